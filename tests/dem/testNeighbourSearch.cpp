// The Verlet list against brute force on a dense polydisperse packing in a
// box of six plane walls:
//   - at a build, the candidate pairs are exactly {d < r_i + r_j + skin} and the
//     candidate wall contacts exactly {distance - r < skin};
//   - the touching pairs seen through the list (World::forEachContact, and the
//     list rows + an overlap check) are exactly the brute-force O(N^2) set, after
//     moves below the skin criterion (no rebuild), after larger moves (rebuild)
//     and with the particles reordered at every build;
//   - the candidate count per particle stays bounded (O(N) list);
//   - contact history survives a rebuild with reordering, keyed by ids.
// All comparisons are exact (set equality, bitwise history): the list must not
// lose or invent a single pair.
#include "dem/Error.hpp"
#include "dem/World.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace
{
using dem::Vec3;
using dem::ParticleId;
using Pair = std::pair<ParticleId, ParticleId>;

constexpr double meanRadius = 1.0;
constexpr double skin = 0.3;
constexpr double L = 26.5;  // box side: 2000 spheres at a solid fraction of ~0.4

Pair ordered(ParticleId a, ParticleId b) { return a < b ? Pair(a, b) : Pair(b, a); }

// Random sequential addition with overlaps up to 10% of r_i + r_j; centres
// within 0.9 r of the walls so that some spheres overlap the walls too. A coarse
// grid (cell 2 r_max) keeps the generation fast; the checks below are brute force.
void fillBox(dem::World& world, std::mt19937_64& rng, std::size_t target)
{
    std::uniform_real_distribution<double> radiusDist(0.8*meanRadius, 1.2*meanRadius);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double h = 2.4*meanRadius;
    const int nc = static_cast<int>(L/h) + 1;
    std::vector<std::vector<std::size_t>> grid(static_cast<std::size_t>(nc*nc*nc));
    auto cell = [&](double c) { return std::min(nc - 1, static_cast<int>(c/h)); };
    auto& p = world.particles;
    for (std::size_t attempt = 0; attempt < 2000*target && p.size() < target; ++attempt)
    {
        const double r = radiusDist(rng);
        const double lo = 0.9*r, hi = L - 0.9*r;
        const Vec3 x(lo + (hi - lo)*unit(rng), lo + (hi - lo)*unit(rng), lo + (hi - lo)*unit(rng));
        const int cx = cell(x.x()), cy = cell(x.y()), cz = cell(x.z());
        bool ok = true;
        for (int z = std::max(0, cz - 1); z <= std::min(nc - 1, cz + 1) && ok; ++z)
            for (int y = std::max(0, cy - 1); y <= std::min(nc - 1, cy + 1) && ok; ++y)
                for (int xx = std::max(0, cx - 1); xx <= std::min(nc - 1, cx + 1) && ok; ++xx)
                    for (std::size_t j : grid[static_cast<std::size_t>(xx + nc*(y + nc*z))])
                    {
                        const double lim = 0.9*(r + p.radius[j]);
                        if ((p.x[j] - x).squaredNorm() < lim*lim) { ok = false; break; }
                    }
        if (!ok) continue;
        grid[static_cast<std::size_t>(cx + nc*(cy + nc*cz))].push_back(p.size());
        p.add(x, r, 2500.0);
    }
}

void addBox(dem::World& world)
{
    dem::ContactModel m;
    m.kn = 1.0;
    world.addWall<dem::PlaneWall>("x-", Vec3::Zero(), Vec3::UnitX(), m);
    world.addWall<dem::PlaneWall>("x+", Vec3(L, 0.0, 0.0), -Vec3::UnitX(), m);
    world.addWall<dem::PlaneWall>("y-", Vec3::Zero(), Vec3::UnitY(), m);
    world.addWall<dem::PlaneWall>("y+", Vec3(0.0, L, 0.0), -Vec3::UnitY(), m);
    world.addWall<dem::PlaneWall>("z-", Vec3::Zero(), Vec3::UnitZ(), m);
    world.addWall<dem::PlaneWall>("z+", Vec3(0.0, 0.0, L), -Vec3::UnitZ(), m);
}

struct PairSets
{
    std::set<Pair> particles;  // (id, id)
    std::set<Pair> walls;      // (id, wall index)
};

// Brute force. The cut-off is evaluated as the list does, (r_a + skin) + r_b with
// a the smaller id, so that ties round identically.
PairSets bruteForce(const dem::World& world, double cutSkin)
{
    const auto& p = world.particles;
    PairSets s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
        {
            const std::size_t a = p.id[i] < p.id[j] ? i : j, b = a == i ? j : i;
            const double cut = (p.radius[a] + cutSkin) + p.radius[b];
            const double d2 = (p.x[b] - p.x[a]).squaredNorm();
            if (d2 < cut*cut) s.particles.insert(ordered(p.id[i], p.id[j]));
        }
    for (std::size_t w = 0; w < world.walls.size(); ++w)
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double gap = world.walls[w]->closestPoint(p.x[i]).distance - p.radius[i];
            if (cutSkin > 0.0 ? gap < cutSkin : gap < 0.0)
                s.walls.insert(Pair(p.id[i], static_cast<ParticleId>(w)));
        }
    return s;
}

