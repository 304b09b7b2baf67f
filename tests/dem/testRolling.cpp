// Rolling of a sphere on a horizontal plane wall (gravity -z):
//
//   rolling none:        a sphere launched sliding without spin ends rolling at
//                        v = 5/7 v0 (angular momentum about the contact point),
//                        with omega r = v, and then keeps its speed
//   rolling spring:      Kr, etaR on the rolling angle make a damped oscillator
//                        with the inertia about the contact point, I + m r^2 = 7/5 m r^2
//   rolling limit mu_r:  a constant resisting moment M = mu_r r m g; with no slip
//                          m a = F,  I a/r = -F r - M   =>   a = -M/(r m (1 + I/(m r^2)))
//                                                               = -5/7 mu_r g
//                        and the friction force adjusts to F = m a = -5/7 mu_r m g.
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
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;
constexpr double g = 9.81;
constexpr double radius = 0.01;     // m
constexpr double density = 2500.0;  // kg/m^3
constexpr double kn = 1.0e5;        // N/m: static overlap m g/kn ~ 1e-4 r
constexpr double ks = 1.0e5;        // N/m
constexpr double zeta = 0.5;        // normal/tangential damping ratio
constexpr double dt = 1.0e-5;       // s, ~ sqrt(m/kn)/32

// A sphere resting on the plane z = 0 at its static overlap.
struct Floor
{
    dem::World world;
    dem::PlaneWall* plane = nullptr;
    double mass = 0.0, inertia = 0.0;

    explicit Floor(const dem::ContactModel& m)
    {
        plane = &world.addWall<dem::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), m);
        world.gravity = Vec3(0.0, 0.0, -g);
        world.neighbours().setSkin(0.1*radius);
        world.particles.add(Vec3::Zero(), radius, density);
        mass = world.particles.mass[0];
        inertia = world.particles.inertia[0];
        world.particles.x[0] = Vec3(0.0, 0.0, radius - mass*g/kn);
        world.setTimeStep(dt);
    }

    const dem::WallContact& contact() const
    {
        for (const auto& wc : world.neighbours().wallContacts)
            if (wc.particle == 0 && wc.wall == 0) return wc;
        throw std::runtime_error("no wall contact");
    }
};

dem::ContactModel frictional(double mu)
{
    dem::ContactModel m;
    m.kn = kn;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = ks;
    m.mu = mu;
    m.setDampingRatio(zeta);
    return m;
}

TEST(Rolling, SlidingSphereEndsRollingAtFiveSevenths)
{
    dem::ContactModel m = frictional(0.3);
    m.rolling = dem::RollingType::none;
    m.kr = 0.0;
    Floor s(m);
    const Vec3 v0 = Vec3(0.6, 0.8, 0.0);  // 1 m/s, not along an axis, no spin
    s.world.particles.v[0] = v0;

    // Slip ends at t = 2 v0/(7 mu g) = 0.097 s; the spring transient then dies.
    s.world.run(30000);  // 0.3 s
    const Vec3 v = s.world.particles.v[0];
    const Vec3 w = s.world.particles.omega[0];
    const Vec3 vExpected = 5.0/7.0*v0;
    report("v [m/s]", v.norm(), vExpected.norm());
    report("omega r [m/s]", w.norm()*radius, v.norm());
    // 1%: exact up to the lever arm r - overlap/2 (~ 0.3 overlap/r ~ 3e-5).
    EXPECT_NEAR((v - vExpected).norm(), 0.0, 0.01*vExpected.norm());
    // Rolling without slip: omega r = v, omega along n x v (1%).
    const Vec3 wExpected = Vec3::UnitZ().cross(v)/radius;
    EXPECT_NEAR((w - wExpected).norm(), 0.0, 0.01*wExpected.norm());

    // With Kr = 0 nothing resists rolling: the speed stays (1e-6 relative over 0.2 s).
    s.world.run(20000);
    report("v after 0.2 s more [m/s]", s.world.particles.v[0].norm(), v.norm());
    EXPECT_NEAR(s.world.particles.v[0].norm(), v.norm(), 1.0e-6*v.norm());
}

