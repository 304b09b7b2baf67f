// The DEM distributed by space (DomainCommunicator) against the serial run:
// 512 polydisperse spheres with friction and rolling resistance, packed
// densely with overlaps and random velocities in a box of six walls, so that
// the bed rearranges violently and particles cross the cuts between the
// sub-domains (migration with their contact histories). Each rank is a
// thread with its own World, exchanging through an in-process Transport
// (parallelTestTransport.hpp); the code on either side of it is the code of
// poroDemFoam -parallel.
//
// Each pair is computed once, by the rank owning the smaller id, with the
// serial orientation; only the order of the force sums differs from the
// serial run. The tolerance is round-off grown chaotically: positions within
// 1e-9 of the mean radius and forces within 1e-6 of the largest force after
// 300 steps (measured: 2e-13 and 1e-11 on 2, 4 and 8 ranks: the printed figures);
// a pair computed twice or lost, a ghost force not returned or a history
// dropped at migration gives differences of order 1 (checked by breaking
// the code: returnGhostForces disabled, max |dx| = 3.6 r; the pair
// histories of migrating particles dropped, 0.14 r).
#include "dem/DomainCommunicator.hpp"
#include "dem/Error.hpp"
#include "dem/World.hpp"

#include "parallelTestTransport.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace
{
using dem::Vec3;

constexpr double rMean = 0.004;  // m
constexpr int nSide = 8;         // 512 spheres
constexpr double L = (2.4 + (nSide - 1)*1.9)*rMean;  // box side, m: the lattice fits tightly
constexpr int nSteps = 300;

std::unique_ptr<dem::World> makeBox()
{
    auto world = std::make_unique<dem::World>();
    dem::ContactModel m;
    m.kn = 2.0e4;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = 8.0e3;
    m.mu = 0.5;
    m.rolling = dem::RollingType::linearSpring;
    m.kr = 2.0e-3;
    m.etaR = 2.0e-6;
    m.rollingLimit = 0.1;
    m.setDampingRatio(0.2);
    world->particleContact = m;
    world->gravity = Vec3(0.0, 0.0, -9.81);
    const Vec3 o = Vec3::Zero(), e = Vec3::Constant(L);
    world->addWall<dem::PlaneWall>("xmin", o, Vec3::UnitX(), m);
    world->addWall<dem::PlaneWall>("xmax", e, -Vec3::UnitX(), m);
    world->addWall<dem::PlaneWall>("ymin", o, Vec3::UnitY(), m);
    world->addWall<dem::PlaneWall>("ymax", e, -Vec3::UnitY(), m);
    world->addWall<dem::PlaneWall>("zmin", o, Vec3::UnitZ(), m);
    world->addWall<dem::PlaneWall>("zmax", e, -Vec3::UnitZ(), m);

    // A jittered lattice at a spacing of 1.9 mean radii filling the box: most
    // neighbours overlap (radii +-15 %), the bed pushes against the walls
    // and rearranges, staying dense.
    demTest::Random rng(2024);
    const double a = 1.9*rMean;
    for (int iz = 0; iz < nSide; ++iz)
        for (int iy = 0; iy < nSide; ++iy)
            for (int ix = 0; ix < nSide; ++ix)
            {
                const Vec3 x = Vec3(1.2*rMean + ix*a, 1.2*rMean + iy*a, 1.2*rMean + iz*a)
                             + 0.05*rMean*Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                const Vec3 v = 0.3*Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                const Vec3 w = 50.0*Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
                world->particles.add(x, rMean*(1.0 + 0.15*rng.uniform(-1, 1)), 2650.0, v, w);
            }
    world->neighbours().setSkin(0.3*rMean);
    world->neighbours().setSortInterval(3);  // reordering between exchanges, too
    world->setTimeStep(0.4*world->criticalTimeStep());
    return world;
}

struct State
{
    Vec3 x, v, omega, force;
};

struct Result
{
    std::map<dem::ParticleId, State> particles;
    std::vector<Vec3> wallForce;
    std::vector<double> wallNormalForce;
    std::size_t contacts = 0, ghosts = 0, migrated = 0, builds = 0;
    // ownersToGhosts: ghosts checked, and those given another particle's values
    std::size_t ghostValuesChecked = 0, ghostValueErrors = 0;
    double dt = 0.0;
};

void collect(const dem::World& w, Result& out)
{
    const dem::Particles& p = w.particles;
    for (std::size_t i = 0; i < p.size(); ++i)
        out.particles[p.id[i]] = {p.x[i], p.v[i], p.omega[i], p.force[i]};
    w.forEachContact([&](const dem::ContactRecord&) { ++out.contacts; });
    out.ghosts += p.ghostCount();
    out.builds = w.neighbours().builds();
    out.dt = w.timeStep();
}

Result serialRun()
{
    auto w = makeBox();
    w->run(nSteps);
    Result r;
    collect(*w, r);
    for (const auto& wall : w->walls)
    {
        r.wallForce.push_back(wall->force);
        r.wallNormalForce.push_back(wall->normalForce);
    }
    return r;
}

// The box decomposed is (lo, hi); by default the one whose cuts pass
// through planes of the lattice, so that particles cross them back and forth.
Result distributedRun(const std::array<int, 3>& n, bool allowEmptyRanks = false,
                      Vec3 lo = Vec3::Zero(), Vec3 hi = Vec3::Constant(2*(1.2 + 3*1.9)*rMean))
{
    const int ranks = n[0]*n[1]*n[2];
    demTest::ThreadHub hub(ranks);
    std::vector<Result> parts(ranks);
    hub.run([&](int rank) {
        demTest::ThreadTransport transport(hub, rank);
        auto w = makeBox();  // every rank builds the whole set, then keeps its part
        dem::DomainCommunicator comm(transport, dem::BoxDecomposition(lo, hi, n));
        comm.distribute(*w);
        w->setCommunicator(&comm);
        for (int k = 0; k < nSteps; ++k) w->step(comm);
        comm.exchangeGhostPositions(*w);  // ghosts at the state reached, for the contact count
        collect(*w, parts[rank]);
        // A coupling's per-particle values (meshDarcy's held forces) reach
        // the ghosts of each owned particle: values of the id, checked
        const dem::Particles& p = w->particles;
        std::vector<double> owned, ghosts;
        for (std::size_t i = 0; i < p.size(); ++i)
            owned.insert(owned.end(), {double(p.id[i]), 2.0*double(p.id[i]) + 1});
        comm.ownersToGhosts(*w, 2, owned, ghosts);
        if (ghosts.size() != 2*p.ghostCount()) ghosts.assign(2*p.ghostCount(), -1.0);
        for (std::size_t g = p.size(); g < p.sizeWithGhosts(); ++g)
        {
            const double* v = ghosts.data() + 2*(g - p.size());
            ++parts[rank].ghostValuesChecked;
            if (v[0] != double(p.id[g]) || v[1] != 2.0*double(p.id[g]) + 1) ++parts[rank].ghostValueErrors;
        }
        parts[rank].migrated = comm.migrated();
        for (const auto& wall : w->walls)
        {
            parts[rank].wallForce.push_back(wall->force);
            parts[rank].wallNormalForce.push_back(wall->normalForce);
        }
    });
    Result all = parts[0];
    all.particles.clear();
    all.contacts = all.ghosts = all.migrated = 0;
    for (int r = 0; r < ranks; ++r)
    {
        for (const auto& [id, s] : parts[r].particles)
            EXPECT_TRUE(all.particles.emplace(id, s).second) << "particle " << id << " owned twice";
        all.contacts += parts[r].contacts;
        all.ghosts += parts[r].ghosts;
        all.migrated += parts[r].migrated;
        EXPECT_EQ(parts[r].ghostValuesChecked, parts[r].ghosts);
        EXPECT_EQ(parts[r].ghostValueErrors, 0u) << "rank " << r << ": ghosts given another particle's values";
        // every rank sees the same walls, bit for bit
        for (std::size_t k = 0; k < parts[r].wallForce.size(); ++k)
        {
            EXPECT_EQ(parts[r].wallForce[k], parts[0].wallForce[k]);
            EXPECT_EQ(parts[r].wallNormalForce[k], parts[0].wallNormalForce[k]);
        }
        if (!allowEmptyRanks)
        {
            EXPECT_GT(parts[r].particles.size(), 0u) << "rank " << r << " has no particles";
        }
    }
    return all;
}

void compare(const Result& serial, const Result& par, const char* label, bool crossing = true)
{
    ASSERT_EQ(par.particles.size(), serial.particles.size()) << "particles lost or duplicated";
    EXPECT_EQ(par.contacts, serial.contacts) << "touching contacts (each pair once over the ranks)";
    EXPECT_EQ(par.dt, serial.dt);
    double fMax = 0.0;
    for (const auto& [id, s] : serial.particles) fMax = std::max(fMax, s.force.norm());
    double dx = 0.0, dv = 0.0, dw = 0.0, df = 0.0;
    for (const auto& [id, s] : serial.particles)
    {
        const auto it = par.particles.find(id);
        ASSERT_NE(it, par.particles.end()) << "particle " << id << " missing";
        dx = std::max(dx, (it->second.x - s.x).norm());
        dv = std::max(dv, (it->second.v - s.v).norm());
        dw = std::max(dw, (it->second.omega - s.omega).norm());
        df = std::max(df, (it->second.force - s.force).norm());
    }
    double dWall = 0.0, wallMax = 0.0;
    for (std::size_t k = 0; k < serial.wallForce.size(); ++k)
    {
        dWall = std::max(dWall, (par.wallForce[k] - serial.wallForce[k]).norm());
        wallMax = std::max(wallMax, serial.wallForce[k].norm());
    }
    std::printf("  %s: %zu particles, %zu contacts, %zu ghosts, %zu migrations, %zu list builds; after %d steps"
                " max |dx|/r = %.2e, |dv| = %.2e m/s, |domega| = %.2e 1/s, |dF|/Fmax = %.2e, |dFwall|/Fwall = %.2e\n",
                label, par.particles.size(), par.contacts, par.ghosts, par.migrated, par.builds, nSteps, dx/rMean,
                dv, dw, df/fMax, dWall/wallMax);
    EXPECT_LT(dx, 1e-9*rMean);
    EXPECT_LT(df, 1e-6*fMax);
    EXPECT_LT(dWall, 1e-6*wallMax);
    if (crossing)
    {
        EXPECT_GT(par.migrated, 20u) << "the test must move particles across the cuts";
        EXPECT_GT(par.ghosts, 50u);
    }
    EXPECT_GT(serial.contacts, 2*serial.particles.size());  // a dense bed
}

const Result& serial()
{
    static const Result r = serialRun();
    return r;
}
}

