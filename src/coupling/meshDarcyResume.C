// meshDarcyCoupling: continuing a coupled stage from <startTime>/uniform
// (meshDarcyState: this run's parts, or the whole mesh's state for a run on
// another number of ranks)
#include "meshDarcyCoupling.H"
#include "meshDarcyState.H"

namespace Foam
{
namespace poroDem
{

void meshDarcyCoupling::resume(dem::World& world, const char* what)
{
    readState(world);
    table_.open(loadWallNames(world), true, lastUpdate_);
    Info<< "meshDarcy: " << what << " continues from " << (startDir_/meshDarcyState::fileName_)
        << ": last fluid step at t = " << lastUpdate_ << " s (" << fluidSteps_ << " fluid steps), "
        << "couplingInterval " << couplingInterval_ << ", DEM step "
        << std::min(world.timeStep(), pendingTimeStep_) << " s, void volume " << storage_.voidVolume() << " m3" << nl;
}


void meshDarcyCoupling::readState(dem::World& world)
{
    meshDarcyState s;
    s.skeleton = storage_.skeletonSource();
    // A state of this number of ranks: its parts, exactly; of another (a
    // serial state decomposed, a parallel one reconstructed or decomposed
    // again): the whole mesh's, and this rank takes its cells
    const label written = meshDarcyState::ranksIn(startDir_, Pstream::nProcs());
    const bool whole = written != Pstream::nProcs();
    s.read(startDir_, whole && written > 1 ? meshDarcyState::wholeFileName_ : meshDarcyState::fileName_, whole,
           whole ? returnReduce(mesh_.nCells(), sumOp<label>()) : mesh_.nCells(), motion_->geometrySize(),
           label(loads_.loads().size()), world.time(), world.timeStep());
    if (whole)
    {
        if (Pstream::parRun()) s.restrictTo(cellAddressing());
        Info<< "meshDarcy: the state was written by a run on " << written << " rank(s): each of the "
            << Pstream::nProcs() << " takes its cells from the whole mesh's" << nl;
    }
    lastUpdate_ = s.lastUpdate;
    fluidSteps_ = s.fluidSteps;
    couplingInterval_ = s.couplingInterval;
    // The stability limits of the original start lowered it: the solver
    // sets it again (maxTimeStep)
    if (s.timeStep != world.timeStep()) pendingTimeStep_ = s.timeStep;

    // The mesh and porosity of the last fluid step
    motion_->moveTo(s.geometry);
    motion_->setWallGeometry(s.wallGeometry);
    useFrame();
    s.checkVolumes(storage_.V());
    storage_.restore(s.Vvoid, s.Vs);
    if (s.skeleton) storage_.skeleton().restore(s.VsSkeleton, s.rattlers);
    storage_.setPorosity(fluid_.porosity());
    volScalarField& p = fluid_.p();
    p.primitiveFieldRef() = s.p;
    p.correctBoundaryConditions();
    fluid_.epsilonDot().primitiveFieldRef() = s.epsilonDot;
    fluid_.epsilonDot().correctBoundaryConditions();
    loads_.restore(s.wallLoads, s.forceIds, s.forces);
    active_ = true;
}

} // End namespace poroDem
} // End namespace Foam
