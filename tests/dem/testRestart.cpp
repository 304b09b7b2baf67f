// Exact restart (dem/Restart.hpp): a granular column (300 spheres, gravity,
// friction, rolling springs, spatial sorting every 5 builds, a lid pressing
// down at 1 m/s) is run for 1500 steps, written, read into a second
// World set up from the same input, and both continue for 1500 steps.
//   - continued from the files: bit-identical to the uninterrupted run
//     (zero tolerance: same storage order, same neighbour list entry for
//     entry, same histories, same time and step count);
//   - the contact file read with the particle file in another order: the
//     same pairs and histories by id (exactly), the trajectories identical
//     to round-off only (other summation order): < 1e-9 m after 200 steps;
//   - the same restart with the contact histories wiped (what a restart
//     without demContacts.dat did) differs by far more than that: the test
//     can fail;
//   - malformed files stop with the file and line (or the duplicate id).
#include "dem/Error.hpp"
#include "dem/PackingIO.hpp"
#include "dem/Restart.hpp"
#include "dem/World.hpp"

#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <tuple>
#include <utility>
#include <vector>

namespace
{
using dem::Vec3;

constexpr double rMean = 0.005;  // m
constexpr double R = 0.05;       // cylinder radius, m
constexpr double density = 2500.0;

// The scene without particles: what the input (a case's dictionaries) sets up.
std::unique_ptr<dem::World> makeScene()
{
    return demTest::liddedColumnScene(R, rMean);
}

std::unique_ptr<dem::World> makeColumn()
{
    auto world = makeScene();
    demTest::fillColumn(*world, rMean, R, density);
    return world;
}

void setTimeStep(dem::World& w) { w.setTimeStep(2.0e-5); }

template<class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()*sizeof(T)) == 0;
}

// A scratch directory, unique per process and name, removed at the end.
class TempDir
{
public:
    explicit TempDir(const std::string& name)
        : path_(::testing::TempDir() + "testRestart_" + std::to_string(::getpid()) + "_" + name)
    {
        ::mkdir(path_.c_str(), 0755);
    }
    ~TempDir()
    {
        for (const char* f : {"/demParticles.dat", "/demWalls.dat", "/demContacts.dat"})
            std::remove((path_ + f).c_str());
        ::rmdir(path_.c_str());
    }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

std::string readFile(const std::string& path)
{
    std::ifstream in(path);
    std::ostringstream os;
    os << in.rdbuf();
    return os.str();
}
void writeFile(const std::string& path, const std::string& s) { std::ofstream(path) << s; }

std::string errorOf(const std::function<void()>& f)
{
    try { f(); }
    catch (const dem::Error& e) { return e.what(); }
    return "";
}

// Largest |x_a - x_b| over particles matched by id.
double maxPositionDifference(const dem::Particles& a, const dem::Particles& b)
{
    std::map<dem::ParticleId, Vec3> xb;
    for (std::size_t i = 0; i < b.size(); ++i) xb[b.id[i]] = b.x[i];
    double d = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a.x[i] - xb.at(a.id[i])).cwiseAbs().maxCoeff());
    return d;
}

// Contact histories by (id, id) and (id, wall index), touching or not.
std::map<std::pair<dem::ParticleId, long>, std::pair<Vec3, Vec3>> historiesById(const dem::World& w)
{
    std::map<std::pair<dem::ParticleId, long>, std::pair<Vec3, Vec3>> h;
    const auto s = w.neighbours().state(w.particles);
    for (const auto& p : s.pairs) h[{p.a, p.b}] = {p.history.shear, p.history.rolling};
    for (const auto& p : s.wallPairs) h[{p.particle, -1 - static_cast<long>(p.wall)}] = {p.history.shear, p.history.rolling};
    return h;
}

struct Restart : ::testing::Test
{
    static constexpr int before = 1500, after = 1500;
};

