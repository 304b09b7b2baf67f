#include "meshDarcyCoupling.H"

#include "surfaceFields.H"
#include "pointFields.H"
#include "pointIOField.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"

#include "demDictionaries.H"

#include "dem/ContactKernel.hpp"
#include "dem/World.hpp"
#include "laboratory/Servo.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace Foam
{
namespace poroDem
{

namespace
{
// Our own entries of meshDarcyCoeffs; the rest belongs to particleMeshMap.
const wordList ownEntries{"couplingInterval", "forceCouplingInterval", "minPorosity", "solidAdvection",
                          "sourceParticles", "skeletonMinContacts", "skeletonMinShare"};
const wordList sourceParticlesNames{"all", "skeleton"};
const wordList mapEntries{"mapping", "subParticleCoeffs", "kernelCoeffs", "particleForce", "darcyCoeffs",
                          "pressureInterpolation"};

dictionary checkedCoeffs(const dictionary& coeffs)
{
    for (const entry& e : coeffs)
    {
        const word& k = e.keyword();
        if (!ownEntries.found(k) && !mapEntries.found(k))
        {
            FatalIOErrorInFunction(coeffs)
                << "Unknown entry '" << k << "' in " << coeffs.name() << nl
                << "Valid entries are " << ownEntries << " and " << mapEntries
                << exit(FatalIOError);
        }
    }
    dictionary d(coeffs);
    for (const word& k : ownEntries) d.remove(k);
    return d;
}

// sourceParticles: all (default) or skeleton; an unknown name lists the valid ones
word readSourceParticles(const dictionary& coeffs)
{
    const word source(coeffs.getOrDefault<word>("sourceParticles", "all"));
    if (!sourceParticlesNames.found(source))
    {
        FatalIOErrorInFunction(coeffs)
            << "Unknown sourceParticles '" << source << "' in " << coeffs.name() << nl
            << "Valid sourceParticles are " << sourceParticlesNames << exit(FatalIOError);
    }
    return source;
}

label patchOf(const fvMesh& mesh, const word& name)
{
    const label i = mesh.boundaryMesh().findPatchID(name);
    if (i < 0)
    {
        FatalErrorInFunction
            << "couplingModel meshDarcy: the mesh has no patch '" << name
            << "' (the wall of the triaxialCell behind it); patches are "
            << mesh.boundaryMesh().names() << nl
            << "Name the patches bottom, top and cylinder in system/blockMeshDict"
            << exit(FatalError);
    }
    return i;
}

// The blockMesh points of constant/polyMesh; the mesh is moved back onto
// them if it was read at a later (stretched) time, so that everything
// built on the mesh (map, probe) starts from the same geometry.
pointField blockMeshPoints(fvMesh& mesh)
{
    const pointIOField x
    (
        IOobject("points", mesh.time().constant(), polyMesh::meshSubDir, mesh, IOobject::MUST_READ,
                 IOobject::NO_WRITE, false)
    );
    if (x.size() != mesh.nPoints())
    {
        FatalErrorInFunction
            << x.objectPath() << " has " << x.size() << " points, the mesh " << mesh.nPoints()
            << exit(FatalError);
    }
    if (x != mesh.points()) mesh.movePoints(x);
    return x;
}

const char* const stateFile = "meshDarcyState";

inline vector toVector(const dem::Vec3& v) { return vector(v.x(), v.y(), v.z()); }
inline dem::Vec3 toVec3(const vector& v) { return dem::Vec3(v.x(), v.y(), v.z()); }

// The normal damping ratio of the particle contact (World::criticalTimeStep's reading)
scalar contactDampingRatio(const dem::World& world)
{
    const dem::ContactModel& m = world.particleContact;
    if (world.particles.empty() || m.normal == dem::NormalType::none || !(m.kn > 0)) return 0;
    const double mEff = 0.5*world.particles.minMass();
    return dem::dashpot(m.normalDashpot, mEff)/(2.0*std::sqrt(mEff*m.kn));
}
}


scalar meshDarcyCoupling::fluidStiffness::couplingStepLimit() const
{
    const scalar w = omega();
    if (!(w > 0)) return GREAT;
    return min(1/w, 2*dampingRatio*contactOmega/(w*w));
}


scalar meshDarcyCoupling::fluidStiffness::timeStepLimit() const
{
    const scalar w2 = sqr(omega()) + sqr(contactOmega);
    return w2 > 0 ? dem::World::maxTimeStepFactor/std::sqrt(w2) : GREAT;
}


meshDarcyCoupling::meshDarcyCoupling
(
    Time& runTime,
    fvMesh& mesh,
    const dictionary& coeffs,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
:
    runTime_(runTime),
    mesh_(mesh),
    points0_(blockMeshPoints(mesh)),
    mapDict_(checkedCoeffs(coeffs)),
    fluid_(mesh),
    map_(mesh, mapDict_),
    couplingInterval_(coeffs.get<label>("couplingInterval")),
    forceInterval_(coeffs.getOrDefault<bool>("forceCouplingInterval", false)),
    minPorosity_(coeffs.getOrDefault<scalar>("minPorosity", 0.01)),
    solidAdvection_(coeffs.getOrDefault<bool>("solidAdvection", false)),
    skeletonSource_(readSourceParticles(coeffs) == "skeleton"),
    skeletonMinContacts_(coeffs.getOrDefault<label>("skeletonMinContacts", 2)),
    skeletonMinShare_(coeffs.getOrDefault<scalar>("skeletonMinShare", 0.3)),
    radius0_(0),
    z0_(GREAT),
    z1_(-GREAT),
    cell_(cell),
    lo0_(point::uniform(GREAT)),
    hi0_(point::uniform(-GREAT)),
    lastMap_(6, GREAT),
    startDir_(runTime.timePath()/"uniform")
{
    if (couplingInterval_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "couplingInterval " << couplingInterval_ << " in " << coeffs.name()
            << " must be at least 1 (DEM steps per fluid step)" << exit(FatalIOError);
    }
    if (skeletonMinContacts_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "skeletonMinContacts " << skeletonMinContacts_ << " in " << coeffs.name()
            << " must be at least 1" << exit(FatalIOError);
    }
    if (!(skeletonMinShare_ > 0 && skeletonMinShare_ <= 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "skeletonMinShare " << skeletonMinShare_ << " in " << coeffs.name()
            << " must lie in (0, 1]" << exit(FatalIOError);
    }
    if (!(minPorosity_ > 0 && minPorosity_ < 1))
    {
        FatalIOErrorInFunction(coeffs)
            << "minPorosity " << minPorosity_ << " in " << coeffs.name()
            << " must lie in (0, 1)" << exit(FatalIOError);
    }
    for (const point& x : points0_)
    {
        lo0_ = min(lo0_, x);
        hi0_ = max(hi0_, x);
    }
    if (skeletonSource_)
    {
        Info<< "meshDarcy: sourceParticles skeleton: the storage source from the displacements of"
            << " the balls with >= " << skeletonMinContacts_ << " contacts (rattlers follow the"
            << " skeleton around them)" << nl;
    }
    if (!cell_)
    {
        matchSceneWalls(world);
        Info<< "meshDarcy: static scene, " << mesh.nCells() << " cells (bounds " << lo0_
            << " to " << hi0_ << " m), Kf " << fluid_.fluidBulkModulus() << " Pa, k "
            << fluid_.permeability() << " m/s, couplingInterval " << couplingInterval_
            << " DEM steps; active from the first step (p = 0 on the initial state)" << nl;
        moveMesh(world);
        // A continued run reads the fluid state back at its first step
        resumeScene_ = demIO::continuesRun(runTime);
        return;
    }
    for (const char* name : {"bottom", "top", "cylinder"})
    {
        loadPatches_.append(patchOf(mesh, name));
    }
    for (const dem::Wall* w : {static_cast<const dem::Wall*>(&cell->bottom()),
                               static_cast<const dem::Wall*>(&cell->top()),
                               static_cast<const dem::Wall*>(&cell->cylinder())})
    {
        for (std::size_t i = 0; i < world.walls.size(); ++i)
        {
            if (world.walls[i].get() == w) loadWalls_.push_back(i);
        }
    }
    loads_.resize(3);
    scalar rMax = 0;
    for (const point& x : points0_)
    {
        rMax = max(rMax, std::hypot(x.x(), x.y()));
        z0_ = min(z0_, x.z());
        z1_ = max(z1_, x.z());
    }
    // The radius of the circle with the mesh's cross-section area: the
    // polygon of the cylinder patch (16 facets: 2.5 % less area than its
    // circle) is stretched to the same volume as the cell, so that the void
    // volume and its changes are the cell's.
    if (z1_ > z0_)
    {
        radius0_ = std::sqrt(gSum(mesh.V().field())/(constant::mathematical::pi*(z1_ - z0_)));
    }
    if (!(radius0_ > 0) || !(z1_ > z0_))
    {
        FatalErrorInFunction
            << "couplingModel meshDarcy: the mesh (radius " << radius0_ << ", z from "
            << z0_ << " to " << z1_ << ") is not a cylinder about the z axis"
            << exit(FatalError);
    }

    Info<< "meshDarcy: " << mesh.nCells() << " cells (blockMesh radius " << rMax
        << " m, of equal area " << radius0_
        << " m, z " << z0_ << " to " << z1_ << " m; triaxial cell radius " << cell->radius()
        << " m, z " << cell->bottomZ() << " to " << cell->topZ() << " m), Kf "
        << fluid_.fluidBulkModulus() << " Pa, k " << fluid_.permeability()
        << " m/s, couplingInterval " << couplingInterval_ << " DEM steps" << nl
        << "meshDarcy: inactive until shearing starts (drained consolidation); the mesh then"
        << " follows the walls" << nl;

    // Start-up estimate on the generated specimen, the mesh on the walls
    // (decided again on the consolidated state at startShearing).
    moveMesh(world);
    scalarField Vvoid;
    mapSolid(world.particles, Vvoid);
    setPorosity(Vvoid);
    const fluidStiffness s = stiffness(world);
    const scalar T = s.couplingStepLimit();
    Info<< "meshDarcy: fluid stiffness k_f " << s.particleStiffness << " N/m per ball ("
        << s.sampled << " balls probed: omega " << s.particleOmega << " 1/s; cell mode"
        << " 2 sqrt(Kf/(n rho_s))/h: " << s.cellOmega << " 1/s; contacts " << s.contactOmega
        << " 1/s, damping ratio " << s.dampingRatio << ")" << nl
        << "meshDarcy: stable coupling step " << T << " s = "
        << label(min(std::floor(T/world.timeStep()), scalar(labelMax))) << " DEM steps of "
        << world.timeStep() << " s (couplingInterval " << couplingInterval_ << "); DEM step limit with the"
        << " fluid " << s.timeStepLimit() << " s (start-up estimate)" << nl;
}


void meshDarcyCoupling::matchSceneWalls(const dem::World& world)
{
    for (label d = 0; d < 3; ++d) boundWall_[d][0] = boundWall_[d][1] = -1;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    wordList unmatched;
    for (std::size_t i = 0; i < world.walls.size(); ++i)
    {
        const dem::Wall& w = *world.walls[i];
        const label patchi = pbm.findPatchID(w.name());
        if (patchi < 0)
        {
            unmatched.append(w.name());
            continue;
        }
        const auto* plane = dynamic_cast<const dem::PlaneWall*>(&w);
        if (!plane)
        {
            FatalErrorInFunction
                << "couplingModel meshDarcy in a static scene: wall '" << w.name()
                << "' of demProperties (type " << w.type() << ") has a patch of the same"
                << " name, but only plane walls are coupled to patches" << exit(FatalError);
        }
        loadPatches_.append(patchi);
        loadWalls_.push_back(i);
        // A wall normal to an axis bounds the box along it: lower if its
        // normal points along +e (particles above it), upper if along -e.
        for (label d = 0; d < 3; ++d)
        {
            const scalar c = plane->normal()[d];
            if (c > 1 - 1e-9) boundWall_[d][0] = label(i);
            if (c < -1 + 1e-9) boundWall_[d][1] = label(i);
        }
    }
    loads_.resize(loadWalls_.size());
    wordList noWall;
    for (const polyPatch& pp : pbm)
    {
        if (!loadPatches_.found(pp.index())) noWall.append(pp.name());
    }
    Info<< "meshDarcy: patches loading the walls of the same name:";
    for (const label patchi : loadPatches_) Info<< ' ' << pbm[patchi].name();
    Info<< nl;
    if (!noWall.empty()) Info<< "meshDarcy: patches without a wall " << noWall << nl;
    if (!unmatched.empty())
    {
        Info<< "meshDarcy: walls without a patch (the water does not push on them) " << unmatched << nl;
    }
}


void meshDarcyCoupling::moveMesh(const dem::World& world)
{
    if (cell_)
    {
        moveMeshTo(cell_->radius(), cell_->bottomZ(), cell_->topZ());
        return;
    }
    // Scene: each axis from the mesh bounds onto its bounding walls (if any)
    scalarField map(6);
    for (label d = 0; d < 3; ++d)
    {
        map[2*d] = lo0_[d];
        map[2*d + 1] = hi0_[d];
        for (label side = 0; side < 2; ++side)
        {
            const label wi = boundWall_[d][side];
            if (wi < 0) continue;
            map[2*d + side] = static_cast<const dem::PlaneWall&>(*world.walls[wi]).point()[d];
        }
    }
    moveMeshToMap(map);
}


void meshDarcyCoupling::moveMeshToMap(const scalarField& map)
{
    if (map == lastMap_) return;   // the walls have not moved: the mesh stays
    lastMap_ = map;
    pointField x(points0_);
    forAll(x, i)
    {
        for (label d = 0; d < 3; ++d)
        {
            const scalar f = (map[2*d + 1] - map[2*d])/(hi0_[d] - lo0_[d]);
            x[i][d] = map[2*d] + f*(points0_[i][d] - lo0_[d]);
        }
    }
    mesh_.movePoints(x);
}


void meshDarcyCoupling::moveMeshTo(const scalar R, const scalar zb, const scalar zt)
{
    lastGeometry_[0] = R;
    lastGeometry_[1] = zb;
    lastGeometry_[2] = zt;
    pointField x(points0_);
    const scalar fr = R/radius0_;
    const scalar fz = (zt - zb)/(z1_ - z0_);
    forAll(x, i)
    {
        x[i] = point(fr*points0_[i].x(), fr*points0_[i].y(), zb + fz*(points0_[i].z() - z0_));
    }
    mesh_.movePoints(x);
}


void meshDarcyCoupling::mapSolid(const dem::Particles& particles, scalarField& Vvoid)
{
    map_.solidVolume(particles, Vs_);
    Vvoid = mesh_.V().field() - Vs_;
}


void meshDarcyCoupling::setPorosity(const scalarField& Vvoid)
{
    volScalarField& n = fluid_.porosity();
    n.primitiveFieldRef() = max(min(Vvoid/mesh_.V().field(), scalar(1)), minPorosity_);
    n.correctBoundaryConditions();
}


meshDarcyCoupling::fluidStiffness meshDarcyCoupling::stiffness(const dem::World& world) const
{
    fluidStiffness s;
    s.dampingRatio = contactDampingRatio(world);
    const scalar crit = world.criticalTimeStep();
    s.contactOmega = std::isfinite(crit) && crit > 0 ? 1/crit : 0;

    const dem::Particles& P = world.particles;
    if (P.empty()) return s;
    const scalar Kf = fluid_.fluidBulkModulus();
    const scalarField& V = mesh_.V().field();
    const scalarField& n = fluid_.porosity().primitiveField();

    // Cell mode: neighbouring cells' solid moving against each other.
    const scalar rhoS = *std::max_element(P.density.begin(), P.density.end());
    const cellList& cf = mesh_.cells();
    const scalarField& magSf = mesh_.magSf().primitiveField();
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    forAll(V, celli)
    {
        scalar aMax = 0;
        for (const label f : cf[celli])
        {
            if (mesh_.isInternalFace(f)) aMax = max(aMax, magSf[f]);
            else
            {
                const label patchi = pbm.whichPatch(f);
                aMax = max(aMax, mesh_.magSf().boundaryField()[patchi][f - pbm[patchi].start()]);
            }
        }
        const scalar h = V[celli]/aMax;
        s.cellOmega = max(s.cellOmega, 2*std::sqrt(Kf/(n[celli]*rhoS))/h);
    }

    // One ball displaced by +-delta along x, y, z: the solid it moves across
    // faces raises p by Kf dVs/(n V) and the pressure pushes it back.
    particleMeshMap probe(mesh_, mapDict_);
    volScalarField dp("meshDarcyProbe", fluid_.p());
    dem::Particles one;
    one.add(P.x[0], P.radius[0], P.density[0]);
    const std::size_t nProbe = std::min<std::size_t>(P.size(), 32);
    const std::size_t stride = P.size()/nProbe;
    scalarField VsPlus, VsMinus;
    std::vector<dem::Vec3> F;
    for (std::size_t k = 0; k < nProbe; ++k)
    {
        const std::size_t i = k*stride;
        one.x[0] = P.x[i];
        one.setRadius(0, P.radius[i]);
        const scalar delta = 0.2*P.radius[i];
        scalar kMax = 0;
        for (direction d = 0; d < 3; ++d)
        {
            dem::Vec3 e = dem::Vec3::Zero();
            e[d] = 1;
            one.x[0] = P.x[i] + delta*e;
            probe.solidVolume(one, VsPlus);
            one.x[0] = P.x[i] - delta*e;
            probe.solidVolume(one, VsMinus);
            one.x[0] = P.x[i];
            // per unit displacement
            dp.primitiveFieldRef() = Kf*(VsPlus - VsMinus)/(2*delta*n*V);
            dp.correctBoundaryConditions();
            probe.fluidForces(dp, fluid_.porosity(), one, F);
            kMax = max(kMax, -F[0][d]);
        }
        s.particleStiffness = max(s.particleStiffness, kMax);
        s.particleOmega = max(s.particleOmega, std::sqrt(kMax/P.mass[i]));
        ++s.sampled;
    }
    return s;
}


void meshDarcyCoupling::applyLimits(dem::World& world, const fluidStiffness& s)
{
    const scalar dt = world.timeStep();
    const scalar T = s.couplingStepLimit();
    const scalar dtMax = s.timeStepLimit();
    Info<< "meshDarcy: fluid stiffness k_f " << s.particleStiffness << " N/m per ball ("
        << s.sampled << " balls probed: omega " << s.particleOmega << " 1/s; cell mode "
        << s.cellOmega << " 1/s; contacts " << s.contactOmega << " 1/s, damping ratio "
        << s.dampingRatio << ")" << nl
        << "meshDarcy: stable coupling step " << T << " s, DEM step limit with the fluid "
        << dtMax << " s (DEM step " << dt << " s, couplingInterval " << couplingInterval_
        << ")" << nl;

    if (dt > dtMax)
    {
        if (forceInterval_)
        {
            WarningInFunction
                << "DEM step " << dt << " s (system/controlDict deltaT) exceeds the limit "
                << dtMax << " s of the contacts plus the fluid spring; kept because of "
                << "forceCouplingInterval yes" << endl;
        }
        else
        {
            Info<< "meshDarcy: the stiff fluid limits the DEM step: deltaT " << dt
                << " s -> " << dtMax << " s (system/controlDict deltaT; keep it with"
                << " forceCouplingInterval yes in constant/couplingProperties)" << nl;
            world.setTimeStep(dtMax, true);
            runTime_.setDeltaT(dtMax, false);
        }
    }
    const scalar dtNow = world.timeStep();
    if (couplingInterval_*dtNow > T)
    {
        const label M = max(label(1), label(std::floor(T/dtNow)));
        if (forceInterval_)
        {
            WarningInFunction
                << "couplingInterval " << couplingInterval_ << " x DEM step " << dtNow
                << " s exceeds the stable coupling step " << T << " s (constant/"
                << "couplingProperties meshDarcyCoeffs couplingInterval); kept because of"
                << " forceCouplingInterval yes" << endl;
        }
        else if (M < couplingInterval_)
        {
            Info<< "meshDarcy: couplingInterval " << couplingInterval_ << " -> " << M
                << " DEM steps (stable coupling step " << T << " s; keep it with"
                << " forceCouplingInterval yes in constant/couplingProperties)" << nl;
            couplingInterval_ = M;
        }
    }
    Info<< "meshDarcy: fluid step " << couplingInterval_*world.timeStep() << " s = "
        << couplingInterval_ << " DEM steps" << nl;
}


void meshDarcyCoupling::startShearing(lab::TriaxialCell& cell, double)
{
    activate(cell.world(), "shearing");
}


void meshDarcyCoupling::startUndrainedLoading(lab::TriaxialCell& cell)
{
    activate(cell.world(), "undrained (drained no) loading");
}


void meshDarcyCoupling::openTable(const dem::World& world, const bool append, const scalar upTo)
{
    if (table_ || tableKept_) return;
    const fileName dir(runTime_.path()/"postProcessing"/"meshDarcy"/"0");
    const fileName file(dir/"meshDarcy.dat");
    if (append && isFile(file))
    {
        // Keep the header and the rows up to the restart time (a run that
        // went further wrote more), then append; the file is rewritten at
        // the first row (table()), so that a run that stops during start-up
        // leaves it as it was.
        std::ifstream in(file);
        std::ostringstream kept;
        std::string line;
        while (std::getline(in, line))
        {
            if (!line.empty() && line[0] != '#' && std::stod(line) > upTo*(1 + 1e-12)) break;
            kept << line << '\n';
        }
        tableKept_.reset(new std::string(kept.str()));
        return;
    }
    mkDir(dir);
    table_.reset(new OFstream(file));
    table_().precision(12);
    table_()
        << "# time pMean pVoidMean voidVolume meshVolume";
    for (const std::size_t wi : loadWalls_) table_() << " load_" << world.walls[wi]->name().c_str();
    for (const std::size_t wi : loadWalls_) table_() << " position_" << world.walls[wi]->name().c_str();
    for (const std::size_t wi : loadWalls_) table_() << " contact_" << world.walls[wi]->name().c_str();
    table_()
        << nl << "# pMean volume-weighted, pVoidMean void-weighted mean excess pressure [Pa];"
        << " volumes [m3]; load_<wall>: the water's compressive normal force on the wall [N];"
        << " position_<wall>: the wall's offset (plane: along its normal; cylinder: radius) [m];"
        << " contact_<wall>: the contacts' compressive normal force on the wall this DEM step [N]"
        << " (the wall's total load is load + contact)" << nl;
}


OFstream& meshDarcyCoupling::table() const
{
    if (tableKept_)
    {
        const fileName file(runTime_.path()/"postProcessing"/"meshDarcy"/"0"/"meshDarcy.dat");
        std::ofstream(file, std::ios::trunc) << *tableKept_;
        tableKept_.reset();
        table_.reset(new OFstream(file, IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true));
        table_().precision(12);
    }
    return table_();
}


void meshDarcyCoupling::resumeShearing(lab::TriaxialCell& cell, double, const lab::RestartState&)
{
    resume(cell.world(), "shearing");
}


void meshDarcyCoupling::resumeUndrainedLoading(lab::TriaxialCell& cell)
{
    resume(cell.world(), "undrained (drained no) loading");
}


void meshDarcyCoupling::resume(dem::World& world, const char* what)
{
    readState(world);
    openTable(world, true, lastUpdate_);
    Info<< "meshDarcy: " << what << " continues from " << (startDir_/stateFile)
        << ": last fluid step at t = " << lastUpdate_ << " s (" << fluidSteps_ << " fluid steps), "
        << "couplingInterval " << couplingInterval_ << ", DEM step " << world.timeStep()
        << " s, void volume " << gSum(Vvoid_) << " m3" << nl;
}


void meshDarcyCoupling::readState(dem::World& world)
{
    const fileName file(startDir_/stateFile);
    std::ifstream in(file);
    auto bad = [&file](const std::string& what)
    {
        FatalErrorInFunction
            << "couplingModel meshDarcy: cannot continue from " << file << ": " << what.c_str()
            << exit(FatalError);
    };
    if (!in) bad("no such file (written at every write time of a coupled stage)");
    in.seekg(0, std::ios::end);
    const std::streamoff fileSize = in.tellg();
    in.seekg(0);
    // Every entry is read as a token: numbers with std::from_chars (exact,
    // as written with 17 digits), finite, counts as signed (no wrap-around)
    // and no larger than the rest of the file can hold.
    auto token = [&](const std::string& what)
    {
        std::string t;
        if (!(in >> t)) bad("unexpected end of file, expected " + what);
        return t;
    };
    auto expect = [&](const char* key)
    {
        const std::string k = token(std::string("'") + key + "'");
        if (k != key) bad(std::string("expected '") + key + "', read '" + k + "'");
    };
    auto number = [&](const std::string& what)
    {
        const std::string t = token(what);
        double v = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v))
        {
            bad(what + ": '" + t + "' is not a finite number");
        }
        return v;
    };
    auto count = [&](const std::string& what, const int fields)
    {
        const std::string t = token(what);
        long long n = 0;
        const auto r = std::from_chars(t.data(), t.data() + t.size(), n);
        if (r.ec != std::errc() || r.ptr != t.data() + t.size()) bad(what + ": '" + t + "' is not a whole number");
        if (n < 0) bad(what + " " + t + " cannot be negative");
        const std::streamoff left = fileSize - in.tellg();
        if (fields > 0 && n > left/(2*fields))
        {
            bad(what + " " + t + ": the rest of the file (" + std::to_string(left) + " bytes) cannot hold that many");
        }
        return n;
    };
    auto sized = [&](const char* key, const std::size_t n)
    {
        expect(key);
        const long long m = count(std::string(key) + " count", 0);
        if (std::size_t(m) != n)
        {
            bad(std::string(key) + " has " + std::to_string(m) + " entries, expected " + std::to_string(n));
        }
    };
    auto field = [&](const char* key, scalarField& f)
    {
        sized(key, std::size_t(mesh_.nCells()));
        f.setSize(mesh_.nCells());
        forAll(f, i) f[i] = number(std::string(key) + " of cell " + std::to_string(i));
    };
    auto rangeError = [&](const std::string& entry, const scalar v, const char* rule)
    {
        std::ostringstream os;
        os << std::setprecision(17) << "entry " << entry << " = " << v << " " << rule;
        bad(os.str());
    };

    expect("lastUpdate");
    lastUpdate_ = number("lastUpdate");
    expect("fluidSteps");
    fluidSteps_ = label(count("fluidSteps", 0));
    expect("couplingInterval");
    const label M = label(count("couplingInterval", 0));
    expect("timeStep");
    const double dt = number("timeStep");
    expect("geometry");
    scalarField map(6);
    if (cell_) for (scalar& v : lastGeometry_) v = number("geometry (radius bottom top)");
    else for (scalar& v : map) v = number("geometry (lower and upper bound per axis)");
    // The state is of the restart time: its last fluid step is not later.
    if (lastUpdate_ > world.time() + 1e-9*max(mag(world.time()), world.timeStep()))
    {
        rangeError("lastUpdate", lastUpdate_, "is later than the restart time");
    }
    if (M < 1) rangeError("couplingInterval", M, "must be at least 1");
    if (!(dt > 0)) rangeError("timeStep", dt, "must be positive");
    if (cell_ && !(lastGeometry_[0] > 0)) rangeError("geometry (radius)", lastGeometry_[0], "must be positive");
    if (cell_ && !(lastGeometry_[2] > lastGeometry_[1]))
    {
        rangeError("geometry (top)", lastGeometry_[2], "must be above the bottom");
    }
    couplingInterval_ = M;
    if (dt != world.timeStep())
    {
        // The stability limits of the original start lowered it
        world.setTimeStep(dt, true);
        runTime_.setDeltaT(dt, false);
    }
    // The mesh and porosity of the last fluid step
    if (cell_) moveMeshTo(lastGeometry_[0], lastGeometry_[1], lastGeometry_[2]);
    else moveMeshToMap(map);
    scalarField pIn;
    field("Vvoid", Vvoid_);
    field("Vs", Vs_);
    // Each cell's void is its volume less the solid in it (mapSolid) on the
    // mesh of the last fluid step, the mesh just restored.
    const scalarField& V = mesh_.V().field();
    forAll(V, i)
    {
        if (Vs_[i] < 0) rangeError("Vs of cell " + std::to_string(i), Vs_[i], "must be >= 0");
        if (mag(Vvoid_[i] + Vs_[i] - V[i]) > 1e-6*V[i])
        {
            rangeError("Vvoid of cell " + std::to_string(i), Vvoid_[i],
                       "must be the cell's volume less its solid volume Vs (V - Vs here)");
        }
    }
    if (!(gSum(Vvoid_) > 0)) rangeError("Vvoid (sum over the cells)", gSum(Vvoid_), "must be positive");
    field("p", pIn);
    setPorosity(Vvoid_);
    volScalarField& p = fluid_.p();
    p.primitiveFieldRef() = pIn;
    p.correctBoundaryConditions();
    field("epsilonDot", pIn);
    fluid_.epsilonDot().primitiveFieldRef() = pIn;
    fluid_.epsilonDot().correctBoundaryConditions();

    sized("wallLoads", loads_.size());
    for (wallLoad& l : loads_)
    {
        l.force.x() = number("wallLoads");
        l.force.y() = number("wallLoads");
        l.force.z() = number("wallLoads");
        l.normal = number("wallLoads");
    }
    expect("particleForces");
    const std::size_t n = std::size_t(count("particleForces", 4));
    forces_.assign(n, dem::Vec3::Zero());
    forceIds_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        forceIds_[i] = dem::ParticleId(count("particleForces id", 0));
        for (int k = 0; k < 3; ++k) forces_[i][k] = number("particleForces");
    }
    if (skeletonSource_)
    {
        // sourceParticles skeleton: the skeleton's solid volume and the
        // rattlers of the last fluid step
        field("VsSkeleton", VsSkeleton_);
        forAll(VsSkeleton_, i)
        {
            if (VsSkeleton_[i] < 0) rangeError("VsSkeleton of cell " + std::to_string(i), VsSkeleton_[i], "must be >= 0");
        }
        expect("rattlers");
        const std::size_t nr = std::size_t(count("rattlers", 1));
        rattlerIds_.assign(nr, 0);
        for (dem::ParticleId& id : rattlerIds_) id = dem::ParticleId(count("rattlers id", 0));
    }
    active_ = true;
}


void meshDarcyCoupling::activate(dem::World& world, const char* what)
{
    moveMesh(world);
    mapSolid(world.particles, Vvoid_);
    setPorosity(Vvoid_);
    if (skeletonSource_) startSkeleton(world);

    volScalarField& p = fluid_.p();
    p.primitiveFieldRef() = 0;
    p.correctBoundaryConditions();
    fluid_.epsilonDot().primitiveFieldRef() = 0;
    fluid_.epsilonDot().correctBoundaryConditions();
    computeWallLoads(world);
    computeParticleForces(world.particles);

    if (cell_)
    {
        const lab::TriaxialCell& cell = *cell_;
        Info<< "meshDarcy: " << what << " starts with p = 0 on the consolidated state: mesh radius "
            << cell.radius() << " m, z " << cell.bottomZ() << " to " << cell.topZ()
            << " m, mesh volume " << gSum(mesh_.V().field()) << " m3 (cell "
            << cell.volume() << " m3), void volume " << gSum(Vvoid_) << " m3, porosity "
            << gSum(Vvoid_)/gSum(mesh_.V().field()) << nl;
    }
    else
    {
        Info<< "meshDarcy: " << what << " starts with p = 0 at t = " << world.time()
            << " s: mesh volume " << gSum(mesh_.V().field()) << " m3, void volume "
            << gSum(Vvoid_) << " m3, porosity " << gSum(Vvoid_)/gSum(mesh_.V().field()) << nl;
    }
    // The time series of the coupled stage (one file per run: a second
    // activation appends)
    openTable(world, false, 0);
    writeSceneRow(world);

    applyLimits(world, stiffness(world));
    lastUpdate_ = world.time();
    active_ = true;
}


namespace
{
// The cylinder's stress servo with the water in its gain. StressServo takes
// the wall's contacts as the only springs: dsigma/dx = contacts k/A. The
// closed water adds Kf A/Vvoid (the void volume the wall sweeps), which with
// the real Kf = 2.1e9 Pa is several times the contacts' and makes the servo
// overshoot; its rate is scaled by k_contacts/(k_contacts + k_water).
class waterStiffenedServo : public dem::WallController
{
    std::shared_ptr<lab::StressServo> servo_;
    const lab::TriaxialCell& cell_;
    const meshDarcyCoupling& water_;

public:
    waterStiffenedServo
    (
        std::shared_ptr<lab::StressServo> servo,
        const lab::TriaxialCell& cell,
        const meshDarcyCoupling& water
    )
    :
        servo_(std::move(servo)), cell_(cell), water_(water)
    {}

    void update(dem::Wall& wall, double time, double dt) override
    {
        servo_->update(wall, time, dt);
        const double A = constant::mathematical::twoPi*cell_.radius()*cell_.height();
        const double kContacts =
            double(std::max<std::size_t>(wall.contacts, 1))*servo_->contactStiffness(wall, dt)/A;
        const double kWater = water_.fluid().fluidBulkModulus()*A/max(water_.voidVolume(), VSMALL);
        wall.setRate(wall.rate()*kContacts/(kContacts + kWater));
    }

    // The restart state is the inner servo's (integral term, last error)
    std::vector<double> state() const override { return servo_->state(); }
    void setState(const std::vector<double>& s) override { servo_->setState(s); }
};
}


std::shared_ptr<dem::WallController> meshDarcyCoupling::radialController
(
    lab::TriaxialCell& cell,
    double confiningStress
)
{
    // cell.radialStress() holds the fluid's push on the cylinder: TOTAL stress
    auto servo = std::dynamic_pointer_cast<lab::StressServo>(radialStressServo(cell, confiningStress));
    if (!servo) return radialStressServo(cell, confiningStress);
    return std::make_shared<waterStiffenedServo>(servo, cell, *this);
}


double meshDarcyCoupling::porePressure(const lab::TriaxialCell&) const
{
    if (!active_) return 0;
    const scalarField& V = mesh_.V().field();
    return gSum(V*fluid_.p().primitiveField())/gSum(V);
}


void meshDarcyCoupling::fluidStep(dem::World& world)
{
    const scalar dtf = world.time() - lastUpdate_;
    moveMesh(world);
    const scalarField VsOld(Vs_);
    scalarField Vvoid;
    mapSolid(world.particles, Vvoid);
    const scalarField& V = mesh_.V().field();
    volScalarField& epsDot = fluid_.epsilonDot();
    scalarField dVvoid(Vvoid - Vvoid_);
    scalarField dVs(Vs_ - VsOld);
    if (skeletonSource_)
    {
        // dVvoid = dV - dVs with the skeleton's dVs instead of all balls'
        const tmp<scalarField> tdVs(skeletonSolidChange(world, dVs));
        dVvoid += dVs - tdVs();
        dVs = tdVs;
    }
    if (solidAdvection_)
    {
        // The water the solid carries across the faces of the (affinely
        // moving) cells when the skeleton does not deform like the mesh:
        // with the solid's volume balance dVs = -sum (1 - n)(v_s - v_mesh).S dt
        // it is sum n (v_s - v_mesh).S dt = -n/(1 - n) dVs. Without it a cell
        // whose skeleton is at rest but whose faces move loses n dV_face of
        // void, i.e. the source follows the mesh's mean strain, not the
        // skeleton's local one (1D consolidation decays ~2.6x too fast).
        // Off by default: it multiplies the mapping noise by n/(1 - n) (up
        // to 9), which with `deposit cell` collapses the undrained triaxial
        // tutorial (doc/meshDarcy.md).
        // Internal faces cancel and no solid crosses the walls: the net is
        // removed so that the closed specimen's water balance stays exact.
        const scalarField n(min(max(Vvoid/V, scalar(0)), scalar(0.9)));
        scalarField advected(-n/(1 - n)*dVs);
        advected -= V*gSum(advected)/gSum(V);
        dVvoid += advected;
    }
    // Mass of water in a cell ~ Vvoid (1 + p/Kf): with the factor
    // (1 + p_old/Kf) on the void change, the implicit storage step conserves
    // sum Vvoid (1 + p/Kf) exactly (impermeable walls), not only to first
    // order; without it sum p_old dVvoid pumps p up in a deforming specimen.
    const scalar Kf = fluid_.fluidBulkModulus();
    epsDot.primitiveFieldRef() = dVvoid*(1 + fluid_.p().primitiveField()/Kf)/(dtf*V);
    epsDot.correctBoundaryConditions();
    setPorosity(Vvoid);
    fluid_.solve(dtf);
    Vvoid_ = Vvoid;
    lastUpdate_ = world.time();
    ++fluidSteps_;
    computeWallLoads(world);
    computeParticleForces(world.particles);
    if (table_ || tableKept_) writeSceneRow(world);
}


std::vector<char> meshDarcyCoupling::rattlerMask(const dem::World& world) const
{
    const std::vector<int> contacts(world.contactCounts());
    std::vector<char> rattler(contacts.size());
    for (std::size_t i = 0; i < contacts.size(); ++i)
    {
        rattler[i] = contacts[i] < skeletonMinContacts_;
    }
    return rattler;
}


std::vector<char> meshDarcyCoupling::lastRattlers(const dem::Particles& particles) const
{
    std::vector<char> mask(particles.size());
    for (std::size_t i = 0; i < mask.size(); ++i)
    {
        mask[i] = std::binary_search(rattlerIds_.begin(), rattlerIds_.end(), particles.id[i]);
    }
    return mask;
}


namespace
{
std::vector<dem::ParticleId> idsOf(const dem::Particles& particles, const std::vector<char>& mask)
{
    std::vector<dem::ParticleId> ids;
    for (std::size_t i = 0; i < mask.size(); ++i) if (mask[i]) ids.push_back(particles.id[i]);
    std::sort(ids.begin(), ids.end());
    return ids;
}
}


void meshDarcyCoupling::startSkeleton(const dem::World& world)
{
    const std::vector<char> rattler(rattlerMask(world));
    scalarField Vr;
    map_.solidVolume(world.particles, Vr, &rattler);
    VsSkeleton_ = Vs_ - Vr;
    rattlerIds_ = idsOf(world.particles, rattler);
}


tmp<scalarField> meshDarcyCoupling::skeletonSolidChange
(
    const dem::World& world,
    const scalarField& dVsAll
)
{
    // A rattler (a ball held by fewer contacts) moves within the cage of
    // skeleton balls around it, pushed by the seepage force: it does not
    // change the cage's pore volume, so its own displacement is no source
    // of the macroscopic storage equation; counted, the rattlers drifting
    // up the 1D column removed the storage of its lower fifth
    // (doc/meshDarcy.md). The change of the balls that were the skeleton at
    // the last fluid step, scaled by Vs/Vs_skeleton: the rattlers follow it.
    // Only the rattlers are mapped (Vs_skeleton = Vs - Vs_rattlers), and of
    // those that changed class only the difference.
    const dem::Particles& P = world.particles;
    const std::vector<char> was(lastRattlers(P));
    const std::vector<char> is(rattlerMask(world));
    scalarField Vr;
    map_.solidVolume(P, Vr, &was);
    const scalarField VsSkeleton(Vs_ - Vr);

    tmp<scalarField> tdVs(new scalarField(dVsAll));
    scalarField& dVs = tdVs.ref();
    forAll(dVs, celli)
    {
        // A cell with little skeleton keeps all balls' change: the scale
        // Vs/Vs_skeleton would amplify the skeleton's mapping noise (with
        // up to 10x the undrained triaxial tutorial collapsed at 1.9 %)
        if (VsSkeleton[celli] > skeletonMinShare_*Vs_[celli])
        {
            dVs[celli] = (VsSkeleton[celli] - VsSkeleton_[celli])*Vs_[celli]/VsSkeleton[celli];
        }
    }
    // The solid's volume is conserved: no net change
    const scalarField& V = mesh_.V().field();
    dVs -= V*gSum(dVs)/gSum(V);

    // The skeleton of this step for the next one: add the balls that left
    // the rattlers, remove those that became rattlers
    std::vector<char> becameRattler(P.size()), leftRattlers(P.size());
    bool changed = false;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        becameRattler[i] = is[i] && !was[i];
        leftRattlers[i] = was[i] && !is[i];
        changed = changed || becameRattler[i] || leftRattlers[i];
    }
    VsSkeleton_ = VsSkeleton;
    if (changed)
    {
        scalarField VsBecame, VsLeft;
        map_.solidVolume(P, VsBecame, &becameRattler);
        map_.solidVolume(P, VsLeft, &leftRattlers);
        VsSkeleton_ += VsLeft - VsBecame;
        rattlerIds_ = idsOf(P, is);
    }
    return tdVs;
}


