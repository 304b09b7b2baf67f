// Plain-text particle files and the initial-state check:
//   readPacking: `x y z radius` lines, `#` comments, blank lines; every error
//                names the file and the line
//   writeParticleStates: a header and one row per particle that reads back
//   World::checkInitialState: overlapping particles and particles outside or
//                overlapping a wall are rejected by id and wall name
#include "dem/Error.hpp"
#include "dem/PackingIO.hpp"
#include "dem/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;

// A file in the test temp dir, unique per process and name, removed at the end.
class TempFile
{
public:
    TempFile(const std::string& name, const std::string& content)
        : path_(::testing::TempDir() + "testPackingIO_" + std::to_string(::getpid()) + "_" + name)
    {
        std::ofstream out(path_, std::ios::binary);
        out << content;
    }
    explicit TempFile(const std::string& name)
        : path_(::testing::TempDir() + "testPackingIO_" + std::to_string(::getpid()) + "_" + name) {}
    ~TempFile() { std::remove(path_.c_str()); }
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// The message of the dem::Error thrown by f, or "" if none.
template<class F>
std::string errorOf(F&& f)
{
    try { f(); }
    catch (const dem::Error& e) { return e.what(); }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(PackingIO, ReadsSpheresCommentsAndBlankLines)
{
    const TempFile f("good.txt",
        "# a packing: x y z radius\n"
        "1.5 -2 3e-3 0.25\n"
        "\n"
        "   \t  \n"
        "    # an indented comment\n"
        "4 5 6 1e-1   # a trailing comment\n"
        "\t-7.25\t8\t9\t0.5\r\n"   // tabs and a CRLF line end
        "  10 11 12 2");            // no final newline
    const auto s = dem::readPacking(f.path());
    ASSERT_EQ(s.size(), 4u);
    // Exact: the decimal literals round to the same doubles in both parsers.
    EXPECT_EQ(s[0].x, Vec3(1.5, -2.0, 3e-3));
    EXPECT_EQ(s[0].radius, 0.25);
    EXPECT_EQ(s[1].x, Vec3(4.0, 5.0, 6.0));
    EXPECT_EQ(s[1].radius, 1e-1);
    EXPECT_EQ(s[2].x, Vec3(-7.25, 8.0, 9.0));
    EXPECT_EQ(s[2].radius, 0.5);
    EXPECT_EQ(s[3].x, Vec3(10.0, 11.0, 12.0));
    EXPECT_EQ(s[3].radius, 2.0);

    // addPacking: mass = rho 4/3 pi r^3, I = 2/5 m r^2 (1e-14 relative, round-off).
    dem::Particles p;
    EXPECT_EQ(dem::addPacking(p, s, 2650.0), 4u);
    ASSERT_EQ(p.size(), 4u);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double m = 2650.0*4.0/3.0*pi*std::pow(s[i].radius, 3);
        EXPECT_NEAR(p.mass[i], m, 1e-14*m);
        EXPECT_NEAR(p.inertia[i], 0.4*m*s[i].radius*s[i].radius, 1e-14*p.inertia[i]);
        EXPECT_EQ(p.x[i], s[i].x);
        EXPECT_EQ(p.id[i], static_cast<dem::ParticleId>(i));
    }
}

// The error for a file whose line `line` is `bad` (after two good lines and a comment).
std::string readError(const std::string& name, const std::string& bad, std::string& path)
{
    const TempFile f(name, "0 0 0 1\n# comment\n\n1 1 1 0.5\n" + bad + "\n2 2 2 1\n");
    path = f.path();
    return errorOf([&] { dem::readPacking(f.path()); });
}

TEST(PackingIO, ErrorsNameFileAndLine)
{
    struct Case { const char* name; const char* line; const char* says; };
    const Case cases[] = {
        {"missing.txt", "1 2 3", "expected `x y z radius`"},
        {"extra.txt", "1 2 3 4 5", "expected `x y z radius`"},
        {"word.txt", "1 2 abc 4", "expected `x y z radius`"},
        {"suffix.txt", "1 2 3 0.5mm", "expected `x y z radius`"},
        {"nan.txt", "1 2 3 nan", "expected `x y z radius`"},
        {"negative.txt", "1 2 3 -0.5", "radius must be positive, got -0.5"},
        {"zero.txt", "1 2 3 0", "radius must be positive, got 0"},
    };
    for (const auto& c : cases)
    {
        std::string path;
        const std::string msg = readError(c.name, c.line, path);
        // The bad entry is on line 5: `<file>:5:` and the reason.
        EXPECT_TRUE(contains(msg, path + ":5:")) << c.name << ": " << msg;
        EXPECT_TRUE(contains(msg, c.says)) << c.name << ": " << msg;
        std::printf("  %-13s -> %s\n", c.name, msg.c_str());
    }
}

TEST(PackingIO, EmptyAndMissingFilesAreErrors)
{
    {
        const TempFile f("empty.txt", "");
        const std::string msg = errorOf([&] { dem::readPacking(f.path()); });
        EXPECT_TRUE(contains(msg, f.path()) && contains(msg, "holds no particles")) << msg;
    }
    {
        const TempFile f("comments.txt", "# only\n\n   # comments\n");
        const std::string msg = errorOf([&] { dem::readPacking(f.path()); });
        EXPECT_TRUE(contains(msg, f.path()) && contains(msg, "holds no particles")) << msg;
    }
    {
        const TempFile f("doesNotExist.txt");  // never written
        const std::string msg = errorOf([&] { dem::readPacking(f.path()); });
        EXPECT_TRUE(contains(msg, "cannot open") && contains(msg, f.path())) << msg;
    }
}

std::vector<std::vector<double>> readRows(const std::string& path, std::vector<std::string>& header)
{
    std::ifstream in(path);
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(in, line))
    {
        if (!line.empty() && line[0] == '#') { header.push_back(line); continue; }
        std::istringstream is(line);
        std::vector<double> row;
        double v;
        while (is >> v) row.push_back(v);
        rows.push_back(row);
    }
    return rows;
}