TEST_F(Restart, ContinuedRunIsBitIdentical)
{
    auto a = makeColumn();
    setTimeStep(*a);
    a->run(before);
    TempDir dir("exact");
    dem::writeRestart(dir.path(), *a);
    ASSERT_TRUE(dem::hasRestart(dir.path()));

    auto b = makeScene();
    dem::readRestart(dir.path(), *b, density);
    setTimeStep(*b);
    // Restored exactly: storage order, list, histories, walls, clock.
    EXPECT_TRUE(bitwiseEqual(a->particles.id, b->particles.id));
    EXPECT_TRUE(bitwiseEqual(a->particles.x, b->particles.x));
    EXPECT_TRUE(bitwiseEqual(a->particles.v, b->particles.v));
    EXPECT_TRUE(bitwiseEqual(a->neighbours().rowStart, b->neighbours().rowStart));
    EXPECT_TRUE(bitwiseEqual(a->neighbours().partner, b->neighbours().partner));
    EXPECT_TRUE(bitwiseEqual(a->neighbours().history, b->neighbours().history));
    EXPECT_EQ(a->neighbours().builds(), b->neighbours().builds());
    EXPECT_EQ(a->time(), b->time());
    EXPECT_EQ(a->stepCount(), b->stepCount());
    for (std::size_t w = 0; w < a->walls.size(); ++w)
    {
        EXPECT_EQ(a->walls[w]->position(), b->walls[w]->position());
        EXPECT_EQ(a->walls[w]->normalForce, b->walls[w]->normalForce);
    }
    std::size_t sliding = 0, rolling = 0;
    for (const auto& h : a->neighbours().history) { sliding += !h.shear.isZero(0.0); rolling += !h.rolling.isZero(0.0); }
    EXPECT_GT(sliding, 50u);   // the histories matter
    EXPECT_GT(rolling, 50u);

    a->run(after);
    b->run(after);
    const auto& pa = a->particles;
    const auto& pb = b->particles;
    bool reordered = false;
    for (std::size_t i = 0; i < pa.size(); ++i) reordered |= pa.id[i] != static_cast<dem::ParticleId>(i);
    EXPECT_TRUE(reordered);
    EXPECT_GT(a->neighbours().builds(), 20u);
    std::printf("  %d + %d steps, %zu list builds, lid at %.6f m, lid force %.6g N\n", before, after,
                a->neighbours().builds(), a->walls[2]->position(), a->walls[2]->normalForce);
    EXPECT_GT(a->walls[2]->normalForce, 0.0);  // the lid reached the column
    // Zero tolerance.
    EXPECT_TRUE(bitwiseEqual(pa.id, pb.id));
    EXPECT_TRUE(bitwiseEqual(pa.x, pb.x));
    EXPECT_TRUE(bitwiseEqual(pa.v, pb.v));
    EXPECT_TRUE(bitwiseEqual(pa.omega, pb.omega));
    EXPECT_TRUE(bitwiseEqual(pa.force, pb.force));
    EXPECT_TRUE(bitwiseEqual(a->neighbours().history, b->neighbours().history));
    for (std::size_t w = 0; w < a->walls.size(); ++w)
    {
        EXPECT_EQ(a->walls[w]->position(), b->walls[w]->position());
        EXPECT_EQ(a->walls[w]->normalForce, b->walls[w]->normalForce);
    }
    EXPECT_EQ(a->time(), b->time());
    EXPECT_EQ(a->stepCount(), b->stepCount());
}

TEST_F(Restart, OtherParticleOrderRestoresHistoriesById)
{
    auto a = makeColumn();
    setTimeStep(*a);
    a->run(before);
    TempDir dir("order");
    dem::writeRestart(dir.path(), *a);

    // The particle rows reversed (comments first).
    std::istringstream in(readFile(dir.path() + "/demParticles.dat"));
    std::string line, head;
    std::vector<std::string> rows;
    while (std::getline(in, line)) (line[0] == '#' ? head : (rows.emplace_back(), rows.back())) += line + "\n";
    std::reverse(rows.begin(), rows.end());
    for (const auto& r : rows) head += r;
    writeFile(dir.path() + "/demParticles.dat", head);

    auto c = makeScene();
    dem::readRestart(dir.path(), *c, density);
    setTimeStep(*c);
    EXPECT_NE(a->particles.id, c->particles.id);
    EXPECT_EQ(historiesById(*a), historiesById(*c));  // exactly, by ids

    constexpr int steps = 200;
    a->run(steps);
    c->run(steps);
    const double d = maxPositionDifference(a->particles, c->particles);
    std::printf("  other storage order: max |dx| after %d steps = %.3g m\n", steps, d);
    EXPECT_LT(d, 1e-9);
}

