// The relaxation's stagnation rule (SpecimenSpec::relaxStagnationWindow,
// laboratory/Specimen.cpp), in the paper's cell with Table 1's laws:
//   - off (the default) a loose specimen (e = 0.87: 475 balls, not jammed)
//     relaxes to maxRelaxSteps and says so; with a window of 2000 steps and
//     a fraction of 0.1 it stops earlier, on stagnation, above
//     relaxTolerance, after at least one window, on a check (every 20
//     steps), and it is the same run as without the rule up to its stop
//     (the ratios the progress callback saw every 500 steps are equal);
//   - a specimen that converges (e = 0.753, test 8: jammed while growing)
//     ends below relaxTolerance with the rule on, bitwise as without it;
//   - a window that is not a multiple of 20 steps and a fraction outside
//     (0, 1) throw dem::Error naming the entry.
#include "laboratory/Specimen.hpp"
#include "triaxialTestHelpers.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace
{
constexpr double r = 0.5*labTest::ballDiameter;

struct Generated
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    lab::GenerationReport report;
    std::map<std::size_t, double> ratios;   // relaxation step -> ratio (progress)
    std::vector<dem::Vec3> x;               // by id

    Generated(double e, std::size_t window, std::size_t maxRelaxSteps = 20000)
    {
        world.particleContact = labTest::ballContact(labTest::Options{});
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{}, labTest::wallContact(labTest::Options{}));
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.2*std::sqrt(labTest::ballMass()/labTest::kn));
        lab::SpecimenSpec s;
        s.packedVoidRatio = e;
        s.seed = 1;
        s.generationFriction = 0.05;
        s.maxRelaxSteps = maxRelaxSteps;
        s.relaxStagnationWindow = window;
        report = lab::generateSpecimen(*cell, s, [&](const lab::GenerationProgress& g) {
            if (std::string(g.phase) == "relaxation") ratios[g.step] = g.unbalancedForceRatio;
        });
        const dem::Particles& p = world.particles;
        x.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) x.at(static_cast<std::size_t>(p.id[i])) = p.x[i];
    }
};
}

TEST(SpecimenStagnation, LooseSpecimenStopsWhenTheRatioNoLongerFalls)
{
    const Generated off(0.87, 0), on(0.87, 2000);
    EXPECT_EQ(off.report.relaxationEnd, lab::RelaxationEnd::maxSteps);
    EXPECT_EQ(off.report.relaxSteps, 20000u);
    ASSERT_EQ(on.report.relaxationEnd, lab::RelaxationEnd::stagnation);
    EXPECT_LT(on.report.relaxSteps, 20000u);
    EXPECT_GE(on.report.relaxSteps, 2000u);
    EXPECT_EQ(on.report.relaxSteps % 20, 0u);
    EXPECT_GE(on.report.unbalancedForceRatio, 0.01);
    // the same run up to the stop
    for (const auto& [step, ratio] : on.ratios) EXPECT_EQ(ratio, off.ratios.at(step)) << "step " << step;
    std::printf("loose specimen: %zu relaxation steps with the rule (ratio %.4f), %zu without (ratio %.4f)\n",
                on.report.relaxSteps, on.report.unbalancedForceRatio, off.report.relaxSteps,
                off.report.unbalancedForceRatio);
}

TEST(SpecimenStagnation, ConvergingSpecimenIsUnchanged)
{
    const Generated off(0.753, 0, 4000), on(0.753, 2000, 4000);
    ASSERT_EQ(off.report.relaxationEnd, lab::RelaxationEnd::tolerance) << "ratio " << off.report.unbalancedForceRatio;
    EXPECT_EQ(on.report.relaxationEnd, lab::RelaxationEnd::tolerance);
    EXPECT_EQ(on.report.relaxSteps, off.report.relaxSteps);
    ASSERT_EQ(on.x.size(), off.x.size());
    for (std::size_t i = 0; i < on.x.size(); ++i) EXPECT_EQ(on.x[i], off.x[i]) << "ball " << i;
}

TEST(SpecimenStagnation, BadEntriesThrow)
{
    auto generate = [](std::size_t window, double fraction) {
        dem::World world;
        world.particleContact = labTest::ballContact(labTest::Options{});
        lab::TriaxialCell cell(world, lab::CellGeometry{}, labTest::wallContact(labTest::Options{}));
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.2*std::sqrt(labTest::ballMass()/labTest::kn));
        lab::SpecimenSpec s;
        s.relaxStagnationWindow = window;
        s.relaxStagnationFraction = fraction;
        lab::generateSpecimen(cell, s);
    };
    for (const auto& [window, fraction, entry] :
         {std::tuple<std::size_t, double, const char*>{2010, 0.1, "relaxStagnationWindow"},
          {2000, 0.0, "relaxStagnationFraction"}, {2000, 1.0, "relaxStagnationFraction"}})
    {
        try
        {
            generate(window, fraction);
            ADD_FAILURE() << "no error for window " << window << ", fraction " << fraction;
        }
        catch (const dem::Error& e)
        {
            EXPECT_NE(std::string(e.what()).find(entry), std::string::npos) << e.what();
        }
    }
}
