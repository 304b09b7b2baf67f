// The water spring of the measurement spheres (MeasurementSpheres::
// waterSpringFrequency, doc/porePressure.md "The water spring") on a
// configuration computed by hand: a ball at the origin and six at +-L on
// the axes, r = 7.5 mm, L = 2.5 r, R = 2r (intersecting balls: reach 3r, so
// the centre's sphere holds the six arms, each arm's sphere only the
// centre; arm-arm distances sqrt(2) L = 3.54 r and 2L are out of reach).
// Every sphere then has omega^2 = 3 Ew pi r^2 L / (m L^2) = 3 Ew pi r^2/(m L)
// = 9 Ew/(4 rho r L) = 0.9 Ew/(rho r^2); for Ew = 2.1e9 Pa, rho = 2650:
// omega = 1.12602e5 1/s. waterStrain pores divides Ew by the porosity.
#include "porePressure/MeasurementSpheres.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

namespace
{
constexpr double r = 0.0075, L = 2.5*r, rho = 2650.0, Ew = 2.1e9;

dem::Particles star()
{
    dem::Particles p;
    p.add(dem::Vec3(0, 0, 0), r, rho);
    for (int d = 0; d < 3; ++d)
        for (double s : {-1.0, 1.0})
        {
            dem::Vec3 x = dem::Vec3::Zero();
            x[d] = s*L;
            p.add(x, r, rho);
        }
    return p;
}
}

TEST(WaterSpring, BreathingModeOfTheStarByHand)
{
    porePressure::MeasurementSphereParameters par;
    par.waterModulus = Ew;
    porePressure::MeasurementSpheres s(par);
    const dem::Particles p = star();
    const std::vector<std::unique_ptr<dem::Wall>> walls;
    s.findElements(p, walls);
    // 6 centre-arm pairs and 12 arm-arm pairs whose spheres overlap (3.54 r
    // < 2R) but push no ball of the other (3.54 r > R + r): not in the spring
    EXPECT_EQ(s.pairCount(), 18u);
    const double omega = s.waterSpringFrequency(p);
    EXPECT_NEAR(omega, std::sqrt(0.9*Ew/(rho*r*r)), 1e-12*omega);
    EXPECT_NEAR(omega, 1.12602e5, 1e-5*omega);
    // the spring scales as sqrt(Ew)
    par.waterModulus = Ew/100;
    porePressure::MeasurementSpheres soft(par);
    soft.findElements(p, walls);
    EXPECT_NEAR(soft.waterSpringFrequency(p), 0.1*omega, 1e-12*omega);
    // waterStrain pores: K = Ew/n
    par.waterModulus = Ew;
    par.waterStrain = porePressure::MeasurementSphereParameters::WaterStrain::pores;
    porePressure::MeasurementSpheres pores(par);
    pores.setPorosity(0.4);
    pores.findElements(p, walls);
    EXPECT_NEAR(pores.waterSpringFrequency(p), omega/std::sqrt(0.4), 1e-12*omega);
}

TEST(WaterSpring, NoPairsNoSpring)
{
    porePressure::MeasurementSpheres s;
    dem::Particles p;
    p.add(dem::Vec3(0, 0, 0), r, rho);
    p.add(dem::Vec3(1, 0, 0), r, rho);  // far apart
    s.findElements(p, {});
    EXPECT_EQ(s.waterSpringFrequency(p), 0.0);
}
