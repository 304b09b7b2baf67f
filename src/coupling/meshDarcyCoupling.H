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
      R/R0, z from [z0, z1] onto [bottom, top], fvMesh::movePoints), the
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
    (tests/foam/restartMeshDarcy, doc/meshDarcy.md).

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
        mapping                 subParticle;// particleMeshMap entries (cellCentre | subParticle | kernel)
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

SourceFiles
    meshDarcyCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshDarcyCoupling_H
#define poroDem_meshDarcyCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "OFstream.H"
#include "autoPtr.H"

#include "darcyPressure.H"
#include "particleMeshMap.H"

#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace poroDem
{

class meshDarcyCoupling
:
    public lab::PorePressureCoupling,
    public lab::UndrainedLoading
{
public:

    //- The water as a spring on the solid (see Description)
    struct fluidStiffness
    {
        scalar particleStiffness = 0;   //!< largest measured k_f of a ball [N/m]
        scalar particleOmega = 0;       //!< its sqrt(k_f/m) [1/s]
        label sampled = 0;              //!< balls measured
        scalar cellOmega = 0;           //!< 2 sqrt(Kf/(n rho_s))/h, largest over cells [1/s]
        scalar contactOmega = 0;        //!< 1/World::criticalTimeStep() [1/s]
        scalar dampingRatio = 0;        //!< of the particle contacts
        scalar omega() const { return max(particleOmega, cellOmega); }
        //- Stable fluid step T_max [s] and DEM step [s]
        scalar couplingStepLimit() const;
        scalar timeStepLimit() const;
    };

private:

    Time& runTime_;
    fvMesh& mesh_;
    //- The blockMesh points (constant/polyMesh/points) the stretch starts
    //  from; the mesh is put back onto them before the map is built (a
    //  restart reads the stretched points of its start time)
    pointField points0_;
    dictionary mapDict_;        //!< meshDarcyCoeffs without our own entries
    darcyPressure fluid_;
    particleMeshMap map_;

    label couplingInterval_;
    bool forceInterval_;
    scalar minPorosity_;
    bool solidAdvection_;       //!< the water carried by the solid across moving faces
    //- sourceParticles skeleton: the source from the displacements of the
    //  balls with at least skeletonMinContacts contacts (walls included);
    //  the others (rattlers) are taken to move with the skeleton around them
    bool skeletonSource_;
    label skeletonMinContacts_;
    scalar skeletonMinShare_;   //!< below it a cell keeps all balls' change
    //- skeleton: the ids of the rattlers (fewer contacts) at the last fluid
    //  step, sorted, and the solid volume per cell of the other balls then
    std::vector<dem::ParticleId> rattlerIds_;
    scalarField VsSkeleton_;

    //- The blockMesh geometry the stretch starts from
    scalar radius0_, z0_, z1_;
    //- The cell's radius, bottom and top at the last fluid step (restart)
    scalar lastGeometry_[3] = {0, 0, 0};

    //- Triaxial cell (null: a static scene of plane walls)
    const lab::TriaxialCell* cell_;
    //- The patches that load walls and the walls' indices in world.walls
    labelList loadPatches_;
    std::vector<std::size_t> loadWalls_;
    //- Scene: mesh bounds and, per axis, the lower/upper bounding wall (-1: none)
    point lo0_, hi0_;
    label boundWall_[3][2];
    scalarField lastMap_;       //!< the last stretch (lo, hi per axis)
    mutable autoPtr<OFstream> table_;   //!< postProcessing/meshDarcy/0/meshDarcy.dat
    //- A continued run's rows of it, until its first row (table())
    mutable std::unique_ptr<std::string> tableKept_;
    //- The table, opened (rewritten with the kept rows) when needed
    OFstream& table() const;

    bool active_ = false;
    bool resumeScene_ = false;  //!< scene continued: read the state at the first step
    fileName startDir_;         //!< <startTime>/uniform: a continued run's state
    scalar lastUpdate_ = 0;     //!< world time of the last fluid step
    label fluidSteps_ = 0;

    scalarField Vs_;            //!< solid volume per cell [m3]
    scalarField Vvoid_;         //!< void volume per cell at the last update [m3]

    //- Wall loads of the current p: force and compressive normal force
    struct wallLoad { dem::Vec3 force = dem::Vec3::Zero(); double normal = 0; };
    std::vector<wallLoad> loads_;

    //- Fluid force on each particle at the last fluid step, and their ids
    std::vector<dem::Vec3> forces_;
    std::vector<dem::ParticleId> forceIds_;

    //- Stretch the mesh onto the cell's walls (or the scene's bounding walls)
    void moveMesh(const dem::World& world);
    //- Triaxial cell: stretch the mesh onto radius R, z from zb to zt
    void moveMeshTo(scalar R, scalar zb, scalar zt);
    //- Scene: stretch the mesh bounds onto map (lo, hi per axis)
    void moveMeshToMap(const scalarField& map);
    //- Open postProcessing/meshDarcy/0/meshDarcy.dat (append: continued
    //  run, the rows after `upTo` dropped)
    void openTable(const dem::World& world, bool append, scalar upTo);
    //- <time>/uniform/meshDarcyState of the start time (resumeShearing)
    void readState(dem::World& world);
    //- Continue a coupled stage from that state (`what` for the log)
    void resume(dem::World& world, const char* what);
    //- Scene: match patches to plane walls by name, find the bounding walls
    void matchSceneWalls(const dem::World& world);
    //- Scene: one row of the time series
    void writeSceneRow(const dem::World& world);
    //- Vs_ and the void volume per cell for the current particles
    void mapSolid(const dem::Particles& particles, scalarField& Vvoid);
    //- skeleton source: mask of the rattlers, the balls with fewer than
    //  skeletonMinContacts contacts (walls included)
    std::vector<char> rattlerMask(const dem::World& world) const;
    //- skeleton source: mask of the balls whose ids are in rattlerIds_
    std::vector<char> lastRattlers(const dem::Particles& particles) const;
    //- skeleton source: start rattlerIds_ and VsSkeleton_ on the current
    //  state (Vs_ mapped)
    void startSkeleton(const dem::World& world);
    //- skeleton source: the solid volume change per cell since the last
    //  fluid step of the balls that were the skeleton then (scaled by
    //  Vs/Vs_skeleton: rattlers follow it); updates rattlerIds_, VsSkeleton_
    tmp<scalarField> skeletonSolidChange(const dem::World& world, const scalarField& dVsAll);
    //- Clamped porosity from a void volume field
    void setPorosity(const scalarField& Vvoid);
    //- One fluid step over deltaT_f
    void fluidStep(dem::World& world);
    //- loads_ and forces_ from the current p
    void computeWallLoads(const dem::World& world);
    void computeParticleForces(const dem::Particles& particles);
    //- Apply the stability limits (startShearing)
    void applyLimits(dem::World& world, const fluidStiffness& s);
    //- Switch the fluid on with p = 0 on the current state (`what` for the log)
    void activate(dem::World& world, const char* what);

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
    std::shared_ptr<dem::WallController> radialController
    (
        lab::TriaxialCell& cell,
        double confiningStress
    ) override;
    double porePressure(const lab::TriaxialCell& cell) const override;
    void addForces(dem::World& world) override;
    bool wallStressesAreTotal() const override { return true; }

    //- The water's stiffness on the current configuration (mesh, porosity)
    fluidStiffness stiffness(const dem::World& world) const;

    bool active() const { return active_; }
    label couplingInterval() const { return couplingInterval_; }
    label fluidSteps() const { return fluidSteps_; }
    const darcyPressure& fluid() const { return fluid_; }
    const particleMeshMap& map() const { return map_; }

    //- Void volume of the mesh now [m3] (sum of V - Vs at the last update)
    scalar voidVolume() const { return gSum(Vvoid_); }

    //- At write times, when active: p, porosity, epsilonDot, the solid
    //  velocity Us (solid-volume weighted mean of the balls' velocities,
    //  zero in empty cells), the moved mesh points and the exact restart
    //  state <time>/uniform/meshDarcyState (17 digits: times, counters,
    //  per-cell void and solid volume and p, held forces and wall loads);
    //  returns whether it wrote them (false when inactive)
    bool writeFields(const dem::Particles& particles) const;

    //- Pore pressure at each particle; false (pp untouched) when inactive
    bool particlePressure(const dem::Particles& particles, std::vector<double>& pp) const;
};


} // End namespace poroDem
} // End namespace Foam

#endif
