// Isotropic consolidation of the paper's specimens (cell 0.10 m x 0.20 m,
// balls d = 0.015 m, Table 1 contact law with rolling springs, damping ratio
// 0.5, dt = 0.2 sqrt(m/Kn)) to 20 kPa with ConsolidationStage:
//
//   dense  packed e = 0.753 (507 balls): all three wall stresses within 1 %
//          of 20 kPa, unbalanced-force ratio below 0.01, e0 close to the
//          packed value (Table 2: 0.75 -> 0.766)
//   loose  packed e = 1.00 (444 balls): the balls do not fill the cell after
//          growth, consolidation compresses them to e0 < packed (Table 2:
//          1.00 -> 0.914)
//   limit  a stage that cannot converge in maxTime throws dem::Error naming
//          the errors and the unbalanced-force ratio
//
// Specimens are grown without friction (see triaxialTestHelpers.hpp).
#include "triaxialTestHelpers.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace
{
using labTest::Lab;
using labTest::sigma3;

void checkConsolidated(Lab& L, const Lab::Consolidation& c, const lab::ConsolidationSpec& spec)
{
    const double tol = spec.tolerance;
    std::printf("  stresses: bottom %.1f (%.2e), top %.1f (%.2e), radial %.1f (%.2e) Pa; ufr %.2e; e0 %.4f\n",
                c.bottom, c.bottom/sigma3 - 1.0, c.top, c.top/sigma3 - 1.0, c.radial, c.radial/sigma3 - 1.0, c.ufr,
                c.e0);
    EXPECT_NEAR(c.bottom, sigma3, tol*sigma3);
    EXPECT_NEAR(c.top, sigma3, tol*sigma3);
    EXPECT_NEAR(c.radial, sigma3, tol*sigma3);
    // The cell's mean axial stress agrees with the plates'.
    EXPECT_NEAR(L.cell->axialStress(), 0.5*(c.bottom + c.top), 1e-9*sigma3);
    EXPECT_LT(c.ufr, spec.unbalancedForceRatio);
    EXPECT_DOUBLE_EQ(c.progress, 1.0);
    // The void ratio from the cell and the balls.
    const double e = L.cell->volume()/lab::solidVolume(L.world) - 1.0;
    EXPECT_NEAR(c.e0, e, 1e-12);
}

TEST(Consolidation, DenseSpecimenReachesTwentyKilopascals)
{
    Lab L(0.753, labTest::seed);
    ASSERT_EQ(L.generation.nParticles, 507u);
    const lab::ConsolidationSpec spec;  // 20 kPa, 1 %, ufr 0.01
    const Lab::Consolidation c = L.consolidate(spec);
    checkConsolidated(L, c, spec);
    // Dense: the balls already fill the cell; e0 stays near the packed value.
    EXPECT_GT(c.e0, 0.70);
    EXPECT_LT(c.e0, 0.78);
    std::printf("  e0 = %.4f (packed %.4f; paper Table 2: 0.750 -> 0.766)\n", c.e0, L.generation.packedVoidRatio);
}

TEST(Consolidation, LooseSpecimenIsCompressed)
{
    Lab L(1.0, labTest::seed);
    ASSERT_EQ(L.generation.nParticles, 444u);
    const lab::ConsolidationSpec spec;
    const Lab::Consolidation c = L.consolidate(spec);
    checkConsolidated(L, c, spec);
    EXPECT_LT(c.e0, L.generation.packedVoidRatio - 0.03);
    EXPECT_GT(c.e0, 0.80);
    std::printf("  e0 = %.4f (packed %.4f; paper Table 2: 1.00 -> 0.914)\n", c.e0, L.generation.packedVoidRatio);
}

TEST(Consolidation, ThrowsWhenNotConvergedInMaxTime)
{
    Lab L(1.0, labTest::seed);
    lab::ConsolidationSpec spec;
    spec.maxTime = 0.002;  // far too short for the loose specimen
    lab::ConsolidationStage stage(*L.cell, spec);
    stage.start();
    try
    {
        while (!stage.step()) {}
        FAIL() << "consolidation converged in " << spec.maxTime << " s";
    }
    catch (const dem::Error& e)
    {
        const std::string what = e.what();
        std::printf("  message: %s\n", what.c_str());
        EXPECT_NE(what.find("consolidation did not converge in 0.002 s"), std::string::npos);
        EXPECT_NE(what.find("unbalanced force ratio"), std::string::npos);
        EXPECT_NE(what.find("radial"), std::string::npos);
    }
    EXPECT_LT(stage.progress(), 1.0);
    EXPECT_THROW(lab::ConsolidationStage(*L.cell, lab::ConsolidationSpec{-1.0}), dem::Error);
}
}
