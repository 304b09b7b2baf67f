// Normal impact of the linear spring-dashpot contact (eqs 14-16, 35): the
// restitution coefficient and the contact duration of a head-on collision of
// two spheres and of a sphere with a plane wall, against the analytic solution
// of the damped oscillator. No gravity; the half-step velocities before and
// after the contact are exact free-flight velocities.
#include "dem/World.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace dem;

namespace
{
constexpr double radius = 1e-3;     // m
constexpr double density = 2600.0;  // kg/m^3
constexpr double kn = 1e3;          // N/m
constexpr double v0 = 0.1;          // m/s, approach speed

double sphereMass(double r) { return density*4.0/3.0*demTest::pi*r*r*r; }

ContactModel normalModel(double zeta)
{
    ContactModel m;
    m.normal = NormalType::linear;
    m.kn = kn;
    m.setDampingRatio(zeta);
    return m;
}

// Runs a collision step by step. `overlap` and `approach` give the overlap at
// the full step and the relative normal approach velocity (half step). The
// duration is the time with overlap > 0, its ends found by linear
// interpolation of the overlap between steps; the restitution is the ratio of
// the separation speed after the contact to the approach speed before it.
demTest::Impact runImpact(World& w, const std::function<double()>& overlap,
                          const std::function<double()>& approach, int maxSteps)
{
    const double dt = w.timeStep();
    const double approachBefore = approach();
    double prev = overlap(), tOn = -1.0, tOff = -1.0;
    for (int k = 0; k < maxSteps && tOff < 0.0; ++k)
    {
        w.step();
        const double d = overlap();
        if (prev <= 0.0 && d > 0.0 && tOn < 0.0) tOn = w.time() - dt + dt*(-prev)/(d - prev);
        if (prev > 0.0 && d <= 0.0 && tOn >= 0.0) tOff = w.time() - dt + dt*prev/(prev - d);
        prev = d;
    }
    EXPECT_GE(tOn, 0.0) << "no contact happened";
    EXPECT_GE(tOff, 0.0) << "contact did not end";
    w.step();  // one more free step: the velocity is now the final one
    return {-approach()/approachBefore, tOff - tOn};
}

// Two spheres of radii r1, r2 approaching head-on along x.
demTest::Impact pairImpact(const ContactModel& model, double r1, double r2, int stepsPerContact)
{
    World w;
    w.particleContact = model;
    const double m1 = sphereMass(r1), m2 = sphereMass(r2);
    const double mEff = m1*m2/(m1 + m2);
    const double dt = demTest::pi*std::sqrt(mEff/kn)/stepsPerContact;
    const double gap = 3.3*v0*dt;  // a few steps of free flight, not step-aligned
    // centre-of-mass frame: total momentum zero
    w.particles.add(Vec3(0.0, 0.0, 0.0), r1, density, Vec3(v0*m2/(m1 + m2), 0.0, 0.0));
    w.particles.add(Vec3(r1 + r2 + gap, 0.0, 0.0), r2, density, Vec3(-v0*m1/(m1 + m2), 0.0, 0.0));
    w.setTimeStep(dt);
    Particles& p = w.particles;
    auto overlap = [&] { return p.radius[0] + p.radius[1] - (p.x[1] - p.x[0]).norm(); };
    auto approach = [&] { return -(p.v[1] - p.v[0]).dot((p.x[1] - p.x[0]).normalized()); };
    return runImpact(w, overlap, approach, 20*stepsPerContact);
}

// A sphere falling (without gravity) onto the plane z = 0.
demTest::Impact wallImpact(const ContactModel& model, int stepsPerContact)
{
    World w;
    w.particleContact = model;
    w.addWall<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), model);
    const double dt = demTest::pi*std::sqrt(sphereMass(radius)/kn)/stepsPerContact;
    const double gap = 3.3*v0*dt;  // a few steps of free flight, not step-aligned
    w.particles.add(Vec3(0.0, 0.0, radius + gap), radius, density, Vec3(0.0, 0.0, -v0));
    w.setTimeStep(dt);
    Particles& p = w.particles;
    auto overlap = [&] { return p.radius[0] - p.x[0].z(); };
    auto approach = [&] { return -p.v[0].z(); };
    return runImpact(w, overlap, approach, 20*stepsPerContact);
}

constexpr int stepsPerContact = 200;  // dt = T/200
}

