// A sphere on an inclined plane wall (gravity -z, plane normal tilted by
// theta): sticking, sliding, rolling without slip and rolling with slip,
// each checked against the rigid-body result.
//
//   rotation fixed, tan(theta) < mu:    sticks; the tangential spring holds
//                                       it at u = m g sin(theta)/ks
//   rotation fixed, tan(theta) > mu:    a = g (sin(theta) - mu cos(theta))
//   rotation free,  tan(theta) < 3.5 mu: rolls, a = 5/7 g sin(theta), omega r = v
//   rotation free,  tan(theta) > 3.5 mu: slides, a = g (sin(theta) - mu cos(theta)),
//                                        alpha = mu m g cos(theta) r / I
//
// Accelerations are measured by a least-squares fit of s(t) = s0 + v0 t + a t^2/2
// (angular ones by a linear fit of omega(t)) after the contact has settled.
#include "dem/World.hpp"
#include "fitHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

namespace
{
using demTest::report;
using demTest::fitQuadraticAcceleration;
using demTest::fitLinearSlope;
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81;
constexpr double radius = 0.01;     // m
constexpr double density = 2500.0;  // kg/m^3
constexpr double kn = 1.0e5;        // N/m: static overlap m g/kn ~ 1e-4 r
constexpr double ks = 1.0e5;        // N/m
constexpr double zeta = 0.5;        // damping ratio: the normal and tangential transients die in ~1 ms
constexpr double dt = 1.0e-5;       // s, ~ sqrt(m/kn)/32 (the limit 0.5 sqrt(m/3.5 ks) is 8.6e-5 s)

struct Incline
{
    dem::World world;
    Vec3 n, down, across;  // plane normal, downhill and horizontal in-plane directions
    dem::PlaneWall* plane = nullptr;
    double mass = 0.0, inertia = 0.0;

    Incline(double thetaDeg, double mu, bool fixRotation)
    {
        const double theta = thetaDeg*pi/180.0;
        const double phi = 30.0*pi/180.0;  // azimuth of the tilt: not along a coordinate axis
        n = Vec3(std::sin(theta)*std::cos(phi), std::sin(theta)*std::sin(phi), std::cos(theta));
        down = Vec3(std::cos(theta)*std::cos(phi), std::cos(theta)*std::sin(phi), -std::sin(theta));
        across = n.cross(down);

        dem::ContactModel m;
        m.kn = kn;
        m.tangential = dem::TangentialType::linearCoulomb;
        m.ks = ks;
        m.mu = mu;
        m.setDampingRatio(zeta);
        plane = &world.addWall<dem::PlaneWall>("incline", Vec3::Zero(), n, m);
        world.gravity = Vec3(0.0, 0.0, -g);
        world.neighbours().setSkin(0.1*radius);  // rebuilds every 0.5 mm of travel: history is carried over

        world.particles.add(Vec3::Zero(), radius, density);
        mass = world.particles.mass[0];
        inertia = world.particles.inertia[0];
        // Start at the static normal overlap, at rest.
        const double overlap0 = mass*g*std::cos(theta)/kn;
        world.particles.x[0] = (radius - overlap0)*n;
        if (fixRotation) world.particles.fixRotation(0);
        world.setTimeStep(dt);
    }

