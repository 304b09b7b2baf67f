#include "heldParticleForces.H"

#include <unordered_map>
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
    ids_ = ids;
}


void heldParticleForces::restore(std::vector<dem::ParticleId> ids, std::vector<dem::Vec3> forces)
{
    ids_ = std::move(ids);
    forces_ = std::move(forces);
}


void heldParticleForces::addTo(dem::Particles& P)
{
    if (P.id != ids_)
    {
        std::unordered_map<dem::ParticleId, std::size_t> index;
        for (std::size_t k = 0; k < ids_.size(); ++k) index[ids_[k]] = k;
        std::vector<dem::Vec3> F(P.size(), dem::Vec3::Zero());
        for (std::size_t i = 0; i < P.size(); ++i)
        {
            const auto it = index.find(P.id[i]);
            if (it != index.end()) F[i] = forces_[it->second];
        }
        forces_.swap(F);
        ids_ = P.id;
    }
    for (std::size_t i = 0; i < P.size(); ++i) P.force[i] += forces_[i];
}

} // End namespace poroDem
} // End namespace Foam
