// Measurement-sphere pore pressure (Okada & Ochiai 2007, eqs 1-9), on
// lattices of balls of r = 7.5 mm at spacing 1.9 r, so that each default
// sphere (R = 2r) holds its ball and its 6 face neighbours:
//   compression  v = -rate x, integrated kinematically: P = Ew eps_v in every
//                sphere to 1 % (no walls), and in the spheres no wall cuts
//                with the 6 walls following the field
//   forces       a uniform P: zero net force on interior balls (1e-12 of
//                P pi r^2), outward on corners; a plane wall cut at distance
//                L receives P pi (R^2 - L^2) in force and normalForce
//   effective    poreForces effectiveStress: a uniform P loads no ball and
//                each wall with P A; a linear field gives the paper's total
//   Darcy        random pressures: stored water volume sum V P / Ew and net
//                inflow conserved to round-off; two spheres relax to the mean
//                as (1 - 2 Ew c dt / V)^n, and sub-cycling at 10x the limit
//                does not overshoot
//   rank         1, 2, 3 (coplanar) and coincident elements: finite results,
//                the expected rank and 1D stretching rate
//   stability    rho g L^2 / (6 k Ew) for the paper's values, and the
//                Gershgorin limit of two spheres
#include "porePressure/MeasurementSpheres.hpp"
#include "porePressure/StrainRateFit.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double r = 0.0075;
constexpr double a = 1.9*r;
constexpr double density = 2650.0;

using Walls = std::vector<std::unique_ptr<dem::Wall>>;

// Walls need a valid contact law; the contacts themselves are not evaluated here.
dem::ContactModel wallContact()
{
    dem::ContactModel c;
    c.kn = 5.0e6;
    return c;
}

// n^3 balls centred on the origin; `interior` marks balls not on the faces.
dem::Particles lattice(int n, std::vector<bool>* interior = nullptr)
{
    dem::Particles p;
    const double c = 0.5*(n - 1);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k)
            {
                p.add(a*dem::Vec3(i - c, j - c, k - c), r, density);
                if (interior) interior->push_back(i > 0 && j > 0 && k > 0 && i < n - 1 && j < n - 1 && k < n - 1);
            }
    return p;
}

void resetForces(dem::Particles& p, Walls& walls)
{
    for (auto& f : p.force) f.setZero();
    for (auto& w : walls) w->resetForces();
}

// Uniform compression v = -rate x of `steps` steps; returns eps_v = 1 - V/V0.
double compress(porePressure::MeasurementSpheres& ms, dem::Particles& p, Walls& walls,
                double rate, double dt, int steps)
{
    double stretch = 1.0;
    for (int s = 0; s < steps; ++s)
    {
        for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -rate*p.x[i];
        for (auto& w : walls) w->setRate(-rate*w->position());  // planes through the origin
        resetForces(p, walls);
        ms.update(p, walls, dt);
        for (std::size_t i = 0; i < p.size(); ++i) p.x[i] += dt*p.v[i];
        for (auto& w : walls) w->advance(dt);
        stretch *= 1.0 - rate*dt;
    }
    return 1.0 - stretch*stretch*stretch;
}
}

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
TEST(MeasurementSpheres, CouplingIntervalHoldsForcesByParticle)
{
    dem::Particles p = lattice(4);
    Walls walls;
    porePressure::MeasurementSphereParameters par;
    par.couplingInterval = 5;
    par.drained = false;
    porePressure::MeasurementSpheres ms(par);
    compress(ms, p, walls, 1.0, 1.0e-5, 5);  // calls 1 (reference) to 5
    resetForces(p, walls);
    for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = -p.x[i];
    ms.update(p, walls, 1.0e-5);  // call 6: the first update with strain
    std::vector<dem::Vec3> byId(p.size());
    double largest = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        byId[p.id[i]] = p.force[i];
        largest = std::max(largest, p.force[i].norm());
    }
    ASSERT_GT(largest, 0.0);  // the corner balls are pushed out
    const std::vector<double> pressureById = [&] {
        std::vector<double> P(p.size());
        for (std::size_t i = 0; i < p.size(); ++i) P[p.id[i]] = ms.pressure()[i];
        return P;
    }();

    std::vector<std::size_t> order(p.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = order.size() - 1 - i;
    p.reorder(order);
    for (int call = 7; call <= 10; ++call)
    {
        resetForces(p, walls);
        ms.update(p, walls, 1.0e-5);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            ASSERT_EQ(p.force[i], byId[p.id[i]]) << "call " << call << ", ball " << p.id[i];
            ASSERT_EQ(ms.pressure()[i], pressureById[p.id[i]]);
            ASSERT_EQ(ms.fitRank()[i], 3);
        }
    }
    // Call 11 updates: the lattice has not moved since call 6, so no strain,
    // and the pressures (undrained) and forces stay those of call 6
    resetForces(p, walls);
    ms.update(p, walls, 1.0e-5);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_NEAR(ms.pressure()[i], pressureById[p.id[i]], 1e-9*std::abs(pressureById[p.id[i]]));
        EXPECT_LT((p.force[i] - byId[p.id[i]]).norm(), 1e-9*largest);
    }
}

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

TEST(MeasurementSpheres, UniformPressureNoNetForceOnInteriorBalls)
{
    std::vector<bool> interior;
    dem::Particles p = lattice(5, &interior);
    Walls walls;
    porePressure::MeasurementSpheres ms;
    ms.findElements(p, walls);
    const double P = 1.0e4;
    ms.setUniformPressure(P);
    resetForces(p, walls);
    ms.applyForces(p, walls);
    const double scale = P*pi*r*r;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (interior[i]) EXPECT_LT(p.force[i].norm(), 1e-12*scale) << "ball " << i;
        else EXPECT_GT(p.force[i].dot(p.x[i]), 0.0) << "ball " << i;  // outward
    }
    // A corner ball is pushed outwards by the spheres of its 3 axis neighbours
    // (at 1.9 r) and of its 3 face-diagonal neighbours (at 2.69 r < R + r =
    // 3 r; the body diagonal, 3.29 r, does not reach): (1 + sqrt 2)(1,1,1).
    EXPECT_NEAR(p.force[0].norm(), std::sqrt(3.0)*(1.0 + std::sqrt(2.0))*scale, 1e-12*scale);
}

