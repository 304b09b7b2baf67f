// Spheres stored as a structure of arrays: one contiguous array per quantity,
// so the hot loops stream through memory and the storage can later be split
// into owned + ghost ranges for domain decomposition without a rewrite.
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

    std::size_t size() const { return x.size(); }
    bool empty() const { return x.empty(); }

    // Freeze translation or rotation of one particle (zero inverse mass /
    // inertia); used by boundary particles and by analytic tests.
    void fixTranslation(std::size_t i) { invMass[i] = 0.0; }
    void fixRotation(std::size_t i) { invInertia[i] = 0.0; }

    // Change a radius keeping the density (used by radius-growth packing).
    void setRadius(std::size_t i, double radius);

    // Reorder all arrays so that new index k holds old particle order[k].
    void reorder(const std::vector<std::size_t>& order);

    double maxRadius() const;
    double minMass() const;

    // Per-particle state: positions and velocities are at the leapfrog's
    // full and half steps respectively.
    std::vector<Vec3> x, v, omega;
    // Accumulators of the current step.
    std::vector<Vec3> force, torque;
    std::vector<double> radius, density, mass, invMass, inertia, invInertia;
    std::vector<ParticleId> id;

private:
    ParticleId nextId_ = 0;
};
}
