// The measurement spheres' own linked-cell grid (SpherePairCandidates): on a
// random polydisperse cloud, the candidates at a build are exactly the
// brute-force pairs closer than R_a + R_b + skin (a < b, sorted); the list is
// stale only after a move beyond skin/2, a radius change or invalidate(); a
// single ball or none gives no pairs.
#include "porePressure/SpherePairCandidates.hpp"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace
{
dem::Particles cloud(std::size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 0.1), ur(0.002, 0.004);
    dem::Particles p;
    for (std::size_t i = 0; i < n; ++i) p.add(dem::Vec3(u(rng), u(rng), 0.5*u(rng)), ur(rng), 2650.0);
    return p;
}

std::vector<double> sphereRadii(const dem::Particles& p, double ratio)
{
    std::vector<double> R;
    for (const double r : p.radius) R.push_back(ratio*r);
    return R;
}

std::vector<std::pair<std::size_t, std::size_t>> bruteForce(const dem::Particles& p, const std::vector<double>& R,
                                                            double skin)
{
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t a = 0; a < p.size(); ++a)
        for (std::size_t b = a + 1; b < p.size(); ++b)
        {
            const double reach = R[a] + R[b] + skin;
            if ((p.x[b] - p.x[a]).squaredNorm() < reach*reach) pairs.emplace_back(a, b);
        }
    return pairs;
}
}

TEST(SpherePairCandidates, BuildMatchesBruteForce)
{
    for (unsigned seed : {1u, 2u, 3u})
    {
        const dem::Particles p = cloud(600, seed);
        const std::vector<double> R = sphereRadii(p, 2.0);
        porePressure::SpherePairCandidates c;
        EXPECT_TRUE(c.stale(p));
        c.build(p, R);
        double rmax = 0.0;
        for (const double r : p.radius) rmax = std::max(rmax, r);
        EXPECT_EQ(c.skin(), 0.25*rmax);
        EXPECT_EQ(c.pairs(), bruteForce(p, R, c.skin()));
        EXPECT_FALSE(c.pairs().empty());
    }
}

TEST(SpherePairCandidates, StaleAfterMovesRadiiOrInvalidate)
{
    dem::Particles p = cloud(200, 7);
    porePressure::SpherePairCandidates c;
    c.build(p, sphereRadii(p, 2.0));
    EXPECT_FALSE(c.stale(p));
    p.x[5][0] += 0.45*c.skin();          // below skin/2
    EXPECT_FALSE(c.stale(p));
    p.x[5][0] += 0.1*c.skin();           // beyond
    EXPECT_TRUE(c.stale(p));
    c.build(p, sphereRadii(p, 2.0));
    EXPECT_FALSE(c.stale(p));
    p.radius[3] *= 1.01;
    EXPECT_TRUE(c.stale(p));
    c.build(p, sphereRadii(p, 2.0));
    c.invalidate();
    EXPECT_TRUE(c.stale(p));
}

TEST(SpherePairCandidates, FewBallsNoPairs)
{
    dem::Particles p;
    porePressure::SpherePairCandidates c;
    c.build(p, {});
    EXPECT_TRUE(c.pairs().empty());
    p.add(dem::Vec3(0, 0, 0), 0.001, 2650.0);
    c.build(p, sphereRadii(p, 2.0));
    EXPECT_TRUE(c.pairs().empty());
    EXPECT_FALSE(c.stale(p));
}