TEST(PackingIO, ParticleStatesReadBack)
{
    dem::Particles p;
    p.add(Vec3(0.1, -0.2, 0.3), 0.01, 2500.0, Vec3(1.0, 2.0, -3.0), Vec3(10.0, 0.0, -5.5));
    p.add(Vec3(1.0/3.0, 2.0/3.0, 1e-7), 0.02, 2500.0, Vec3(-0.125, 0.0, 4e-9), Vec3(0.0, 7.0, 0.0));
    p.add(Vec3(-12.5, 1e3, -0.001), 0.015, 2500.0);
    p.force[0] = Vec3(0.5, -0.25, 9.81);
    p.force[2] = Vec3(1.0/7.0, 0.0, -2.0);
    p.reorder({2, 0, 1});  // ids no longer equal indices
    const double time = 0.123456789012345678;

    const TempFile f("states.txt");
    TempFile stale("states.txt.tmp");
    dem::writeParticleStates(f.path(), p, time);
    dem::writeParticleStates(f.path(), p, time);  // overwriting is fine

    std::vector<std::string> header;
    const auto rows = readRows(f.path(), header);
    ASSERT_EQ(header.size(), 2u);
    EXPECT_TRUE(contains(header[0], "time 0.12345678901234568")) << header[0];  // 17 digits
    EXPECT_TRUE(contains(header[1], "id x y z radius vx vy vz wx wy wz fx fy fz")) << header[1];
    ASSERT_EQ(rows.size(), p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        ASSERT_EQ(rows[i].size(), 14u);
        EXPECT_EQ(rows[i][0], static_cast<double>(p.id[i]));
        const double expected[13] = {p.x[i].x(), p.x[i].y(), p.x[i].z(), p.radius[i],
                                     p.v[i].x(), p.v[i].y(), p.v[i].z(),
                                     p.omega[i].x(), p.omega[i].y(), p.omega[i].z(),
                                     p.force[i].x(), p.force[i].y(), p.force[i].z()};
        // 10 significant digits are written: relative rounding error <= 5e-10.
        for (int c = 0; c < 13; ++c)
            EXPECT_NEAR(rows[i][static_cast<std::size_t>(c) + 1], expected[c], 5e-10*std::abs(expected[c]))
                << "particle " << p.id[i] << ", column " << c + 1;
    }
    // Written through a temporary file that is gone afterwards.
    EXPECT_FALSE(std::ifstream(stale.path()).good());

    // An unwritable place is an error naming it.
    const std::string bad = ::testing::TempDir() + "no/such/dir/states.txt";
    const std::string msg = errorOf([&] { dem::writeParticleStates(bad, p, time); });
    EXPECT_TRUE(contains(msg, bad)) << msg;
}

// ---------------------------------------------------------------- checkInitialState

dem::ContactModel wallModel()
{
    dem::ContactModel m;
    m.kn = 1.0e4;
    return m;
}

