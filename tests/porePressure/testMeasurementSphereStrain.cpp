// Measurement spheres, strain (MeasurementSphereStrain.cpp), on lattices
// (measurementSphereTestHelpers.hpp):
//   compression  v = -rate x, integrated kinematically: P = Ew eps_v in every
//                sphere to 1 % (no walls), and in the spheres no wall cuts
//                with the 6 walls following the field; also with a coupling
//                interval (mean velocities over the interval)
//   rank         1, 2, 3 (coplanar) and coincident elements: finite results,
//                the expected rank and 1D stretching rate
#include "measurementSphereTestHelpers.hpp"

#include <gtest/gtest.h>

using namespace msTest;

TEST(MeasurementSpheres, UniformCompressionGivesEwTimesVolumetricStrain)
{
    dem::Particles p = lattice(5);
    Walls walls;
    porePressure::MeasurementSpheres ms;
    const double epsV = compress(ms, p, walls, 1.0, 1.0e-5, 100);  // 0.1 % axial per direction
    const double expected = ms.parameters().waterModulus*epsV;
    ASSERT_EQ(ms.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_NEAR(ms.pressure()[i], expected, 0.01*expected) << "sphere " << i;
        EXPECT_EQ(ms.fitRank()[i], 3);
    }
    EXPECT_GT(ms.elementCount()[62], 6);  // the centre ball and its face neighbours
}

// couplingInterval 10: the fit of each ball's displacement over 10 steps is
// exact for the affine motion too. After 100 steps of motion, the update at
// call 101 has seen all of it: P = Ew eps_v(100 steps) to 1 %.

TEST(MeasurementSpheres, CouplingIntervalGivesEwTimesVolumetricStrain)
{
    dem::Particles p = lattice(5);
    Walls walls;
    porePressure::MeasurementSphereParameters par;
    par.couplingInterval = 10;
    porePressure::MeasurementSpheres ms(par);
    const double epsV = compress(ms, p, walls, 1.0, 1.0e-5, 100);
    resetForces(p, walls);
    ms.update(p, walls, 1.0e-5);  // call 101: an update, of the positions after 100 steps
    const double expected = par.waterModulus*epsV;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_NEAR(ms.pressure()[i], expected, 0.01*expected) << "sphere " << i;
        EXPECT_EQ(ms.fitRank()[i], 3);
    }
}

// Between updates every ball keeps the pore force of the last update, by
// id, also after the particles are reordered (the neighbour sort); the
// next update computes new ones.

TEST(MeasurementSpheres, CompressionBetweenWallsInteriorSpheres)
{
    std::vector<bool> interior;
    dem::Particles p = lattice(6, &interior);
    Walls walls;
    const dem::ContactModel contact = wallContact();
    const double X = 2.5*a + r;  // walls touch the outer balls
    for (int d = 0; d < 3; ++d)
        for (int s : {-1, 1})
        {
            dem::Vec3 n = dem::Vec3::Zero();
            n[d] = -s;  // into the specimen
            walls.push_back(std::make_unique<dem::PlaneWall>("w", dem::Vec3::Zero(), n, contact));
            walls.back()->setPosition(-X);
        }
    porePressure::MeasurementSphereParameters par;
    par.drained = false;  // keep the walls' (tangentially rigid) bias out of the interior
    porePressure::MeasurementSpheres ms(par);
    const double epsV = compress(ms, p, walls, 1.0, 1.0e-5, 100);
    const double expected = par.waterModulus*epsV;
    int checked = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        ASSERT_TRUE(std::isfinite(ms.pressure()[i]));
        EXPECT_GT(ms.pressure()[i], 0.0);
        if (!interior[i]) continue;
        EXPECT_NEAR(ms.pressure()[i], expected, 0.01*expected) << "sphere " << i;
        ++checked;
    }
    EXPECT_EQ(checked, 64);
    // The walls were pushed outwards by the pore pressure
    for (const auto& w : walls) EXPECT_GT(w->normalForce, 0.0);
}

TEST(MeasurementSpheres, RankDeficientSpheresStayFinite)
{
    const double u = 0.01, dt = 1e-5;
    // One isolated ball: no gradient at all
    {
        dem::Particles p;
        p.add(dem::Vec3::Zero(), r, density, dem::Vec3(0.3, -0.2, 0.1));
        Walls walls;
        porePressure::MeasurementSpheres ms;
        ms.update(p, walls, dt);
        EXPECT_EQ(ms.fitRank()[0], 0);
        EXPECT_EQ(ms.pressure()[0], 0.0);
    }
    // Two approaching balls: rank 1, stretching rate -2u/a along the line
    {
        dem::Particles p;
        p.add(dem::Vec3::Zero(), r, density, dem::Vec3(u, 0, 0));
        p.add(dem::Vec3(a, 0, 0), r, density, dem::Vec3(-u, 0.5*u, 0));
        Walls walls;
        porePressure::MeasurementSpheres ms;
        ms.update(p, walls, dt);
        for (int i = 0; i < 2; ++i)
        {
            EXPECT_EQ(ms.fitRank()[i], 1);
            EXPECT_NEAR(ms.volumetricStrainIncrement()[i], 2*u/a*dt, 1e-12*u/a*dt);
            EXPECT_TRUE(std::isfinite(p.force[i].norm()));
        }
    }
    // Three coplanar balls: rank 2, finite
    {
        dem::Particles p;
        p.add(dem::Vec3::Zero(), r, density, dem::Vec3(u, u, 0));
        p.add(dem::Vec3(a, 0, 0), r, density, dem::Vec3(-u, 0, u));
        p.add(dem::Vec3(0, a, 0), r, density, dem::Vec3(0, -u, -u));
        Walls walls;
        porePressure::MeasurementSpheres ms;
        ms.update(p, walls, dt);
        EXPECT_EQ(ms.fitRank()[0], 2);
        for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(std::isfinite(ms.pressure()[i]));
    }
    // Coincident elements: M = 0
    {
        porePressure::StrainRateAccumulator acc;
        acc.add(dem::Vec3(1, 2, 3), dem::Vec3(1, 0, 0));
        acc.add(dem::Vec3(1, 2, 3), dem::Vec3(-1, 0, 0));
        const porePressure::StrainRateFit f = acc.fit();
        EXPECT_EQ(f.rank, 0);
        EXPECT_EQ(f.volumetricRate(), 0.0);
        dem::Particles p;
        p.add(dem::Vec3::Zero(), r, density, dem::Vec3(u, 0, 0));
        p.add(dem::Vec3::Zero(), r, density, dem::Vec3(-u, 0, 0));
        Walls walls;
        porePressure::MeasurementSpheres ms;
        ms.update(p, walls, dt);
        for (std::size_t i = 0; i < 2; ++i)
        {
            EXPECT_TRUE(std::isfinite(ms.pressure()[i]));
            EXPECT_TRUE(std::isfinite(p.force[i].norm()));
        }
    }
}
