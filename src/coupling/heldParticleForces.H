/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::heldParticleForces

Description
    meshDarcy's force on each particle from the last fluid step, held until
    the next one and matched to the particles by id (they may be reordered
    in between). No OpenFOAM type: tests/coupling/testHeldParticleForces.

    Note: this is meshDarcy's own copy of "per-particle values held between
    coupling updates, keyed by id" (issue 16 asks for one shared class,
    src/porePressure); it is isolated here so that the shared one can replace
    it in one place.

SourceFiles
    heldParticleForces.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_heldParticleForces_H
#define poroDem_heldParticleForces_H

#include "dem/Particles.hpp"

#include <vector>

namespace Foam
{
namespace poroDem
{

class heldParticleForces
{
    std::vector<dem::Vec3> forces_;
    std::vector<dem::ParticleId> ids_;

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
    const std::vector<dem::ParticleId>& ids() const { return ids_; }
};

} // End namespace poroDem
} // End namespace Foam

#endif
