// Triaxial shearing of the paper's specimens after consolidation to 20 kPa
// (ShearStage, top plate down at the paper's 0.01 m/s = 5 %/s, bottom fixed):
//
//   constant volume (coupling constantVolume, Ng & Dobry)
//     - pi R^2 H stays at V0 within 1e-4 at every step (it is exact to
//       rounding: ~1e-15), the total sigma3 is the confining stress and
//       u = sigma3 - sigma3'
//     - dense (packed e 0.753): u turns negative at once and stays so
//       (strong dilative tendency), classify() -> dense
//     - loose (packed e 1.00): u rises to ~sigma3, p' falls below 25 % of
//       p'_0 (quasi-liquefaction), classify() -> loose
//   drained (coupling none): the cylinder's stress servo (P + I, Coupling.hpp
//     defaults) holds sigma3 = 20 kPa: mean |error| < 1 % and 95 % of the
//     steps within 3 % after the first 0.1 % strain (measured for seeds 1-3:
//     mean 0.2-0.4 %, 95 % 0.7-1.3 %, 99 % 1.6-3.5 %, single spikes to ~10 %
//     when a force chain gives way)
//     - dense: the volumetric strain (compression positive) is first
//       positive (a small contraction), then negative: net dilation of more
//       than 2 % at 5 % axial strain; classifyDrained() -> dense
//     - loose: contracts: eps_v > 0 at every state beyond 0.1 % axial
//       strain, more than 1 % at its largest, still > 0.2 % at 5 %; not
//       dense. With rolling springs the packed-e 1.0 specimen sits near the
//       loose/medium border in drained shear and the packing is chaotic (a
//       round-off change in the DEM core gives another specimen): seeds 1-3
//       reach eps_v 1.4-2.3 % and end at 1.1-2.2 % (classifyDrained ->
//       loose), but one earlier build's seed 1 (e0 0.922 instead of 0.915)
//       contracted to 1.55 % at 1.8 % axial strain and dilated back to 0.5 %
//       (-> medium). Without rolling springs the specimens collapse further
//       in consolidation (e0 0.83-0.86) and contract to 0.5-1.2 %.
#include "triaxialTestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using labTest::Lab;
using labTest::sigma3;

lab::ShearSpec shearSpec(double maxStrain)
{
    lab::ShearSpec s;
    s.axialRate = 0.01;  // the paper's speed
    s.maxAxialStrain = maxStrain;
    s.confiningStress = sigma3;
    return s;
}

double maxOf(const std::vector<lab::TriaxialState>& h, double lo, double hi, double lab::TriaxialState::*m)
{
    double v = -1e300;
    for (const auto& s : h)
        if (s.axialStrain >= lo && s.axialStrain <= hi) v = std::max(v, s.*m);
    return v;
}

TEST(Shear, ConstantVolumeDense)
{
    Lab L(0.753, labTest::seed);
    L.consolidate();
    auto coupling = std::make_unique<lab::ConstantVolumeCoupling>();
    ASSERT_FALSE(coupling->wallStressesAreTotal());
    const double v0 = L.cell->volume(), r0 = L.cell->radius();
    double worst = 0.0;
    const auto run = labTest::shear(L, *coupling, shearSpec(0.02), 0.001, [&](const lab::ShearStage&) {
        worst = std::max(worst, std::abs(L.cell->volume() - v0)/v0);
    });
    labTest::printHistory(run.history, 0.0025);
    std::printf("  max |V - V0|/V0 = %.2e; R %.6f -> %.6f m\n", worst, r0, L.cell->radius());
    EXPECT_LT(worst, 1e-4);
    EXPECT_GT(L.cell->radius(), r0);  // the cylinder follows the axial compression

    const auto& s = run.history.back();
    EXPECT_NEAR(s.axialStrain, 0.02, 1e-4);
    EXPECT_NEAR(s.volumetricStrain, 0.0, 1e-4);
    // Total sigma3 = confining stress; effective = what the walls feel.
    EXPECT_NEAR(s.sigma3, sigma3, 1e-9*sigma3);
    EXPECT_NEAR(s.sigma3Eff, L.cell->radialStress(), 1e-9*sigma3);
    EXPECT_NEAR(s.porePressure, sigma3 - L.cell->radialStress(), 1e-9*sigma3);
    EXPECT_NEAR(s.sigma1, s.sigma1Eff + s.porePressure, 1e-9*sigma3);
    EXPECT_NEAR(s.sigma1Eff, L.cell->axialStress(), 1e-9*sigma3);
    // Dense: negative pore pressure, rising effective stress.
    EXPECT_LT(s.porePressure, -0.5*sigma3);
    EXPECT_GT(s.pEff, 2.0*run.history.front().pEff);
    EXPECT_EQ(lab::classify(run.history), lab::Behaviour::dense);
}

