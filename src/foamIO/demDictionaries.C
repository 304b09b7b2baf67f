#include "demDictionaries.H"
#include "IOstreams.H"
#include "dem/SphereGeometry.hpp"
#include "IFstream.H"
#include "OSspecific.H"

#include "dem/Error.hpp"
#include "demGuard.H"
#include "dem/PackingIO.hpp"
#include "dem/Restart.hpp"
#include "triaxialIO.H"

#include <algorithm>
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


void checkEntries(const dictionary& dict, const wordList& allowed)
{
    for (const entry& e : dict)
    {
        // Keywords starting with '_' are the user's variables for $macro
        // expansion (e.g. the per-test values of cases/okada2007).
        if (e.keyword().size() && e.keyword()[0] == '_') continue;
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << "Unknown entry '" << e.keyword() << "' in dictionary "
                << dict.name() << nl << "Valid entries are " << allowed
                << exit(FatalIOError);
        }
    }
}


label readCountOrDefault(const dictionary& dict, const word& key, label deflt, label minValue)
{
    const label n = dict.getOrDefault<label>(key, deflt);
    if (n < minValue)
    {
        FatalIOErrorInFunction(dict)
            << "Entry '" << key << "' in " << dict.name() << " is " << n
            << "; it must be a whole number of at least " << minValue
            << exit(FatalIOError);
    }
    return n;
}


label readCount(const dictionary& dict, const word& key, label minValue)
{
    // get<> first: a missing entry is reported as missing, not as too small
    dict.get<label>(key);
    return readCountOrDefault(dict, key, 0, minValue);
}


