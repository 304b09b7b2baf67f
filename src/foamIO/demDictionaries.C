#include "demDictionaries.H"
#include "IOstreams.H"
#include "dem/SphereGeometry.hpp"
#include "IFstream.H"
#include "OSspecific.H"
#include "clockTime.H"

#include "dem/Error.hpp"
#include "demGuard.H"
#include "dem/PackingIO.hpp"
#include "dem/Restart.hpp"
#include "triaxialIO.H"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <fstream>
#include <random>

namespace Foam
{
namespace demIO
{


namespace
{
// A dem::Error while reading restart files (they name file and line) is a
// FatalError about those files, not about the dictionary that asked.
template<class F>
auto restartGuarded(const fileName& what, F f) -> decltype(f())
{
    try
    {
        return f();
    }
    catch (const dem::Error& e)
    {
        FatalErrorInFunction
            << "Cannot restart from " << what << ": " << e.what() << exit(FatalError);
        throw;  // not reached: FatalError exits
    }
}

const dictionary& coeffs(const dictionary& dict, const word& model, const wordList& coeffKeys)
{
    const dictionary& c = dict.subDict(model + "Coeffs");
    checkEntries(c, coeffKeys);
    return c;
}
}




dem::ContactModel readContactModel(const dictionary& dict)
{
    checkEntries(dict, {"normal", "linearCoeffs", "damping", "dampingRatioCoeffs",
        "coefficientsCoeffs", "massProportionalCoeffs", "tangential",
        "linearCoulombCoeffs", "rolling", "linearSpringCoeffs"});

    dem::ContactModel m;
    const word normal = readModelName(dict, "normal", toWordList(dem::normalTypeNames()));
    m.normal = dem::normalTypeFromName(normal);
    if (m.normal == dem::NormalType::linear)
        m.kn = coeffs(dict, normal, {"kn"}).get<scalar>("kn");

    const word tangential = readModelName(dict, "tangential", toWordList(dem::tangentialTypeNames()));
    m.tangential = dem::tangentialTypeFromName(tangential);
    if (m.tangential == dem::TangentialType::linearCoulomb)
    {
        const dictionary& c = coeffs(dict, tangential, {"ks", "mu"});
        m.ks = c.get<scalar>("ks");
        m.mu = c.get<scalar>("mu");
    }

    const word rolling = readModelName(dict, "rolling", toWordList(dem::rollingTypeNames()));
    m.rolling = dem::rollingTypeFromName(rolling);
    // linearSpringCoeffs are read also with `rolling none` when given: a
    // loading stage may switch the rolling restraint on (stage entry rolling).
    if (m.rolling == dem::RollingType::linearSpring || dict.found("linearSpringCoeffs"))
    {
        const dictionary& c = coeffs(dict, "linearSpring", {"kr", "etaR", "rollingLimit"});
        m.kr = c.get<scalar>("kr");
        m.etaR = c.get<scalar>("etaR");
        m.rollingLimit = c.getOrDefault<scalar>("rollingLimit", 0);
    }

    const word damping = readModelName(dict, "damping", toWordList(dem::dampingTypeNames()));
    // The setters check their coefficients (dem::Error): report them on this dictionary.
    guarded(dict, [&] {
    switch (dem::dampingTypeFromName(damping))
    {
        case dem::DampingType::none:
            m.setNoDamping();
            break;
        case dem::DampingType::dampingRatio:
            m.setDampingRatio(coeffs(dict, damping, {"zeta"}).get<scalar>("zeta"));
            break;
        case dem::DampingType::coefficients:
        {
            const dictionary& c = coeffs(dict, damping, {"etaN", "etaS"});
            m.setDampingCoefficients(c.get<scalar>("etaN"), c.getOrDefault<scalar>("etaS", 0));
            break;
        }
        case dem::DampingType::massProportional:
        {
            const dictionary& c = coeffs(dict, damping, {"gammaN", "gammaS"});
            m.setMassProportionalDamping(c.get<scalar>("gammaN"), c.getOrDefault<scalar>("gammaS", 0));
            break;
        }
    }
    });
    guarded(dict, [&] { m.validate(dict.name()); });
    return m;
}


void readParticles(const dictionary& dict, const Time& runTime, dem::World& world)
{
    checkEntries(dict, {"type", "density", "fileCoeffs", "latticeCoeffs", "specimenCoeffs", "stateCoeffs"});
    const word type = readModelName(dict, "type", {"file", "lattice", "specimen", "state"});
    const scalar density = dict.get<scalar>("density");

    if (type == "state")
    {
        // Restart: the particles written at a time directory (default: the
        // start time). With demContacts.dat beside them: exact (storage
        // order, contact histories, time; buildWorld does it).
        if (dem::hasRestart(stateDirectory(dict, runTime))) return;
        // Older state files: in id order so ids are kept, no contact history.
        const fileName path = stateDirectory(dict, runTime)/"demParticles.dat";
        auto states = restartGuarded(path, [&] { return dem::readParticleStates(path); });
        std::sort(states.begin(), states.end(),
                  [](const dem::ParticleState& a, const dem::ParticleState& b) { return a.id < b.id; });
        guarded(dict, [&] {
            for (const auto& s : states) world.particles.add(s.x, s.radius, density, s.v, s.omega);
        });
        Info<< "Read " << label(states.size()) << " particles from " << path << nl;
        return;
    }

    if (type == "file")
    {
        const dictionary& c = coeffs(dict, type, {"file"});
        fileName path = c.get<fileName>("file");
        path.expand();
        // (the case, not processorN, in a parallel run)
        if (!path.isAbsolute()) path = runTime.globalPath()/path;
        guarded(c, [&] { return dem::addPacking(world.particles, dem::readPacking(path), density); });
    }
    else
    {
        // A regular lattice with random jitter: a quick loose packing for demos.
        const dictionary& c = coeffs(dict, type, {"origin", "n", "spacing", "radius", "jitter", "seed"});
        const vector origin = c.get<vector>("origin");
        const Vector<label> n = c.get<Vector<label>>("n");
        const scalar spacing = c.get<scalar>("spacing");
        const scalar radius = c.get<scalar>("radius");
        const scalar jitter = c.getOrDefault<scalar>("jitter", 0);
        // A lattice with no ball along one axis is an empty scene, not a demo
        if (min(n.x(), min(n.y(), n.z())) < 1)
        {
            FatalIOErrorInFunction(c)
                << "n " << n << " in " << c.name() << ": the lattice needs at least one ball"
                << " along each axis" << exit(FatalIOError);
        }
        // Radii vary by +-jitter; centres move at most half the remaining gap,
        // so neighbours never overlap.
        const scalar rMax = radius*(1 + jitter);
        if (jitter < 0 || jitter >= 1 || spacing < 2*rMax)
        {
            FatalIOErrorInFunction(c)
                << "spacing " << spacing << " is too small for radius " << radius
                << " and jitter " << jitter << ": spheres would overlap"
                << exit(FatalIOError);
        }
        std::mt19937_64 rng(readCountOrDefault(c, "seed", 1, 0));
        std::uniform_real_distribution<double> u(-1, 1);
        const scalar amplitude = 0.5*(spacing - 2*rMax);
        guarded(c, [&] {
            for (label k = 0; k < n.z(); ++k)
                for (label j = 0; j < n.y(); ++j)
                    for (label i = 0; i < n.x(); ++i)
                    {
                        const dem::Vec3 x = toVec3(origin) + spacing*dem::Vec3(i + 0.5, j + 0.5, k + 0.5);
                        const dem::Vec3 d(u(rng), u(rng), u(rng));
                        world.particles.add(x + amplitude*d/std::sqrt(3.0), radius*(1 + jitter*u(rng)), density);
                    }
        });
    }
}


namespace
{
// The void ratio the specimen would have in the cell, from packedVoidRatio
// or nParticles: below the densest packing of equal spheres (FCC, e =
// 3 sqrt(2)/pi - 1 = 0.350) the balls cannot be placed at all, at or below
// zero they hold more solid than the cell's volume.
void checkSpecimenVoidRatio(const dictionary& c, const lab::TriaxialCell& cell, const lab::SpecimenSpec& spec)
{
    if (!(spec.ballDiameter > 0) || (spec.nParticles == 0 && !(spec.packedVoidRatio > 0))) return;  // the generator says so
    // The laboratory's own count and void ratio: they check the ball's size
    // against the cell before any volume is computed (no overflow).
    lab::CellGeometry g;
    g.diameter = 2*cell.radius();
    g.height = cell.height();
    const std::size_t N = spec.nParticles
        ? std::size_t(spec.nParticles)
        : guarded(c, [&] { return lab::ballNumber(g, spec.ballDiameter, spec.packedVoidRatio); });
    if (N == 0) return;  // the generator says so
    const scalar e = guarded(c, [&] { return lab::voidRatioOf(g, spec.ballDiameter, N); });
    const scalar Vb = dem::pi*pow3(spec.ballDiameter)/6;
    const scalar V = dem::pi*sqr(cell.radius())*cell.height();
    const scalar eMin = 3*std::sqrt(2.0)/dem::pi - 1;
    if (e < eMin)
    {
        FatalIOErrorInFunction(c)
            << (spec.nParticles ? "nParticles " : "packedVoidRatio ")
            << (spec.nParticles ? scalar(spec.nParticles) : spec.packedVoidRatio) << " in " << c.name()
            << ": " << label(N) << " balls of diameter " << spec.ballDiameter << " m (solid volume " << N*Vb
            << " m3) in the cell of volume " << V << " m3 give a void ratio " << e
            << (e <= 0 ? ", not positive" : "")
            << ", below " << eMin << ", that of the densest packing of equal spheres: the generator cannot place balls this densely"
            << exit(FatalIOError);
    }
}
}


bool continuesRun(const Time& runTime)
{
    return runTime.value() > 0 && dem::hasRestart(runTime.timePath()/"uniform");
}


fileName stateDirectory(const dictionary& particles, const Time& runTime)
{
    const dictionary* c = particles.findDict("stateCoeffs");
    if (c) checkEntries(*c, {"time"});
    const word time = c ? c->getOrDefault<word>("time", runTime.timeName()) : runTime.timeName();
    return runTime.path()/time/"uniform";
}


void readWalls(const dictionary& dict, const dem::ContactModel& defaultContact,
               dem::World& world, demScene& scene)
{
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << e.keyword() << "' in " << dict.name()
                << " must be a wall sub-dictionary" << exit(FatalIOError);
        }
        const dictionary& w = e.dict();
        const word name = e.keyword();
        const word type = readModelName(w, "type", {"plane", "cylinder", "triaxialCell"});
        const dem::ContactModel contact =
            w.found("contact") ? readContactModel(w.subDict("contact")) : defaultContact;

