// Measurement spheres, forces (MeasurementSphereForces.cpp):
//   forces       a uniform P: zero net force on interior balls (1e-12 of
//                P pi r^2), outward on corners; a plane wall cut at distance
//                L receives P pi (R^2 - L^2) in force and normalForce
//   effective    poreForces effectiveStress: a uniform P loads no ball and
//                each wall with P A; a linear field gives the paper's total
//   held         couplingInterval > 1: the forces of an update follow their
//                balls (by id) across a reordering until the next update
#include "measurementSphereTestHelpers.hpp"

#include <gtest/gtest.h>

using namespace msTest;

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