autoPtr<IOdictionary> optionalDictionary(const Time& runTime, const word& name)
{
    const fileName path = runTime.path()/runTime.constant()/name;
    // exists() without the gzip check: a directory of that name counts too
    const bool plain = Foam::exists(path, false);
    if (!plain && !isFile(path + ".gz", false)) return nullptr;

    auto refuse = [&path](const std::string& what)
    {
        FatalIOError("Foam::demIO::optionalDictionary", __FILE__, __LINE__, path, 1)
            << path << " " << what.c_str() << nl
            << "    A file of this name must be a readable OpenFOAM dictionary (FoamFile header,"
            << " class dictionary); remove it to run without it" << exit(FatalIOError);
    };
    if (plain && isDir(path)) refuse("is a directory, not a dictionary file");
    if (plain)
    {
        // Empty and binary files are recognised before the parser sees them,
        // so that the message says so.
        std::ifstream in(path, std::ios::binary);
        char buf[4096];
        in.read(buf, sizeof buf);
        const std::streamsize n = in.gcount();
        bool blank = true, binary = false;
        for (std::streamsize i = 0; i < n; ++i)
        {
            const unsigned char c = static_cast<unsigned char>(buf[i]);
            if (!std::isspace(c)) blank = false;
            if (c == 0 || (c < 32 && !std::isspace(c)) || c == 127) binary = true;
        }
        if (!in.good() && !in.eof()) refuse("cannot be read");
        if (blank) refuse("is empty");
        if (binary) refuse("is binary (control or NUL bytes), not a text dictionary");
    }
    {
        IFstream is(path);
        if (!is.good()) refuse("cannot be opened for reading");
        const token first(is);
        if (!(is.good() && first.isWord() && first.wordToken() == "FoamFile"))
        {
            refuse("has no FoamFile header (the first entry must be FoamFile { ... })");
        }
        const dictionary header(is);
        const word cls = header.getOrDefault<word>("class", word::null);
        if (cls != IOdictionary::typeName)
        {
            refuse("has class '" + cls + "' in its FoamFile header, expected 'dictionary'");
        }
    }
    return autoPtr<IOdictionary>::New
    (
        IOobject(name, runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    );
}


word readModelName(const dictionary& dict, const word& key, const wordList& valid)
{
    const word name = dict.get<word>(key);
    if (!valid.found(name))
    {
        FatalIOErrorInFunction(dict)
            << "Unknown " << key << " model '" << name << "' in " << dict.name()
            << nl << "Valid " << key << " models are " << valid
            << exit(FatalIOError);
    }
    return name;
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
        if (!path.isAbsolute()) path = runTime.path()/path;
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


demScene buildWorld(const dictionary& demProperties, const Time& runTime, dem::World& world)
{
    demScene scene;
    checkEntries(demProperties, {"FoamFile", "gravity", "neighbourSearch", "particles",
        "contact", "wallContact", "walls", "forceTimeStep", "checkInitialOverlap", "progressInterval"});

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
        scene.generation = guarded(particles, [&] { return lab::generateSpecimen(*scene.cell, spec); });
        scene.generated = true;
        Info<< "Specimen: " << label(scene.generation.nParticles) << " balls, packed void ratio "
            << scene.generation.packedVoidRatio << ", relaxed in " << label(scene.generation.relaxSteps)
            << " steps to unbalanced-force ratio " << scene.generation.unbalancedForceRatio << nl;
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


void checkControlDict(const fileName& path)
{
    // Before Time is constructed: Time's own check covers writeControl
    // timeStep only, writeInterval 0 traps (SIGFPE) in Time::readDict and a
    // negative one never writes. A file that does not parse is left to Time.
    if (!isFile(path)) return;
    IFstream is(path);
    const dictionary dict(is);
    if (!dict.found("writeInterval")) return;  // Time's default
    const scalar w = dict.get<scalar>("writeInterval");
    if (!(w > 0) || !std::isfinite(w))
    {
        FatalIOErrorInFunction(dict)
            << "writeInterval " << w << " in system/controlDict must be positive (the interval"
            << " of the particle output and restart files: time, or steps for writeControl timeStep)"
            << exit(FatalIOError);
    }
}


scalar minRadius(const dem::World& world)
{
    const auto& r = world.particles.radius;
    return r.empty() ? 0 : *std::min_element(r.begin(), r.end());
}


void checkMotion(const dictionary& demProperties, const Time& runTime, const dem::World& world)
{
    const scalar dt = world.timeStep();
    const scalar rMin = minRadius(world);
    if (!(rMin > 0) || !(dt > 0)) return;
    const scalar dxMax = maxStepMotion*rMin;

    // Wall motions: refused, a wall that jumps into the balls is not a
    // loading but a numerical artefact (contact forces from the jump).
    const dictionary& walls = demProperties.subDict("walls");
    for (const entry& e : walls)
    {
        if (!e.isDict()) continue;
        const dictionary* motion = e.dict().findDict("motion");
        if (!motion || motion->getOrDefault<word>("type", "fixed") != "constantRate") continue;
        const scalar rate = motion->get<scalar>("rate");
        if (!(mag(rate)*dt <= dxMax))
        {
            FatalIOErrorInFunction(*motion)
                << "rate " << rate << " m/s of wall '" << e.keyword() << "' in " << motion->name()
                << " moves it " << mag(rate)*dt << " m per DEM step (deltaT " << dt << " s), more than "
                << maxStepMotion*100 << " % of the smallest ball radius " << rMin << " m" << nl
                << "    The limit is |rate| <= " << dxMax/dt << " m/s at this deltaT" << exit(FatalIOError);
        }
    }

    // Gravity: warned. The speed after falling the scene's height H,
    // sqrt(2 g H), times dt; the contacts may still stop the balls in time
    // (the time step limit is checked on its own), but a fall that fast is
    // worth a word.
    const dem::Vec3 g = world.gravity;
    const scalar gMag = g.norm();
    if (gMag > 0 && world.particles.size())
    {
        const dem::Vec3 down = g/gMag;
        scalar lo = GREAT, hi = -GREAT;
        for (const auto& x : world.particles.x)
        {
            lo = min(lo, scalar(x.dot(down)));
            hi = max(hi, scalar(x.dot(down)));
        }
        // plane walls facing against gravity below the balls (a floor)
        for (const auto& w : world.walls)
        {
            if (const auto* p = dynamic_cast<const dem::PlaneWall*>(w.get()))
            {
                if (p->normal().dot(down) < -0.5) hi = max(hi, scalar(p->point().dot(down)));
            }
        }
        const scalar H = hi - lo;
        const scalar v = std::sqrt(2*gMag*max(H, scalar(0)));
        if (v*dt > dxMax)
        {
            IOWarningInFunction(demProperties)
                << "gravity " << toVector(g) << " in " << demProperties.name() << ": a ball falling the"
                << " scene's height " << H << " m reaches sqrt(2 g H) = " << v << " m/s and moves "
                << v*dt << " m per DEM step (deltaT " << dt << " s), more than " << maxStepMotion*100
                << " % of the smallest ball radius " << rMin << " m; reduce deltaT below "
                << dxMax/v << " s for resolved impacts" << endl;
        }
    }

    // A forced time step above the limit: warned (forcing is deliberate).
    if (demProperties.getOrDefault<bool>("forceTimeStep", false))
    {
        const scalar crit = world.criticalTimeStep();
        if (std::isfinite(crit) && dt > dem::World::maxTimeStepFactor*crit)
        {
            IOWarningInFunction(demProperties)
                << "forceTimeStep yes in " << demProperties.name() << ": deltaT " << dt << " s is "
                << dt/crit << " x the critical step sqrt(m_min/k_max) = " << crit << " s, above the limit "
                << dem::World::maxTimeStepFactor << " x; contacts are not resolved and the run may"
                << " blow up (the results are not checked for it)" << endl;
        }
    }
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
    Info<< "DEM time step " << world.timeStep() << " s = "
        << world.timeStep()/world.criticalTimeStep() << " x sqrt(m_min/k_max)"
        << (force ? " (forced)" : "") << nl;
}

} // End namespace demIO
} // End namespace Foam