// Small damping: the textbook e = exp(-pi zeta/sqrt(1-zeta^2)) and t = pi/omega_d.
// They assume a tensile dashpot force at the end of the contact; the model has
// none (fn >= 0), which raises e by O(zeta^2) (0.5 % at zeta = 0.05): 1 % on e.
// The contact time is shortened by the same effect and by the leapfrog's
// O((omega dt)^2) error: 2 %.
TEST(NormalImpact, pairMatchesTextbookForSmallDamping)
{
    const double mEff = 0.5*sphereMass(radius);
    for (double zeta : {0.01, 0.03, 0.05})
    {
        const auto measured = pairImpact(normalModel(zeta), radius, radius, stepsPerContact);
        const auto exact = demTest::impactWithTension(zeta, std::sqrt(kn/mEff));
        EXPECT_NEAR(measured.restitution/exact.restitution, 1.0, 0.01) << "zeta = " << zeta;
        EXPECT_NEAR(measured.duration/exact.duration, 1.0, 0.02) << "zeta = " << zeta;
    }
}

TEST(NormalImpact, wallMatchesTextbookForSmallDamping)
{
    const double mEff = sphereMass(radius);  // the wall is infinitely heavy
    for (double zeta : {0.01, 0.03, 0.05})
    {
        const auto measured = wallImpact(normalModel(zeta), stepsPerContact);
        const auto exact = demTest::impactWithTension(zeta, std::sqrt(kn/mEff));
        EXPECT_NEAR(measured.restitution/exact.restitution, 1.0, 0.01) << "zeta = " << zeta;
        EXPECT_NEAR(measured.duration/exact.duration, 1.0, 0.02) << "zeta = " << zeta;
    }
}

// Undamped: e = 1 and t = pi sqrt(mEff/kn) for the pair and the wall. The
// leapfrog is symplectic: no energy drift, only an O((omega dt)^2) phase
// error. Measured at T/200: 1e-7 on e, 1e-5 on t; tolerances 1e-5 and 1e-4.
TEST(NormalImpact, undampedIsElastic)
{
    const auto pair = pairImpact(normalModel(0.0), radius, radius, stepsPerContact);
    EXPECT_NEAR(pair.restitution, 1.0, 1e-5);
    EXPECT_NEAR(pair.duration/(demTest::pi*std::sqrt(0.5*sphereMass(radius)/kn)), 1.0, 1e-4);
    const auto wall = wallImpact(normalModel(0.0), stepsPerContact);
    EXPECT_NEAR(wall.restitution, 1.0, 1e-5);
    EXPECT_NEAR(wall.duration/(demTest::pi*std::sqrt(sphereMass(radius)/kn)), 1.0, 1e-4);
}

// Any damping against the exact solution of the no-tension model: the force
// vanishes at k d + eta d' = 0, then free flight (testHelpers.hpp). This holds
// for large zeta too. The dashpot uses the half-step velocity, an O(zeta omega
// dt) lag: the error halves with dt (measured at T/400: e within 9e-4, time
// within 2.2e-3 up to zeta = 0.7). Tolerance 5e-3 at T/400.
TEST(NormalImpact, matchesNoTensionSolutionForAnyDamping)
{
    const double m = sphereMass(radius);
    const int fine = 2*stepsPerContact;
    for (double zeta : {0.0, 0.05, 0.1, 0.3, 0.5, 0.7})
    {
        const auto pair = pairImpact(normalModel(zeta), radius, radius, fine);
        const auto pairExact = demTest::impactNoTension(zeta, std::sqrt(kn/(0.5*m)));
        EXPECT_NEAR(pair.restitution/pairExact.restitution, 1.0, 5e-3) << "zeta = " << zeta;
        EXPECT_NEAR(pair.duration/pairExact.duration, 1.0, 5e-3) << "zeta = " << zeta;

        const auto wall = wallImpact(normalModel(zeta), fine);
        const auto wallExact = demTest::impactNoTension(zeta, std::sqrt(kn/m));
        EXPECT_NEAR(wall.restitution/wallExact.restitution, 1.0, 5e-3) << "zeta = " << zeta;
        EXPECT_NEAR(wall.duration/wallExact.duration, 1.0, 5e-3) << "zeta = " << zeta;
    }
}

