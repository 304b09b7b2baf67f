// Measurement spheres, Darcy exchange (MeasurementSphereExchange.cpp):
//   Darcy        random pressures: stored water volume sum V P / Ew and net
//                inflow conserved to round-off; two spheres relax to the mean
//                as (1 - 2 Ew c dt / V)^n, and sub-cycling at 10x the limit
//                does not overshoot
//   stability    rho g L^2 / (6 k Ew) for the paper's values, and the
//                Gershgorin limit of two spheres
#include "measurementSphereTestHelpers.hpp"

#include <gtest/gtest.h>

using namespace msTest;

TEST(MeasurementSpheres, DarcyExchangeConservesWater)
{
    dem::Particles p = lattice(5);
    Walls walls;
    porePressure::MeasurementSpheres ms;
    ms.findElements(p, walls);
    std::mt19937 gen(7);
    std::uniform_real_distribution<double> u(-2.0e4, 3.0e4);
    for (std::size_t i = 0; i < ms.size(); ++i) ms.setPressure(i, u(gen));
    const double stored0 = ms.storedWaterVolume();
    double sumAbs = 0.0;
    for (std::size_t i = 0; i < ms.size(); ++i) sumAbs += std::abs(ms.pressure()[i])*ms.sphereVolume(i)/ms.parameters().waterModulus;
    for (int s = 0; s < 20; ++s)
    {
        ms.exchange(0.5*ms.stableTimeStep());
        EXPECT_LT(std::abs(ms.lastNetInflow()), 1e-14*sumAbs);
    }
    EXPECT_NEAR(ms.storedWaterVolume(), stored0, 1e-13*sumAbs);
    EXPECT_GT(ms.pairCount(), 0u);
}

TEST(MeasurementSpheres, TwoSpheresRelaxToEqualPressure)
{
    dem::Particles p;
    p.add(dem::Vec3::Zero(), r, density);
    p.add(dem::Vec3(a, 0, 0), r, density);
    Walls walls;
    porePressure::MeasurementSpheres ms;
    ms.findElements(p, walls);
    const auto& par = ms.parameters();
    const double V = ms.sphereVolume(0);
    const double c = par.conductivity*pi*r*r/(par.waterDensity*par.gravity*a);
    EXPECT_NEAR(ms.stableTimeStep(), V/(par.waterModulus*c), 1e-12*V/(par.waterModulus*c));

    const double P0 = 1.0e4, dt = 0.1*ms.stableTimeStep();
    ms.setPressure(0, P0);
    ms.setPressure(1, 0.0);
    const int n = 50;
    for (int s = 0; s < n; ++s) ms.exchange(dt);
    const double diff = P0*std::pow(1.0 - 2.0*par.waterModulus*c*dt/V, n);
    EXPECT_NEAR(ms.pressure()[0] - ms.pressure()[1], diff, 1e-9*P0);
    EXPECT_NEAR(ms.pressure()[0] + ms.pressure()[1], P0, 1e-12*P0);
    for (int s = 0; s < 2000; ++s) ms.exchange(dt);
    EXPECT_NEAR(ms.pressure()[0], 0.5*P0, 1e-9*P0);
    EXPECT_NEAR(ms.pressure()[1], 0.5*P0, 1e-9*P0);

    // A step of 10x the limit is sub-cycled: no overshoot past the mean
    ms.setPressure(0, P0);
    ms.setPressure(1, 0.0);
    ms.exchange(10.0*ms.stableTimeStep());
    EXPECT_GE(ms.pressure()[0], ms.pressure()[1]);
    EXPECT_NEAR(ms.pressure()[0] + ms.pressure()[1], P0, 1e-12*P0);
}

TEST(MeasurementSpheres, StabilityLimit)
{
    // rho_w g L^2 / (6 k Ew) = 1000 * 9.81 * 0.015^2 / (6 * 1e-3 * 2.1e6)
    const double dt = porePressure::diffusionStabilityLimit(1000.0, 9.81, 0.015, 1.0e-3, 2.1e6);
    EXPECT_NEAR(dt, 1.7517857e-4, 1e-6*1.7517857e-4);
}
