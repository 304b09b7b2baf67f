// Two runs of the same granular column (300 polydisperse spheres falling into a
// cylinder with a floor: gravity, friction, rolling resistance, spatial sorting)
// must agree bit for bit after 3000 steps. The second run also calls the
// read-only measurements (checkInitialState, energies, forEachContact) on the
// way, which must not change anything.
// Tolerance: zero. Same input, same binary, one thread: any difference is a
// bug (uninitialised memory, order taken from pointers or hash tables, a
// measurement that writes state).
#include "dem/Communicator.hpp"
#include "dem/World.hpp"

#include "dem/Error.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>

namespace
{
using dem::Vec3;

constexpr double rMean = 0.005;  // m
constexpr double R = 0.05;       // cylinder radius, m

std::unique_ptr<dem::World> makeColumn()
{
    auto world = demTest::columnScene(R);

    // Jittered lattice of 300 spheres inside the cylinder, random velocities and spins.
    demTest::fillColumn(*world, rMean, R, 2500.0);
    world->neighbours().setSkin(0.2*rMean);
    world->neighbours().setSortInterval(5);
    world->setTimeStep(0.5*world->criticalTimeStep());
    return world;
}

template<class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()*sizeof(T)) == 0;
}

TEST(Determinism, TwoRunsAreBitIdentical)
{
    auto a = makeColumn();
    auto b = makeColumn();
    ASSERT_EQ(a->particles.size(), 300u);
    b->checkInitialState();

    a->run(3000);
    double energySum = 0.0;
    std::size_t contacts = 0;
    for (int k = 0; k < 3000; ++k)
    {
        b->step();
        if (k % 10 == 9)
        {
            energySum += b->energies().total();
            contacts = 0;
            b->forEachContact([&](const dem::ContactRecord&) { ++contacts; });
        }
    }  // the last measurement is at the end

    const auto& pa = a->particles;
    const auto& pb = b->particles;
    // The run did something: the column fell, collided, was re-sorted.
    std::size_t touching = 0;
    a->forEachContact([&](const dem::ContactRecord&) { ++touching; });
    std::printf("  %zu steps (%.3f s), %zu list builds, %zu touching contacts at the end\n",
                static_cast<std::size_t>(a->stepCount()), a->time(), a->neighbours().builds(), touching);
    EXPECT_GT(touching, 300u);
    EXPECT_GT(a->neighbours().builds(), 10u);
    bool reordered = false;
    for (std::size_t i = 0; i < pa.size(); ++i) reordered |= pa.id[i] != static_cast<dem::ParticleId>(i);
    EXPECT_TRUE(reordered);
    EXPECT_GT(a->walls[0]->normalForce, 0.0);

    // Bit for bit (zero tolerance).
    EXPECT_TRUE(bitwiseEqual(pa.id, pb.id));
    EXPECT_TRUE(bitwiseEqual(pa.x, pb.x));
    EXPECT_TRUE(bitwiseEqual(pa.v, pb.v));
    EXPECT_TRUE(bitwiseEqual(pa.omega, pb.omega));
    EXPECT_TRUE(bitwiseEqual(pa.force, pb.force));
    for (std::size_t i = 0; i < pa.size(); ++i)
        for (int c = 0; c < 3; ++c)
        {
            ASSERT_EQ(pa.x[i][c], pb.x[i][c]) << "particle " << pa.id[i];
            ASSERT_EQ(pa.omega[i][c], pb.omega[i][c]) << "particle " << pa.id[i];
        }
    for (std::size_t w = 0; w < a->walls.size(); ++w)
    {
        EXPECT_EQ(a->walls[w]->normalForce, b->walls[w]->normalForce);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(a->walls[w]->force[c], b->walls[w]->force[c]);
    }
    EXPECT_EQ(a->neighbours().builds(), b->neighbours().builds());
    EXPECT_TRUE(bitwiseEqual(a->neighbours().partner, b->neighbours().partner));
    EXPECT_EQ(contacts, touching);
    EXPECT_TRUE(std::isfinite(energySum));
}

// The public phases of World::step(), called one by one with the serial
// communication points between them (as poroDem::simulation::step() does),
// give the same run bit for bit: step() is those phases in that order.
TEST(Determinism, PhasesWithSerialCommunicatorAreStep)
{
    auto a = makeColumn();
    auto b = makeColumn();
    std::unique_ptr<dem::Communicator> comm = std::make_unique<dem::SerialCommunicator>();
    a->run(2000);
    for (int k = 0; k < 2000; ++k)
    {
        comm->migrate(*b);
        b->updateNeighbours();
        comm->exchangeGhostPositions(*b);
        b->resetForces();
        b->contactForces();
        b->externalForces();
        comm->returnGhostForces(*b);
        comm->sumWallForces(*b);
        b->controlWalls();
        b->integrate();
        b->advanceTime();
    }
    EXPECT_EQ(a->stepCount(), b->stepCount());
    EXPECT_EQ(a->time(), b->time());
    EXPECT_TRUE(bitwiseEqual(a->particles.id, b->particles.id));
    EXPECT_TRUE(bitwiseEqual(a->particles.x, b->particles.x));
    EXPECT_TRUE(bitwiseEqual(a->particles.v, b->particles.v));
    EXPECT_TRUE(bitwiseEqual(a->particles.omega, b->particles.omega));
    EXPECT_TRUE(bitwiseEqual(a->particles.force, b->particles.force));
    for (std::size_t w = 0; w < a->walls.size(); ++w) EXPECT_EQ(a->walls[w]->normalForce, b->walls[w]->normalForce);
    EXPECT_EQ(comm->sum(2.5), 2.5);
    EXPECT_EQ(comm->max(-1.0), -1.0);
    // Without a time step the first phase refuses, as step() does.
    dem::World empty;
    EXPECT_THROW(empty.updateNeighbours(), dem::Error);
}
}
