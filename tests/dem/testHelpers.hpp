// Small shared helpers of the DEM unit tests: a platform-independent random
// number source and the analytic linear spring-dashpot impact.
#pragma once

#include "dem/Walls.hpp"
#include "dem/World.hpp"

#include <cmath>
#include <memory>
#include <cstdint>
#include <random>

namespace demTest
{
constexpr double pi = 3.14159265358979323846;

// Uniform numbers in [lo, hi) from std::mt19937_64 with a fixed seed. The
// engine's output sequence is fixed by the standard; the mapping to doubles is
// our own (std::uniform_real_distribution is implementation-defined), so the
// tests see the same numbers on every platform.
class Random
{
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}
    double uniform(double lo = 0.0, double hi = 1.0)
    {
        const double u = static_cast<double>(engine_() >> 11)*0x1.0p-53;  // [0, 1)
        return lo + (hi - lo)*u;
    }

private:
    std::mt19937_64 engine_;
};

// Linear spring-dashpot head-on impact, m d'' + eta d' + k d = 0 with d the
// overlap, d(0) = 0, d'(0) = v0, zeta = eta/(2 sqrt(m k)) < 1/sqrt(2).
//
// The textbook result e = exp(-pi zeta/sqrt(1 - zeta^2)), contact time
// pi/omega_d, holds if the contact ends at d = 0, i.e. if the dashpot may pull
// (tension) at the end of the contact. With fn = max(0, k d + eta d') the
// force vanishes earlier, at t* where k d + eta d' = 0; the bodies then fly
// apart freely at the speed they have at t* (Schwager & Poeschel, Phys. Rev.
// E 75, 051304, 2007). These functions give both versions.
struct Impact
{
    double restitution;  // |d'(end)|/v0
    double duration;     // time during which d > 0
};

inline Impact impactWithTension(double zeta, double omega0)
{
    const double s = std::sqrt(1.0 - zeta*zeta);
    return {std::exp(-pi*zeta/s), pi/(omega0*s)};
}

inline Impact impactNoTension(double zeta, double omega0)
{
    const double s = std::sqrt(1.0 - zeta*zeta);
    const double omegaD = omega0*s, gamma = zeta*omega0;
    // k d + eta d' = 0  <=>  tan(omegaD t) = -2 zeta s/(1 - 2 zeta^2)
    const double phase = pi - std::atan2(2.0*zeta*s, 1.0 - 2.0*zeta*zeta);
    const double tStar = phase/omegaD;
    const double decay = std::exp(-gamma*tStar);
    const double d = decay*std::sin(phase)/omegaD;                             // d(t*)/v0
    const double dDot = decay*(std::cos(phase) - zeta/s*std::sin(phase));     // d'(t*)/v0 < 0
    return {-dDot, tStar + d/(-dDot)};
}

// A floor and a cylinder of radius R about the z axis (inside), gravity -z, and
// one contact law with every axis on (linear Coulomb, rolling spring with a
// limit, damping ratio 0.3) for particles and walls: the column scene of the
// determinism and restart tests.
inline std::unique_ptr<dem::World> columnScene(double R)
{
    auto world = std::make_unique<dem::World>();
    dem::ContactModel m;
    m.kn = 1.0e4;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = 5.0e3;
    m.mu = 0.4;
    m.rolling = dem::RollingType::linearSpring;
    m.kr = 1.0e-3;
    m.etaR = 1.0e-6;
    m.rollingLimit = 0.1;
    m.setDampingRatio(0.3);
    world->particleContact = m;
    world->gravity = dem::Vec3(0.0, 0.0, -9.81);
    world->addWall<dem::PlaneWall>("floor", dem::Vec3::Zero(), dem::Vec3::UnitZ(), m);
    world->addWall<dem::CylinderWall>("cell", dem::Vec3::Zero(), dem::Vec3::UnitZ(), R,
                                      dem::CylinderWall::Side::inside, m);
    return world;
}

// The column scene with a lid just above the column moving down at 1 m/s
// (position = offset along -z), the list's skin 0.2 rMean, a sort every 5
// steps: the scene of the restart tests.
inline std::unique_ptr<dem::World> liddedColumnScene(double R, double rMean)
{
    auto world = columnScene(R);
    const dem::ContactModel& m = world->particleContact;
    auto& lid = world->addWall<dem::PlaneWall>("lid", dem::Vec3(0.0, 0.0, 0.097), -dem::Vec3::UnitZ(), m);
    lid.setController(std::make_shared<dem::ConstantRate>(1.0));
    world->neighbours().setSkin(0.2*rMean);
    world->neighbours().setSortInterval(5);
    return world;
}

// 300 spheres (radius rMean ± 20 %) on a jittered lattice inside the column
// scene's cylinder of radius R, with random velocities and spins (seed fixed).
inline void fillColumn(dem::World& world, double rMean, double R, double density)
{
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double a = 2.6*rMean;
    std::size_t n = 0;
    for (int iz = 0; n < 300; ++iz)
        for (int iy = -4; iy <= 4 && n < 300; ++iy)
            for (int ix = -4; ix <= 4 && n < 300; ++ix)
            {
                const dem::Vec3 x(ix*a + 0.1*rMean*u(rng), iy*a + 0.1*rMean*u(rng), 1.3*rMean + iz*a);
                if (std::hypot(x.x(), x.y()) > R - 1.35*rMean) continue;
                world.particles.add(x, rMean*(1.0 + 0.2*u(rng)), density,
                                    0.3*dem::Vec3(u(rng), u(rng), u(rng)), 20.0*dem::Vec3(u(rng), u(rng), u(rng)));
                ++n;
            }
}
}
