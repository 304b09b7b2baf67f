// World's measurements and checks of a state (World.hpp): contact counts,
// energies, the initial-state check. Apart from World.cpp, which holds the step.
#include "dem/World.hpp"
#include "dem/ContactKernel.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{

std::vector<int> World::contactCounts() const
{
    const Particles& p = particles;
    const NeighbourList& nl = neighbours_;
    std::vector<int> n(p.sizeWithGhosts(), 0);
    if (nl.rowStart.size() != p.sizeWithGhosts() + 1) return n;  // no list yet: no contacts known

    if (particleContact.normal != NormalType::none)
        for (std::size_t i = 0; i < p.size(); ++i)
            for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            {
                const std::size_t j = nl.partner[k];
                const double rsum = p.radius[i] + p.radius[j];
                if ((p.x[j] - p.x[i]).squaredNorm() >= rsum*rsum) continue;
                ++n[i];
                ++n[j];
            }

    for (const auto& wc : nl.wallContacts)
    {
        if (wc.wall >= walls.size()) continue;
        const Wall& wall = *walls[wc.wall];
        const std::size_t i = wc.particle;
        if (wall.contact().normal == NormalType::none) continue;
        if (p.radius[i] - wall.closestPoint(p.x[i]).distance > 0.0) ++n[i];
    }
    return n;
}

Energies World::energies() const
{
    Energies e;
    const Particles& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        e.translational += 0.5*p.mass[i]*p.v[i].squaredNorm();
        e.rotational += 0.5*p.inertia[i]*p.omega[i].squaredNorm();
        e.gravitational -= p.mass[i]*gravity.dot(p.x[i]);
    }
    const NeighbourList& nl = neighbours_;
    if (nl.rowStart.size() == p.sizeWithGhosts() + 1)
        for (std::size_t i = 0; i < p.size(); ++i)
            for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            {
                const std::size_t j = nl.partner[k];
                const double overlap = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
                if (overlap > 0.0) e.elastic += elasticEnergy(particleContact, overlap, nl.history[k]);
            }
    for (const auto& wc : nl.wallContacts)
    {
        if (wc.wall >= walls.size()) continue;
        const double overlap = p.radius[wc.particle] - walls[wc.wall]->closestPoint(p.x[wc.particle]).distance;
        if (overlap > 0.0) e.elastic += elasticEnergy(walls[wc.wall]->contact(), overlap, wc.history);
    }
    return e;
}

void World::checkInitialState(double tol) const
{
    const Particles& p = particles;
    NeighbourList probe(0.0);
    Particles copy = p;  // the probe must not reorder the caller's particles
    probe.update(copy, walls, true);
    for (std::size_t i = 0; i < copy.size(); ++i)
        for (Index k = probe.rowStart[i]; k < probe.rowStart[i + 1]; ++k)
        {
            const std::size_t j = probe.partner[k];
            const double overlap = copy.radius[i] + copy.radius[j] - (copy.x[j] - copy.x[i]).norm();
            // (whatever the tolerance: coincident centres have no contact normal)
            if (copy.x[j] == copy.x[i])
                fail("particles ", copy.id[i], " and ", copy.id[j], " are at the same position (",
                     copy.x[i].transpose(), ")");
            if (overlap > tol*std::min(copy.radius[i], copy.radius[j]))
                fail("particles ", copy.id[i], " and ", copy.id[j], " overlap by ", overlap,
                     " m, more than ", tol, " of the smaller radius");
        }
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double dist = walls[w]->closestPoint(p.x[i]).distance;
            if (dist < 0.0)
                fail("particle ", p.id[i], " at (", p.x[i].transpose(), ") is outside wall ", walls[w]->name());
            if (p.radius[i] - dist > tol*p.radius[i])
                fail("particle ", p.id[i], " overlaps wall ", walls[w]->name(), " by ", p.radius[i] - dist, " m");
        }
}

}
