// okada (issue 22): growth frictionDecrease of laboratory/Specimen.hpp
// (YADE's triaxial compaction: growth servoed to a stress, then the friction
// lowered until the balls are full size). cases/okada2007's laws (Table 1,
// rolling limit 0.15 at the balls and the walls, damping ratio 0.5), the
// specimen grown to 20 kPa without rolling resistance, then consolidated
// isotropically to 20 kPa with the rolling restraint (the cases' path):
//   - the packing jams at its packed void ratio: e0 after the consolidation
//     within 0.015 of the packed e (issue 22's tolerance on e0; Table 2: the
//     paper's consolidation moved e by at most 0.01 for tests 2-7, packed
//     0.80-0.90), for test 6's packed e 0.85 and test 3's 0.88; test 3 grown
//     linearly at generation friction 0.05 (the cases' procedure before)
//     ends more than 0.015 below it (e0all.md: 0.033 below on the mean of 3
//     seeds), so the check can fail;
//   - at the end of generation the fixed walls are not over-compressed
//     (mean stress at most 1.1 x the generation stress), the friction was
//     lowered (0 < mu < 0.6) and the contact law is restored (mu 0.6, the
//     rolling spring);
//   - bad values throw dem::Error naming the entry.
#include "laboratory/Specimen.hpp"
#include "laboratory/Measurements.hpp"
#include "triaxialTestHelpers.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

namespace
{
constexpr double r = 0.5*labTest::ballDiameter;
constexpr double stress = 20e3;   // [Pa] generation and consolidation

labTest::Options okadaLaws()
{
    labTest::Options o;
    o.rollingLimit = 0.15;
    o.wallRolling = true;
    return o;
}

struct Generated
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    lab::GenerationReport report;

    explicit Generated(const lab::SpecimenSpec& s)
    {
        world.particleContact = labTest::ballContact(okadaLaws());
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{}, labTest::wallContact(okadaLaws()));
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.2*std::sqrt(labTest::ballMass()/labTest::kn));
        report = lab::generateSpecimen(*cell, s);
        std::printf("  packed e %.4f: grown in %zu steps, mu at the end %.4f, mean wall stress %.0f Pa, "
                    "relaxed %zu steps to ufr %.3g\n", report.packedVoidRatio, report.growthSteps,
                    report.finalGenerationFriction, report.meanWallStress, report.relaxSteps,
                    report.unbalancedForceRatio);
    }

    double consolidate()
    {
        lab::ConsolidationSpec c;
        c.stress = stress;
        lab::ConsolidationStage stage(*cell, c);
        stage.start();
        while (!stage.step()) {}
        return stage.voidRatio();
    }
};

lab::SpecimenSpec refdSpec(double e)
{
    lab::SpecimenSpec s;
    s.packedVoidRatio = e;
    s.seed = 1;
    s.growth = lab::GrowthProcedure::frictionDecrease;
    s.generationStress = stress;
    s.generationWallRolling = false;
    return s;
}

constexpr double e0Tolerance = 0.015;

void expectJamsAtPackedVoidRatio(double e)
{
    Generated g(refdSpec(e));
    EXPECT_LE(g.report.meanWallStress, 1.1*stress);
    EXPECT_GT(g.report.finalGenerationFriction, 0.0);
    EXPECT_LT(g.report.finalGenerationFriction, labTest::mu);
    EXPECT_EQ(g.world.particleContact.mu, labTest::mu);
    EXPECT_EQ(g.world.particleContact.rolling, dem::RollingType::linearSpring);
    for (const auto& w : g.world.walls) EXPECT_EQ(w->contact().rolling, dem::RollingType::linearSpring) << w->name();
    const double e0 = g.consolidate();
    std::printf("  e0 after consolidation %.4f (packed %.4f)\n", e0, g.report.packedVoidRatio);
    EXPECT_NEAR(e0, g.report.packedVoidRatio, e0Tolerance);
}

void expectError(const lab::SpecimenSpec& s, const std::string& what)
{
    dem::World world;
    world.particleContact = labTest::ballContact(okadaLaws());
    lab::TriaxialCell cell(world, lab::CellGeometry{}, labTest::wallContact(okadaLaws()));
    world.setTimeStep(0.2*std::sqrt(labTest::ballMass()/labTest::kn));
    try
    {
        lab::generateSpecimen(cell, s);
        ADD_FAILURE() << "no error for " << what;
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
}
}

TEST(SpecimenFrictionDecrease, Test6JamsAtItsPackedVoidRatio) { expectJamsAtPackedVoidRatio(0.85); }

TEST(SpecimenFrictionDecrease, Test3JamsAtItsPackedVoidRatio) { expectJamsAtPackedVoidRatio(0.88); }

TEST(SpecimenFrictionDecrease, LinearGrowthOfTest3EndsBelowItsPackedVoidRatio)
{
    lab::SpecimenSpec s;
    s.packedVoidRatio = 0.88;
    s.seed = 1;
    s.generationFriction = 0.05;
    s.generationWallRolling = false;
    Generated g(s);
    const double e0 = g.consolidate();
    std::printf("  linear growth: e0 after consolidation %.4f (packed %.4f)\n", e0, g.report.packedVoidRatio);
    EXPECT_LT(e0, g.report.packedVoidRatio - e0Tolerance);
}

TEST(SpecimenFrictionDecrease, BadValuesThrow)
{
    lab::SpecimenSpec s = refdSpec(0.85);
    s.generationStress = 0.0;
    expectError(s, "generationStress");
    s.generationStress = std::nan("");
    expectError(s, "generationStress");
    s = refdSpec(0.85);
    s.generationFriction = 0.05;
    expectError(s, "generationFriction");
    s = refdSpec(0.85);
    s.radiusFactor = 1.0;
    expectError(s, "radiusFactor < 1");
}
