// The cycle analysis of cyclic triaxial tests (CycleAnalysis.hpp) on
// synthetic histories with known answers:
//   viscoelastic  q = E eps + eta deps/dt, eps = eps0 sin(w t): each cycle's
//                 damping ratio D = W_D/(4 pi W_S) is (eta w/2E)/sqrt(1 +
//                 (eta w/E)^2) (secant triangle on the peaks), i.e. eta w/(2E)
//                 to 0.5 % at eta w/E = 0.1 (checked to 1 %), and the exact
//                 expression to 1e-4 at eta w/E = 0.1 and 0.6; the loop area
//                 pi eta w eps0^2; G = q_SA/(3 eps_SA) = sqrt(E^2 + eta^2 w^2)/3
//   counter       7.4 periods sampled at an irregular step: 7 finished cycles,
//                 each exactly one period long, the 8th in progress
//   drift         eps = a sin(w t) + b t: each cycle's double amplitude is the
//                 analytic max - min over the period (to 1e-6)
//   ru            u ramps linearly: u max and r_u = u/sigma'3,0 per cycle
//   restart       saved mid-cycle and restored into a new analysis, the rest
//                 of the history gives identical cycles (bit for bit)
//   bad input     zero/negative period or sigma'3,0, samples out of order
#include "laboratory/CycleAnalysis.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>

namespace
{
constexpr double pi = 3.14159265358979323846;

// Samples of f(t) from t0 to t1 at the step dt (the last at t1)
void feed(lab::CycleAnalysis& a, double t0, double t1, double dt,
          const std::function<lab::CycleSample(double)>& f)
{
    const long n = long(std::ceil((t1 - t0)/dt));
    for (long k = 0; k <= n; ++k) a.add(f(std::min(t0 + double(k)*dt, t1)));
}

void viscoelastic(double etaOmegaOverE, double dampingTolerance)
{
    const double E = 30e6, eps0 = 1e-3, T = 0.1, w = 2*pi/T, eta = etaOmegaOverE*E/w;
    lab::CycleAnalysis a(0.0, T, 20e3);
    feed(a, 0.0, 5*T, T/1237.3, [&](double t) {
        lab::CycleSample s;
        s.time = t;
        s.axialStrain = eps0*std::sin(w*t);
        s.q = E*s.axialStrain + eta*eps0*w*std::cos(w*t);
        return s;
    });
    ASSERT_EQ(a.cycles().size(), 5u);
    const double x = etaOmegaOverE;
    const double exact = 0.5*x/std::sqrt(1 + x*x), approx = 0.5*x;
    for (const auto& c : a.cycles())
    {
        std::printf("  eta w/E %.2f cycle %zu: D %.6f  exact %.6f  eta w/(2E) %.6f  G %.6g (expected %.6g)"
                    "  W_D %.6g (expected %.6g)\n", x, c.index, c.dampingRatio(), exact, approx,
                    c.shearModulus(), E*std::sqrt(1 + x*x)/3, c.loopArea, pi*eta*w*eps0*eps0);
        EXPECT_NEAR(c.dampingRatio(), exact, 1e-4*exact);
        EXPECT_NEAR(c.loopArea, pi*eta*w*eps0*eps0, 1e-4*pi*eta*w*eps0*eps0);
        EXPECT_NEAR(c.shearModulus(), E*std::sqrt(1 + x*x)/3, 1e-4*E);
        EXPECT_NEAR(c.doubleAmplitudeStrain(), 2*eps0, 1e-5*eps0);
        if (dampingTolerance > 0) { EXPECT_NEAR(c.dampingRatio(), approx, dampingTolerance*approx); }
    }
}
}

TEST(CycleAnalysis, ViscoelasticDampingRatio)
{
    viscoelastic(0.1, 0.01);   // D = eta w/(2E) to 1 %
    viscoelastic(0.6, 0.0);    // heavy damping: the exact expression only
}

