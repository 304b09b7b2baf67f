#include "heldParticleForces.H"

#include <utility>

namespace Foam
{
namespace poroDem
{

void heldParticleForces::hold
(
    std::vector<dem::Vec3>& forces,
    const std::vector<dem::ParticleId>& ids
)
{
    forces_.swap(forces);
    order_.reset(ids);
}


void heldParticleForces::restore(std::vector<dem::ParticleId> ids, std::vector<dem::Vec3> forces)
{
    order_.reset(ids);
    forces_ = std::move(forces);
}


void heldParticleForces::addTo(dem::Particles& P)
{
    // (the particles may have been reordered since the forces were held)
    if (order_.sync(P.id)) order_.remap(forces_, dem::Vec3(dem::Vec3::Zero()));
    for (std::size_t i = 0; i < P.size(); ++i) P.force[i] += forces_[i];
}

} // End namespace poroDem
} // End namespace Foam