void meshDarcyCoupling::writeSceneRow(const dem::World& world)
{
    const scalarField& V = mesh_.V().field();
    const scalarField& p = fluid_.p().primitiveField();
    OFstream& os = table();
    os  << world.time() << ' ' << gSum(V*p)/gSum(V) << ' '
        << gSum(Vvoid_*p)/max(gSum(Vvoid_), VSMALL) << ' ' << gSum(Vvoid_) << ' ' << gSum(V);
    for (const wallLoad& l : loads_) os << ' ' << l.normal;
    for (const std::size_t wi : loadWalls_) os << ' ' << world.walls[wi]->position();
    // Called before this coupling adds its loads: normalForce holds the contacts'
    for (const std::size_t wi : loadWalls_) os << ' ' << world.walls[wi]->normalForce;
    os  << nl;
}


void meshDarcyCoupling::computeParticleForces(const dem::Particles& particles)
{
    map_.fluidForces(fluid_.p(), fluid_.porosity(), particles, forces_);
    forceIds_ = particles.id;
}


void meshDarcyCoupling::computeWallLoads(const dem::World& world)
{
    const volScalarField& p = fluid_.p();
    forAll(loadPatches_, w)
    {
        const label patchi = loadPatches_[w];
        const dem::Wall* wall = world.walls[loadWalls_[w]].get();
        loads_[w].force = toVec3(particleMeshMap::patchForce(p, patchi));
        // Compressive normal component: along the wall's normal into the specimen
        const vectorField& Sf = mesh_.Sf().boundaryField()[patchi];
        const vectorField& Cf = mesh_.Cf().boundaryField()[patchi];
        const scalarField& pf = p.boundaryField()[patchi];
        double normal = 0;
        forAll(Sf, f)
        {
            const dem::Vec3 nIn = wall->closestPoint(toVec3(Cf[f])).normal;
            normal -= pf[f]*toVec3(Sf[f]).dot(nIn);
        }
        if (!cell_)
        {
            // Scene: the patch is the wall's face of the box
            loads_[w].normal = normal;
            continue;
        }
        // The patch is a polygon (plates) or prism (cylinder) of the
        // cell's volume: scale its load to the wall's true area, so that a
        // uniform p adds exactly p to each wall stress.
        const scalar R = cell_->radius(), H = cell_->height();
        const scalar area = w < 2 ? constant::mathematical::pi*R*R : constant::mathematical::twoPi*R*H;
        const scalar patchArea = gSum(mesh_.magSf().boundaryField()[patchi]);
        loads_[w].force *= area/patchArea;
        loads_[w].normal = normal*area/patchArea;
    }
}


