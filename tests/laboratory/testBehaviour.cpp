// Behaviour classes (TriaxialTest.hpp) on synthetic histories shaped like the
// paper's figures, and run-time selection of the coupling model.
//
//   undrained, from u(eps_a) and p' (p'_0 = 20 kPa, sigma3 = 20 kPa):
//     loose   u = 18.5 kPa (1 - exp(-eps/0.4 %)), p' = sigma3 - u + q/3
//             (test 2, Fig 5: steady state at 1.5 %, p'_final < 25 % p'_0),
//             also with +-5 % oscillations on the plateau
//     medium  u peaks at 17.4 kPa at 4.3 % then falls to 8 kPa at 10 %
//             (test 4, Fig 8: phase transformation)
//     dense   u > 0 only up to 0.5 % (peak 1 kPa at 0.25 %), then falls to
//             -28.5 kPa (test 8, Fig 7)
//     a monotonic rise of u that leaves p' above 25 % of p'_0 is not loose
//     (no quasi-liquefaction): medium; u positive up to 5 % and negative at
//     the end is dense if t rises monotonically meanwhile (the paper's test
//     5), also with a 26 % dip, and medium if t falls below half its peak
//   drained, from eps_v (compression positive): monotonic contraction ->
//     loose, small contraction then dilation below zero -> dense, contraction
//     then partial dilation -> medium; classify() on a history with u = 0
//     everywhere gives the drained class
//   couplings: names, types, and the error for an unknown name lists them
#include "laboratory/TriaxialTest.hpp"
#include "laboratory/MeasurementSphereCoupling.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double sigma3 = 20.0e3;

using Curve = std::function<double(double)>;

// An undrained history (constant volume): sigma3' = sigma3 - u, q(eps).
std::vector<lab::TriaxialState> undrained(const Curve& u, const Curve& q, double maxStrain = 0.10, int n = 200)
{
    std::vector<lab::TriaxialState> h;
    for (int k = 0; k <= n; ++k)
    {
        lab::TriaxialState s;
        s.axialStrain = maxStrain*k/n;
        s.porePressure = u(s.axialStrain);
        s.sigma3 = sigma3;
        s.sigma3Eff = sigma3 - s.porePressure;
        s.q = q(s.axialStrain);
        s.sigma1Eff = s.sigma3Eff + s.q;
        s.sigma1 = s.sigma1Eff + s.porePressure;
        s.pEff = (s.sigma1Eff + 2.0*s.sigma3Eff)/3.0;
        s.sEff = 0.5*(s.sigma1Eff + s.sigma3Eff);
        s.t = 0.5*s.q;
        h.push_back(s);
    }
    return h;
}

std::vector<lab::TriaxialState> drained(const Curve& epsV, double maxStrain = 0.05, int n = 200)
{
    std::vector<lab::TriaxialState> h;
    for (int k = 0; k <= n; ++k)
    {
        lab::TriaxialState s;
        s.axialStrain = maxStrain*k/n;
        s.volumetricStrain = epsV(s.axialStrain);
        s.sigma3 = s.sigma3Eff = sigma3;
        s.q = 40.0e3*(1.0 - std::exp(-s.axialStrain/0.005));
        s.sigma1 = s.sigma1Eff = sigma3 + s.q;
        s.pEff = sigma3 + s.q/3.0;
        h.push_back(s);
    }
    return h;
}

const Curve looseU = [](double e) { return 18.5e3*(1.0 - std::exp(-e/0.004)); };
const Curve looseQ = [](double e) { return 3.0e3*std::exp(-e/0.01) + 1.5e3*(1.0 - std::exp(-e/0.002)) - 3.0e3; };
const Curve mediumU = [](double e) {
    return e <= 0.043 ? 17.4e3*std::sin(0.5*pi*e/0.043) : 17.4e3 - 9.4e3*(e - 0.043)/0.057;
};
const Curve mediumQ = [](double e) { return e <= 0.038 ? 3.0e3 + 5.0e3*std::exp(-e/0.005) : 3.0e3 + 2.0e5*(e - 0.038); };
const Curve denseU = [](double e) { return e <= 0.005 ? 1.0e3*std::sin(pi*e/0.005) : -3.0e5*(e - 0.005); };
const Curve denseQ = [](double e) { return 1.0e6*e; };

TEST(Behaviour, Names)
{
    EXPECT_STREQ(lab::nameOf(lab::Behaviour::loose), "loose");
    EXPECT_STREQ(lab::nameOf(lab::Behaviour::medium), "medium");
    EXPECT_STREQ(lab::nameOf(lab::Behaviour::dense), "dense");
}

