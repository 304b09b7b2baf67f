// The loading variants of ConsolidationStage (TriaxialTest.hpp):
//
//   oedometric  type oedometricLoading: after isotropic consolidation to
//               20 kPa, a drained step to 30 kPa with the bottom plate and
//               the cylinder fixed (their positions unchanged to the bit),
//               the top plate servo-controlled to within the tolerance, the
//               stage lasting at least minTime; the specimen compresses
//               (e decreases) and the radial stress rises (K0 loading)
//   undrained   drained = false needs a coupling that loads the walls
//               (an UndrainedLoading): none, or no coupling, throws
//   bad input   minTime outside [0, maxTime) throws
#include "triaxialTestHelpers.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

namespace
{
using labTest::Lab;
using labTest::sigma3;

TEST(OedometricLoading, OnlyTheTopPlateMoves)
{
    Lab L(0.753, labTest::seed);
    L.consolidate();
    const double zBottom = L.cell->bottomZ(), R = L.cell->radius();
    const double e0 = L.cell->volume()/lab::solidVolume(L.world) - 1.0;
    const double radial0 = L.cell->radialStress();

    lab::ConsolidationSpec spec;
    spec.stress = 1.5*sigma3;
    spec.oedometric = true;
    spec.minTime = 0.02;
    lab::ConsolidationStage stage(*L.cell, spec);
    EXPECT_STREQ(stage.type(), "oedometricLoading");
    stage.start();
    const double t0 = L.world.time();
    // While minTime runs, the progress follows the clock (not 100 %)
    double progressAtHalf = -1.0;
    while (!stage.step())
        if (progressAtHalf < 0.0 && L.world.time() - t0 >= 0.5*spec.minTime) progressAtHalf = stage.progress();
    EXPECT_NEAR(progressAtHalf, 0.5, 0.01);
    const double e = stage.voidRatio();
    std::printf("  %s\n  lasted %.4f s, e %.5f -> %.5f, radial %.0f -> %.0f Pa\n", stage.status().c_str(),
                L.world.time() - t0, e0, e, radial0, L.cell->radialStress());
    EXPECT_EQ(L.cell->bottomZ(), zBottom);
    EXPECT_EQ(L.cell->radius(), R);
    EXPECT_NEAR(stage.topStress(), spec.stress, spec.tolerance*spec.stress);
    EXPECT_GE(L.world.time() - t0, spec.minTime);
    EXPECT_LT(e, e0);
    EXPECT_GT(L.cell->radialStress(), radial0);
    EXPECT_DOUBLE_EQ(stage.progress(), 1.0);
    EXPECT_EQ(stage.porePressure(), 0.0);
}

// loadRate: the top plate's stress follows the ramp sigma0 + rate t within
// 5 % of sigma (a proportional servo lags a moving target by about rate x
// its response time: 3.5 %, ~1.5 ms, at this fast 500 kPa/s ramp), the stage
// lasts at least (sigma - sigma0)/rate and ends at the target.
TEST(OedometricLoading, LoadRateRampsTheTarget)
{
    Lab L(0.753, labTest::seed);
    L.consolidate();
    lab::ConsolidationSpec spec;
    spec.stress = 1.5*sigma3;
    spec.oedometric = true;
    spec.loadRate = 0.5*sigma3/0.02;   // the step in 0.02 s
    lab::ConsolidationStage stage(*L.cell, spec);
    stage.start();
    const double t0 = L.world.time(), s0 = stage.topStress();
    double worst = 0.0, progressAtHalf = -1.0;
    while (!stage.step())
    {
        const double t = L.world.time() - t0;
        if (t > 0.005 && t < 0.02)
            worst = std::max(worst, std::abs(stage.topStress() - (s0 + spec.loadRate*t))/spec.stress);
        if (progressAtHalf < 0.0 && t >= 0.01) progressAtHalf = stage.progress();
    }
    std::printf("  ramp %.0f -> %.0f Pa in %.4f s, worst |sigma - ramp|/sigma %.4f, progress at half %.3f\n",
                s0, stage.topStress(), L.world.time() - t0, worst, progressAtHalf);
    EXPECT_LT(worst, 0.05);
    EXPECT_GE(L.world.time() - t0, 0.02);
    EXPECT_NEAR(stage.topStress(), spec.stress, spec.tolerance*spec.stress);
    EXPECT_NEAR(progressAtHalf, 0.5, 0.05);
    lab::ConsolidationSpec bad;
    bad.loadRate = -1.0;
    EXPECT_THROW(lab::ConsolidationStage(*L.cell, bad), dem::Error);
}

TEST(OedometricLoading, UndrainedNeedsACouplingThatLoadsTheWalls)
{
    Lab L(0.753, labTest::seed);
    lab::ConsolidationSpec spec;
    spec.drained = false;
    EXPECT_THROW(lab::ConsolidationStage(*L.cell, spec), dem::Error);
    auto none = std::make_unique<lab::DrainedCoupling>();
    EXPECT_EQ(dynamic_cast<lab::UndrainedLoading*>(none.get()), nullptr);
    try
    {
        lab::ConsolidationStage stage(*L.cell, spec, none.get());
        FAIL() << "an undrained stage accepted couplingModel none";
    }
    catch (const dem::Error& e)
    {
        std::printf("  message: %s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("UndrainedLoading"), std::string::npos);
    }
}

TEST(OedometricLoading, MinTimeMustLieBelowMaxTime)
{
    Lab L(0.753, labTest::seed);
    lab::ConsolidationSpec spec;
    spec.minTime = spec.maxTime;
    EXPECT_THROW(lab::ConsolidationStage(*L.cell, spec), dem::Error);
    spec.minTime = -1.0;
    EXPECT_THROW(lab::ConsolidationStage(*L.cell, spec), dem::Error);
}
}