        dem::Wall* wall = nullptr;
        if (type == "triaxialCell")
        {
            if (scene.cell)
            {
                FatalIOErrorInFunction(w) << "Only one triaxialCell is allowed" << exit(FatalIOError);
            }
            const lab::CellGeometry g = readCellGeometry(w);
            scene.cell.reset(new lab::TriaxialCell(world, g, contact));
            continue;
        }
        else if (type == "plane")
        {
            checkEntries(w, {"type", "origin", "normal", "contact", "motion"});
            const vector origin = w.get<vector>("origin");
            const vector normal = w.get<vector>("normal");
            wall = guarded(w, [&] {
                return &world.addWall<dem::PlaneWall>(name, toVec3(origin), toVec3(normal), contact);
            });
        }
        else
        {
            checkEntries(w, {"type", "axisPoint", "axis", "radius", "side", "contact", "motion"});
            const vector axisPoint = w.get<vector>("axisPoint");
            const vector axis = w.get<vector>("axis");
            const scalar radius = w.get<scalar>("radius");
            const word side = readModelName(w, "side", {"inside", "outside"});
            wall = guarded(w, [&] {
                return &world.addWall<dem::CylinderWall>(name, toVec3(axisPoint), toVec3(axis), radius,
                    side == "inside" ? dem::CylinderWall::Side::inside : dem::CylinderWall::Side::outside,
                    contact);
            });
        }

