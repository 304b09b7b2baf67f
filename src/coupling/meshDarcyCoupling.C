#include "meshDarcyCoupling.H"
#include "demVectors.H"

#include "pointIOField.H"
#include "mathematicalConstants.H"
#include "OSspecific.H"

#include "demDictionaries.H"
#include "meshDarcyState.H"
#include "waterStiffenedServo.H"
#include "wallWaterStiffness.H"
#include "meshFramePositions.H"
#include "locallyUndrainedCells.H"

#include "dem/World.hpp"
#include "laboratory/Servo.hpp"

#include <cmath>

namespace Foam
{
namespace poroDem
{

namespace
{
// Our own entries of meshDarcyCoeffs (and those of storageSource and
// skeletonSolid); the rest belongs to particleMeshMap.
const wordList ownEntries{"couplingInterval", "forceCouplingInterval", "minPorosity", "solidAdvection",
                          "sourceParticles", "skeletonMinContacts", "skeletonMinShare",
                          "meshStretchTolerance"};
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

// meshStretchTolerance: the relative change of the walls' stretch that moves
// the mesh (meshStretch.H); 0 moves it at every change
scalar stretchTolerance(const dictionary& coeffs)
{
    const scalar tol = coeffs.getOrDefault<scalar>("meshStretchTolerance", 1e-4);
    if (!(tol >= 0 && tol <= 0.01))
    {
        FatalIOErrorInFunction(coeffs)
            << "meshStretchTolerance " << tol << " in " << coeffs.name() << " must lie in [0, 0.01]"
            << " (relative change of the stretch; 0 moves the mesh at every fluid step)"
            << exit(FatalIOError);
    }
    return tol;
}

// The controller of a stress-controlled wall of the cell with the water in
// it (one undrainedWalls group per stage)
std::shared_ptr<dem::WallController> waterServo
(
    const std::shared_ptr<undrainedWalls>& walls,
    const std::shared_ptr<lab::StressServo>& servo,
    const dem::Wall& wall
)
{
    return std::make_shared<undrainedWallServo>(walls, servo, wall);
}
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
    cell_(cell),
    motion_(meshStretch::New(mesh, world, cell, stretchTolerance(coeffs))),
    mapDict_(checkedCoeffs(coeffs)),
    fluid_(mesh),
    map_(mesh, mapDict_),
    couplingInterval_(coeffs.get<label>("couplingInterval")),
    forceInterval_(coeffs.getOrDefault<bool>("forceCouplingInterval", false)),
    storage_(mesh, map_, coeffs),
    loads_(mesh, world, cell),
    stability_(mesh, mapDict_),
    table_(runTime.globalPath()/"postProcessing"/"meshDarcy"/"0"),
    startDir_(runTime.timePath()/"uniform")
{
    if (couplingInterval_ < 1)
    {
        FatalIOErrorInFunction(coeffs)
            << "couplingInterval " << couplingInterval_ << " in " << coeffs.name()
            << " must be at least 1 (DEM steps per fluid step)" << exit(FatalIOError);
    }
    if (Pstream::parRun())
    {
        checkParallel(coeffs);
        view_.reset(new meshParticleView(mesh));
        map_.setParallel([this](std::vector<double>& v) { view_->sumOverCopies(v, 1); });
        // The largest H_c = support 2 R_c/sqrt(3) of the blockMesh's cells
        // (solidVolumeKernel; the mesh is on the blockMesh points here)
        const labelListList& cellPoints = mesh.cellPoints();
        const pointField& points = mesh.points();
        const vectorField& C = mesh.cellCentres();
        scalar R2 = 0;
        forAll(C, celli)
        {
            for (const label pointi : cellPoints[celli]) R2 = max(R2, magSqr(points[pointi] - C[celli]));
        }
        cellSupport_ = returnReduce(map_.kernelSupport()*2/std::sqrt(3.0)*std::sqrt(R2), maxOp<scalar>());
    }
    if (!cell_)
    {
        Info<< "meshDarcy: static scene, " << mesh.nCells() << " cells (";
        motion_->describe(Info);
        Info<< "), Kf " << fluid_.fluidBulkModulus() << " Pa, k "
            << fluid_.permeability() << " m/s, couplingInterval " << couplingInterval_
            << " DEM steps; active from the first step (p = 0 on the initial state)" << nl;
        motion_->place(world);
        useFrame();
        // A continued run reads the fluid state back at its first step
        resumeScene_ = demIO::continuesRun(runTime);
        return;
    }

    Info<< "meshDarcy: " << returnReduce(mesh.nCells(), sumOp<label>()) << " cells (";
    motion_->describe(Info);
    Info<< "; triaxial cell radius " << cell->radius()
        << " m, z " << cell->bottomZ() << " to " << cell->topZ() << " m), Kf "
        << fluid_.fluidBulkModulus() << " Pa, k " << fluid_.permeability()
        << " m/s, couplingInterval " << couplingInterval_ << " DEM steps" << nl
        << "meshDarcy: inactive until shearing starts (drained consolidation); the mesh then"
        << " follows the walls" << nl;

    // Start-up estimate on the generated specimen, the mesh on the walls
    // (decided again on the consolidated state at startShearing).
    motion_->place(world);
    useFrame();
    scalarField Vvoid;
    storage_.mapSolid(mapped(world), Vvoid);
    storage_.setPorosity(fluid_.porosity(), Vvoid);
    const fluidStiffness s = stiffness(world);
    const scalar T = s.couplingStepLimit();
    Info<< "meshDarcy: fluid stiffness k_f " << s.particleStiffness << " N/m per ball ("
        << label(s.sampled) << " balls probed: omega " << s.particleOmega << " 1/s; cell mode"
        << " 2 sqrt(Kf/(n rho_s))/h: " << s.cellOmega << " 1/s; contacts " << s.contactOmega
        << " 1/s, damping ratio " << s.dampingRatio << ")" << nl
        << "meshDarcy: stable coupling step " << T << " s = "
        << label(min(std::floor(T/world.timeStep()), scalar(labelMax))) << " DEM steps of "
        << world.timeStep() << " s (couplingInterval " << couplingInterval_ << "); DEM step limit with the"
        << " fluid " << s.timeStepLimit() << " s (start-up estimate)" << nl;
}


// * * * * * * * * * * * * * * * * * Stages  * * * * * * * * * * * * * * * * //

void meshDarcyCoupling::startShearing(lab::TriaxialCell& cell, double)
{
    activate(cell.world(), "shearing");
}


void meshDarcyCoupling::startUndrainedLoading(lab::TriaxialCell& cell)
{
    activate(cell.world(), "undrained (drained no) loading");
    waterStiffenWalls(cell);
}


void meshDarcyCoupling::resumeShearing(lab::TriaxialCell& cell, double, const lab::RestartState&)
{
    resume(cell.world(), "shearing");
}


void meshDarcyCoupling::resumeUndrainedLoading(lab::TriaxialCell& cell)
{
    resume(cell.world(), "undrained (drained no) loading");
    waterStiffenWalls(cell);
}


std::shared_ptr<undrainedWalls> meshDarcyCoupling::undrainedWallsOf(const lab::TriaxialCell& cell) const
{
    auto walls = std::make_shared<undrainedWalls>(waterKappa(fluid_, storage_, cell, active_));
    walls->setLocalKappa(localWaterKappa(fluid_, storage_));
    return walls;
}


void meshDarcyCoupling::waterStiffenWalls(lab::TriaxialCell& cell)
{
    // The stage's stress servos (it keeps them: targets, errors, restart
    // state) solved together with the water (waterStiffenedServo.H)
    auto walls = undrainedWallsOf(cell);
    for (dem::Wall* w : {static_cast<dem::Wall*>(&cell.bottom()), static_cast<dem::Wall*>(&cell.top()),
                         static_cast<dem::Wall*>(&cell.cylinder())})
    {
        auto* servo = dynamic_cast<lab::StressServo*>(w->controller());
        if (!servo) continue;   // a fixed wall (oedometric): it takes no water
        // Not owned: the stage holds its servos for the whole run
        std::shared_ptr<lab::StressServo> s(servo, [](lab::StressServo*) {});
        w->setController(waterServo(walls, s, *w));
    }
}


void meshDarcyCoupling::activate(dem::World& world, const char* what)
{
    motion_->place(world);
    useFrame();
    storage_.start(world, view_ ? &mapped(world) : nullptr);
    storage_.setPorosity(fluid_.porosity());

    volScalarField& p = fluid_.p();
    p.primitiveFieldRef() = 0;
    p.correctBoundaryConditions();
    fluid_.epsilonDot().primitiveFieldRef() = 0;
    fluid_.epsilonDot().correctBoundaryConditions();
    loads_.compute(world, map_, fluid_.p(), fluid_.gradP(), fluid_.porosity(), view_.get());

    const scalar Vmesh = gSum(storage_.V());
    const scalar Vvoid = storage_.voidVolume();
    if (cell_)
    {
        const lab::TriaxialCell& cell = *cell_;
        Info<< "meshDarcy: " << what << " starts with p = 0 on the consolidated state: mesh radius "
            << cell.radius() << " m, z " << cell.bottomZ() << " to " << cell.topZ()
            << " m, mesh volume " << Vmesh << " m3 (cell " << cell.volume() << " m3), void volume "
            << Vvoid << " m3, porosity " << Vvoid/Vmesh << nl;
    }
    else
    {
        Info<< "meshDarcy: " << what << " starts with p = 0 at t = " << world.time()
            << " s: mesh volume " << Vmesh << " m3, void volume " << Vvoid << " m3, porosity "
            << Vvoid/Vmesh << nl;
    }
    // The time series of the coupled stage (one file per run: a second
    // activation appends)
    table_.open(loadWallNames(world), false, 0);
    writeRow(world, true);

    if (view_)
    {
        Info<< "meshDarcy: parallel: " << returnReduce(view_->foreign(), sumOp<label>())
            << " balls mapped by a rank that does not own them (within the kernel's reach of its part"
            << " of the mesh), " << label(world.globalParticleCount()) << " balls" << nl;
    }
    applyLimits(world, stiffness(world));
    lastUpdate_ = world.time();
    active_ = true;
}


// * * * * * * * * * * * * * * * * Fluid step  * * * * * * * * * * * * * * * //

void meshDarcyCoupling::update(dem::World& world)
{
    if (!active_)
    {
        // A static scene couples from its first step.
        if (cell_) return;
        if (resumeScene_) resume(world, "static scene");
        else activate(world, "static scene");
    }
    // A fluid step once couplingInterval DEM steps have passed
    if (world.time() - lastUpdate_ > (couplingInterval_ - 0.5)*world.timeStep())
    {
        fluidStep(world);
    }
}


void meshDarcyCoupling::useFrame()
{
    storage_.setCellVolumes(motion_->cellVolumes());
    const meshFrame toBlockMesh(motion_->referenceFrame());
    map_.setKernelFrame(toBlockMesh.scale, toBlockMesh.offset);
    map_.setGradientScale(motion_->frame().scale);
    loads_.setFrame(motion_->frame());
}


void meshDarcyCoupling::fluidStep(dem::World& world)
{
    const scalar dtf = world.time() - lastUpdate_;
    {
        const auto t = timers_.time(tMotion_);
        motion_->follow(world);
        useFrame();
    }
    // The balls where the (lagging) mesh sees them, until the loads are computed
    meshFramePositions framed(world.particles, motion_->frame(), framedX_);
    {
        const auto t = timers_.time(tMapping_);
        storage_.step(world, dtf, fluid_.p(), fluid_.fluidBulkModulus(), fluid_.epsilonDot(),
                      view_ ? &mapped(world) : nullptr);
        storage_.setPorosity(fluid_.porosity());
    }
    {
        const auto t = timers_.time(tSolve_);
        fluid_.solve(dtf);
    }
    lastUpdate_ = world.time();
    ++fluidSteps_;
    {
        const auto t = timers_.time(tForces_);
        loads_.compute(world, map_, fluid_.p(), fluid_.gradP(), fluid_.porosity(), view_.get());
    }
    if (table_.opened()) writeRow(world);
}


void meshDarcyCoupling::addForces(dem::World& world)
{
    if (!active_) return;
    loads_.addTo(world);
}


// * * * * * * * * * * * * * * * * Stability * * * * * * * * * * * * * * * * //

fluidStiffness meshDarcyCoupling::stiffness(const dem::World& world) const
{
    return stability_.stiffness(world, fluid_);
}


couplingLimits meshDarcyCoupling::stabilityLimits(const dem::World& world) const
{
    return stiffness(world).limits();
}


// The limits at a coupled start: the coupling lowers its own interval; the
// DEM step they allow goes to the solver (maxTimeStep).

void meshDarcyCoupling::applyLimits(dem::World& world, const fluidStiffness& s)
{
    const couplingLimits limits = s.limits();
    const scalar dt = world.timeStep();
    const scalar T = limits.couplingStep;
    const scalar dtMax = limits.timeStep;
    Info<< "meshDarcy: fluid stiffness k_f " << s.particleStiffness << " N/m per ball ("
        << label(s.sampled) << " balls probed: omega " << s.particleOmega << " 1/s; cell mode "
        << s.cellOmega << " 1/s";
    if (s.drainedCellOmega > s.cellOmega)
    {
        Info<< " (" << s.drainedCellOmega << " 1/s undrained, overdamped by the cells' drainage)";
    }
    Info<< "; contacts " << s.contactOmega << " 1/s, damping ratio "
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
            // The solver sets it (maxTimeStep, simulation::limitTimeStep)
            pendingTimeStep_ = dtMax;
        }
    }
    const scalar dtNow = std::min(world.timeStep(), pendingTimeStep_);
    if (couplingInterval_*dtNow > T)
    {
        const label M = label(limits.stableInterval(dtNow));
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
    Info<< "meshDarcy: fluid step " << couplingInterval_*dtNow << " s = "
        << couplingInterval_ << " DEM steps" << nl;
    warnIfLocallyUndrained(mesh_, fluid_, map_.pressureInterpolation(), s, couplingInterval_*dtNow);
}


// * * * * * * * * * * * * * * * Walls, output * * * * * * * * * * * * * * * //

std::shared_ptr<dem::WallController> meshDarcyCoupling::radialController
(
    lab::TriaxialCell& cell,
    double confiningStress
)
{
    // cell.radialStress() holds the fluid's push on the cylinder: TOTAL
    // stress. The plates move at their rates (ShearStage): the feedforward.
    auto servo = std::dynamic_pointer_cast<lab::StressServo>(radialStressServo(cell, confiningStress));
    if (!servo) return radialStressServo(cell, confiningStress);
    auto walls = undrainedWallsOf(cell);
    const lab::TriaxialCell* c = &cell;
    auto plateArea = [c] { return constant::mathematical::pi*sqr(c->radius()); };
    walls->addMovingWall(cell.bottom(), 1, plateArea);
    walls->addMovingWall(cell.top(), 1, plateArea);
    return waterServo(walls, servo, cell.cylinder());
}


double meshDarcyCoupling::porePressure(const lab::TriaxialCell&) const
{
    if (!active_) return 0;
    const scalarField& V = mesh_.V().field();
    return gSum(V*fluid_.p().primitiveField())/gSum(V);
}


std::vector<std::string> meshDarcyCoupling::loadWallNames(const dem::World& world) const
{
    std::vector<std::string> names;
    for (const std::size_t wi : loads_.walls()) names.push_back(world.walls[wi]->name());
    return names;
}


void meshDarcyCoupling::writeRow(const dem::World& world, const bool contactsSummed)
{
    const scalarField& V = mesh_.V().field();
    const scalarField& p = fluid_.p().primitiveField();
    const scalarField& Vvoid = storage_.Vvoid();
    const scalar voidVolume = storage_.voidVolume();
    std::vector<double> row
    {
        world.time(), gSum(V*p)/gSum(V), gSum(Vvoid*p)/max(voidVolume, VSMALL), voidVolume, gSum(storage_.V())
    };
    for (const fluidLoads::wallLoad& l : loads_.loads()) row.push_back(l.normal);
    for (const std::size_t wi : loads_.walls()) row.push_back(world.walls[wi]->position());
    // Called before this coupling adds its loads: normalForce holds the contacts'
    for (const std::size_t wi : loads_.walls())
    {
        scalar f = world.walls[wi]->normalForce;
        if (view_ && !contactsSummed) reduce(f, sumOp<scalar>());
        row.push_back(f);
    }
    table_.write(row);
}


bool meshDarcyCoupling::writeFields(const dem::Particles& particles) const
{
    if (!active_) return false;
    table_.flush();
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
    const meshFrame& frame = motion_->frame();
    // (parallel: the balls near this part of the mesh, each in the part
    // whose cells hold it)
    meshParticleView near(mesh_);
    if (view_) near.build(particles, 2*globalMaxRadius(particles));
    const dem::Particles& P = view_ ? near.particles() : particles;
    for (std::size_t i = 0; i < P.size(); ++i)
    {
        const label celli = mesh_.findCell(frame.toMesh(demIO::toVector(P.x[i])));
        if (celli < 0) continue;
        const scalar v = 4.0/3.0*constant::mathematical::pi*std::pow(P.radius[i], 3);
        U[celli] += v*demIO::toVector(P.v[i]);
        Vp[celli] += v;
    }
    forAll(U, celli)
    {
        if (Vp[celli] > 0) U[celli] /= Vp[celli];
    }
    Us.correctBoundaryConditions();
    Us.write();

    // The mesh on the walls (not where it lags), so that paraFoam shows the
    // fields where they are
    pointIOField x
    (
        IOobject("points", runTime_.timeName(), polyMesh::meshSubDir, mesh_,
                 IOobject::NO_READ, IOobject::NO_WRITE, false),
        motion_->wallPoints()
    );
    x.write();

    // The exact restart state (resumeShearing reads it back); parallel:
    // each rank's in processor<N>/<t>/uniform, its cells
    meshDarcyState s;
    s.ranks = Pstream::nProcs();
    s.lastUpdate = lastUpdate_;
    s.fluidSteps = fluidSteps_;
    s.couplingInterval = couplingInterval_;
    s.timeStep = runTime_.deltaTValue();
    s.geometry = motion_->geometry();
    s.wallGeometry = motion_->wallGeometry();
    s.Vvoid = storage_.Vvoid();
    s.Vs = storage_.Vs();
    s.p = fluid_.p().primitiveField();
    s.epsilonDot = fluid_.epsilonDot().primitiveField();
    s.wallLoads = loads_.loads();
    if (view_)
    {
        gatherParticleForces(s.forceIds, s.forces);
    }
    else
    {
        s.forceIds = loads_.particleForces().ids();
        s.forces = loads_.particleForces().forces();
    }
    s.skeleton = storage_.skeletonSource();
    if (s.skeleton)
    {
        s.VsSkeleton = storage_.skeleton().VsSkeleton();
        s.rattlers = storage_.skeleton().rattlerIds();
    }
    s.write(runTime_.timePath()/"uniform");
    if (Pstream::parRun())
    {
        // For a run on another number of ranks: the whole mesh's state
        const meshDarcyState w = s.gathered(cellAddressing(), returnReduce(mesh_.nCells(), sumOp<label>()));
        if (Pstream::master()) w.write(runTime_.timePath()/"uniform", meshDarcyState::wholeFileName_);
    }
    return true;
}


} // End namespace poroDem
} // End namespace Foam
