// gatherWholeSpecimen (SpecimenGather.hpp): records of doubles per ball,
// contact pair and wall contact, gathered over the ranks, rebuilt in id order.
#include "laboratory/SpecimenGather.hpp"

#include <algorithm>
#include <vector>

namespace lab
{
namespace
{
void put(std::vector<double>& b, const dem::Vec3& a) { b.insert(b.end(), {a.x(), a.y(), a.z()}); }
dem::Vec3 vec(const double* q) { return dem::Vec3(q[0], q[1], q[2]); }
dem::ParticleId idOf(double x) { return static_cast<dem::ParticleId>(x); }

}

void gatherWholeSpecimen(dem::World& world, const dem::Communicator& comm)
{
    // id, x, v, omega, r, rho, force, torque; a, b, shear, rolling
    constexpr std::size_t ballSize = 18, historySize = 8;
    dem::Particles& p = world.particles;
    dem::NeighbourList& list = world.neighbours();
    const dem::HistoryById h = list.historyById(p);
    std::vector<double> balls, pairs, wallPairs;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        balls.push_back(static_cast<double>(p.id[i]));
        put(balls, p.x[i]); put(balls, p.v[i]); put(balls, p.omega[i]);
        balls.insert(balls.end(), {p.radius[i], p.density[i]});
        put(balls, p.force[i]); put(balls, p.torque[i]);
    }
    for (const auto& pr : h.pairs)
    {
        pairs.insert(pairs.end(), {static_cast<double>(pr.a), static_cast<double>(pr.b)});
        put(pairs, pr.history.shear); put(pairs, pr.history.rolling);
    }
    for (const auto& wp : h.wallPairs)
    {
        wallPairs.insert(wallPairs.end(), {static_cast<double>(wp.particle), static_cast<double>(wp.wall)});
        put(wallPairs, wp.history.shear); put(wallPairs, wp.history.rolling);
    }
    comm.gather(balls);
    comm.gather(pairs);
    comm.gather(wallPairs);

    p.removeGhosts();
    p.keepOwned(std::vector<bool>(p.size(), false));
    const std::size_t m = balls.size()/ballSize;
    std::vector<std::size_t> order(m);
    for (std::size_t k = 0; k < m; ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return balls[a*ballSize] < balls[b*ballSize];
    });
    for (const std::size_t k : order)
    {
        const double* q = &balls[k*ballSize];
        const std::size_t i = p.addWithId(idOf(q[0]), vec(q + 1), q[10], q[11], vec(q + 4), vec(q + 7));
        p.force[i] = vec(q + 12);
        p.torque[i] = vec(q + 15);
    }
    dem::HistoryById all;
    for (std::size_t k = 0; k < pairs.size(); k += historySize)
        all.pairs.push_back({idOf(pairs[k]), idOf(pairs[k + 1]), {vec(&pairs[k + 2]), vec(&pairs[k + 5])}});
    for (std::size_t k = 0; k < wallPairs.size(); k += historySize)
        all.wallPairs.push_back({idOf(wallPairs[k]), static_cast<dem::Index>(wallPairs[k + 1]),
                                 {vec(&wallPairs[k + 2]), vec(&wallPairs[k + 5])}});
    list.carryHistory(std::move(all));
}
}