        if (const dictionary* motion = w.findDict("motion"))
        {
            checkEntries(*motion, {"type", "rate"});
            const word mtype = readModelName(*motion, "type", {"fixed", "constantRate"});
            if (mtype == "constantRate")
                wall->setController(std::make_shared<dem::ConstantRate>(motion->get<scalar>("rate")));
        }
    }
}


demScene buildWorld(const dictionary& demProperties, const Time& runTime, dem::World& world,
                    const lab::GenerationRanks& generationRanks)
{
    demScene scene;
    checkEntries(demProperties, {"FoamFile", "gravity", "neighbourSearch", "particles",
        "contact", "wallContact", "walls", "forceTimeStep", "checkInitialOverlap", "progressInterval",
        "timing"});

    world.gravity = toVec3(demProperties.getOrDefault<vector>("gravity", Zero));

    const dictionary& ns = demProperties.subDict("neighbourSearch");
    checkEntries(ns, {"skin", "sortInterval"});
    guarded(ns, [&] {
        world.neighbours().setSkin(ns.get<scalar>("skin"));
        world.neighbours().setSortInterval(readCountOrDefault(ns, "sortInterval", 20, 1));
    });

    world.particleContact = readContactModel(demProperties.subDict("contact"));
    const dem::ContactModel wallContact = demProperties.found("wallContact")
        ? readContactModel(demProperties.subDict("wallContact")) : world.particleContact;
    readWalls(demProperties.subDict("walls"), wallContact, world, scene);

    const dictionary& particles = demProperties.subDict("particles");
    const word particleType = particles.get<word>("type");
    fileName restartDir;
    if (particleType != "state" && continuesRun(runTime))
    {
        restartDir = runTime.timePath()/"uniform";
        scene.continued = true;
    }
    else if (particleType == "state" && dem::hasRestart(stateDirectory(particles, runTime)))
        restartDir = stateDirectory(particles, runTime);
    if (!restartDir.empty())
    {
        // Exact restart (dem/Restart.hpp): nothing is generated or checked.
        const scalar density = particles.get<scalar>("density");
        scene.restartTimeStep = restartGuarded(restartDir, [&] { return dem::readRestart(restartDir, world, density); });
        scene.restarted = true;
        Info<< "Restart from " << restartDir << ": " << label(world.particles.size())
            << " particles, walls, " << label(world.neighbours().pairCount())
            << " neighbour pairs with their contact histories, t = " << world.time()
            << " s, step " << label(world.stepCount()) << nl;
        return scene;
    }
    if (particleType == "specimen")
    {
        if (!scene.cell)
        {
            FatalIOErrorInFunction(particles)
                << "particles of type specimen need a wall of type triaxialCell"
                << exit(FatalIOError);
        }
        checkEntries(particles, {"type", "density", "specimenCoeffs"});
        lab::SpecimenSpec spec = readSpecimenSpec(particles);
        checkSpecimenVoidRatio(particles.subDict("specimenCoeffs"), *scene.cell, spec);
        spec.forceTimeStep = demProperties.getOrDefault<bool>("forceTimeStep", false);
        setTimeStep(demProperties, runTime, world);
        Info<< "Generating the specimen ..." << endl;
        // A line at most every 10 s of wall-clock time: large specimens take minutes
        clockTime clock;
        scalar lastLine = 0;
        const auto progress = [&](const lab::GenerationProgress& g) {
            const scalar elapsed = clock.elapsedTime();
            if (elapsed - lastLine < 10) return;
            lastLine = elapsed;
            Info<< "  generation: " << g.phase << " step " << label(g.step);
            if (g.steps > 0) Info<< " of at most " << label(g.steps);
            Info<< ", elapsed " << label(elapsed) << " s";
            if (g.unbalancedForceRatio > 0)
            {
                Info<< ", unbalanced-force ratio " << g.unbalancedForceRatio << " (stops below "
                    << spec.relaxTolerance << ")";
            }
            else if (g.steps > g.step)
            {
                Info<< ", growth ETA " << label(elapsed*scalar(g.steps - g.step)/g.step) << " s";
            }
            Info<< endl;
        };
        // distributed yes: over the ranks of a parallel run (another specimen per rank count)
        const bool distributed = spec.distributed && generationRanks;
        if (distributed) Info<< "  distributed over " << label(Pstream::nProcs()) << " ranks" << nl;
        scene.generation = guarded(particles, [&] {
            return lab::generateSpecimen(*scene.cell, spec, progress, distributed ? generationRanks : lab::GenerationRanks());
        });
        scene.generated = true;
        Info<< "Specimen: " << label(scene.generation.nParticles) << " balls, packed void ratio "
            << scene.generation.packedVoidRatio << ", relaxed in " << label(scene.generation.relaxSteps)
            << " steps to unbalanced-force ratio " << scene.generation.unbalancedForceRatio
            << "; grown in " << label(scene.generation.growthSteps) << " steps, friction at the end "
            << scene.generation.finalGenerationFriction << ", mean wall stress "
            << scene.generation.meanWallStress << " Pa; relaxation ended "
            << lab::relaxationEndName(scene.generation.relaxationEnd) << nl;
    }
    else
    {
        readParticles(particles, runTime, world);
    }
    if (particles.get<word>("type") == "state")
    {
        // The walls as they were when the state was written.
        const fileName path = stateDirectory(particles, runTime)/"demWalls.dat";
        restartGuarded(path, [&] { dem::readWallStates(path, world.walls); });
        Info<< "Read wall positions from " << path << nl;
        WarningInFunction
            << "No demContacts.dat in " << path.path() << ": the contact history starts from zero"
            << " (not an exact restart)" << endl;
    }

    const scalar tolerance = demProperties.getOrDefault<scalar>("checkInitialOverlap", 0.01);
    // A generated specimen is the result of DEM dynamics: its overlaps are
    // contact deformations, not input errors.
    const bool restart = particles.get<word>("type") == "state";
    if (!scene.generated && !restart) guarded(demProperties, [&] { world.checkInitialState(tolerance); });
    return scene;
}




void setTimeStep(const dictionary& demProperties, const Time& runTime, dem::World& world,
                 scalar restartTimeStep)
{
    const bool force = demProperties.getOrDefault<bool>("forceTimeStep", false);
    scalar dt = runTime.deltaTValue();
    if (restartTimeStep > 0)
    {
        if (mag(dt - restartTimeStep) <= 1e-9*restartTimeStep) dt = restartTimeStep;
        else
        {
            Info<< "deltaT " << dt << " s differs from the restart's time step " << restartTimeStep
                << " s: the run continues with deltaT (not an exact continuation)" << nl;
        }
    }
    // The offending entry is controlDict's deltaT: report it there.
    guarded(runTime.controlDict(), [&] { world.setTimeStep(dt, force); });
    const scalar critical = world.criticalTimeStep();
    Info<< "DEM time step " << world.timeStep() << " s";
    if (std::isfinite(critical))
    {
        Info<< " = " << world.timeStep()/critical << " x sqrt(m_min/k_max)";
    }
    else
    {
        // a specimen to generate: the generation checks it against its balls
        Info<< " (no particles yet: checked against the balls generated)";
    }
    Info<< (force ? " (forced)" : "") << nl;
}

} // End namespace demIO
} // End namespace Foam