// The candidates stored in the list.
PairSets candidates(const dem::World& world)
{
    const auto& p = world.particles;
    const auto& nl = world.neighbours();
    PairSets s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (dem::Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            EXPECT_TRUE(s.particles.insert(ordered(p.id[i], p.id[nl.partner[k]])).second) << "duplicate pair";
    for (const auto& wc : nl.wallContacts)
        EXPECT_TRUE(s.walls.insert(Pair(p.id[wc.particle], wc.wall)).second) << "duplicate wall contact";
    return s;
}

// Touching pairs as seen through World::forEachContact.
PairSets touchingViaWorld(const dem::World& world)
{
    const auto& p = world.particles;
    PairSets s;
    world.forEachContact([&](const dem::ContactRecord& c) {
        const bool fresh = c.wall ? s.walls.insert(Pair(p.id[c.a], static_cast<ParticleId>(c.b))).second
                                  : s.particles.insert(ordered(p.id[c.a], p.id[c.b])).second;
        EXPECT_TRUE(fresh) << "contact visited twice";
    });
    return s;
}

// Touching pairs from the list rows with an explicit overlap check.
PairSets touchingViaList(const dem::World& world)
{
    const auto& p = world.particles;
    const auto& nl = world.neighbours();
    PairSets s;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (dem::Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
        {
            const std::size_t j = nl.partner[k];
            const double rsum = p.radius[i] + p.radius[j];
            if ((p.x[j] - p.x[i]).squaredNorm() < rsum*rsum) s.particles.insert(ordered(p.id[i], p.id[j]));
        }
    for (const auto& wc : nl.wallContacts)
        if (world.walls[wc.wall]->closestPoint(p.x[wc.particle]).distance < p.radius[wc.particle])
            s.walls.insert(Pair(p.id[wc.particle], wc.wall));
    return s;
}

void expectExactTouching(const dem::World& world, const char* stage)
{
    const PairSets truth = bruteForce(world, 0.0);
    const PairSets viaWorld = touchingViaWorld(world);
    const PairSets viaList = touchingViaList(world);
    std::printf("  %-28s touching pairs %zu (brute force %zu), wall contacts %zu (%zu)\n", stage,
                viaWorld.particles.size(), truth.particles.size(), viaWorld.walls.size(), truth.walls.size());
    EXPECT_TRUE(viaWorld.particles == truth.particles) << stage;
    EXPECT_TRUE(viaWorld.walls == truth.walls) << stage;
    EXPECT_TRUE(viaList.particles == truth.particles) << stage;
    EXPECT_TRUE(viaList.walls == truth.walls) << stage;

    // World::contactCounts: each particle's touching contacts, as brute force counts them
    const auto& p = world.particles;
    std::map<ParticleId, int> expected;
    for (const auto& pr : truth.particles) { ++expected[pr.first]; ++expected[pr.second]; }
    for (const auto& pw : truth.walls) ++expected[pw.first];
    const std::vector<int> counts = world.contactCounts();
    ASSERT_EQ(counts.size(), p.size()) << stage;
    int mismatched = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        mismatched += counts[i] != (expected.count(p.id[i]) ? expected[p.id[i]] : 0);
    EXPECT_EQ(mismatched, 0) << stage << ": particles whose contactCounts differs from brute force";
}

void expectExactCandidates(const dem::World& world, const char* stage)
{
    const PairSets truth = bruteForce(world, skin);
    const PairSets list = candidates(world);
    std::printf("  %-28s candidate pairs %zu (brute force %zu), wall candidates %zu (%zu)\n", stage,
                list.particles.size(), truth.particles.size(), list.walls.size(), truth.walls.size());
    EXPECT_TRUE(list.particles == truth.particles) << stage;
    EXPECT_TRUE(list.walls == truth.walls) << stage;
}

void moveRandomly(dem::World& world, std::mt19937_64& rng, double maxDisplacement)
{
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (auto& x : world.particles.x)
    {
        Vec3 d(normal(rng), normal(rng), normal(rng));
        x += (maxDisplacement*unit(rng)/d.norm())*d;
    }
}

class DensePacking : public ::testing::Test
{
protected:
    void SetUp() override
    {
        addBox(world);
        fillBox(world, rng, 2000);
        world.particleContact.kn = 1.0;
        world.neighbours().setSkin(skin);
    }
    bool update(bool force = false) { return world.neighbours().update(world.particles, world.walls, force); }

    dem::World world;
    std::mt19937_64 rng{20240611};
};

TEST_F(DensePacking, ListMatchesBruteForce)
{
    ASSERT_GE(world.particles.size(), 1900u);  // the packing is dense enough to be a test
    double volume = 0.0;
    for (double r : world.particles.radius) volume += 4.18879020478639098*r*r*r;
    std::printf("  %zu spheres, solid fraction %.3f\n", world.particles.size(), volume/(L*L*L));
    EXPECT_TRUE(update());
    EXPECT_EQ(world.neighbours().builds(), 1u);
    expectExactCandidates(world, "first build");
    expectExactTouching(world, "first build");
    const PairSets touching0 = bruteForce(world, 0.0);
    EXPECT_GT(touching0.particles.size(), 500u);  // enough contacts to make the comparison mean something
    EXPECT_GT(touching0.walls.size(), 20u);

    // Moves up to 0.4 skin: 2 x 0.4 < 1, no pair outside the list can touch yet.
    moveRandomly(world, rng, 0.4*skin);
    EXPECT_FALSE(update());
    EXPECT_EQ(world.neighbours().builds(), 1u);
    expectExactTouching(world, "moved 0.4 skin, no rebuild");
    // The move created contacts that were not there at the build.
    std::size_t newPairs = 0;
    for (const auto& pr : bruteForce(world, 0.0).particles) newPairs += touching0.particles.count(pr) == 0;
    std::printf("  new touching pairs since the build: %zu\n", newPairs);
    EXPECT_GT(newPairs, 10u);

    // Moves up to 1.5 skin: the list must rebuild.
    moveRandomly(world, rng, 1.5*skin);
    EXPECT_TRUE(update());
    EXPECT_EQ(world.neighbours().builds(), 2u);
    expectExactCandidates(world, "moved 1.5 skin, rebuilt");
    expectExactTouching(world, "moved 1.5 skin, rebuilt");

    // Moves up to 0.7 skin: two spheres may close 1.4 skin > skin, so this
    // must rebuild too (the criterion is 2 max|dx| >= skin, not max|dx| >= skin).
    moveRandomly(world, rng, 0.7*skin);
    EXPECT_TRUE(update());
    EXPECT_EQ(world.neighbours().builds(), 3u);
    expectExactTouching(world, "moved 0.7 skin, rebuilt");
}

TEST_F(DensePacking, ListStaysExactWhenReorderingEveryBuild)
{
    world.neighbours().setSortInterval(1);
    const std::vector<ParticleId> idsBefore = world.particles.id;
    EXPECT_TRUE(update());
    EXPECT_NE(world.particles.id, idsBefore);  // the particles really were reordered
    expectExactCandidates(world, "sorted build");
    expectExactTouching(world, "sorted build");
    for (int round = 0; round < 2; ++round)
    {
        const std::vector<ParticleId> ids = world.particles.id;
        moveRandomly(world, rng, 4.0*skin);  // reshuffles the cells
        EXPECT_TRUE(update());
        EXPECT_NE(world.particles.id, ids);
        expectExactCandidates(world, "moved 4 skin, sorted build");
        expectExactTouching(world, "moved 4 skin, sorted build");
    }
    // Every id is still there exactly once.
    std::vector<ParticleId> ids = world.particles.id;
    std::sort(ids.begin(), ids.end());
    for (std::size_t k = 0; k < ids.size(); ++k) ASSERT_EQ(ids[k], static_cast<ParticleId>(k));
}

TEST_F(DensePacking, CandidatesPerParticleAreBounded)
{
    update();
    const auto& nl = world.neighbours();
    std::vector<int> count(world.particles.size(), 0);
    for (std::size_t i = 0; i < world.particles.size(); ++i)
        for (dem::Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k) { ++count[i]; ++count[nl.partner[k]]; }
    const int maxCount = *std::max_element(count.begin(), count.end());
    const double mean = 2.0*static_cast<double>(nl.pairCount())/static_cast<double>(world.particles.size());
    std::printf("  candidates per particle: mean %.2f, max %d\n", mean, maxCount);
    // Partners have centres within r_i + r_j + skin <= 2.7 r of a sphere: at 0.11
    // spheres per r^3 that is ~ 4/3 pi 2.3^3 0.11 ~ 5 on average; 30 bounds any
    // particle unless the list degenerates (a cell list gone wrong grows with N).
    EXPECT_LT(maxCount, 30);
    EXPECT_LT(mean, 12.0);
}

// ---------------------------------------------------------------- history

// A cluster of 3 x 3 x 2 spheres pressed together on a floor, spinning and
// sliding against each other; created top layer first and in reverse x order,
// so that the list's cell sort changes their order.
std::unique_ptr<dem::World> makeCluster()
{
    auto world = std::make_unique<dem::World>();
    dem::ContactModel m;
    m.kn = 1.0e5;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = 5.0e4;
    m.mu = 0.5;
    m.rolling = dem::RollingType::linearSpring;
    m.kr = 2.0;
    m.etaR = 2.5e-4;  // rolling damping ratio 0.19 < the normal 0.2: the step is set by the latter
    m.setDampingRatio(0.2);
    world->particleContact = m;
    world->addWall<dem::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), m);
    world->gravity = Vec3(0.0, 0.0, -9.81);

    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // Overlaps of 2-6e-4 r (forces of a few weights): the cluster holds together.
    const double r = 0.01, spacing = 2.0*r*(1.0 - 2.0e-4);
    for (int iz = 1; iz >= 0; --iz)
        for (int iy = 2; iy >= 0; --iy)
            for (int ix = 2; ix >= 0; --ix)
            {
                const Vec3 x(ix*spacing, iy*spacing, r*(1.0 - 2.0e-4) + iz*spacing);
                // slow random translation and spin: relative tangential motion at
                // the contacts, small enough for most of them to stay stuck
                world->particles.add(x, r*(1.0 + 1.0e-4*u(rng)), 2500.0,
                                     Vec3(u(rng), u(rng), u(rng))*2.0e-4, Vec3(u(rng), u(rng), u(rng))*0.02);
            }
    world->neighbours().setSkin(0.2*r);
    world->setTimeStep(0.2*world->criticalTimeStep());
    return world;
}

