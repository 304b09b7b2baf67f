// The restart state of a distributed run in per-rank parts (Restart.hpp):
// the column of testRestart.cpp (particles falling onto a floor under a
// moving lid, friction, a cylinder wall) on 2 ranks (threads, as in
// testParallelGhosts.cpp), written at step 300 into processor0/ and
// processor1/ of a scratch case, then
//   - each part holds its rank's particles only (header `part k of 2`);
//   - readRestart of either part gives the whole state: every particle with
//     the values the ranks owned, bit for bit;
//   - mergeRestartParts writes it whole (the serial format) and it reads
//     back to the same particles and list state as the parts;
//   - continued 300 steps on 2 ranks from the parts, and serially from the
//     merged state, against the uninterrupted 2-rank run: positions within
//     1e-9 r (only the order of sums can differ; measured 7e-16 and 3e-15
//     r: printed; with part 1's pair histories dropped at the join, a
//     mutation, 0.24 r and 0.18 r);
//   - parts that do not make a whole are refused, naming the file.
#include "dem/DomainCommunicator.hpp"
#include "dem/Error.hpp"
#include "dem/Restart.hpp"
#include "dem/World.hpp"

#include "parallelTestTransport.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{
using dem::Vec3;
namespace fs = std::filesystem;

constexpr double rMean = 0.005, R = 0.05, density = 2500.0;
constexpr int before = 300, after = 300;

std::unique_ptr<dem::World> makeScene()
{
    auto world = demTest::liddedColumnScene(R, rMean);
    world->setTimeStep(2.0e-5);
    return world;
}

dem::BoxDecomposition slabs() { return dem::BoxDecomposition(Vec3(-R, -R, 0.0), Vec3(R, R, 0.1), {2, 1, 1}); }

struct State { Vec3 x, v, omega, force; };
using States = std::map<dem::ParticleId, State>;

void collect(const dem::World& w, States& out)
{
    const dem::Particles& p = w.particles;
    for (std::size_t i = 0; i < p.size(); ++i) out[p.id[i]] = {p.x[i], p.v[i], p.omega[i], p.force[i]};
}

double maxDx(const States& a, const States& b)
{
    double d = 0.0;
    for (const auto& [id, s] : a)
    {
        const auto it = b.find(id);
        if (it == b.end()) return INFINITY;
        d = std::max(d, (s.x - it->second.x).norm());
    }
    return a.size() == b.size() ? d : INFINITY;
}

std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const dem::Error& e) { return e.what(); }
    return "";
}

struct ParallelRestart : ::testing::Test
{
    fs::path base = fs::path(::testing::TempDir()) / ("testParallelRestart_" + std::to_string(::getpid()));
    std::string part(int k) const { return (base / ("processor" + std::to_string(k)) / "0.006" / "uniform").string(); }
    std::size_t n = 0;
    States atWrite, uninterrupted;

    void SetUp() override
    {
        fs::remove_all(base);
        for (int k = 0; k < 2; ++k) fs::create_directories(part(k));
        {
            auto w = makeScene();
            demTest::fillColumn(*w, rMean, R, density);
            n = w->particles.size();
        }
        std::vector<States> a(2), b(2);
        demTest::ThreadHub hub(2);
        hub.run([&](int rank) {
            demTest::ThreadTransport transport(hub, rank);
            auto w = makeScene();
            demTest::fillColumn(*w, rMean, R, density);
            dem::DomainCommunicator comm(transport, slabs());
            comm.distribute(*w);
            w->setCommunicator(&comm);
            for (int k = 0; k < before; ++k) w->step(comm);
            dem::writeRestart(part(rank), *w);
            collect(*w, a[rank]);
            for (int k = 0; k < after; ++k) w->step(comm);
            collect(*w, b[rank]);
        });
        for (int r = 0; r < 2; ++r)
        {
            atWrite.insert(a[r].begin(), a[r].end());
            uninterrupted.insert(b[r].begin(), b[r].end());
        }
    }
    void TearDown() override { fs::remove_all(base); }
};
}