TEST(ParallelGhosts, TwoSlabsGiveTheSerialForces)
{
    compare(serial(), distributedRun({2, 1, 1}), "2 ranks (2 x 1 x 1)");
}

TEST(ParallelGhosts, FourBoxesGiveTheSerialForces)
{
    // corners: a particle is a ghost on up to three other ranks
    compare(serial(), distributedRun({2, 2, 1}), "4 ranks (2 x 2 x 1)");
}

TEST(ParallelGhosts, EightBoxesGiveTheSerialForces)
{
    // a particle near the centre is a ghost on up to seven ranks
    compare(serial(), distributedRun({2, 2, 2}), "8 ranks (2 x 2 x 2)");
}

TEST(ParallelGhosts, RanksWithoutParticlesTakePartInEveryExchange)
{
    // Three slabs along x, cuts at x = 0 and x = L: the outer two ranks own
    // nothing (until a particle would leave the box) but take part in every
    // collective call; the run is the serial one.
    compare(serial(), distributedRun({3, 1, 1}, true, Vec3(-L, 0, 0), Vec3(2*L, L, L)), "3 ranks, 2 empty",
            false);
}

TEST(ParallelGhosts, DecompositionMismatchIsRefused)
{
    demTest::ThreadHub hub(2);
    demTest::ThreadTransport transport(hub, 0);
    EXPECT_THROW(dem::DomainCommunicator(transport, dem::BoxDecomposition(Vec3::Zero(), Vec3::Constant(L), {3, 1, 1})),
                 dem::Error);
}