using History = std::map<Pair, dem::ContactHistory>;

History pairHistory(const dem::World& world)
{
    const auto& p = world.particles;
    const auto& nl = world.neighbours();
    History h;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (dem::Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            if (!nl.history[k].isZero())
            {
                // The pair lives in the row of the smaller id: its orientation is fixed.
                EXPECT_LT(p.id[i], p.id[nl.partner[k]]);
                h[Pair(p.id[i], p.id[nl.partner[k]])] = nl.history[k];
            }
    return h;
}

History wallHistory(const dem::World& world)
{
    History h;
    for (const auto& wc : world.neighbours().wallContacts)
        if (!wc.history.isZero()) h[Pair(world.particles.id[wc.particle], wc.wall)] = wc.history;
    return h;
}

// Bitwise equality of two history maps.
void expectSameHistory(const History& a, const History& b, const char* what)
{
    ASSERT_EQ(a.size(), b.size()) << what;
    for (const auto& [key, ha] : a)
    {
        const auto it = b.find(key);
        ASSERT_TRUE(it != b.end()) << what << ": pair (" << key.first << ", " << key.second << ") lost";
        for (int c = 0; c < 3; ++c)
        {
            EXPECT_EQ(ha.shear[c], it->second.shear[c]) << what << " (" << key.first << ", " << key.second << ")";
            EXPECT_EQ(ha.rolling[c], it->second.rolling[c]) << what << " (" << key.first << ", " << key.second << ")";
        }
    }
}

TEST(ContactHistory, SurvivesRebuildWithReordering)
{
    auto reference = makeCluster();
    auto sorted = makeCluster();
    reference->run(200);
    sorted->run(200);
    const History h0 = pairHistory(*reference);
    const History w0 = wallHistory(*reference);
    std::printf("  stored histories: %zu pairs, %zu wall contacts\n", h0.size(), w0.size());
    ASSERT_GE(h0.size(), 20u);  // the cluster has its 33 lattice contacts, most still loaded
    ASSERT_GE(w0.size(), 5u);
    // Most particle contacts are stuck: |Ft| below the Coulomb limit mu |Fn|.
    std::size_t stuck = 0;
    reference->forEachContact([&](const dem::ContactRecord& c) {
        const double fn = c.force.dot(c.normal);
        const double ft = (c.force - fn*c.normal).norm();
        if (!c.wall && ft > 0.0 && ft < 0.99*reference->particleContact.mu*std::abs(fn)) ++stuck;
    });
    std::printf("  stuck particle contacts: %zu\n", stuck);
    EXPECT_GE(stuck, 10u);

    // Rebuild with the list's own sort: new order, same history per (id, id).
    const std::vector<ParticleId> idsBefore = sorted->particles.id;
    sorted->neighbours().setSortInterval(1);
    sorted->neighbours().invalidate();
    const std::size_t builds = sorted->neighbours().builds();
    EXPECT_TRUE(sorted->neighbours().update(sorted->particles, sorted->walls));
    EXPECT_EQ(sorted->neighbours().builds(), builds + 1);
    EXPECT_NE(sorted->particles.id, idsBefore);
    expectSameHistory(h0, pairHistory(*sorted), "0 steps after the sorted rebuild");
    expectSameHistory(w0, wallHistory(*sorted), "0 steps after the sorted rebuild (walls)");

    // One step on: each pair's update sees bitwise the same kinematics, so the
    // histories stay bitwise equal (only force sums are reassociated).
    reference->step();
    sorted->step();
    expectSameHistory(pairHistory(*reference), pairHistory(*sorted), "1 step after the sorted rebuild");
    expectSameHistory(wallHistory(*reference), wallHistory(*sorted), "1 step after (walls)");

    // 100 steps on, with a rebuild and a sort every step: the trajectories agree to
    // round-off (1e-9 r); a lost history would shift them by ~ the tangential
    // spring's deflection, mu Fn/ks ~ 1e-7 m = 1e-5 r.
    sorted->neighbours().setSkin(0.0);
    for (int k = 0; k < 100; ++k) { reference->step(); sorted->step(); }
    double maxDiff = 0.0;
    for (std::size_t i = 0; i < sorted->particles.size(); ++i)
    {
        const auto& ref = reference->particles;
        const std::size_t j = static_cast<std::size_t>(
            std::find(ref.id.begin(), ref.id.end(), sorted->particles.id[i]) - ref.id.begin());
        maxDiff = std::max(maxDiff, (sorted->particles.x[i] - ref.x[j]).norm());
    }
    std::printf("  max position difference after 100 more steps: %.3e m\n", maxDiff);
    EXPECT_LT(maxDiff, 1.0e-9*0.01);
}
}

// A blown-up run can leave finite but absurd positions (1e200 m): the list
// must say the run became unstable, not overflow its cell counts (an FPE
// under OpenFOAM's trap).
TEST(NeighbourList, AbsurdSpreadIsAClearError)
{
    dem::Particles p;
    p.add(Vec3::Zero(), 0.01, 2650.0);
    p.add(Vec3(1e200, 0.0, 0.0), 0.01, 2650.0);
    dem::NeighbourList list(0.001);
    std::vector<std::unique_ptr<dem::Wall>> walls;
    try
    {
        list.update(p, walls, true);
        FAIL() << "no error for particles 1e200 m apart";
    }
    catch (const dem::Error& e)
    {
        EXPECT_NE(std::string(e.what()).find("became unstable"), std::string::npos) << e.what();
    }
}
