// Dense-bed benchmark of the DEM core: a settled bed of equal spheres in a box
// with planar walls (open top), the physics of ../shared/bench/README.md, run
// for a number of steps after a warm-up. Prints the speed in particle-steps
// per second and a physics sanity check (the bed must stay settled, the floor
// must carry the weight), so a "fast" run that does no work shows.
//
//   denseBedBenchmark --packing denseBed5785.xyzr [--steps 5000] [--warmup 200]
//                     [--replicate NX NY] [--box LX LY] [--sort-interval N]
//
// --replicate tiles the bed NX x NY times in x and y (the walls move to the
// enlarged box) to check that the cost per particle-step does not grow with N.
// The last lines are machine-readable:
//   particle-steps/s: X
//   ns/particle-step: Y
//   ns/particle-step (CPU time): Z
// It exits with status 3, before printing them, if the bed did not stay in
// equilibrium (walls not carrying the weight) or lost its contacts.

#include "dem/Error.hpp"
#include "dem/PackingIO.hpp"
#include "dem/World.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <string>

namespace
{
struct Options
{
    std::string packing;
    long steps = 5000;
    long warmup = 200;
    int nx = 1, ny = 1;
    double lx = 0.31, ly = 0.31;  // box of the packing file (walls at 0 and L)
    int sortInterval = 1;         // reorder by cell at every neighbour build
};

[[noreturn]] void usage(const char* msg)
{
    std::cerr << "denseBedBenchmark: " << msg << "\n"
              << "usage: denseBedBenchmark --packing FILE [--steps N] [--warmup N]"
                 " [--replicate NX NY] [--box LX LY] [--sort-interval N]\n";
    std::exit(2);
}

long toLong(const char* s, long min)
{
    char* end = nullptr;
    const long v = std::strtol(s, &end, 10);
    if (end == s || *end != '\0' || v < min) usage((std::string("bad integer '") + s + "'").c_str());
    return v;
}

double toDouble(const char* s)
{
    char* end = nullptr;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || !(v > 0.0)) usage((std::string("bad length '") + s + "'").c_str());
    return v;
}

Options parse(int argc, char** argv)
{
    Options o;
    for (int a = 1; a < argc; ++a)
    {
        const std::string k = argv[a];
        auto need = [&](int n) { if (a + n >= argc) usage(("missing value after " + k).c_str()); };
        if (k == "--packing") { need(1); o.packing = argv[++a]; }
        else if (k == "--steps") { need(1); o.steps = toLong(argv[++a], 1); }
        else if (k == "--warmup") { need(1); o.warmup = toLong(argv[++a], 0); }
        else if (k == "--replicate") { need(2); o.nx = int(toLong(argv[++a], 1)); o.ny = int(toLong(argv[++a], 1)); }
        else if (k == "--box") { need(2); o.lx = toDouble(argv[++a]); o.ly = toDouble(argv[++a]); }
        else if (k == "--sort-interval") { need(1); o.sortInterval = int(toLong(argv[++a], 0)); }
        else if (k == "-h" || k == "--help") usage("help");
        else usage(("unknown option " + k).c_str());
    }
    if (o.packing.empty()) usage("--packing is required");
    return o;
}

// The contact law of the LIGGGHTS input (hooke/stiffness, tangential history).
dem::ContactModel benchContact()
{
    dem::ContactModel m;
    m.normal = dem::NormalType::linear;
    m.kn = 5.0e6;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = 1.25e6;
    m.mu = 0.6;
    m.setMassProportionalDamping(27700.0, 13850.0);  // eta = gamma * m_eff
    return m;
}

struct Counts
{
    std::size_t particleContacts = 0, wallContacts = 0;
};

Counts countContacts(const dem::World& world)
{
    Counts c;
    world.forEachContact([&](const dem::ContactRecord& r) { ++(r.wall ? c.wallContacts : c.particleContacts); });
    return c;
}
}