TEST(CycleAnalysis, CountsPeriods)
{
    const double t0 = 1.25, T = 0.2;
    lab::CycleAnalysis a(t0, T, 10e3);
    feed(a, t0, t0 + 7.4*T, T/97.77, [&](double t) {
        lab::CycleSample s;
        s.time = t;
        s.q = 5e3*std::sin(2*pi*(t - t0)/T);
        s.axialStrain = 1e-3*std::sin(2*pi*(t - t0)/T);
        s.porePressure = 1e3*(t - t0);   // a ramp
        s.pEff = 10e3 - s.porePressure;
        return s;
    });
    ASSERT_EQ(a.cycles().size(), 7u);
    EXPECT_EQ(a.current().index, 8u);
    EXPECT_FALSE(a.current().complete);
    EXPECT_NEAR(a.cyclesAt(t0 + 7.4*T), 7.4, 1e-12);
    for (std::size_t k = 0; k < 7; ++k)
    {
        const lab::CycleRecord& c = a.cycles()[k];
        EXPECT_EQ(c.index, k + 1);
        EXPECT_TRUE(c.complete);
        EXPECT_NEAR(c.startTime, t0 + double(k)*T, 1e-12);
        EXPECT_NEAR(c.endTime, t0 + double(k + 1)*T, 1e-12);
        // the ramp's largest value is at the end of the cycle (interpolated there)
        EXPECT_NEAR(c.uMax, 1e3*double(k + 1)*T, 1e-9);
        EXPECT_NEAR(c.ruMax, c.uMax/10e3, 1e-15);
        EXPECT_NEAR(c.pEffMin, 10e3 - c.uMax, 1e-9);
        // peaks within the sampling error of a sine at 98 samples per period
        EXPECT_NEAR(c.qMax, 5e3, 5e3*1e-3);
        EXPECT_NEAR(c.qMin, -5e3, 5e3*1e-3);
    }
    std::printf("  7.4 periods: %zu finished cycles, current %zu (%.3f cycles)\n", a.cycles().size(),
                a.current().index, a.cyclesAt(t0 + 7.4*T));
}

TEST(CycleAnalysis, DoubleAmplitudeOnDriftingSine)
{
    const double a0 = 2e-3, b = 4e-3, T = 0.5, w = 2*pi/T;  // drift b T = 2e-3 per cycle
    lab::CycleAnalysis a(0.0, T, 20e3);
    feed(a, 0.0, 4*T, T/20000, [&](double t) {
        lab::CycleSample s;
        s.time = t;
        s.axialStrain = a0*std::sin(w*t) + b*t;
        s.q = std::sin(w*t);
        return s;
    });
    ASSERT_EQ(a.cycles().size(), 4u);
    // Within each period the extremes are where a w cos(w t) = -b
    const double c = -b/(a0*w), t1 = std::acos(c)/w, t2 = (2*pi - std::acos(c))/w;
    const double da = (a0*std::sin(w*t1) + b*t1) - (a0*std::sin(w*t2) + b*t2);
    for (const auto& cy : a.cycles())
    {
        std::printf("  cycle %zu: DA %.9f  expected %.9f (2 a = %.4g: the drift counts)\n", cy.index,
                    cy.doubleAmplitudeStrain(), da, 2*a0);
        EXPECT_NEAR(cy.doubleAmplitudeStrain(), da, 1e-6*da);
        EXPECT_NEAR(cy.strainMax - b*cy.startTime, a0*std::sin(w*t1) + b*t1, 1e-9);
    }
}