    double along() const { return world.particles.x[0].dot(down); }
    double spin() const { return world.particles.omega[0].dot(n.cross(down)); }  // rolling sense > 0
};

struct Measured
{
    double a, alpha, vSlip;
};

// Run `settle` seconds, then fit over `window` seconds.
Measured measure(Incline& s, double settle, double window)
{
    s.world.run(static_cast<std::uint64_t>(std::llround(settle/dt)));
    std::vector<double> t, x, w;
    const std::uint64_t steps = static_cast<std::uint64_t>(std::llround(window/dt));
    for (std::uint64_t k = 0; k < steps; ++k)
    {
        s.world.step();
        if (k % 50 == 0)
        {
            t.push_back(s.world.time());
            x.push_back(s.along());
            w.push_back(s.spin());
        }
    }
    const auto& p = s.world.particles;
    const double la = radius - (radius - s.plane->closestPoint(p.x[0]).distance)/2.0;
    const double vSlip = p.v[0].dot(s.down) - la*s.spin();
    return {fitQuadraticAcceleration(t, x), fitLinearSlope(t, w), vSlip};
}

TEST(Incline, FixedRotationSticksBelowFrictionAngle)
{
    const double theta = 10.0, mu = 0.5;  // tan(theta) = 0.18 < mu
    Incline s(theta, mu, true);
    const double sinT = std::sin(theta*pi/180.0), cosT = std::cos(theta*pi/180.0);
    const Vec3 x0 = s.world.particles.x[0];

    s.world.run(10000);  // 0.1 s = 300 periods of the tangential spring at zeta = 0.5
    const Vec3 d1 = s.world.particles.x[0] - x0;
    s.world.run(20000);  // another 0.2 s: no creep
    const Vec3 d2 = s.world.particles.x[0] - x0;

    // Held by the tangential spring alone: ks u = m g sin(theta).
    const double u = s.mass*g*sinT/ks;
    report("static deflection u [m]", d1.dot(s.down), u);
    report("speed at rest [m/s]", s.world.particles.v[0].norm(), 0.0);
    report("wall normalForce [N]", s.plane->normalForce, s.mass*g*cosT);
    // 1%: the static deflection is exact up to the settling residue (e^-150).
    EXPECT_NEAR(d1.dot(s.down), u, 0.01*u);
    EXPECT_LT(d1.dot(s.down), 2.0*u);  // the brief's bound (no slip during the transient)
    // No creep once stuck: 1e-3 u over 0.2 s.
    EXPECT_NEAR(d2.dot(s.down), d1.dot(s.down), 1.0e-3*u);
    // Nothing drives motion across the slope: 1e-6 u (round-off).
    EXPECT_NEAR(d2.dot(s.across), 0.0, 1.0e-6*u);

    // At rest: below 1e-6 of the spring's velocity scale g sin(theta) sqrt(m/ks).
    const double vScale = g*sinT*std::sqrt(s.mass/ks);
    EXPECT_LT(s.world.particles.v[0].norm(), 1.0e-6*vScale);

    // The wall carries the whole weight, friction included: force = m g_vec,
    // normalForce = m g cos(theta); 1e-9 relative (static equilibrium).
    const Vec3 weight = s.mass*s.world.gravity;
    EXPECT_NEAR((s.plane->force - weight).norm(), 0.0, 1.0e-9*s.mass*g);
    EXPECT_NEAR(s.plane->normalForce, s.mass*g*cosT, 1.0e-9*s.mass*g);
}

TEST(Incline, FixedRotationSlidesAboveFrictionAngle)
{
    const double theta = 25.0, mu = 0.3;  // tan(theta) = 0.47 > mu
    Incline s(theta, mu, true);
    const Measured r = measure(s, 0.02, 0.2);
    const double th = theta*pi/180.0;
    const double a = g*(std::sin(th) - mu*std::cos(th));
    report("a [m/s^2]", r.a, a);
    // 1%: Coulomb limit exact while sliding; fit of an exact quadratic.
    EXPECT_NEAR(r.a, a, 0.01*a);
    EXPECT_EQ(s.world.particles.omega[0].norm(), 0.0);  // rotation fixed
}

TEST(Incline, FreeRotationRollsWithoutSlip)
{
    const double theta = 20.0, mu = 0.3;  // tan(theta) = 0.36 < 3.5 mu = 1.05
    Incline s(theta, mu, false);
    const Measured r = measure(s, 0.02, 0.2);
    const double th = theta*pi/180.0;
    const double a = 5.0/7.0*g*std::sin(th);
    report("a [m/s^2]", r.a, a);
    report("alpha r [m/s^2]", r.alpha*radius, a);
    report("slip velocity [m/s]", r.vSlip, 0.0);
    // 1%: the lever arm r - overlap/2 shifts a by ~0.3 overlap/r ~ 3e-5.
    EXPECT_NEAR(r.a, a, 0.01*a);
    EXPECT_NEAR(r.alpha*radius, a, 0.01*a);
    // Rolling without slip: the contact point's velocity is below 1e-3 of v.
    const double v = s.world.particles.v[0].dot(s.down);
    EXPECT_LT(std::abs(r.vSlip), 1.0e-3*v);
}

TEST(Incline, FreeRotationSlidesAboveRollingLimit)
{
    const double theta = 30.0, mu = 0.1;  // tan(theta) = 0.58 > 3.5 mu = 0.35
    Incline s(theta, mu, false);
    const Measured r = measure(s, 0.02, 0.2);
    const double th = theta*pi/180.0;
    const double a = g*(std::sin(th) - mu*std::cos(th));
    const double alpha = mu*s.mass*g*std::cos(th)*radius/s.inertia;  // = 2.5 mu g cos(theta)/r
    report("a [m/s^2]", r.a, a);
    report("alpha [rad/s^2]", r.alpha, alpha);
    // 1%: Coulomb limit exact while sliding; the lever arm is r(1 - 5e-5).
    EXPECT_NEAR(r.a, a, 0.01*a);
    EXPECT_NEAR(r.alpha, alpha, 0.01*alpha);
    // It really slips: the slip velocity grows as (a - alpha r) t, well above zero.
    EXPECT_GT(r.vSlip, 0.5*(a - alpha*radius)*0.2);
}
}
