// Spheres stored as a structure of arrays: one contiguous array per quantity,
// so the hot loops stream through memory. In a run distributed by space
// (dem/DomainCommunicator.hpp) the arrays hold this rank's particles,
// indices 0 .. size()-1, then ghosts, size() .. sizeWithGhosts()-1: copies of
// other ranks' particles near this rank's sub-domain, which contacts see but
// which are neither integrated nor written (a serial run has no ghosts).
//
// Every particle carries a global id that never changes; contact history is
// keyed by ids, so particles may be reordered (spatial sorting, migration
// between processors) without losing it.
#pragma once

#include "dem/Vec3.hpp"

#include <cstdint>
#include <vector>

namespace dem
{
using ParticleId = std::int64_t;

class Particles
{
public:
    // Add a sphere; returns its local index. Mass and moment of inertia
    // follow from radius and density (solid sphere, I = 2/5 m r^2).
    std::size_t add(const Vec3& position, double radius, double density,
                    const Vec3& velocity = Vec3::Zero(),
                    const Vec3& angularVelocity = Vec3::Zero());

    // Add a sphere with a given id (restarts: ids are kept). The caller
    // keeps ids unique; later add() calls continue after the largest id.
    std::size_t addWithId(ParticleId id, const Vec3& position, double radius, double density,
                          const Vec3& velocity, const Vec3& angularVelocity);

    // Particles owned here (a serial run: all of them); every loop over
    // "the particles" runs to size().
    std::size_t size() const { return nOwned_; }
    bool empty() const { return nOwned_ == 0; }
    // Owned particles and ghosts: the extent of the arrays.
    std::size_t sizeWithGhosts() const { return x.size(); }
    std::size_t ghostCount() const { return x.size() - nOwned_; }

    // Ghosts (DomainCommunicator): appended after the owned particles with
    // their owner's values; removed all at once before particles migrate.
    std::size_t addGhost(ParticleId id, const Vec3& position, const Vec3& velocity, const Vec3& angularVelocity,
                         double radius, double density, double mass, double inertia);
    void removeGhosts();
    // Keep the owned particles with keep[i] (in their order), drop the others
    // (they migrated); no ghosts may be present.
    void keepOwned(const std::vector<bool>& keep);

    // Freeze translation or rotation of one particle (zero inverse mass /
    // inertia); used by boundary particles and by analytic tests.
    void fixTranslation(std::size_t i) { invMass[i] = 0.0; }
    void fixRotation(std::size_t i) { invInertia[i] = 0.0; }

    // Change a radius keeping the density (used by radius-growth packing).
    void setRadius(std::size_t i, double radius);

    // Reorder all arrays so that new index k holds old particle order[k];
    // owned particles must stay before ghosts.
    void reorder(const std::vector<std::size_t>& order);

    // Over the owned particles (0 without particles).
    double maxRadius() const;
    double minMass() const;

    // Per-particle state: positions and velocities are at the leapfrog's
    // full and half steps respectively.
    std::vector<Vec3> x, v, omega;
    // Accumulators of the current step.
    std::vector<Vec3> force, torque;
    std::vector<double> radius, density, mass, invMass, inertia, invInertia;
    std::vector<ParticleId> id;

    // The id the next add() gives (ids stay unique over all ranks: every
    // rank generates or reads the whole set, then keeps its part).
    ParticleId nextId() const { return nextId_; }

private:
    // One particle's entries appended to every array (owned or ghost alike)
    void append(ParticleId newId, const Vec3& position, const Vec3& velocity,
                const Vec3& angularVelocity, double r, double rho, double m, double i);

    ParticleId nextId_ = 0;
    std::size_t nOwned_ = 0;
};
}
