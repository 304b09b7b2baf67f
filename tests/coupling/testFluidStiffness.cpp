// The stability limits of meshDarcy's explicit exchange
// (src/coupling/fluidStiffness, doc/meshDarcy.md):
//   limits      T_max = min(1/omega_f, 2 zeta omega_c/omega_f^2) (each branch),
//               DEM step 0.5/sqrt(omega_c^2 + omega_f^2), none without water
//   interval    floor(T_max/dt), at least 1
//   contacts    the damping ratio and frequency of a World's contacts
#include "fluidStiffness.H"

#include <gtest/gtest.h>

#include <cmath>

using Foam::poroDem::couplingLimits;
using Foam::poroDem::fluidStiffness;

TEST(FluidStiffness, CouplingStepLimitBothBranches)
{
    fluidStiffness s;
    s.contactOmega = 1.0e5;
    s.dampingRatio = 0.5;
    s.particleOmega = 2.0e4;    // omega_f: 1/w = 5e-5, 2 zeta wc/w^2 = 2.5e-4
    s.cellOmega = 1.0e4;
    EXPECT_EQ(s.omega(), 2.0e4);
    EXPECT_DOUBLE_EQ(s.couplingStepLimit(), 5.0e-5);
    s.particleOmega = 2.0e5;    // 1/w = 5e-6, 2 zeta wc/w^2 = 2.5e-6
    EXPECT_DOUBLE_EQ(s.couplingStepLimit(), 2.5e-6);
    EXPECT_DOUBLE_EQ(s.timeStepLimit(), 0.5/std::sqrt(4.0e10 + 1.0e10));
    const couplingLimits l = s.limits();
    EXPECT_EQ(l.couplingStep, s.couplingStepLimit());
    EXPECT_EQ(l.timeStep, s.timeStepLimit());
}

TEST(FluidStiffness, NoWaterNoLimit)
{
    fluidStiffness s;
    EXPECT_EQ(s.couplingStepLimit(), couplingLimits::none);
    EXPECT_EQ(s.timeStepLimit(), couplingLimits::none);
    s.contactOmega = 1.0e5;     // contacts alone: the DEM's own limit
    EXPECT_EQ(s.couplingStepLimit(), couplingLimits::none);
    EXPECT_DOUBLE_EQ(s.timeStepLimit(), dem::World::maxTimeStepFactor/1.0e5);
}

TEST(FluidStiffness, StableInterval)
{
    couplingLimits l;
    l.couplingStep = 1.05e-4;
    EXPECT_EQ(l.stableInterval(1.0e-5), 10);
    EXPECT_EQ(l.stableInterval(2.0e-4), 1);    // at least one DEM step
    l.couplingStep = 1.0e-4;
    EXPECT_EQ(l.stableInterval(1.0e-4), 1);
}

TEST(FluidStiffness, ContactPartOfAWorld)
{
    dem::World world;
    EXPECT_EQ(Foam::poroDem::contactDampingRatio(world), 0.0);   // no particles
    world.particleContact.kn = 5.0e6;
    world.particleContact.setDampingRatio(0.3);
    world.particles.add(dem::Vec3::Zero(), 0.0075, 2650.0);
    world.particles.add(dem::Vec3(0.02, 0, 0), 0.005, 2650.0);
    const fluidStiffness s = Foam::poroDem::contactStiffness(world);
    EXPECT_NEAR(s.dampingRatio, 0.3, 1e-12);
    EXPECT_DOUBLE_EQ(s.contactOmega, 1.0/world.criticalTimeStep());
    EXPECT_EQ(s.omega(), 0.0);
}