TEST_F(Restart, RestartWithoutHistoriesDiffers)
{
    auto a = makeColumn();
    setTimeStep(*a);
    a->run(before);
    TempDir dir("wiped");
    dem::writeRestart(dir.path(), *a);

    auto d = makeScene();
    dem::readRestart(dir.path(), *d, density);
    setTimeStep(*d);
    for (auto& h : d->neighbours().history) h = dem::ContactHistory{};
    for (auto& wc : d->neighbours().wallContacts) wc.history = dem::ContactHistory{};

    constexpr int steps = 200;
    a->run(steps);
    d->run(steps);
    const double diff = maxPositionDifference(a->particles, d->particles);
    std::printf("  histories wiped: max |dx| after %d steps = %.3g m\n", steps, diff);
    EXPECT_GT(diff, 1e-7);
}

TEST_F(Restart, EveryDoubleRoundTrips)
{
    // Subnormal, negative zero, the largest double, 1/3: all read back bit for bit.
    auto a = makeScene();
    const double tiny = 4.9406564584124654e-324, third = 1.0/3.0;
    a->particles.add(Vec3(third, -0.0, 0.01), 0.004, density, Vec3(tiny, -tiny, 1.7976931348623157e308),
                     Vec3(-0.0, 2.2250738585072009e-308, -third));
    a->particles.add(Vec3(0.02, 0.0, 0.01), 0.004, density);
    a->particles.force[1] = Vec3(tiny, third, -0.0);
    a->setTime(third);
    TempDir dir("doubles");
    dem::writeRestart(dir.path(), *a);
    auto b = makeScene();
    dem::readRestart(dir.path(), *b, density);
    EXPECT_TRUE(bitwiseEqual(a->particles.x, b->particles.x));
    EXPECT_TRUE(bitwiseEqual(a->particles.v, b->particles.v));
    EXPECT_TRUE(bitwiseEqual(a->particles.omega, b->particles.omega));
    EXPECT_TRUE(bitwiseEqual(a->particles.force, b->particles.force));
    EXPECT_EQ(std::memcmp(&a->particles.x[0][1], &b->particles.x[0][1], sizeof(double)), 0);  // -0.0
    EXPECT_EQ(a->time(), b->time());
}

TEST_F(Restart, MalformedContactFilesNameFileAndLine)
{
    auto a = makeColumn();
    setTimeStep(*a);
    a->run(50);
    TempDir dir("bad");
    dem::writeRestart(dir.path(), *a);
    const std::string path = dir.path() + "/demContacts.dat";
    const std::string good = readFile(path);

    auto readInto = [&] { auto w = makeScene(); dem::readRestart(dir.path(), *w, density); };
    EXPECT_EQ(errorOf(readInto), "");

    // A pair line cut short.
    std::string s = good;
    const auto pairs = s.find("\npairs ");
    const auto row = s.find('\n', pairs + 1) + 1;
    const auto rowEnd = s.find('\n', row);
    s.replace(row, rowEnd - row, s.substr(row, s.rfind(' ', rowEnd) - row));
    writeFile(path, s);
    std::string e = errorOf(readInto);
    EXPECT_NE(e.find(path + ":"), std::string::npos) << e;
    EXPECT_NE(e.find("idA idB"), std::string::npos) << e;

    // A wall the scene does not have.
    s = good;
    const auto lid = s.find("\nlid ");
    ASSERT_NE(lid, std::string::npos);
    s.replace(lid + 1, 3, "roof");
    writeFile(path, s);
    e = errorOf(readInto);
    EXPECT_NE(e.find("roof"), std::string::npos) << e;

    // A particle that is not in the particle file.
    s = good;
    const auto ref = s.find("\nreference ");
    const auto firstRef = s.find('\n', ref + 1) + 1;
    s.replace(firstRef, s.find(' ', firstRef) - firstRef, "999999");
    writeFile(path, s);
    e = errorOf(readInto);
    EXPECT_NE(e.find("999999"), std::string::npos) << e;
    EXPECT_NE(e.find("demContacts.dat"), std::string::npos) << e;

    // Truncated.
    writeFile(path, good.substr(0, good.size()/2));
    e = errorOf(readInto);
    EXPECT_NE(e.find(path), std::string::npos) << e;

    // A particle listed twice in the particle file.
    writeFile(path, good);
    const std::string particles = dir.path() + "/demParticles.dat";
    const std::string ps = readFile(particles);
    const std::string lastRow = ps.substr(ps.rfind('\n', ps.size() - 2) + 1);
    writeFile(particles, ps + lastRow);
    e = errorOf(readInto);
    EXPECT_NE(e.find("appears twice"), std::string::npos) << e;
}