// poreForces effectiveStress: a uniform P in a box of six walls loads no
// ball at all and each wall with exactly P x its area; a pressure gradient
// gives every pair the same net force as the paper's eqs 6 (so the total
// force on the balls is the paper's), shared by the two balls.
TEST(MeasurementSpheres, EffectiveStressUniformPressureLoadsOnlyTheWalls)
{
    dem::Particles p = lattice(5);
    Walls walls;
    const double X = 2.0*a + r;  // walls touch the outer balls
    for (int d = 0; d < 3; ++d)
        for (int s : {-1, 1})
        {
            dem::Vec3 n = dem::Vec3::Zero();
            n[d] = -s;
            walls.push_back(std::make_unique<dem::PlaneWall>("w", dem::Vec3::Zero(), n, wallContact()));
            walls.back()->setPosition(-X);
        }
    porePressure::MeasurementSphereParameters par;
    par.poreForces = porePressure::MeasurementSphereParameters::PoreForces::effectiveStress;
    porePressure::MeasurementSpheres ms(par);
    ms.findElements(p, walls);
    const double P = 1.0e4, area = 4.0*X*X;
    ms.setUniformPressure(P);
    resetForces(p, walls);
    EXPECT_THROW(ms.applyForces(p, walls), dem::Error);  // no wall areas given
    ms.setWallAreas(std::vector<double>(6, area));
    resetForces(p, walls);
    ms.applyForces(p, walls);
    for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_LT(p.force[i].norm(), 1e-12*P*pi*r*r) << "ball " << i;
    for (const auto& w : walls)
    {
        EXPECT_NEAR(w->normalForce, P*area, 1e-12*P*area);
        const dem::Vec3 n = w->closestPoint(dem::Vec3::Zero()).normal;  // into the box
        EXPECT_NEAR(w->force.dot(n), -P*area, 1e-12*P*area);
    }

    // The paper's forces for comparison: the walls get the overlapping discs
    // (more than P A here) and the outer balls are pushed outwards.
    porePressure::MeasurementSpheres paper;
    paper.findElements(p, walls);
    paper.setUniformPressure(P);
    resetForces(p, walls);
    paper.applyForces(p, walls);
    EXPECT_GT(walls[0]->normalForce, 1.2*P*area);
    EXPECT_GT(p.force[0].norm(), P*pi*r*r);

    // A linear pressure field: the total force on the balls is the paper's.
    auto totalBallForce = [&](porePressure::MeasurementSpheres& m) {
        m.findElements(p, walls);
        for (std::size_t i = 0; i < p.size(); ++i) m.setPressure(i, P*(1.0 + p.x[i].x()/a));
        resetForces(p, walls);
        m.applyForces(p, walls);
        dem::Vec3 f = dem::Vec3::Zero();
        for (const auto& fi : p.force) f += fi;
        return f;
    };
    const dem::Vec3 fPaper = totalBallForce(paper), fEff = totalBallForce(ms);
    EXPECT_LT(fPaper.x(), 0.0);  // from high to low pressure
    EXPECT_NEAR(fEff.x(), fPaper.x(), 1e-12*std::abs(fPaper.x()));
    EXPECT_NEAR(fEff.y(), 0.0, 1e-9*std::abs(fPaper.x()));
}

TEST(MeasurementSpheres, WallForceFromCutDisc)
{
    dem::Particles p;
    p.add(dem::Vec3(0, 0, 0.012), r, density);
    Walls walls;
    walls.push_back(std::make_unique<dem::PlaneWall>("bottom", dem::Vec3::Zero(), dem::Vec3::UnitZ(), wallContact()));
    porePressure::MeasurementSpheres ms;
    ms.findElements(p, walls);
    const double P = 2.0e4, R = 2*r, L = 0.012;
    ms.setUniformPressure(P);
    resetForces(p, walls);
    ms.applyForces(p, walls);
    const double F = P*pi*(R*R - L*L);
    EXPECT_NEAR(walls[0]->normalForce, F, 1e-12*F);
    EXPECT_NEAR(walls[0]->force.z(), -F, 1e-12*F);  // pushed away from the ball
    EXPECT_LT(p.force[0].norm(), 1e-300);           // the ball's own sphere does not push it
}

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

TEST(MeasurementSpheres, StabilityLimit)
{
    // rho_w g L^2 / (6 k Ew) = 1000 * 9.81 * 0.015^2 / (6 * 1e-3 * 2.1e6)
    const double dt = porePressure::diffusionStabilityLimit(1000.0, 9.81, 0.015, 1.0e-3, 2.1e6);
    EXPECT_NEAR(dt, 1.7517857e-4, 1e-6*1.7517857e-4);
}

TEST(MeasurementSpheres, BadParametersAreRefused)
{
    porePressure::MeasurementSphereParameters p;
    p.waterModulus = 0.0;
    EXPECT_THROW(porePressure::MeasurementSpheres ms(p), dem::Error);
    porePressure::MeasurementSphereParameters q;
    q.couplingInterval = 0;
    try
    {
        porePressure::MeasurementSpheres ms(q);
        ADD_FAILURE() << "couplingInterval 0 accepted";
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("couplingInterval must be >= 1"), std::string::npos) << e.what();
    }
}