// Ten spheres of radius 0.01 in a row along x inside a cylinder (axis z) on a
// floor, 1 mm apart; then reordered by the world's own list so that indices
// differ from ids.
struct Scene
{
    dem::World world;
    Scene()
    {
        for (int k = 9; k >= 0; --k) world.particles.add(Vec3(0.021*(k - 4.5), 0.0, 0.02), 0.01, 2500.0);
        world.particleContact.kn = 1.0e4;
        world.addWall<dem::PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), wallModel());
        world.addWall<dem::CylinderWall>("cell", Vec3::Zero(), Vec3::UnitZ(), 0.2,
                                         dem::CylinderWall::Side::inside, wallModel());
    }
    std::size_t indexOf(dem::ParticleId id) const
    {
        for (std::size_t i = 0; i < world.particles.size(); ++i)
            if (world.particles.id[i] == id) return i;
        throw std::runtime_error("no such id");
    }
    void sort()
    {
        world.neighbours().setSortInterval(1);
        world.neighbours().update(world.particles, world.walls, true);
    }
};

TEST(InitialState, AcceptsValidStateAndSmallOverlaps)
{
    Scene s;
    s.sort();
    ASSERT_NE(s.world.particles.id[0], 0);  // reordered
    EXPECT_EQ(errorOf([&] { s.world.checkInitialState(); }), "");
    // Overlaps of 0.5% of r with a neighbour and with the floor are within the
    // default tolerance (1% of the smaller radius).
    s.world.particles.x[s.indexOf(4)].x() = s.world.particles.x[s.indexOf(3)].x() - 0.01995;  // 5e-5 m
    s.world.particles.x[s.indexOf(6)].z() = 0.00995;
    EXPECT_EQ(errorOf([&] { s.world.checkInitialState(); }), "");
    // The same overlaps fail a tighter tolerance (0.1%).
    EXPECT_NE(errorOf([&] { s.world.checkInitialState(0.001); }), "");
    // The check does not touch the world's particles.
    EXPECT_EQ(s.world.particles.x[s.indexOf(6)].z(), 0.00995);
}

TEST(InitialState, RejectsOverlappingParticlesById)
{
    Scene s;
    s.sort();
    // Particles 3 and 7: move 7 onto 3, overlapping by 0.5 mm = 5% of r.
    s.world.particles.x[s.indexOf(7)] = s.world.particles.x[s.indexOf(3)] + Vec3(0.0, 0.0195, 0.0);
    const std::string msg = errorOf([&] { s.world.checkInitialState(); });
    std::printf("  %s\n", msg.c_str());
    EXPECT_TRUE(contains(msg, "particles 3 and 7 overlap")) << msg;
    // The overlap is reported in metres: 0.0005 (to the printed precision).
    EXPECT_TRUE(contains(msg, "by 0.0005")) << msg;
}

TEST(InitialState, RejectsParticlesOutsideOrOverlappingWalls)
{
    {
        Scene s;
        s.sort();
        s.world.particles.x[s.indexOf(5)].z() = -0.001;  // centre below the floor
        const std::string msg = errorOf([&] { s.world.checkInitialState(); });
        std::printf("  %s\n", msg.c_str());
        EXPECT_TRUE(contains(msg, "particle 5") && contains(msg, "outside wall floor")) << msg;
    }
    {
        Scene s;
        s.sort();
        s.world.particles.x[s.indexOf(2)].z() = 0.009;  // 1 mm = 10% of r into the floor
        const std::string msg = errorOf([&] { s.world.checkInitialState(); });
        std::printf("  %s\n", msg.c_str());
        EXPECT_TRUE(contains(msg, "particle 2 overlaps wall floor by 0.001")) << msg;
    }
    {
        Scene s;
        s.sort();
        s.world.particles.x[s.indexOf(8)] = Vec3(0.0, 0.195, 0.02);  // 5 mm into the cylinder
        const std::string msg = errorOf([&] { s.world.checkInitialState(); });
        std::printf("  %s\n", msg.c_str());
        EXPECT_TRUE(contains(msg, "particle 8 overlaps wall cell by 0.005")) << msg;
    }
    {
        Scene s;
        s.sort();
        s.world.particles.x[s.indexOf(0)] = Vec3(0.3, 0.0, 0.02);  // outside the cylinder
        const std::string msg = errorOf([&] { s.world.checkInitialState(); });
        std::printf("  %s\n", msg.c_str());
        EXPECT_TRUE(contains(msg, "particle 0") && contains(msg, "outside wall cell")) << msg;
    }
}
}