TEST(Behaviour, UndrainedClasses)
{
    const auto loose = undrained(looseU, looseQ);
    std::printf("  loose: u_final %.0f Pa, p'_final/p'_0 %.3f\n", loose.back().porePressure,
                loose.back().pEff/loose.front().pEff);
    EXPECT_EQ(lab::classify(loose), lab::Behaviour::loose);

    // Noisy plateau: +-5 % of u_max, the last sample at the bottom of a wiggle.
    const auto noisy = undrained([](double e) { return looseU(e)*(1.0 - 0.05*std::cos(2.0*pi*e/0.004)); }, looseQ);
    EXPECT_EQ(lab::classify(noisy), lab::Behaviour::loose);

    const auto medium = undrained(mediumU, mediumQ);
    EXPECT_EQ(lab::classify(medium), lab::Behaviour::medium);

    const auto dense = undrained(denseU, denseQ);
    EXPECT_EQ(lab::classify(dense), lab::Behaviour::dense);

    // The same dense shape over only 2 % of strain: still dense.
    EXPECT_EQ(lab::classify(undrained(denseU, denseQ, 0.02)), lab::Behaviour::dense);
}

TEST(Behaviour, UndrainedBorderCases)
{
    // Monotonic rise, but p' keeps half its initial value: no quasi-liquefaction.
    const auto halfway = undrained([](double e) { return 10.0e3*(1.0 - std::exp(-e/0.004)); }, looseQ);
    EXPECT_GT(halfway.back().pEff, 0.25*halfway.front().pEff);
    EXPECT_EQ(lab::classify(halfway), lab::Behaviour::medium);

    // Positive up to 5 % and negative at the end. The paper's discriminator
    // is t (test 5: dense because "the effective deviator stress
    // monotonically increased"): with t rising monotonically, dense ...
    const Curve lateU = [](double e) { return 10.0e3*std::sin(pi*e/0.05); };
    const auto late = undrained(lateU, denseQ);
    EXPECT_LT(late.back().porePressure, 0.0);
    EXPECT_EQ(lab::classify(late), lab::Behaviour::dense);
    // (u > 400 Pa = 2 % p'_0 up to 5 % - asin(0.04) 5 %/pi = 4.94 %)
    EXPECT_NEAR(lab::undrainedFeatures(late).positiveUntil, 0.0494, 0.0006);
    EXPECT_EQ(lab::undrainedFeatures(late).softening, 0.0);
    // ... with t falling from 5 kPa to 0.5 kPa meanwhile (phase
    // transformation), medium ...
    const auto softening = undrained(lateU, [](double e) {
        return e <= 0.005 ? 2.0e6*e : e <= 0.03 ? 10.0e3 - 3.6e5*(e - 0.005) : 1.0e3 + 1.0e6*(e - 0.03);
    });
    EXPECT_NEAR(lab::undrainedFeatures(softening).softening, 0.9, 0.05);   // rounded valley
    EXPECT_EQ(lab::classify(softening), lab::Behaviour::medium);
    // ... and with a dip of 26 % (below half), dense. (Averaging over
    // 0.25 % strain rounds the peak and the valley: less than 3.5/13.5.)
    const auto dip = undrained(lateU, [](double e) {
        return e <= 0.005 ? 2.7e6*e : e <= 0.01 ? 13.5e3 - 0.7e6*(e - 0.005) : 10.0e3 + 1.0e6*(e - 0.01);
    });
    const double dipSoftening = lab::undrainedFeatures(dip).softening;
    EXPECT_GT(dipSoftening, 0.1);
    EXPECT_LT(dipSoftening, 3.5/13.5);
    EXPECT_EQ(lab::classify(dip), lab::Behaviour::dense);
    // One sample of t down by 1 kPa (83 %) at 0.12 % strain, states every
    // 0.01 % as in the cases: stick-slip noise, not softening.
    const auto spike = undrained(lateU, [](double e) { return std::abs(e - 0.0012) < 5e-6 ? 0.4e3 : 2.0e6*e; },
                                 0.10, 1000);
    EXPECT_LT(lab::undrainedFeatures(spike).softening, 0.05);
    EXPECT_EQ(lab::classify(spike), lab::Behaviour::dense);

    // A peak in the last 20 % of the strain range counts as rising to the end.
    const auto latePeak = undrained([](double e) { return 19.0e3*std::sin(0.5*pi*e/0.085); }, looseQ);
    EXPECT_EQ(lab::classify(latePeak), lab::Behaviour::loose);

    // Noise below 2 % of p'_0 does not stop a dense class.
    const auto wobbly = undrained([](double e) { return denseU(e) + (e < 0.02 ? 300.0*std::sin(e/0.001) : 0.0); },
                                  denseQ);
    EXPECT_EQ(lab::classify(wobbly), lab::Behaviour::dense);
}