TEST(Rolling, RollingSpringIsADampedOscillatorAboutTheContactPoint)
{
    // Rolling mode: (I + m r^2) phi'' = -kr phi - etaR phi'. It is chosen 58x slower
    // than the tangential mode sqrt(3.5 ks/m), so the no-slip constraint holds
    // quasi-statically (corrections ~ (100/5800)^2 = 3e-4).
    const double omegaN = 100.0, zetaR = 0.1;  // rad/s
    dem::ContactModel m = frictional(0.5);
    Floor s0(m);  // for the mass only
    const double jContact = s0.inertia + s0.mass*radius*radius;  // 7/5 m r^2
    m.rolling = dem::RollingType::linearSpring;
    m.kr = omegaN*omegaN*jContact;
    m.etaR = 2.0*zetaR*std::sqrt(m.kr*jContact);
    Floor s(m);

    const double w0 = 2.0;  // rad/s; friction needed ~ kr w0/omegaN/(1.4 r) = 0.4 mu m g: no slip
    s.world.particles.v[0] = Vec3(w0*radius, 0.0, 0.0);
    s.world.particles.omega[0] = Vec3(0.0, w0, 0.0);  // rolling without slip along +x

    const double omegaD = omegaN*std::sqrt(1.0 - zetaR*zetaR);
    const double period = 2.0*pi/omegaD;
    // omega(t) = w0 e^{-zeta wn t} (cos wd t - zeta wn/wd sin wd t); first zero at
    const double t1 = std::atan(std::sqrt(1.0 - zetaR*zetaR)/zetaR)/omegaD;
    // and the rolling angle there, phi(t1) = w0/wd e^{-zeta wn t1} sin(wd t1).
    const double phi1 = w0/omegaD*std::exp(-zetaR*omegaN*t1)*std::sin(omegaD*t1);

    double tPrev = 0.0, wPrev = w0, tZero = -1.0, momentAtZero = 0.0;
    bool opposes = true;
    std::vector<double> peakT, peakW;  // positive maxima of omega_y
    double w1 = w0, w2 = w0;           // the last three samples
    const std::uint64_t steps = static_cast<std::uint64_t>(5.0*period/dt);
    for (std::uint64_t k = 0; k < steps; ++k)
    {
        s.world.step();
        // omega is at t - dt/2 (leapfrog)
        const double t = s.world.time() - 0.5*dt;
        const double w = s.world.particles.omega[0].y();
        const Vec3 moment = s.contact().history.rolling - m.etaR*s.world.particles.omega[0];
        if (tZero < 0.0)
        {
            if (w <= 0.0)
            {
                tZero = tPrev + (t - tPrev)*wPrev/(wPrev - w);
                momentAtZero = s.contact().history.rolling.norm();
            }
            // While it still turns forward, the rolling moment brakes it.
            else if (!(moment.dot(s.world.particles.omega[0]) < 0.0)) opposes = false;
        }
        if (w2 < w1 && w1 > w && w1 > 0.0 && k > 2) { peakT.push_back(t - dt); peakW.push_back(w1); }
        w2 = w1; w1 = w;
        tPrev = t; wPrev = w;
    }
    const double wEnd = s.world.particles.omega[0].y();
    const double tEnd = s.world.time() - 0.5*dt;

    EXPECT_TRUE(opposes);
    ASSERT_GT(tZero, 0.0);
    report("first stop t1 [s]", tZero, t1);
    report("rolling moment at t1 [N m]", momentAtZero, m.kr*phi1);
    // 1%: the quasi-static no-slip reduction is accurate to ~3e-4.
    EXPECT_NEAR(tZero, t1, 0.01*t1);
    // 2%: the elastic moment at the stop is kr times the analytic rolling angle.
    EXPECT_NEAR(momentAtZero, m.kr*phi1, 0.02*m.kr*phi1);

    // Successive positive maxima decay by exp(-2 pi zeta/sqrt(1 - zeta^2)) per period (2%).
    ASSERT_GE(peakW.size(), 3u);
    const double ratio = peakW[2]/peakW[1];
    const double ratioExpected = std::exp(-2.0*pi*zetaR/std::sqrt(1.0 - zetaR*zetaR));
    report("peak ratio per period", ratio, ratioExpected);
    EXPECT_NEAR(ratio, ratioExpected, 0.02*ratioExpected);
    report("peak spacing [s]", peakT[2] - peakT[1], period);
    EXPECT_NEAR(peakT[2] - peakT[1], period, 0.01*period);

    // After 5 periods |omega| is within the envelope w0 e^{-zeta wn t}/sqrt(1 - zeta^2)
    // (+2%), i.e. below 5% of w0.
    const double envelope = w0*std::exp(-zetaR*omegaN*tEnd)/std::sqrt(1.0 - zetaR*zetaR);
    report("|omega| end / w0", std::abs(wEnd)/w0, envelope/w0);
    EXPECT_LT(std::abs(wEnd), 1.02*envelope);
    EXPECT_LT(std::abs(wEnd), 0.05*w0);
}

TEST(Rolling, RollingLimitDeceleratesAtFiveSeventhsMuRG)
{
    const double muR = 0.05;
    dem::ContactModel m = frictional(0.5);  // mu > 5/7 mu_r: friction can supply m a
    m.rolling = dem::RollingType::linearSpring;
    m.kr = 0.015;   // N m/rad: saturates within ~1e-4 s
    m.etaR = 3e-6;  // N m s
    m.rollingLimit = muR;
    Floor s(m);
    const double v0 = 0.5;  // m/s, stops after v0/(5/7 mu_r g) = 1.43 s
    const Vec3 dir = Vec3(0.8, -0.6, 0.0);
    s.world.particles.v[0] = v0*dir;
    s.world.particles.omega[0] = Vec3::UnitZ().cross(dir)*(v0/radius);

    s.world.run(5000);  // 0.05 s: the rolling spring saturates, the transient dies
    std::vector<double> t, x;
    double wallForceAlong = 0.0;
    int samples = 0;
    for (int k = 0; k < 100000; ++k)  // 1 s of rolling
    {
        s.world.step();
        if (k % 100 == 0)
        {
            t.push_back(s.world.time());
            x.push_back(s.world.particles.x[0].dot(dir));
            wallForceAlong += s.plane->force.dot(dir);
            ++samples;
        }
    }
    const double a = fitQuadraticAcceleration(t, x);
    const double aExpected = -5.0/7.0*muR*g;
    report("a [m/s^2]", a, aExpected);
    // 2%: the moment is exactly at its limit mu_r r Fn; lever-arm effects ~1e-4.
    EXPECT_NEAR(a, aExpected, 0.02*std::abs(aExpected));

    // The friction force adjusts: the particle pushes the wall forward with
    // -F = 5/7 mu_r m g (2%).
    const double fExpected = 5.0/7.0*muR*s.mass*g;
    report("friction on wall [N]", wallForceAlong/samples, fExpected);
    EXPECT_NEAR(wallForceAlong/samples, fExpected, 0.02*fExpected);

    // Still rolling without slip (1e-3 of v).
    const Vec3 v = s.world.particles.v[0];
    const Vec3 w = s.world.particles.omega[0];
    EXPECT_NEAR((w*radius - Vec3::UnitZ().cross(v)).norm(), 0.0, 1.0e-3*v.norm());
    EXPECT_GT(v.norm(), 0.1);  // and not yet stopped
}
}