int main(int argc, char** argv)
try
{
    const Options o = parse(argc, argv);
    const double density = 2650.0;
    const std::vector<dem::SphereSpec> bed = dem::readPacking(o.packing);

    // Tiles alternate with their mirror images, so that across every seam a
    // wall layer faces its own reflection (particles face particles, voids
    // face voids) and the seam holds like the wall it replaces; plain copies
    // would let the particles of one wall layer drop into the voids of the
    // other and the bed would resettle.
    dem::World world;
    for (int i = 0; i < o.nx; ++i)
        for (int j = 0; j < o.ny; ++j)
            for (const auto& s : bed)
            {
                const double x = i % 2 ? o.lx - s.x.x() : s.x.x();
                const double y = j % 2 ? o.ly - s.x.y() : s.x.y();
                world.particles.add(dem::Vec3(i*o.lx + x, j*o.ly + y, s.x.z()), s.radius, density);
            }
    const double lx = o.nx*o.lx, ly = o.ny*o.ly;

    world.particleContact = benchContact();
    world.gravity = dem::Vec3(0.0, 0.0, -9.81);
    const dem::ContactModel wallLaw = benchContact();
    using dem::PlaneWall;
    using dem::Vec3;
    world.addWall<PlaneWall>("bottom", Vec3(0, 0, 0), Vec3(0, 0, 1), wallLaw);
    world.addWall<PlaneWall>("xMin", Vec3(0, 0, 0), Vec3(1, 0, 0), wallLaw);
    world.addWall<PlaneWall>("xMax", Vec3(lx, 0, 0), Vec3(-1, 0, 0), wallLaw);
    world.addWall<PlaneWall>("yMin", Vec3(0, 0, 0), Vec3(0, 1, 0), wallLaw);
    world.addWall<PlaneWall>("yMax", Vec3(0, ly, 0), Vec3(0, -1, 0), wallLaw);
    const dem::Wall& bottom = *world.walls[0];

    world.neighbours().setSkin(0.0015);
    world.neighbours().setSortInterval(o.sortInterval);
    world.setTimeStep(1.0e-5);
    // the tiles' seams may overlap a little more than the settled bed does
    world.checkInitialState(o.nx*o.ny > 1 ? 0.1 : 0.01);

    const std::size_t n = world.particles.size();
    double weight = 0.0;
    for (double m : world.particles.mass) weight += m*9.81;

    std::printf("denseBed: %zu particles (%d x %d tiles of %s), box %.4g x %.4g m, dt %g s\n",
                n, o.nx, o.ny, o.packing.c_str(), lx, ly, world.timeStep());

    world.run(static_cast<std::uint64_t>(o.warmup));
    const std::size_t buildsBefore = world.neighbours().builds();

    // Wall-clock time is the figure; the CPU time beside it shows whether
    // another job took the core (then CPU time < wall time).
    const std::clock_t c0 = std::clock();
    const auto t0 = std::chrono::steady_clock::now();
    world.run(static_cast<std::uint64_t>(o.steps));
    const auto t1 = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    const double seconds = std::chrono::duration<double>(t1 - t0).count();
    const double cpuSeconds = double(c1 - c0)/CLOCKS_PER_SEC;

    // Physics sanity after the timed run: still at rest, the floor carries
    // the weight (less what the side walls hold by friction).
    double vMax = 0.0;
    for (const auto& v : world.particles.v) vMax = std::max(vMax, v.norm());
    double wallsZ = 0.0;
    for (const auto& w : world.walls) wallsZ += w->force.z();
    const Counts c = countContacts(world);

    std::printf("denseBed: warm-up %ld steps, timed %ld steps in %.3f s (CPU %.3f s); neighbour builds %zu"
                " in the timed steps (%zu in all), %zu pairs in the list\n",
                o.warmup, o.steps, seconds, cpuSeconds, world.neighbours().builds() - buildsBefore,
                world.neighbours().builds(), world.neighbours().pairCount());
    std::printf("denseBed: contacts %zu particle-particle + %zu particle-wall; coordination %.3f"
                " (particle-particle only %.3f)\n",
                c.particleContacts, c.wallContacts, (2.0*c.particleContacts + c.wallContacts)/double(n),
                2.0*c.particleContacts/double(n));
    std::printf("denseBed: sanity: max speed %.3g m/s; floor normal force / weight %.4f;"
                " all walls' vertical force / weight %.4f\n",
                vMax, bottom.normalForce/weight, -wallsZ/weight);

    const double balance = -wallsZ/weight, coordination = 2.0*c.particleContacts/double(n);
    if (!(std::abs(balance - 1.0) < 0.05) || !(coordination > 3.0))
    {
        std::fprintf(stderr, "denseBedBenchmark: sanity check failed: the walls carry %.4f of the weight"
                     " (must be 1 within 5%%), coordination %.3f (must be > 3)\n", balance, coordination);
        return 3;
    }

    const double rate = double(n)*double(o.steps)/seconds;
    std::printf("particle-steps/s: %.4g\n", rate);
    std::printf("ns/particle-step: %.2f\n", 1.0e9/rate);
    std::printf("ns/particle-step (CPU time): %.2f\n", 1.0e9*cpuSeconds/(double(n)*double(o.steps)));
    return 0;
}
catch (const dem::Error& e)
{
    std::cerr << "denseBedBenchmark: " << e.what() << '\n';
    return 1;
}