void meshDarcyCoupling::addForces(dem::World& world)
{
    if (!active_)
    {
        // A static scene couples from its first step.
        if (cell_) return;
        if (resumeScene_) resume(world, "static scene");
        else activate(world, "static scene");
    }
    // A fluid step once couplingInterval DEM steps have passed (positions at
    // world.time() now, before this step's integration).
    if (world.time() - lastUpdate_ > (couplingInterval_ - 0.5)*world.timeStep())
    {
        fluidStep(world);
    }
    // The forces of the last fluid step, held until the next one (the
    // particles may have been reordered since: match them by id).
    dem::Particles& P = world.particles;
    if (P.id != forceIds_)
    {
        std::unordered_map<dem::ParticleId, std::size_t> index;
        for (std::size_t k = 0; k < forceIds_.size(); ++k) index[forceIds_[k]] = k;
        std::vector<dem::Vec3> F(P.size(), dem::Vec3::Zero());
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            const auto it = index.find(P.id[i]);
            if (it != index.end()) F[i] = forces_[it->second];
        }
        forces_.swap(F);
        forceIds_ = P.id;
    }
    for (std::size_t i = 0; i < P.size(); ++i) P.force[i] += forces_[i];
    forAll(loadPatches_, w)
    {
        dem::Wall& wall = *world.walls[loadWalls_[w]];
        wall.force += loads_[w].force;
        wall.normalForce += loads_[w].normal;
    }
}


