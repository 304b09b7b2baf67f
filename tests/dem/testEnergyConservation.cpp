// Energy conservation of undamped elastic collisions: a gas of spheres in a
// closed box of six plane walls, no gravity, linear normal springs only. The
// leapfrog is symplectic, so the kinetic energy measured whenever no contact
// is active must not drift. At such an instant the half-step velocities are
// the free-flight velocities, so the kinetic energy from them is exact (no
// elastic energy is stored).
#include "dem/World.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

using namespace dem;

namespace
{
constexpr double radius = 1e-3, density = 2600.0, kn = 1e3;

struct GasResult
{
    double maxDrift;      // max |E/E0 - 1| over the contact-free instants
    double finalDrift;    // at the last contact-free instant
    long contactSteps;    // steps with at least one active contact
    long freeSteps;       // contact-free steps sampled
};

bool anyContact(const World& w)
{
    const Particles& p = w.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        for (const auto& wall : w.walls)
            if (wall->closestPoint(p.x[i]).distance < p.radius[i]) return true;
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            const double rs = p.radius[i] + p.radius[j];
            if ((p.x[j] - p.x[i]).squaredNorm() < rs*rs) return true;
        }
    }
    return false;
}

double kineticEnergy(const Particles& p)
{
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
        e += 0.5*p.mass[i]*p.v[i].squaredNorm() + 0.5*p.inertia[i]*p.omega[i].squaredNorm();
    return e;
}

GasResult runGas(long steps, double stepsPerContact, bool polydisperse, std::uint64_t seed = 20240611, double speed = 0.2)
{
    World w;
    w.particleContact.normal = NormalType::linear;
    w.particleContact.kn = kn;
    const double L = 10.0*radius;
    const ContactModel& wallModel = w.particleContact;
    w.addWall<PlaneWall>("x0", Vec3(0, 0, 0), Vec3(1, 0, 0), wallModel);
    w.addWall<PlaneWall>("x1", Vec3(L, 0, 0), Vec3(-1, 0, 0), wallModel);
    w.addWall<PlaneWall>("y0", Vec3(0, 0, 0), Vec3(0, 1, 0), wallModel);
    w.addWall<PlaneWall>("y1", Vec3(0, L, 0), Vec3(0, -1, 0), wallModel);
    w.addWall<PlaneWall>("z0", Vec3(0, 0, 0), Vec3(0, 0, 1), wallModel);
    w.addWall<PlaneWall>("z1", Vec3(0, 0, L), Vec3(0, 0, -1), wallModel);
    w.neighbours().setSkin(0.2*radius);

    // 20 of the 27 cells of a 3x3x3 grid, jittered, no initial overlap.
    demTest::Random rng(seed);
    const double cell = L/3.0;
    int placed = 0;
    for (int c = 0; c < 27 && placed < 20; ++c)
    {
        if (c % 4 == 3) continue;  // skip some cells: 7 skipped, 20 used
        const Vec3 centre((c % 3 + 0.5)*cell, (c/3 % 3 + 0.5)*cell, (c/9 + 0.5)*cell);
        const double r = polydisperse ? radius*rng.uniform(0.7, 1.2) : radius;
        const Vec3 jitter(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
        const Vec3 v(rng.uniform(-speed, speed), rng.uniform(-speed, speed), rng.uniform(-speed, speed));
        w.particles.add(centre + cell*jitter, r, density, v);
        ++placed;
    }
    w.checkInitialState(0.0);

    // contact time of the lightest pair: pi sqrt(mEff/kn), mEff = m_min/2
    const double T = demTest::pi*std::sqrt(0.5*w.particles.minMass()/kn);
    w.setTimeStep(T/stepsPerContact);

    GasResult r{0.0, 0.0, 0, 0};
    const double e0 = kineticEnergy(w.particles);
    for (long k = 0; k < steps; ++k)
    {
        w.step();
        if (anyContact(w)) { ++r.contactSteps; continue; }
        ++r.freeSteps;
        const double drift = kineticEnergy(w.particles)/e0 - 1.0;
        r.maxDrift = std::max(r.maxDrift, std::abs(drift));
        r.finalDrift = drift;
    }
    return r;
}
}

// Leapfrog energy error of one collision, measured (and reproduced with an
// independent implementation): head-on it falls as (omega dt)^3 (3e-5 at
// dt = T/50, 5e-7 at T/200); oblique collisions, where the normal turns during
// the contact, only about linearly in dt (1e-4 at T/50, 2e-5 at T/200, for
// overlaps ~1 % of the radius). The errors have random signs, so the total
// energy makes a random walk, not a drift. At dt = T/50 the gas (0.1 m/s) reached
// 2e-4..4e-4 after 1e5 steps, at T/200 (T = pi sqrt(mEff/kn), the contact
// time) 2e-6..1.7e-5 over 10 tried seeds: we run at T/200 with a 1e-4
// tolerance. Several hundred collisions happen (about 40 % of the steps have
// an active contact).
constexpr double stepsPerContact = 200.0;
constexpr long steps = 100000;

TEST(EnergyConservation, elasticGasInABox)
{
    const GasResult r = runGas(steps, stepsPerContact, false);
    // the run must contain many collisions, or the test proves nothing
    EXPECT_GT(r.contactSteps, 20000);
    EXPECT_GT(r.freeSteps, 20000);
    EXPECT_LT(r.maxDrift, 1e-4);
}

// Polydisperse (radii 0.7 to 1.2 r): unequal effective masses.
TEST(EnergyConservation, elasticPolydisperseGas)
{
    const GasResult r = runGas(steps, stepsPerContact, true);
    EXPECT_GT(r.contactSteps, 20000);
    EXPECT_GT(r.freeSteps, 20000);
    EXPECT_LT(r.maxDrift, 1e-4);
}
