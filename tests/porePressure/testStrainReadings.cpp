// The alternative readings of the measurement spheres (MeasurementSpheres.hpp):
//   geometry        lens and cap volumes of strainMeasure solidFraction against
//                   Monte Carlo integration (2e6 samples, tolerance 5 sigma)
//                   and their exact limits
//   solidFraction   a wall advancing into a sphere whose balls stand still
//                   raises P by exactly Ew ln(Vin_old / Vin_new)
//   volumeBalance   with random (non-affine) velocities the volume-weighted
//                   mean strain increment equals the specimen's to 1e-12,
//                   the pressure differences between spheres are unchanged
//   waterStrain     pores: the same non-affine step gives n^-1 times the
//                   pressure of `sphere` (n = 0.4), and a porosity outside
//                   (0, 1] is refused
//   names           unknown names are refused, listing the valid ones
#include "porePressure/MeasurementSpheres.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double r = 0.0075;
constexpr double density = 2650.0;
using Walls = std::vector<std::unique_ptr<dem::Wall>>;

dem::ContactModel wallContact()
{
    dem::ContactModel c;
    c.kn = 5.0e6;
    return c;
}

// Monte Carlo volume of {|x| < R} and {|x - d ez| < rb}, and its standard error.
std::pair<double, double> lensMonteCarlo(double R, double rb, double d, int n)
{
    std::mt19937_64 gen(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int hits = 0;
    for (int i = 0; i < n; ++i)
    {
        const dem::Vec3 x(rb*u(gen), rb*u(gen), d + rb*u(gen));  // box around the ball
        if (x.squaredNorm() < R*R && (x - dem::Vec3(0, 0, d)).squaredNorm() < rb*rb) ++hits;
    }
    const double box = 8.0*rb*rb*rb, f = double(hits)/n;
    return {box*f, box*std::sqrt(f*(1.0 - f)/n)};
}
}

TEST(StrainReadings, LensVolumeMatchesMonteCarlo)
{
    const double R = 2*r;
    for (double d : {1.2*r, 1.9*r, 2.5*r, 2.9*r})
    {
        const double v = porePressure::ballVolumeInSphere(R, r, d);
        const auto mc = lensMonteCarlo(R, r, d, 2000000);
        EXPECT_NEAR(v, mc.first, 5.0*mc.second + 1e-15) << "d/r = " << d/r;
    }
    const double ball = 4.0/3.0*pi*r*r*r;
    EXPECT_DOUBLE_EQ(porePressure::ballVolumeInSphere(R, r, 0.5*r), ball);  // inside
    EXPECT_NEAR(porePressure::ballVolumeInSphere(R, r, (1.0 + 1e-12)*r), ball, 1e-9*ball);  // continuous at R - r
    EXPECT_NEAR(porePressure::ballVolumeInSphere(R, r, (3.0 - 1e-9)*r), 0.0, 1e-12*ball);   // and at R + r
    EXPECT_EQ(porePressure::ballVolumeInSphere(R, r, 3.0*r), 0.0);
}

TEST(StrainReadings, CapVolumeLimits)
{
    const double R = 2*r, V = 4.0/3.0*pi*R*R*R;
    EXPECT_NEAR(porePressure::sphereCapVolume(R, 0.0), 0.5*V, 1e-14*V);
    EXPECT_EQ(porePressure::sphereCapVolume(R, R), 0.0);
    EXPECT_NEAR(porePressure::sphereCapVolume(R, -R), V, 1e-14*V);
    // Cap of height H = R - h: pi H^2 (3R - H)/3
    const double h = 0.3*R, H = R - h;
    EXPECT_NEAR(porePressure::sphereCapVolume(R, h), pi*H*H*(3*R - H)/3.0, 1e-14*V);
}

TEST(StrainReadings, SolidFractionSeesAnAdvancingWall)
{
    dem::Particles p;
    p.add(dem::Vec3(0, 0, 0), r, density);
    Walls walls;
    walls.push_back(std::make_unique<dem::PlaneWall>("w", dem::Vec3::Zero(), dem::Vec3(0, 0, -1), wallContact()));
    walls[0]->setPosition(-0.012);  // plane z = 0.012, normal towards the ball
    porePressure::MeasurementSphereParameters par;
    par.strainMeasure = porePressure::MeasurementSphereParameters::StrainMeasure::solidFraction;
    porePressure::MeasurementSpheres ms(par);
    const double R = 2*r, V = 4.0/3.0*pi*R*R*R;
    ms.update(p, walls, 1e-5);  // first step: reference solid fraction, no strain
    EXPECT_EQ(ms.pressure()[0], 0.0);
    const double vin0 = V - porePressure::sphereCapVolume(R, 0.012);
    walls[0]->setPosition(-0.010);
    ms.update(p, walls, 1e-5);
    const double vin1 = V - porePressure::sphereCapVolume(R, 0.010);
    const double expected = par.waterModulus*std::log(vin0/vin1);
    EXPECT_GT(expected, 0.0);
    EXPECT_NEAR(ms.pressure()[0], expected, 1e-12*expected);
}

