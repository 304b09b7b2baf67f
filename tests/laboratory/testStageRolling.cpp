// lab::StageRolling: a stage switches the rolling model (and its limit) of the
// ball-ball and ball-wall laws and the case's laws come back for a stage without one; a
// law with no rolling coefficients refuses linearSpring; the critical time
// step follows the law (rolling springs stiffen the rotation).
#include "laboratory/StageRolling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

namespace
{
dem::ContactModel law(double kr, double etaR)
{
    dem::ContactModel m;
    m.kn = 5.0e6;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = 1.25e6;
    m.mu = 0.6;
    m.rolling = dem::RollingType::none;  // the case's: no rolling restraint
    m.kr = kr;                           // ... but its coefficients given
    m.etaR = etaR;
    return m;
}

// A world with one ball of radius r in the paper's cell, both laws law(kr, etaR),
// the time step `factor` x the critical one.
struct OneBall
{
    dem::World world;
    lab::TriaxialCell cell;
    OneBall(double kr, double etaR, double r, double factor)
    : cell(world, {}, law(kr, etaR))
    {
        world.particleContact = law(kr, etaR);
        world.particles.add(dem::Vec3(0, 0, 0.05), r, 2650.0);
        world.setTimeStep(factor*world.criticalTimeStep());
    }
};
}

TEST(StageRolling, SwitchesBothLawsAndRestoresTheCase)
{
    // A ball of the paper (r 7.5 mm): the rolling dashpot etaR adds a damping
    // ratio of ~0.18, which shortens the critical step.
    OneBall paper(70.3, 1e-3, 0.0075, 0.1);
    dem::World& world = paper.world;
    const double dtCase = world.criticalTimeStep();

    lab::StageRolling rolling(world);
    rolling.apply(dem::RollingType::linearSpring, 0.1, "consolidation");
    EXPECT_EQ(world.particleContact.rolling, dem::RollingType::linearSpring);
    for (const auto& w : world.walls) EXPECT_EQ(w->contact().rolling, dem::RollingType::linearSpring);
    EXPECT_DOUBLE_EQ(world.particleContact.kr, 70.3);
    EXPECT_DOUBLE_EQ(world.particleContact.rollingLimit, 0.1);
    for (const auto& w : world.walls) EXPECT_DOUBLE_EQ(w->contact().rollingLimit, 0.1);
    EXPECT_LT(world.criticalTimeStep(), dtCase);  // the rolling spring counts now

    rolling.apply(std::nullopt, std::nullopt, "shearing");  // the case's law again
    EXPECT_EQ(world.particleContact.rolling, dem::RollingType::none);
    for (const auto& w : world.walls) EXPECT_EQ(w->contact().rolling, dem::RollingType::none);
    EXPECT_DOUBLE_EQ(world.criticalTimeStep(), dtCase);
    EXPECT_DOUBLE_EQ(world.particleContact.rollingLimit, 0.0);
    EXPECT_THROW(rolling.apply(std::nullopt, -0.1, "shearing"), dem::Error);
}

TEST(StageRolling, RefusesRollingWithoutCoefficientsOrAboveTheStepLimit)
{
    OneBall bare(0.0, 0.0, 0.0075, 0.1);
    lab::StageRolling noCoefficients(bare.world);
    EXPECT_THROW(noCoefficients.apply(dem::RollingType::linearSpring, std::nullopt, "consolidation"), dem::Error);
    EXPECT_NO_THROW(noCoefficients.apply(dem::RollingType::none, std::nullopt, "consolidation"));

    // A stiff rolling spring on a small ball: the step chosen without it is too large.
    OneBall stiff(1e3, 0.0, 0.001, 0.4);
    lab::StageRolling tooStiff(stiff.world);
    try
    {
        tooStiff.apply(dem::RollingType::linearSpring, std::nullopt, "stage 1 (isotropicConsolidation)");
        FAIL() << "no error";
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("stage 1 (isotropicConsolidation)"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("time step"), std::string::npos) << e.what();
    }
}