TEST(Shear, ConstantVolumeLooseLiquefies)
{
    Lab L(1.0, labTest::seed);
    L.consolidate();
    auto coupling = std::make_unique<lab::ConstantVolumeCoupling>();
    const double v0 = L.cell->volume();
    double worst = 0.0;
    const auto run = labTest::shear(L, *coupling, shearSpec(0.015), 0.0005, [&](const lab::ShearStage&) {
        worst = std::max(worst, std::abs(L.cell->volume() - v0)/v0);
    });
    labTest::printHistory(run.history, 0.0025);
    EXPECT_LT(worst, 1e-4);
    const double p0 = run.history.front().pEff;
    const auto& s = run.history.back();
    std::printf("  p'_0 %.1f Pa, p'_final %.1f Pa, u_final %.1f Pa\n", p0, s.pEff, s.porePressure);
    EXPECT_LT(s.pEff, 0.25*p0);
    EXPECT_GT(s.porePressure, 0.75*sigma3);
    EXPECT_EQ(lab::classify(run.history), lab::Behaviour::loose);
}

// sigma3 error statistics of a drained shear.
struct RadialErrors
{
    std::vector<double> e;
    void add(double sigma) { e.push_back(std::abs(sigma/sigma3 - 1.0)); }
    double mean() const
    {
        double s = 0.0;
        for (double x : e) s += x;
        return s/static_cast<double>(e.size());
    }
    double quantile(double q)
    {
        std::sort(e.begin(), e.end());
        return e[static_cast<std::size_t>(q*static_cast<double>(e.size() - 1))];
    }
};

// Consolidate, shear drained to 5 %, and check that the cylinder servo held
// sigma3 (relative error after 0.1 % axial strain: mean < 1 %, 95 % of the
// steps < 3 %).
labTest::ShearRun drainedShearHoldingSigma3(Lab& L)
{
    L.consolidate();
    auto coupling = std::make_unique<lab::DrainedCoupling>();
    RadialErrors err;
    auto run = labTest::shear(L, *coupling, shearSpec(0.05), 0.0002, [&](const lab::ShearStage& st) {
        if (st.axialStrain() > 0.001) err.add(L.cell->radialStress());
    });
    labTest::printHistory(run.history, 0.0025);
    const double mean = err.mean(), p95 = err.quantile(0.95), p99 = err.quantile(0.99);
    std::printf("  sigma3 |error|: mean %.4f, 95 %% %.4f, 99 %% %.4f, max %.4f\n", mean, p95, p99, err.quantile(1.0));
    EXPECT_LT(mean, 0.01);
    EXPECT_LT(p95, 0.03);
    return run;
}

TEST(Shear, DrainedDenseDilatesAfterSmallContraction)
{
    Lab L(0.753, labTest::seed);
    const auto run = drainedShearHoldingSigma3(L);
    for (const auto& s : run.history) EXPECT_DOUBLE_EQ(s.porePressure, 0.0);

    const double contraction = maxOf(run.history, 0.0, 0.005, &lab::TriaxialState::volumetricStrain);
    const double final = run.history.back().volumetricStrain;
    std::printf("  largest eps_v below 0.5 %% axial strain: %.3e; eps_v at 5 %%: %.4f\n", contraction, final);
    EXPECT_GT(contraction, 0.0);  // a small contraction first
    EXPECT_LT(final, -0.02);      // then dilation
    EXPECT_EQ(lab::classifyDrained(run.history), lab::Behaviour::dense);
    EXPECT_EQ(lab::classify(run.history), lab::Behaviour::dense);  // u = 0 throughout: the drained rule
    // Dense sand: a peak deviator stress well above the confining stress.
    EXPECT_GT(maxOf(run.history, 0.0, 0.05, &lab::TriaxialState::q), 2.0*sigma3);
}

TEST(Shear, DrainedLooseContracts)
{
    Lab L(1.0, labTest::seed);
    const auto run = drainedShearHoldingSigma3(L);

    const double final = run.history.back().volumetricStrain;
    const double largest = maxOf(run.history, 0.0, 0.05, &lab::TriaxialState::volumetricStrain);
    const lab::Behaviour b = lab::classifyDrained(run.history);
    std::printf("  eps_v: largest %.4f, at 5 %% %.4f; classifyDrained: %s\n", largest, final, lab::nameOf(b));
    for (const auto& st : run.history)
    {
        if (st.axialStrain <= 0.001) continue;
        EXPECT_GT(st.volumetricStrain, 0.0) << "at axial strain " << st.axialStrain;
    }
    EXPECT_GT(largest, 0.01);
    EXPECT_GT(final, 0.002);
    EXPECT_NE(b, lab::Behaviour::dense);
}
}