bool meshDarcyCoupling::writeFields(const dem::Particles& particles) const
{
    if (!active_) return false;
    if (table_) table_().flush();
    fluid_.p().write();
    fluid_.porosity().write();
    fluid_.epsilonDot().write();

    // Solid velocity: each ball's volume and velocity to the cell of its centre
    volVectorField Us
    (
        IOobject("Us", runTime_.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
        mesh_,
        dimensionedVector(dimVelocity, Zero)
    );
    scalarField Vp(mesh_.nCells(), 0);
    vectorField& U = Us.primitiveFieldRef();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        const label celli = mesh_.findCell(toVector(particles.x[i]));
        if (celli < 0) continue;
        const scalar v = 4.0/3.0*constant::mathematical::pi*std::pow(particles.radius[i], 3);
        U[celli] += v*toVector(particles.v[i]);
        Vp[celli] += v;
    }
    forAll(U, celli)
    {
        if (Vp[celli] > 0) U[celli] /= Vp[celli];
    }
    Us.correctBoundaryConditions();
    Us.write();

    // The stretched mesh, so that paraFoam shows the fields where they are
    pointIOField x
    (
        IOobject("points", runTime_.timeName(), polyMesh::meshSubDir, mesh_,
                 IOobject::NO_READ, IOobject::NO_WRITE, false),
        mesh_.points()
    );
    x.write();

    // The exact restart state (resumeShearing reads it back)
    const fileName dir(runTime_.timePath()/"uniform");
    mkDir(dir);
    std::ofstream os(dir/stateFile);
    os  << std::setprecision(std::numeric_limits<double>::max_digits10);
    os  << "lastUpdate " << lastUpdate_ << "\nfluidSteps " << fluidSteps_
        << "\ncouplingInterval " << couplingInterval_ << "\ntimeStep " << runTime_.deltaTValue()
        << "\ngeometry";
    if (cell_) os << ' ' << lastGeometry_[0] << ' ' << lastGeometry_[1] << ' ' << lastGeometry_[2];
    else for (const scalar v : lastMap_) os << ' ' << v;
    os  << '\n';
    auto field = [&os](const char* key, const scalarField& f)
    {
        os << key << ' ' << f.size() << '\n';
        for (const scalar v : f) os << v << '\n';
    };
    field("Vvoid", Vvoid_);
    field("Vs", Vs_);
    field("p", fluid_.p().primitiveField());
    field("epsilonDot", fluid_.epsilonDot().primitiveField());
    os  << "wallLoads " << loads_.size() << '\n';
    for (const wallLoad& l : loads_)
    {
        os << l.force.x() << ' ' << l.force.y() << ' ' << l.force.z() << ' ' << l.normal << '\n';
    }
    os  << "particleForces " << forces_.size() << '\n';
    for (std::size_t i = 0; i < forces_.size(); ++i)
    {
        os << forceIds_[i] << ' ' << forces_[i].x() << ' ' << forces_[i].y() << ' ' << forces_[i].z() << '\n';
    }
    if (skeletonSource_)
    {
        field("VsSkeleton", VsSkeleton_);
        os  << "rattlers " << rattlerIds_.size() << '\n';
        for (const dem::ParticleId id : rattlerIds_) os << id << '\n';
    }
    if (!os.flush())
    {
        FatalErrorInFunction << "cannot write " << (dir/stateFile) << exit(FatalError);
    }
    return true;
}


bool meshDarcyCoupling::particlePressure(const dem::Particles& particles, std::vector<double>& pp) const
{
    if (!active_) return false;
    map_.particlePressure(fluid_.p(), particles, pp);
    return true;
}


} // End namespace poroDem
} // End namespace Foam
