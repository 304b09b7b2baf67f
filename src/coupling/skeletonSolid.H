/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::skeletonSolid

Description
    meshDarcy's `sourceParticles skeleton`: the solid volume change per cell
    of the skeleton, the balls with at least skeletonMinContacts contacts
    (walls included), instead of all balls'. A rattler (fewer contacts)
    moves inside the cage of skeleton balls around it, pushed by the seepage
    force: it does not change the cage's pore volume, so its displacement is
    no source of the storage equation (doc/meshDarcy.md).

    Held between fluid steps: the ids of the rattlers of the last fluid step
    (sorted) and the skeleton's solid volume per cell then (Vs_skeleton = Vs
    - Vs_rattlers: only the rattlers are mapped, and of the balls that
    changed class only the difference).

    constant/couplingProperties meshDarcyCoeffs:
    \verbatim
        skeletonMinContacts     2;      // optional
        skeletonMinShare        0.3;    // optional: a cell whose skeleton holds
                                        // less of its solid keeps all balls' change
    \endverbatim

SourceFiles
    skeletonSolid.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_skeletonSolid_H
#define poroDem_skeletonSolid_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"

#include "particleMeshMap.H"

#include "dem/World.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class skeletonSolid
{
    label minContacts_;
    scalar minShare_;
    std::vector<dem::ParticleId> rattlerIds_;
    scalarField VsSkeleton_;

    //- Mask of the rattlers now
    std::vector<char> rattlerMask(const dem::World& world) const;
    //- Mask of the balls whose ids are in rattlerIds_
    std::vector<char> lastRattlers(const dem::Particles& particles) const;

public:

    explicit skeletonSolid(const dictionary& coeffs);

    label minContacts() const { return minContacts_; }

    //- Start on the current state (Vs: all balls' solid volume per cell)
    void start(const dem::World& world, particleMeshMap& map, const scalarField& Vs);

    //- The skeleton's solid volume change per cell since the last fluid
    //  step of the balls that were the skeleton then, scaled by
    //  Vs/Vs_skeleton (rattlers follow it), where the skeleton holds more
    //  than skeletonMinShare of the cell's solid (else dVsAll, all balls'
    //  change); no net change. Moves the skeleton on to this step.
    tmp<scalarField> solidChange
    (
        const dem::World& world,
        particleMeshMap& map,
        const fvMesh& mesh,
        const scalarField& Vs,
        const scalarField& dVsAll
    );

    //- Restart state
    const scalarField& VsSkeleton() const { return VsSkeleton_; }
    const std::vector<dem::ParticleId>& rattlerIds() const { return rattlerIds_; }
    void restore(const scalarField& VsSkeleton, const std::vector<dem::ParticleId>& rattlerIds);
};

} // End namespace poroDem
} // End namespace Foam

#endif
