/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::heldParticleForces

Description
    meshDarcy's force on each particle from the last fluid step, held until
    the next one and matched to the particles by id (they may be reordered
    in between). No OpenFOAM type: tests/coupling/testHeldParticleForces.

    The matching by id is the shared dem::IdOrder (dem/HeldById.hpp), as
    for the measurement spheres and the particle-mesh map.

SourceFiles
    heldParticleForces.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_heldParticleForces_H
#define poroDem_heldParticleForces_H

#include "dem/HeldById.hpp"
#include "dem/Particles.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class heldParticleForces
{
    std::vector<dem::Vec3> forces_;
    dem::IdOrder order_;

public:

    //- Hold these forces (one per particle, of the particles' ids now);
    //  forces is swapped in (left with the previous ones)
    void hold(std::vector<dem::Vec3>& forces, const std::vector<dem::ParticleId>& ids);

    //- Restart: the held forces as written (ids and forces)
    void restore(std::vector<dem::ParticleId> ids, std::vector<dem::Vec3> forces);

    //- Add them to particles.force: a particle whose id was not held gets
    //  none (the held set is re-keyed to the particles' order first if it
    //  changed)
    void addTo(dem::Particles& particles);

    const std::vector<dem::Vec3>& forces() const { return forces_; }
    const std::vector<dem::ParticleId>& ids() const { return order_.ids(); }
};

} // End namespace poroDem
} // End namespace Foam

#endif
