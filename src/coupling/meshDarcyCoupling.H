/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshDarcyCoupling

Description
    couplingModel meshDarcy of a triaxial test: the excess pore pressure p
    solved on a background mesh (darcyPressure) and coupled to the particles
    and walls (particleMeshMap), behind lab::PorePressureCoupling.

    - Consolidation: inactive (no fluid forces, u = 0): drained.
    - startShearing, or startUndrainedLoading (an isotropicConsolidation
      stage with `drained no;`: undrained isotropic loading, Skempton's B):
      the mesh is stretched onto the walls, the solid volume mapped, p = 0 on
      the current (consolidated) configuration; the coupling switches on.
      The fluid's stiffness and the stability limits follow from it.
    - Every DEM step (addForces): the forces of the last fluid step (held
      between fluid steps, matched to the particles by id):
      -V_p grad(p)/(1 - n) (or buoyancy) on the particles and, on each wall,
      the patch force sum p_f Sf in wall.force and its compressive normal
      component in wall.normalForce (scaled from the patch's area to the
      wall's), so the wall stresses are TOTAL; the cylinder's servo
      (radialStressServo) holds the total radial stress, its gain including
      the water's stiffness Kf A/Vvoid besides the contacts'.
    - Every couplingInterval DEM steps (the fluid step deltaT_f): the mesh
      follows the walls (affine stretch of the blockMesh points: x, y by
      R/R0, z from [z0, z1] onto [bottom, top], fvMesh::movePoints, when
      the stretch has changed by more than meshStretchTolerance; the balls
      are mapped onto the lagging mesh in between: meshStretch.H), the
      solid volume Vs is mapped, porosity n = 1 - Vs/V (clamped to
      [minPorosity, 1] for the storage term) and
          epsilonDot = (Vvoid_new - Vvoid_old)(1 + p_old/Kf)/(deltaT_f V_new),
      Vvoid = V - Vs: the void volume lost by the skeleton is the source of
      the storage equation, and the factor (1 + p_old/Kf) makes the step
      conserve the water's mass sum Vvoid (1 + p/Kf) exactly, so that in a
      closed specimen the void-weighted mean p = Kf (Vvoid_0/Vvoid - 1);
      then darcyPressure::solve(deltaT_f). With `sourceParticles skeleton`
      the solid's change in it is that of the skeleton of the last fluid
      step (the balls with at least skeletonMinContacts contacts then;
      Vs_skeleton = Vs - Vs_rattlers, only the rattlers mapped) scaled by
      Vs/Vs_skeleton: a rattler moving inside its cage does not change the
      cage's pore volume.
    - porePressure(): the volume-weighted mean p over the cells (the mesh is
      the specimen).

    Stability of the explicit exchange (doc/meshDarcy.md): the water acts as
    an extra spring on the solid, of angular frequency omega_f (the larger of
    the measured one-ball stiffness sqrt(k_f/m) and the cell mode
    2 sqrt(Kf/(n rho_s))/h). Held over a fluid step T it adds a negative
    damping ~ k_f T/4 m; the stable fluid step is taken as
        T_max = min(1/omega_f, 2 zeta omega_c/omega_f^2)
    (zeta, omega_c: contact damping ratio and frequency), and the DEM step
    as 0.5/sqrt(omega_c^2 + omega_f^2). Both are printed at start-up and
    checked at startShearing: couplingInterval is reduced and the DEM step
    lowered automatically unless `forceCouplingInterval yes;`. The limit is
    conservative: for the undrained tutorial (Kf 2.1e6 Pa) it allows 11 DEM
    steps; runs with k = 1e-9 m/s (no Darcy damping) grow noisier from ~100
    and diverge at 300.

    Restart: writeFields() also writes <time>/uniform/meshDarcyState (17
    digits); resumeShearing, resumeUndrainedLoading and a continued static
    scene read it back (p is not reset) and continue bit-identically
    (tests/foam/restartMeshDarcy, doc/meshDarcy.md). In parallel each rank
    writes and reads processor<N>/<time>/uniform/meshDarcyState, its cells
    and every ball's held force (tests/foam/parallelMeshDarcy, part D).

    The mesh is stretched so that its volume equals the cell's (the faceted
    cylinder patch is inscribed in its circle: the stretch uses the radius
    of equal area), so the mesh's void volume is the specimen's.

    constant/couplingProperties:
    \verbatim
    couplingModel meshDarcy;
    meshDarcyCoeffs
    {
        couplingInterval        10;         // DEM steps per fluid step
        forceCouplingInterval   no;         // optional: keep it (and deltaT) even if unstable
        minPorosity             0.01;       // optional: clamp of n in the storage term
        meshStretchTolerance    1e-4;       // optional: relative change of the walls' stretch
                                            // that moves the mesh (0: every change)
        solidAdvection          no;         // optional: + water carried across the cell faces
                                            // by the solid's motion relative to the mesh
                                            // (needed for consolidation; doc/meshDarcy.md)
        sourceParticles         all;        // optional: all | skeleton (the source from the balls
                                            // with >= skeletonMinContacts contacts; the others,
                                            // rattlers, follow the skeleton; doc/meshDarcy.md)
        skeletonMinContacts     2;          // optional, sourceParticles skeleton (4 for frictional balls
                                            // without rolling restraint: fewer do not hold a ball)
        skeletonMinShare        0.3;        // optional: a cell whose skeleton holds less of its
                                            // solid keeps all balls' change
        mapping                 kernel;     // particleMeshMap entries (cellCentre | subParticle | kernel; default kernel)
        kernelCoeffs            { support 2; }  // optional, mapping kernel
        particleForce           darcy;
    }
    \endverbatim
    The mesh needs patches bottom, top and cylinder (the walls of the
    triaxialCell); fields in 0/ (p), constant/transportProperties.

    Static scenes (no triaxialCell, e.g. a box of plane walls): the
    coupling is active from the first DEM step (p = 0 on the initial state,
    stability limits applied then). Each mesh patch named after a plane wall
    of demProperties loads that wall (sum p_f Sf, no area scaling: the patch
    is the wall's face of the box); patches without a wall (or walls without
    a patch) are listed in the log. The mesh is an axis-aligned box: along
    each axis bounded by such a wall (normal +e or -e), the blockMesh points
    are stretched affinely from the mesh bounds onto the wall positions, so
    the mesh only moves when those walls move. The time series
    postProcessing/meshDarcy/0/meshDarcy.dat holds, every fluid step, the
    volume- and void-weighted mean p, the void and mesh volumes and each
    wall's compressive normal load from the water, its position and the
    contacts' normal force on it (total load = water + contacts; also
    written in a triaxial test, from the start of the coupled stage).