TEST(StrainReadings, VolumeBalanceSetsTheMeanAndKeepsDifferences)
{
    std::mt19937_64 gen(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    dem::Particles p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) p.add(1.9*r*dem::Vec3(i, j, k), r, density);
    for (auto& v : p.v) v = 0.01*dem::Vec3(u(gen), u(gen), u(gen));
    Walls walls;
    porePressure::MeasurementSphereParameters par;
    par.drained = false;  // no exchange: pressures are the strain increments only
    porePressure::MeasurementSpheres plain(par);
    par.volumeBalance = porePressure::MeasurementSphereParameters::VolumeBalance::specimen;
    porePressure::MeasurementSpheres balanced(par);
    const double dt = 1e-5, target = 3.0e-6;
    plain.update(p, walls, dt);
    balanced.setMeanStrainIncrement(target);
    balanced.update(p, walls, dt);
    double mean = 0.0;
    for (double e : balanced.volumetricStrainIncrement()) mean += e;  // equal spheres
    mean /= balanced.size();
    EXPECT_NEAR(mean, target, 1e-12*target);
    EXPECT_NEAR(balanced.meanPressure(), par.waterModulus*target, 1e-9*par.waterModulus*target);
    const double shift = balanced.pressure()[0] - plain.pressure()[0];
    EXPECT_GT(std::abs(plain.pressure()[0] - plain.pressure()[1]), 1e-3);  // non-affine: spheres differ
    for (std::size_t a = 0; a < p.size(); ++a)
        EXPECT_NEAR(balanced.pressure()[a] - plain.pressure()[a], shift, 1e-9*std::abs(shift)) << a;
    // Used once: the next update without a new target is not shifted
    plain.update(p, walls, dt);
    balanced.update(p, walls, dt);
    EXPECT_NEAR(balanced.pressure()[5] - plain.pressure()[5], shift, 1e-9*std::abs(shift));
}

TEST(StrainReadings, PoreStrainDividesByPorosity)
{
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    dem::Particles p;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) p.add(1.9*r*dem::Vec3(i, j, k), r, density);
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -0.5*p.x[i] + 0.01*dem::Vec3(u(gen), u(gen), u(gen));
    Walls walls;
    porePressure::MeasurementSphereParameters par;
    par.drained = false;
    porePressure::MeasurementSpheres sphere(par);
    par.waterStrain = porePressure::MeasurementSphereParameters::WaterStrain::pores;
    porePressure::MeasurementSpheres pores(par);
    pores.setPorosity(0.4);
    EXPECT_DOUBLE_EQ(pores.waterStiffness(), par.waterModulus/0.4);
    sphere.update(p, walls, 1e-5);
    pores.update(p, walls, 1e-5);
    for (std::size_t a = 0; a < p.size(); ++a)
        EXPECT_NEAR(pores.pressure()[a], sphere.pressure()[a]/0.4, 1e-12*std::abs(sphere.pressure()[a]/0.4)) << a;
    EXPECT_THROW(pores.setPorosity(0.0), dem::Error);
    EXPECT_THROW(pores.setPorosity(1.5), dem::Error);
}

TEST(StrainReadings, UnknownNamesListTheValidOnes)
{
    try
    {
        porePressure::parseStrainMeasure("fit");
        FAIL() << "no error";
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("velocityFit solidFraction"), std::string::npos) << e.what();
    }
    EXPECT_THROW(porePressure::parseWallElements("frictional"), dem::Error);
    EXPECT_THROW(porePressure::parseVolumeBalance("global"), dem::Error);
    EXPECT_THROW(porePressure::parseWaterStrain("skeleton"), dem::Error);
    EXPECT_EQ(porePressure::parseVolumeBalance("specimen"),
              porePressure::MeasurementSphereParameters::VolumeBalance::specimen);
}