// Restart files are input: nan/inf (which std::from_chars accepts), negative
// counts (which an unsigned read wraps), counts the file cannot hold (refused
// before allocating) and coincident particles stop with the file named.
TEST_F(Restart, NonFiniteNegativeAbsurdAndCoincidentEntriesAreRefused)
{
    auto a = makeColumn();
    setTimeStep(*a);
    a->run(50);
    TempDir dir("refused");
    dem::writeRestart(dir.path(), *a);
    const std::string contacts = dir.path() + "/demContacts.dat";
    const std::string particles = dir.path() + "/demParticles.dat";
    const std::string walls = dir.path() + "/demWalls.dat";
    const std::string goodC = readFile(contacts), goodP = readFile(particles), goodW = readFile(walls);
    auto readInto = [&] { auto w = makeScene(); dem::readRestart(dir.path(), *w, density); };
    ASSERT_EQ(errorOf(readInto), "");

    // The line starting with `key ` replaced by `line`
    auto withLine = [](std::string s, const std::string& key, const std::string& line) {
        const auto at = s.find("\n" + key + " ") + 1;
        s.replace(at, s.find('\n', at) - at, line);
        return s;
    };
    // Field k (0-based) of the first data row replaced
    auto withField = [](std::string s, int k, const std::string& value) {
        std::size_t row = 0;
        while (s[row] == '#') row = s.find('\n', row) + 1;
        std::size_t b = row;
        for (int i = 0; i < k; ++i) b = s.find(' ', b) + 1;
        s.replace(b, s.find_first_of(" \n", b) - b, value);
        return s;
    };
    const std::vector<std::tuple<std::string, std::string, std::string>> cases{
        {contacts, withLine(goodC, "steps", "steps -5"), "steps -5 cannot be negative"},
        {contacts, withLine(goodC, "pairs", "pairs 999999999999"), "cannot hold that many"},
        {contacts, withLine(goodC, "reference", "reference -1"), "cannot be negative"},
        {contacts, withLine(goodC, "time", "time nan"), "finite"},
        {contacts, withLine(goodC, "timeStep", "timeStep inf"), "finite"},
        {particles, withField(goodP, 5, "nan"), "id x y z radius"},
        {particles, withField(goodP, 1, "-inf"), "id x y z radius"},
        {walls, withField(goodW, 2, "nan"), "finite"},
        {walls, withField(goodW, 4, "inf"), "finite"},
        {walls, withField(goodW, 8, "-2"), "cannot be negative"},
    };
    for (const auto& [file, text, message] : cases)
    {
        writeFile(contacts, goodC);
        writeFile(particles, goodP);
        writeFile(walls, goodW);
        writeFile(file, text);
        const std::string e = errorOf(readInto);
        EXPECT_NE(e.find(file), std::string::npos) << e;
        EXPECT_NE(e.find(message), std::string::npos) << message << ": " << e;
    }

    // Two particles at the same centre: both ids named
    writeFile(contacts, goodC);
    writeFile(walls, goodW);
    std::istringstream in(goodP);
    std::string line, out;
    std::vector<std::string> first;
    int n = 0;
    while (std::getline(in, line))
    {
        if (line[0] != '#' && n++ < 2)
        {
            std::istringstream row(line);
            std::vector<std::string> f;
            for (std::string w; row >> w;) f.push_back(w);
            if (n == 1) first = f;
            else
            {
                for (int k = 1; k <= 3; ++k) f[k] = first[k];
                line.clear();
                for (const auto& w : f) line += (line.empty() ? "" : " ") + w;
            }
        }
        out += line + "\n";
    }
    writeFile(particles, out);
    const std::string e = errorOf(readInto);
    EXPECT_NE(e.find(" " + first[0] + " "), std::string::npos) << e;  // either id first
    EXPECT_NE(e.find("same position"), std::string::npos) << e;
}
}