Structure (issue 16): this class is the orchestrator; its jobs are
    classes of their own in src/coupling:
        meshStretch          mesh motion: cylinderStretch, boxStretch; the
                             mesh lags the walls by meshStretchTolerance
                             (meshFramePositions maps the balls onto it)
        storageSource        Vs, Vvoid, porosity, epsilonDot (skeletonSolid:
                             sourceParticles skeleton)
        fluidLoads           the loads on particles (heldParticleForces) and walls
        stabilityEstimate    the fluid stiffness -> couplingLimits (fluidStiffness)
        meshDarcyState       the restart state <time>/uniform/meshDarcyState
        meshDarcyTable       the time series postProcessing/meshDarcy/0/meshDarcy.dat
        undrainedWalls       the stress-controlled walls with the water (waterStiffenedServo.H)
    update() runs a fluid step when one is due (called by the simulation's
    step()); stabilityLimits() returns the limits, and maxTimeStep() the DEM
    step they allow, which the solver sets (simulation::limitTimeStep).

SourceFiles
    meshDarcyCoupling.C
    meshDarcyParallel.C (the parallel run's parts, particlePressure)

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshDarcyCoupling_H
#define poroDem_meshDarcyCoupling_H

#include "fvMesh.H"
#include <limits>
#include "volFields.H"
#include "labelIOList.H"
#include "dictionary.H"

#include "darcyPressure.H"
#include "particleMeshMap.H"
#include "meshStretch.H"
#include "storageSource.H"
#include "fluidLoads.H"
#include "fluidStiffness.H"
#include "stabilityEstimate.H"
#include "meshDarcyTable.H"
#include "meshParticleView.H"

#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace poroDem
{

class undrainedWalls;

class meshDarcyCoupling
:
    public lab::PorePressureCoupling,
    public lab::UndrainedLoading
{
    Time& runTime_;
    fvMesh& mesh_;
    //- Triaxial cell (null: a static scene of plane walls)
    const lab::TriaxialCell* cell_;
    //- First: puts the mesh back onto the blockMesh points (a restart reads
    //  the stretched points of its start time) before anything is built on it
    std::unique_ptr<meshStretch> motion_;
    dictionary mapDict_;        //!< meshDarcyCoeffs without our own entries
    darcyPressure fluid_;
    particleMeshMap map_;

    label couplingInterval_;
    bool forceInterval_;

    storageSource storage_;
    fluidLoads loads_;
    stabilityEstimate stability_;
    mutable meshDarcyTable table_;   // flushed at write times

    bool active_ = false;
    bool resumeScene_ = false;  //!< scene continued: read the state at the first update
    fileName startDir_;         //!< <startTime>/uniform: a continued run's state
    scalar lastUpdate_ = 0;     //!< world time of the last fluid step
    label fluidSteps_ = 0;

    //- Work array: the particle positions in the mesh's frame
    std::vector<dem::Vec3> framedX_;

    //- A parallel run: the particles this rank's part of the mesh needs
    //  (null in a serial run), and the largest kernel support of a cell of
    //  the blockMesh
    std::unique_ptr<meshParticleView> view_;
    scalar cellSupport_ = 0;

    //- Refuse what runs serial only (a parallel run)
    void checkParallel(const dictionary& coeffs) const;

    //- The particles to map: world.particles (serial) or, parallel, the
    //  view of them within `reach` of this part of the mesh (kernel's
    //  support by default), built now (collective)
    const dem::Particles& mapped(const dem::World& world, scalar reach = -1);

    //- The largest radius of the owned particles over all ranks
    static scalar globalMaxRadius(const dem::Particles& particles);

    //- Parallel restart: the held particle forces of all ranks, one per
    //  id, sorted by id, on every rank (collective)
    void gatherParticleForces(std::vector<dem::ParticleId>& ids, std::vector<dem::Vec3>& forces) const;

    //- Parallel: this rank's cells' indices in the whole mesh
    //  (processor<N>/constant/polyMesh/cellProcAddressing, read once)
    const labelList& cellAddressing() const;
    mutable std::unique_ptr<labelIOList> cellAddressing_;

    //- The mesh's frame (meshStretch::frame) to the storage and the map
    void useFrame();
    //- One fluid step over deltaT_f
    void fluidStep(dem::World& world);
    //- Switch the fluid on with p = 0 on the current state (`what` for the log)
    void activate(dem::World& world, const char* what);
    //- Continue a coupled stage from <startTime>/uniform/meshDarcyState
    //  (parallel: processor<N>/<startTime>/uniform/meshDarcyState)
    void resume(dem::World& world, const char* what);
    void readState(dem::World& world);
    //- One row of the time series
    //  (contactsSummed: the walls' normalForce is summed over the ranks
    //  already, as between steps; in a step it is this rank's contacts')
    void writeRow(const dem::World& world, bool contactsSummed = false);
    std::vector<std::string> loadWallNames(const dem::World& world) const;

    //- The stability limits of a coupled start: print them, lower the
    //  couplingInterval (the coupling's own), and leave the DEM step they
    //  allow in pendingTimeStep_ for the solver (maxTimeStep)
    void applyLimits(dem::World& world, const fluidStiffness& s);

    //- The DEM step the fluid allows (or a restart's): the solver sets it
    double pendingTimeStep_ = std::numeric_limits<double>::infinity();

    //- Timers of the fluid step's parts (off unless the solver enables them)
    dem::PhaseTimers timers_;
    const std::size_t tMotion_ = timers_.add("fluidUpdate.meshMotion");
    const std::size_t tMapping_ = timers_.add("fluidUpdate.mapping");
    const std::size_t tSolve_ = timers_.add("fluidUpdate.solve");
    const std::size_t tForces_ = timers_.add("fluidUpdate.forces");
    //- (parallel: the balls sent to the parts of the mesh, inside mapping)
    const std::size_t tView_ = timers_.add("fluidUpdate.mapping.particleExchange");

public:

    meshDarcyCoupling
    (
        Time& runTime,
        fvMesh& mesh,
        const dictionary& coeffs,
        const dem::World& world,
        const lab::TriaxialCell* cell
    );

    const char* type() const override { return "meshDarcy"; }

    void startShearing(lab::TriaxialCell& cell, double confiningStress) override;
    //- A continued run: the fluid as written in <time>/uniform/meshDarcyState
    void resumeShearing
    (
        lab::TriaxialCell& cell,
        double confiningStress,
        const lab::RestartState& state
    ) override;
    void startUndrainedLoading(lab::TriaxialCell& cell) override;
    void resumeUndrainedLoading(lab::TriaxialCell& cell) override;
    //- The stage's stress servos of the cell's walls, with the water
    //  (undrainedWalls, waterStiffenedServo.H)
    void waterStiffenWalls(lab::TriaxialCell& cell);
    //- The cell's walls with the water (whole and local stiffness of the
    //  live state), to register the servos with
    std::shared_ptr<undrainedWalls> undrainedWallsOf(const lab::TriaxialCell& cell) const;
    std::shared_ptr<dem::WallController> radialController
    (
        lab::TriaxialCell& cell,
        double confiningStress
    ) override;
    double porePressure(const lab::TriaxialCell& cell) const override;
    bool wallStressesAreTotal() const override { return true; }

    //- Once per DEM step, after the DEM forces and before addForces
    //  (positions at world.time(), before this step's integration): a
    //  static scene switches the fluid on at its first step; a fluid step
    //  once couplingInterval DEM steps have passed
    void update(dem::World& world) override;

    //- The DEM step the fluid's stability allows (infinite: no limit); the
    //  solver lowers the DEM step and deltaT to it (simulation::limitTimeStep)
    double maxTimeStep(const dem::World&) const override { return pendingTimeStep_; }

    //- The parts of a fluid step (mesh motion, mapping, solve, forces)
    dem::PhaseTimers* timers() override { return &timers_; }

    //- The held loads of the last fluid step on the particles and walls
    void addForces(dem::World& world) override;

    //- The water's stiffness on the current configuration (mesh, porosity)
    fluidStiffness stiffness(const dem::World& world) const;

    //- The largest stable DEM step and fluid step now: for the solver to
    //  apply (applyLimits does, for now)
    couplingLimits stabilityLimits(const dem::World& world) const;

    bool active() const { return active_; }
    label couplingInterval() const { return couplingInterval_; }
    label fluidSteps() const { return fluidSteps_; }
    const darcyPressure& fluid() const { return fluid_; }
    const particleMeshMap& map() const { return map_; }

    //- Void volume of the mesh now [m3] (sum of V - Vs at the last update)
    scalar voidVolume() const { return storage_.voidVolume(); }

    //- At write times, when active: p, porosity, epsilonDot, the solid
    //  velocity Us (solid-volume weighted mean of the balls' velocities,
    //  zero in empty cells), the moved mesh points and the exact restart
    //  state <time>/uniform/meshDarcyState; returns whether it wrote them
    //  (false when inactive)
    bool writeFields(const dem::Particles& particles) const;

    //- Pore pressure at each particle; false (pp untouched) when inactive
    bool particlePressure(const dem::Particles& particles, std::vector<double>& pp) const;
};


} // End namespace poroDem
} // End namespace Foam

#endif