TEST(CycleAnalysis, RestartContinuesIdentically)
{
    const double T = 0.1;
    auto f = [&](double t) {
        lab::CycleSample s;
        s.time = t;
        s.axialStrain = 1e-3*std::sin(2*pi*t/T) + 1e-3*t;
        s.q = 3e3*std::sin(2*pi*t/T + 0.3);
        s.porePressure = 100*t*t;
        s.pEff = 2e4 - s.porePressure;
        return s;
    };
    lab::CycleAnalysis whole(0.0, T, 20e3), first(0.0, T, 20e3);
    const double dt = T/333.3;
    for (int k = 0; k <= 1500; ++k) whole.add(f(k*dt));
    for (int k = 0; k <= 700; ++k) first.add(f(k*dt));
    lab::RestartState s;
    first.save(s, "cycles.");
    lab::CycleAnalysis second(0.0, T, 20e3);
    second.restore(s, "cycles.");
    for (int k = 701; k <= 1500; ++k) second.add(f(k*dt));
    ASSERT_EQ(second.cycles().size(), whole.cycles().size());
    for (std::size_t k = 0; k < whole.cycles().size(); ++k)
    {
        const auto &x = whole.cycles()[k], &y = second.cycles()[k];
        EXPECT_EQ(x.loopArea, y.loopArea);
        EXPECT_EQ(x.qMax, y.qMax);
        EXPECT_EQ(x.strainMin, y.strainMin);
        EXPECT_EQ(x.ruMax, y.ruMax);
        EXPECT_EQ(x.endTime, y.endTime);
    }
    EXPECT_EQ(whole.current().loopArea, second.current().loopArea);
    EXPECT_EQ(whole.current().index, second.current().index);
}

TEST(CycleAnalysis, BadInput)
{
    EXPECT_THROW(lab::CycleAnalysis(0.0, 0.0, 1e4), dem::Error);
    EXPECT_THROW(lab::CycleAnalysis(0.0, -1.0, 1e4), dem::Error);
    EXPECT_THROW(lab::CycleAnalysis(0.0, 1.0, 0.0), dem::Error);
    lab::CycleAnalysis a(0.0, 1.0, 1e4);
    lab::CycleSample s;
    s.time = 0.5;
    a.add(s);
    s.time = 0.4;
    EXPECT_THROW(a.add(s), dem::Error);
}

// The outcome classes (classifyCycles, the rule in CycleAnalysis.hpp)
TEST(CycleAnalysis, OutcomeClasses)
{
    auto cycle = [](double da, double ru) {
        lab::CycleRecord c;
        c.strainMax = 0.5*da;
        c.strainMin = -0.5*da;
        c.ruMax = ru;
        return c;
    };
    using lab::CyclicBehaviour;
    using lab::CyclicStop;
    const std::vector<lab::CycleRecord> gradual{cycle(0.001, 0.5), cycle(0.004, 0.8), cycle(0.006, 0.96)};
    const std::vector<lab::CycleRecord> sudden{cycle(0.001, 0.5), cycle(0.0012, 0.6), cycle(0.02, 0.96)};
    const std::vector<lab::CycleRecord> drained{cycle(0.01, 0.0), cycle(0.03, 0.0), cycle(0.06, 0.0)};
    EXPECT_EQ(lab::classifyCycles(gradual, CyclicStop::maxCycles, false), CyclicBehaviour::noLiquefaction);
    EXPECT_EQ(lab::classifyCycles(gradual, CyclicStop::porePressureRatio, false), CyclicBehaviour::cyclicMobility);
    // a collapse of q without a run-away strain is still mobility
    EXPECT_EQ(lab::classifyCycles(gradual, CyclicStop::porePressureRatio, true), CyclicBehaviour::cyclicMobility);
    EXPECT_EQ(lab::classifyCycles(sudden, CyclicStop::porePressureRatio, true), CyclicBehaviour::flowLiquefaction);
    EXPECT_EQ(lab::classifyCycles(sudden, CyclicStop::doubleAmplitudeStrain, true), CyclicBehaviour::flowLiquefaction);
    EXPECT_EQ(lab::classifyCycles(sudden, CyclicStop::porePressureRatio, false), CyclicBehaviour::cyclicMobility);
    // the strain criterion without pore pressure (drained) is no liquefaction
    EXPECT_EQ(lab::classifyCycles(drained, CyclicStop::doubleAmplitudeStrain, true), CyclicBehaviour::noLiquefaction);
    // liquefied in the first cycle: the run-away is trivially met
    EXPECT_EQ(lab::classifyCycles({cycle(0.002, 0.95)}, CyclicStop::porePressureRatio, true),
              CyclicBehaviour::flowLiquefaction);
    EXPECT_EQ(lab::classifyCycles({}, CyclicStop::porePressureRatio, true), CyclicBehaviour::noLiquefaction);
}