// The no-tension clamp: at zeta = 0.3 the measured e lies clearly above the
// textbook value (which needs a pulling dashpot at the end of the contact):
// the exact no-tension value is 0.4510 vs 0.3723, i.e. 21 % higher; we require
// more than 10 % so that discretisation (< 0.1 %) cannot decide the outcome.
// The contact (overlap > 0) also ends earlier: 1.4 % before pi/omega_d; we
// require 1 % (discretisation error 0.2 %).
TEST(NormalImpact, noTensionRaisesRestitution)
{
    const double zeta = 0.3, m = sphereMass(radius);
    const auto textbook = demTest::impactWithTension(zeta, std::sqrt(kn/m));
    const auto pair = pairImpact(normalModel(zeta), radius, radius, stepsPerContact);
    const auto wall = wallImpact(normalModel(zeta), stepsPerContact);
    EXPECT_GT(pair.restitution, 1.10*textbook.restitution);
    EXPECT_GT(wall.restitution, 1.10*textbook.restitution);
    EXPECT_LT(wall.duration, 0.99*textbook.duration);
}

// Unequal spheres: the effective mass m1 m2/(m1 + m2) sets both the damping
// (eta = 2 zeta sqrt(mEff kn)) and the period. Same tolerances as above.
TEST(NormalImpact, unequalSpheresUseEffectiveMass)
{
    const double r2 = 1.5*radius, zeta = 0.05;
    const double m1 = sphereMass(radius), m2 = sphereMass(r2), mEff = m1*m2/(m1 + m2);
    const auto measured = pairImpact(normalModel(zeta), radius, r2, stepsPerContact);
    const auto exact = demTest::impactNoTension(zeta, std::sqrt(kn/mEff));
    EXPECT_NEAR(measured.restitution/exact.restitution, 1.0, 5e-3);
    EXPECT_NEAR(measured.duration/exact.duration, 1.0, 5e-3);
}

// The three damping options are one dashpot eta(mEff): a literal eta
// (coefficients) = 2 zeta sqrt(mEff kn), or eta = gamma mEff with gamma =
// 2 zeta sqrt(kn/mEff) (massProportional), must reproduce the dampingRatio
// collision. Same arithmetic up to the rounding of eta: equal to 1e-12.
TEST(NormalImpact, dampingOptionsAgreeAtTheWall)
{
    const double zeta = 0.05, m = sphereMass(radius);  // wall contact: mEff = m
    const auto reference = wallImpact(normalModel(zeta), stepsPerContact);

    ContactModel literal = normalModel(0.0);
    literal.setDampingCoefficients(2.0*zeta*std::sqrt(m*kn), 0.0);
    const auto byCoefficients = wallImpact(literal, stepsPerContact);
    EXPECT_NEAR(byCoefficients.restitution, reference.restitution, 1e-12);
    EXPECT_NEAR(byCoefficients.duration/reference.duration, 1.0, 1e-12);

    ContactModel proportional = normalModel(0.0);
    proportional.setMassProportionalDamping(2.0*zeta*std::sqrt(kn/m), 0.0);
    const auto byMass = wallImpact(proportional, stepsPerContact);
    EXPECT_NEAR(byMass.restitution, reference.restitution, 1e-12);
    EXPECT_NEAR(byMass.duration/reference.duration, 1.0, 1e-12);

    // and all of them give the physical value (1 %, see above)
    EXPECT_NEAR(reference.restitution/demTest::impactWithTension(zeta, 1.0).restitution, 1.0, 0.01);
}

// The same for a pair, where mEff = m/2: a literal eta computed with the full
// mass m instead would give zeta*sqrt(2) and a visibly lower e.
TEST(NormalImpact, dampingOptionsAgreeForAPair)
{
    const double zeta = 0.05, mEff = 0.5*sphereMass(radius);
    const auto reference = pairImpact(normalModel(zeta), radius, radius, stepsPerContact);

    ContactModel literal = normalModel(0.0);
    literal.setDampingCoefficients(2.0*zeta*std::sqrt(mEff*kn), 0.0);
    EXPECT_NEAR(pairImpact(literal, radius, radius, stepsPerContact).restitution, reference.restitution, 1e-12);

    ContactModel proportional = normalModel(0.0);
    proportional.setMassProportionalDamping(2.0*zeta*std::sqrt(kn/mEff), 0.0);
    EXPECT_NEAR(pairImpact(proportional, radius, radius, stepsPerContact).restitution, reference.restitution, 1e-12);
}