TEST_F(ParallelRestart, PartsJoinToTheWholeStateAndContinue)
{
    ASSERT_EQ(atWrite.size(), n);
    for (int k = 0; k < 2; ++k)
    {
        const dem::RestartPart h = dem::restartPart(part(k));
        EXPECT_EQ(h.part, k);
        EXPECT_EQ(h.parts, 2);
        EXPECT_EQ(h.total, n);
    }
    EXPECT_EQ(dem::restartPart(base.string()).parts, 0) << "no file: not a part";

    // Either part read serially: the whole state, the ranks' values exactly
    for (int k = 0; k < 2; ++k)
    {
        auto s = makeScene();
        dem::readRestart(part(k), *s, density);
        States got;
        collect(*s, got);
        ASSERT_EQ(got.size(), n);
        for (const auto& [id, v] : atWrite)
        {
            const State& g = got.at(id);
            EXPECT_TRUE(g.x == v.x && g.v == v.v && g.omega == v.omega && g.force == v.force) << "particle " << id;
        }
    }

    // Merged (the serial format): the same particles, order and list state
    const std::string whole = (base / "0.006" / "uniform").string();
    fs::create_directories(whole);
    EXPECT_EQ(dem::mergeRestartParts(part(0), whole), n);
    EXPECT_EQ(dem::restartPart(whole).parts, 0);
    auto fromParts = makeScene(), fromWhole = makeScene();
    dem::readRestart(part(0), *fromParts, density);
    dem::readRestart(whole, *fromWhole, density);
    EXPECT_EQ(fromParts->particles.id, fromWhole->particles.id);
    EXPECT_EQ(fromParts->particles.x, fromWhole->particles.x);
    EXPECT_EQ(fromParts->neighbours().pairCount(), fromWhole->neighbours().pairCount());
    EXPECT_EQ(fromParts->stepCount(), std::uint64_t(before));

    // Continued serially from the merged state
    fromWhole->run(after);
    States serial;
    collect(*fromWhole, serial);
    const double dSerial = maxDx(serial, uninterrupted);

    // Continued on 2 ranks from the parts
    std::vector<States> c(2);
    demTest::ThreadHub hub(2);
    hub.run([&](int rank) {
        demTest::ThreadTransport transport(hub, rank);
        auto w = makeScene();
        dem::readRestart(part(rank), *w, density);
        dem::DomainCommunicator comm(transport, slabs());
        comm.distribute(*w);
        w->setCommunicator(&comm);
        for (int k = 0; k < after; ++k) w->step(comm);
        collect(*w, c[rank]);
    });
    States parallel(c[0]);
    parallel.insert(c[1].begin(), c[1].end());
    const double dParallel = maxDx(parallel, uninterrupted);
    std::printf("  %zu particles, continued %d steps: max |dx|/r from the parts on 2 ranks %.2e,"
                " serially from the merged state %.2e\n", n, after, dParallel/rMean, dSerial/rMean);
    EXPECT_LT(dParallel, 1e-9*rMean);
    EXPECT_LT(dSerial, 1e-9*rMean);
}

TEST_F(ParallelRestart, PartsThatDoNotMakeAWholeAreRefused)
{
    const std::string p1 = part(1) + "/demParticles.dat";
    auto readInto = [&] { auto w = makeScene(); dem::readRestart(part(0), *w, density); };
    auto edit = [&](const std::string& from, const std::string& to) {
        std::ifstream in(p1);
        std::stringstream ss;
        ss << in.rdbuf();
        std::string s = ss.str();
        const auto at = s.find(from);
        ASSERT_NE(at, std::string::npos);
        s.replace(at, from.size(), to);
        std::ofstream(p1) << s;
    };
    const std::string total = ", " + std::to_string(n) + " particles";
    // another processor's header in processor1
    edit("# part 1 of 2", "# part 0 of 2");
    std::string e = errorOf(readInto);
    EXPECT_NE(e.find(p1 + ": part 0 of 2"), std::string::npos) << e;
    EXPECT_NE(e.find("where part 1 of 2"), std::string::npos) << e;
    edit("# part 0 of 2", "# part 1 of 2");
    // counts that do not add up
    edit("# part 1 of 2" + total, "# part 1 of 2, 7 particles");
    e = errorOf(readInto);
    EXPECT_NE(e.find("part 1 of 2, 7 particles in all parts, where part 1 of 2" + total), std::string::npos) << e;
    edit("# part 1 of 2, 7 particles", "# part 1 of 2" + total);
    // a part missing
    fs::remove(p1);
    e = errorOf(readInto);
    EXPECT_NE(e.find(p1 + ": missing, part 1 of the 2 parts"), std::string::npos) << e;
    // a part outside a processor directory (reconstructPar's copy)
    const std::string copy = (base / "0.006" / "uniform").string();
    fs::create_directories(copy);
    for (const char* f : {"demParticles.dat", "demWalls.dat", "demContacts.dat"})
        fs::copy_file(part(0) + "/" + f, copy + "/" + f);
    e = errorOf([&] { auto w = makeScene(); dem::readRestart(copy, *w, density); });
    EXPECT_NE(e.find("poroDemReconstructState"), std::string::npos) << e;
}
