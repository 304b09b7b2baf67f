// The per-update shortcuts of the measurement spheres give the results of a
// full search, bit for bit: a persistent MeasurementSpheres (candidate pairs
// and wall cuts kept between updates, rebuilt after a move beyond the skin)
// against a fresh one every step (everything searched anew), on a jittered
// polydisperse lattice in a box of plane walls and a cylinder that move by
// many skins; and the accumulator's pair and offset adds against add().
#include "measurementSphereTestHelpers.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace
{
using namespace msTest;

bool sameBits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

dem::Particles jittered(int n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> j(-0.15*r, 0.15*r), rr(0.8*r, 1.1*r);
    dem::Particles p;
    const double c = 0.5*(n - 1);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k)
            for (int l = 0; l < n; ++l)
                p.add(a*dem::Vec3(i - c, k - c, l - c) + dem::Vec3(j(rng), j(rng), j(rng)), rr(rng), density);
    return p;
}
}

TEST(MeasurementSphereReuse, SameAsAFullSearchEveryStep)
{
    const int n = 7;
    dem::Particles p = jittered(n, 3);
    const double half = 0.5*(n - 1)*a + 1.2*r;
    Walls walls;
    walls.push_back(std::make_unique<dem::PlaneWall>("bottom", dem::Vec3(0, 0, -half), dem::Vec3(0, 0, 1), wallContact()));
    walls.push_back(std::make_unique<dem::PlaneWall>("top", dem::Vec3(0, 0, half), dem::Vec3(0, 0, -1), wallContact()));
    walls.push_back(std::make_unique<dem::CylinderWall>("cylinder", dem::Vec3::Zero(), dem::Vec3(0, 0, 1), 1.4*half,
                                                        dem::CylinderWall::Side::inside, wallContact()));
    porePressure::MeasurementSphereParameters par;
    par.wallElements = porePressure::MeasurementSphereParameters::WallElements::wallVelocity;
    porePressure::MeasurementSpheres kept(par);
    std::mt19937 rng(5);
    std::normal_distribution<double> g(0.0, 1.0);
    const double dt = 1e-4;
    for (int step = 0; step < 200; ++step)
    {
        // Random velocities, walls closing in: in the first half the balls
        // move by several skins (skin = r_max/4, pair candidates rebuilt),
        // in the second hardly at all while the walls move on by several
        // skins (the wall cuts' own rebuild)
        for (std::size_t i = 0; i < p.size(); ++i) p.v[i] = (step < 100 ? 1.0 : 0.001)*dem::Vec3(g(rng), g(rng), g(rng));
        walls[0]->setRate(0.5);
        walls[1]->setRate(0.5);
        walls[2]->setRate(-0.5);
        porePressure::MeasurementSpheres fresh(par);
        kept.findElements(p, walls);
        fresh.findElements(p, walls);
        ASSERT_EQ(kept.pairCount(), fresh.pairCount()) << "step " << step;
        ASSERT_TRUE(sameBits(kept.stableTimeStep(), fresh.stableTimeStep())) << "step " << step;
        kept.setUniformPressure(0.0);
        fresh.setUniformPressure(0.0);
        kept.addStrainPressure(p, dt);
        fresh.addStrainPressure(p, dt);
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            ASSERT_EQ(kept.elementCount()[i], fresh.elementCount()[i]) << "step " << step << " sphere " << i;
            ASSERT_TRUE(sameBits(kept.pressure()[i], fresh.pressure()[i])) << "step " << step << " sphere " << i;
        }
        // Forces of the same pressures on balls and walls
        resetForces(p, walls);
        kept.applyForces(p, walls);
        std::vector<dem::Vec3> fk = p.force;
        std::vector<double> wk;
        for (auto& w : walls) wk.push_back(w->normalForce);
        resetForces(p, walls);
        fresh.applyForces(p, walls);
        for (std::size_t i = 0; i < p.size(); ++i)
            for (int d = 0; d < 3; ++d) ASSERT_TRUE(sameBits(fk[i][d], p.force[i][d])) << "step " << step;
        for (std::size_t w = 0; w < walls.size(); ++w) ASSERT_TRUE(sameBits(wk[w], walls[w]->normalForce));
        for (std::size_t i = 0; i < p.size(); ++i) p.x[i] += dt*p.v[i];
        for (auto& w : walls) w->advance(dt);
    }
}

TEST(MeasurementSphereReuse, AccumulatorShortcutsEqualAdd)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto vec = [&] { return dem::Vec3(u(rng), u(rng), u(rng)); };
    for (int trial = 0; trial < 200; ++trial)
    {
        const dem::Vec3 xa = vec(), xb = 0.5*vec(), va = vec(), vb = vec();
        porePressure::StrainRateAccumulator A, B, A2, B2;
        A.add(xa, va);
        B.add(xb, vb);
        A2.start(xa, va);
        B2.start(xb, vb);
        for (int e = 0; e < 6; ++e)
        {
            const dem::Vec3 x = xa + 0.3*vec(), v = vec();
            A.add(x, v);
            A2.addOffset(x - xa, v);
            B.add(x, v);
            B2.addOffset(-(xb - x), v);
        }
        A.add(xb, vb);
        B.add(xa, va);
        porePressure::StrainRateAccumulator::addPair(A2, B2, xb - xa, vb, va);
        const porePressure::StrainRateFit fa = A.fit(), fa2 = A2.fit(), fb = B.fit(), fb2 = B2.fit();
        ASSERT_EQ(fa.elements, fa2.elements);
        ASSERT_EQ(fb.elements, fb2.elements);
        for (int i = 0; i < 9; ++i)
        {
            ASSERT_TRUE(sameBits(fa.gradient.data()[i], fa2.gradient.data()[i])) << trial;
            ASSERT_TRUE(sameBits(fb.gradient.data()[i], fb2.gradient.data()[i])) << trial;
        }
    }
}
