// okada (issue 22): generationWallRolling of laboratory/Specimen.hpp.
// With generationRolling off, the ball-wall laws keep their rolling
// restraint during generation by default (the behaviour before the option);
// with generationWallRolling off no contact has it while the balls grow:
//   - the generated positions are then bitwise those of a cell whose wall
//     law has no rolling at all, and differ with the default;
//   - the walls' laws are restored afterwards (rolling, kr, limit).
#include "laboratory/Specimen.hpp"
#include "triaxialTestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace
{
constexpr double r = 0.5*labTest::ballDiameter;

// cases/okada2007's laws: Table 1 with the rolling limit 0.15, at the walls
// too or not
labTest::Options okadaLaws(bool wallRolling)
{
    labTest::Options o;
    o.rollingLimit = 0.15;
    o.wallRolling = wallRolling;
    return o;
}

struct Generated
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    std::vector<dem::Vec3> x;   // by id

    Generated(bool wallRolling, bool generationWallRolling)
    {
        world.particleContact = labTest::ballContact(okadaLaws(wallRolling));
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{}, labTest::wallContact(okadaLaws(wallRolling)));
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.2*std::sqrt(labTest::ballMass()/labTest::kn));
        lab::SpecimenSpec s;
        s.packedVoidRatio = 0.753;      // test 8: jammed while growing, walls loaded
        s.seed = 3;
        s.growthSteps = 2000;
        s.maxRelaxSteps = 1000;
        s.generationFriction = 0.05;
        s.generationWallRolling = generationWallRolling;
        lab::generateSpecimen(*cell, s);
        const dem::Particles& p = world.particles;
        x.resize(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) x.at(static_cast<std::size_t>(p.id[i])) = p.x[i];
    }
};
}

TEST(SpecimenWallRolling, OffGeneratesAsWallsWithoutRollingAndRestoresTheWallLaws)
{
    const Generated off(true, false), none(false, true), on(true, true);
    ASSERT_EQ(off.x.size(), none.x.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < off.x.size(); ++i)
    {
        EXPECT_EQ(off.x[i], none.x[i]) << "ball " << i;
        differ += on.x[i] != none.x[i];
    }
    EXPECT_GT(differ, 0u) << "the walls' rolling springs changed nothing with generationWallRolling yes";
    for (const auto& w : off.world.walls)
    {
        EXPECT_EQ(w->contact().rolling, dem::RollingType::linearSpring) << w->name();
        EXPECT_EQ(w->contact().kr, 70.3) << w->name();
        EXPECT_EQ(w->contact().rollingLimit, 0.15) << w->name();
    }
}
