/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::storageSource

Description
    meshDarcy's storage source: the solid volume Vs per cell (particleMeshMap)
    and the void volume Vvoid = V - Vs, the porosity n = Vvoid/V (clamped to
    [minPorosity, 1] for the storage term) and, per fluid step deltaT_f,
        epsilonDot = (Vvoid_new - Vvoid_old)(1 + p_old/Kf)/(deltaT_f V_new):
    the void volume lost by the skeleton is the source of the storage
    equation, and the factor (1 + p_old/Kf) makes the step conserve the
    water's mass sum Vvoid (1 + p/Kf) exactly.

    sourceParticles all: every ball's solid change; skeleton: the
    skeleton's (skeletonSolid). solidAdvection: plus the water the solid
    carries across the faces of the moving cells (doc/meshDarcy.md).

    constant/couplingProperties meshDarcyCoeffs:
    \verbatim
        minPorosity         0.01;   // optional
        solidAdvection      no;     // optional
        sourceParticles     all;    // optional: all | skeleton
        skeletonMinContacts 2;      // optional (skeletonSolid)
        skeletonMinShare    0.3;    // optional (skeletonSolid)
    \endverbatim

SourceFiles
    storageSource.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_storageSource_H
#define poroDem_storageSource_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"

#include "particleMeshMap.H"
#include "skeletonSolid.H"

#include "dem/World.hpp"

namespace Foam
{
namespace poroDem
{

class storageSource
{
    const fvMesh& mesh_;
    particleMeshMap& map_;
    scalar minPorosity_;
    bool solidAdvection_;
    bool skeletonSource_;
    //- Always read (its entries are checked also with sourceParticles all)
    skeletonSolid skeleton_;

    //- The cells' volumes on the walls (meshStretch::cellVolumes)
    scalarField V_;
    scalarField Vs_;            //!< solid volume per cell [m3]
    scalarField Vvoid_;         //!< void volume per cell at the last fluid step [m3]
    scalar voidVolume_ = 0;     //!< gSum(Vvoid_)

    void setVoid(const scalarField& Vvoid);

public:

    //- The entries are those above, the map the one of the fluid forces
    storageSource(const fvMesh& mesh, particleMeshMap& map, const dictionary& coeffs);

    bool skeletonSource() const { return skeletonSource_; }
    const skeletonSolid& skeleton() const { return skeleton_; }

    //- Vs of the current particles (the mesh where it is now) and their
    //  void volume per cell
    void mapSolid(const dem::Particles& particles, scalarField& Vvoid);

    //- Start on the current state: Vs, Vvoid (and the skeleton)
    //  (mapped: the particles to map, default world.particles; a parallel
    //  run's meshParticleView)
    void start(const dem::World& world, const dem::Particles* mapped = nullptr);

    //- One fluid step over dtf (the mesh moved): Vs, Vvoid of the current
    //  particles and the source epsilonDot of the step from p_old
    void step
    (
        const dem::World& world, scalar dtf, const volScalarField& p, scalar Kf, volScalarField& epsilonDot,
        const dem::Particles* mapped = nullptr
    );

    //- Clamped porosity from Vvoid (default: the last fluid step's)
    void setPorosity(volScalarField& n, const scalarField& Vvoid) const;
    void setPorosity(volScalarField& n) const { setPorosity(n, Vvoid_); }

    //- The cells' volumes on the walls (meshStretch::cellVolumes): call
    //  after every motion of the walls
    void setCellVolumes(const scalarField& V);
    //- Volume of each cell in the cell [m3]
    const scalarField& V() const { return V_; }

    const scalarField& Vs() const { return Vs_; }
    const scalarField& Vvoid() const { return Vvoid_; }
    //- Void volume of the mesh at the last fluid step [m3] (sum of Vvoid)
    scalar voidVolume() const { return voidVolume_; }

    //- Restart: Vvoid and Vs as written (checked by meshDarcyState)
    void restore(const scalarField& Vvoid, const scalarField& Vs);
    skeletonSolid& skeleton() { return skeleton_; }
};

} // End namespace poroDem
} // End namespace Foam

#endif
