// meshDarcy's cylinder servo with the water in its gain
// (src/coupling/waterStiffenedServo):
//   no water    Kf = 0: the rate is the inner StressServo's, bit for bit
//   scaled      the rate is the inner servo's times k_c/(k_c + Kf A/Vvoid),
//               k_c = max(contacts, 1) (kn + eta/dt)/A, A = 2 pi R H
//   no void     Vvoid = 0 gives a finite (vanishing) rate
//   state       the restart state is the inner servo's
#include "waterStiffenedServo.H"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double target = 20.0e3;

struct Cell
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    Cell()
    {
        dem::ContactModel wall;
        wall.kn = 5.0e6;
        wall.setDampingRatio(0.5);
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{0.10, 0.20}, wall);
        world.setTimeStep(1.0e-5);
    }
    // A servo that measures 10 kPa (below target): it moves the cylinder
    std::shared_ptr<lab::StressServo> servo() const
    {
        const lab::TriaxialCell* c = cell.get();
        auto area = [c] { return 2.0*pi*c->radius()*c->height(); };
        return std::make_shared<lab::StressServo>([] { return 10.0e3; }, area, -1.0, target, 0.8, 0.05);
    }
};

double rateOf(dem::WallController& controller, dem::Wall& wall)
{
    wall.setRate(0);
    controller.update(wall, 0.0, 1.0e-5);
    return wall.rate();
}
}

TEST(WaterStiffenedServo, NoWaterIsTheInnerServo)
{
    Cell s;
    dem::Wall& cyl = s.cell->cylinder();
    auto inner = s.servo();
    const double expected = rateOf(*inner, cyl);
    ASSERT_NE(expected, 0.0);
    Foam::poroDem::waterStiffenedServo water(s.servo(), *s.cell, 0.0, [] { return 1.0e-3; });
    EXPECT_EQ(rateOf(water, cyl), expected);
}

TEST(WaterStiffenedServo, RateScaledByTheContactsShare)
{
    Cell s;
    dem::Wall& cyl = s.cell->cylinder();
    auto inner = s.servo();
    const double innerRate = rateOf(*inner, cyl);
    const double Kf = 2.1e9, Vvoid = 7.0e-4;
    Foam::poroDem::waterStiffenedServo water(s.servo(), *s.cell, Kf, [Vvoid] { return Vvoid; });
    const double A = 2.0*pi*s.cell->radius()*s.cell->height();
    const double kc = inner->contactStiffness(cyl, 1.0e-5)/A;     // no contacts: counted as one
    const double kw = Kf*A/Vvoid;
    EXPECT_DOUBLE_EQ(water.waterStiffness(), kw);
    EXPECT_NEAR(rateOf(water, cyl), innerRate*kc/(kc + kw), 1e-12*std::abs(innerRate));
    EXPECT_LT(std::abs(rateOf(water, cyl)), std::abs(innerRate));
}

TEST(WaterStiffenedServo, NoVoidStaysFinite)
{
    Cell s;
    dem::Wall& cyl = s.cell->cylinder();
    Foam::poroDem::waterStiffenedServo water(s.servo(), *s.cell, 2.1e9, [] { return 0.0; });
    const double rate = rateOf(water, cyl);
    EXPECT_TRUE(std::isfinite(rate));
    EXPECT_LT(std::abs(rate), 1e-200);
}

TEST(WaterStiffenedServo, StateIsTheInnerServos)
{
    Cell s;
    dem::Wall& cyl = s.cell->cylinder();
    auto inner = s.servo();
    inner->setIntegralSteps(50);
    Foam::poroDem::waterStiffenedServo water(inner, *s.cell, 2.1e6, [] { return 1.0e-3; });
    rateOf(water, cyl);
    EXPECT_EQ(water.state(), inner->state());
    std::vector<double> st = water.state();
    for (double& v : st) v += 1.0;
    water.setState(st);
    EXPECT_EQ(inner->state(), st);
}