TEST(Behaviour, DrainedUsesVolumetricStrain)
{
    const auto loose = drained([](double e) { return 0.02*(1.0 - std::exp(-e/0.01)); });
    const auto dense = drained([](double e) { return e <= 0.002 ? 3.0e-4*std::sin(pi*e/0.002) : -(e - 0.002); });
    const auto medium = drained([](double e) { return e <= 0.03 ? 0.015*std::sin(0.5*pi*e/0.03) : 0.015 - 0.5*(e - 0.03); });
    EXPECT_EQ(lab::classifyDrained(loose), lab::Behaviour::loose);
    EXPECT_EQ(lab::classifyDrained(dense), lab::Behaviour::dense);
    EXPECT_EQ(lab::classifyDrained(medium), lab::Behaviour::medium);
    // u = 0 everywhere: classify() applies the drained rule.
    EXPECT_EQ(lab::classify(loose), lab::Behaviour::loose);
    EXPECT_EQ(lab::classify(dense), lab::Behaviour::dense);
    EXPECT_EQ(lab::classify(medium), lab::Behaviour::medium);
    // Strains measured from the first state of the history.
    auto shifted = dense;
    for (auto& s : shifted)
    {
        s.axialStrain += 0.01;
        s.volumetricStrain += 0.003;
    }
    EXPECT_EQ(lab::classifyDrained(shifted), lab::Behaviour::dense);
}

TEST(Behaviour, BadHistoriesThrow)
{
    const auto h = undrained(looseU, looseQ);
    EXPECT_THROW(lab::classify({h[0], h[1]}), dem::Error);
    EXPECT_THROW(lab::classifyDrained({}), dem::Error);
    auto backwards = h;
    backwards[10].axialStrain = 0.0;
    EXPECT_THROW(lab::classify(backwards), dem::Error);
    auto flat = h;
    for (auto& s : flat) s.axialStrain = 0.0;
    EXPECT_THROW(lab::classify(flat), dem::Error);
    auto noStress = h;
    noStress.front().pEff = 0.0;
    EXPECT_THROW(lab::classify(noStress), dem::Error);
}

// The names are those of the solver's table of couplings
// (src/simulation/couplingModels.C, tested by tests/foam/badInput).
TEST(Coupling, NamesAndTypes)
{
    EXPECT_STREQ(lab::DrainedCoupling().type(), "none");
    EXPECT_STREQ(lab::ConstantVolumeCoupling().type(), "constantVolume");
    EXPECT_STREQ(lab::MeasurementSphereCoupling().type(), "measurementSphere");
    EXPECT_TRUE(lab::DrainedCoupling().wallStressesAreTotal());
    EXPECT_FALSE(lab::ConstantVolumeCoupling().wallStressesAreTotal());
    EXPECT_TRUE(lab::MeasurementSphereCoupling().wallStressesAreTotal());
}

TEST(Coupling, MeasurementSphereParametersAndInactiveBeforeShearing)
{
    porePressure::MeasurementSphereParameters par;
    par.waterModulus = 3.0e6;
    par.radiusRatio = 1.5;
    std::unique_ptr<lab::PorePressureCoupling> c = std::make_unique<lab::MeasurementSphereCoupling>(par);
    auto* ms = dynamic_cast<lab::MeasurementSphereCoupling*>(c.get());
    ASSERT_TRUE(ms);
    EXPECT_EQ(ms->spheres().parameters().waterModulus, 3.0e6);
    EXPECT_EQ(ms->spheres().parameters().radiusRatio, 1.5);
    par.waterModulus = -1.0;
    EXPECT_THROW(lab::MeasurementSphereCoupling{par}, dem::Error);

    // Before startShearing: no fluid forces, u = 0.
    dem::World world;
    dem::ContactModel wall;
    wall.kn = 5.0e6;
    lab::TriaxialCell cell(world, lab::CellGeometry{}, wall);
    for (auto& w : world.walls) w->normalForce = 0.0;
    c->addForces(world);
    for (const auto& w : world.walls) EXPECT_EQ(w->normalForce, 0.0);
    EXPECT_FALSE(ms->active());
    EXPECT_EQ(c->porePressure(cell), 0.0);
    c->startShearing(cell, 20.0e3);
    EXPECT_TRUE(ms->active());
    EXPECT_EQ(c->porePressure(cell), 0.0);  // measured from the consolidated state
}

TEST(Coupling, PorePressures)
{
    dem::World world;
    dem::ContactModel wall;
    wall.kn = 5.0e6;
    lab::TriaxialCell cell(world, lab::CellGeometry{}, wall);
    // 12 kPa on the cylinder: 12e3 * 2 pi R H.
    cell.cylinder().normalForce = 12.0e3*2.0*pi*cell.radius()*cell.height();
    auto none = std::make_unique<lab::DrainedCoupling>();
    auto cv = std::make_unique<lab::ConstantVolumeCoupling>();
    EXPECT_EQ(none->porePressure(cell), 0.0);
    EXPECT_EQ(cv->porePressure(cell), 0.0);  // before shearing starts
    cv->startShearing(cell, sigma3);
    EXPECT_NEAR(cv->porePressure(cell), 8.0e3, 1e-9);  // sigma3 - sigma3'
    // Controllers of the right kinds.
    EXPECT_TRUE(dynamic_cast<lab::StressServo*>(none->radialController(cell, sigma3).get()));
    EXPECT_TRUE(dynamic_cast<lab::ConstantVolumeRadius*>(cv->radialController(cell, sigma3).get()));
}
}
