// Specimen generation (Specimen.hpp).
//
// 1. Insertion: random sequential addition of N centres, uniform in the part
//    of the cylinder that keeps a sphere of the reduced radius rr =
//    radiusFactor*r inside every wall, rejecting any overlap (checked on a
//    grid of cells of side 2 rr: O(1) per attempt). The random numbers come
//    from std::mt19937_64 (its sequence is fixed by the standard) mapped to
//    doubles here, and the disc is sampled by rejection from its square (no
//    trigonometric functions), so a seed gives the same specimen everywhere.
// 2. Growth: over growthSteps DEM steps the radii grow linearly from rr to r,
//    walls fixed. During growth the density is scaled so that every ball
//    keeps its final mass (the time step chosen for the full-size balls is
//    stable throughout, the small balls are not lighter); at the end the
//    density is the specified one exactly. Velocities and spins are zeroed
//    every velocityResetInterval growth steps and at the end of growth (a
//    quench: the kinetic energy that the growth pumps into the packing is
//    removed instead of waiting for the contact dashpots).
//    The neighbour list's own rebuild criterion (2 max displacement >= skin)
//    does not know about growth, so the list is invalidated here as soon as
//    2 (growth + max displacement) since the last build reaches the skin:
//    a pair's gap shrinks by at most that much, so no contact is missed.
// 3. Relaxation: DEM steps until the unbalanced-force ratio is below
//    relaxTolerance (checked every 20 steps) or maxRelaxSteps. A specimen
//    that is not jammed at full size (few contacts, balls drifting: the
//    ratio stays near 1) relaxes for maxRelaxSteps. With
//    relaxStagnationWindow W > 0 it also stops once the smallest ratio of
//    the last W steps is not relaxStagnationFraction below the smallest one
//    before them: the loose specimens of 10^5-10^6 balls (e 0.87) fall to
//    0.1-0.15 in 2000-4000 steps and then wander there until maxRelaxSteps
//    (83 % of the steps of a 10^6-ball generation; doc/parallel.md).
// Distributed (GenerationRanks, Specimen.hpp): the insertion is the serial
// one on every rank; growth and relaxation go through the distributed step
// (every ball has the same radius: each rank sets its ghosts' radii as their
// owners do), the list criterion of the growth is decided over all ranks (a
// build is collective; the reference positions are taken after it, on the
// rank that owns the ball then), the ratio and the wall stresses are sums
// over the ranks; at the end every rank gets the whole specimen back.
//    growth frictionDecrease replaces the linear schedule by YADE's
//    triaxial compaction (Chareyre's REFD, "radius expansion with friction
//    decrease": TriaxialStressController's internalCompaction and the
//    friction loop of its examples/triax-tutorial/script-session1.py). The
//    radius grows each step by maxGrowth (1 - p/generationStress), maxGrowth
//    = (r - rr)/growthSteps and p the mean wall stress of the last step
//    ((sigma_a + 2 sigma_r)/3, walls fixed); once the packing carries the
//    stress (p averaged over 100 steps within 5 % of it) the gain is 10x
//    lower (YADE's finalMaxMultiplier, 1/10 of its maxMultiplier) and may
//    shrink the balls, and the friction angle falls by 5 % (YADE's 0.95 per
//    O.run(500)) from the law's, at most every 500 steps and only while the
//    packing carries the stress (or after 20000 steps without a decrease), so
//    the packing densifies under the stress until the balls reach full size,
//    that is the packed void ratio (YADE's target porosity: here N, r and
//    the cell fix it). Below 0.01 rad the friction is 0 and the balls grow at
//    maxGrowth to full size (a packed e denser than frictionless jamming at
//    the stress: compressed, as linear growth at mu 0). A packing looser
//    than the law's friction can jam at the stress never carries it and
//    reaches full size as a gas (as with linear growth).
// During 2 and 3 the ball-ball friction may be replaced (generationFriction)
// and the rolling resistance is off unless generationRolling: elastic,
// unlimited rolling springs wound up by the large rearrangements of growth
// lock the packing at MPa stresses, and Table 2 gives identical e0 for the
// tests with and without rolling restraint (our reading: the packing was made
// without it). The world's contact law is restored at the end (rolling
// moments start from zero). The ball-wall laws keep their rolling unless
// generationWallRolling is off (then no contact has rolling resistance while
// the balls grow; the walls' laws are restored at the end too).
// Gravity is whatever the caller set (the paper has none).
#include "laboratory/Specimen.hpp"
#include "laboratory/SpecimenGather.hpp"
#include "dem/SphereGeometry.hpp"
#include "laboratory/Measurements.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace lab
{
namespace
{
using dem::pi;

// Consecutive failed attempts after which a ball is declared impossible to place.
constexpr std::size_t maxAttemptsPerBall = 200000;
// Relaxation: steps between two evaluations of the unbalanced-force ratio.
constexpr std::size_t relaxCheckInterval = 20;

double ballVolume(double d) { return pi*d*d*d/6.0; }

void checkDiameter(double d)
{
    if (!(d > 0.0) || !std::isfinite(d)) dem::fail("specimen: ball diameter must be positive and finite, got ", d);
}

void checkGeometry(const CellGeometry& cell)
{
    if (!(cell.diameter > 0.0) || !std::isfinite(cell.diameter) || !(cell.height > 0.0) || !std::isfinite(cell.height))
        dem::fail("specimen: cell diameter and height must be positive, got ", cell.diameter, " and ", cell.height);
}

// Most balls a specimen may have: far beyond what fits in memory, and a
// ball/cell size ratio whose cube cannot overflow or underflow.
constexpr double maxBalls = 1e9;

// The ball must fit in the cell and be no smaller than 1e-4 of it, checked
// on the ratio before any volume is computed (1e-200 or 1e300 would
// underflow or overflow into a floating-point trap).
void checkBallSize(const CellGeometry& cell, double d)
{
    checkDiameter(d);
    const double size = std::min(cell.diameter, cell.height);
    if (d > size)
        dem::fail("specimen: ball diameter ", d, " m does not fit into the cell (diameter ", cell.diameter,
                  " m, height ", cell.height, " m)");
    if (d < 1e-4*size)
        dem::fail("specimen: ball diameter ", d, " m is below 1e-4 of the cell size ", size,
                  " m: more than ", maxBalls, " balls");
}

// Uniform doubles in [0, 1) with our own mapping of the engine's output.
class Uniform
{
public:
    explicit Uniform(std::uint64_t seed) : engine_(seed) {}
    double operator()() { return static_cast<double>(engine_() >> 11)*0x1.0p-53; }

private:
    std::mt19937_64 engine_;
};

// Cells of side >= 2 rr over the insertion box: a new centre can only overlap
// centres in its own and the 26 neighbouring cells.
class InsertionGrid
{
public:
    InsertionGrid(const dem::Vec3& lo, const dem::Vec3& hi, double minDistance)
        : lo_(lo), d2_(minDistance*minDistance)
    {
        for (int k = 0; k < 3; ++k)
        {
            n_[k] = std::max(1L, static_cast<long>(std::floor((hi[k] - lo[k])/minDistance)));
            h_[k] = (hi[k] - lo[k])/static_cast<double>(n_[k]);
            if (!(h_[k] >= minDistance)) h_[k] = minDistance;  // degenerate (zero-width) boxes
        }
        cells_.resize(static_cast<std::size_t>(n_[0]*n_[1]*n_[2]));
    }

    bool free(const dem::Vec3& x) const
    {
        long c[3];
        cellOf(x, c);
        for (long z = std::max(0L, c[2] - 1); z <= std::min(n_[2] - 1, c[2] + 1); ++z)
            for (long y = std::max(0L, c[1] - 1); y <= std::min(n_[1] - 1, c[1] + 1); ++y)
                for (long xx = std::max(0L, c[0] - 1); xx <= std::min(n_[0] - 1, c[0] + 1); ++xx)
                    for (const std::size_t j : cells_[index(xx, y, z)])
                        if ((centres_[j] - x).squaredNorm() < d2_) return false;
        return true;
    }

    void insert(const dem::Vec3& x)
    {
        long c[3];
        cellOf(x, c);
        cells_[index(c[0], c[1], c[2])].push_back(centres_.size());
        centres_.push_back(x);
    }

    const std::vector<dem::Vec3>& centres() const { return centres_; }

private:
    void cellOf(const dem::Vec3& x, long c[3]) const
    {
        for (int k = 0; k < 3; ++k)
            c[k] = std::clamp(static_cast<long>(std::floor((x[k] - lo_[k])/h_[k])), 0L, n_[k] - 1);
    }
    std::size_t index(long x, long y, long z) const { return static_cast<std::size_t>(x + n_[0]*(y + n_[1]*z)); }

    dem::Vec3 lo_;
    double d2_;
    long n_[3];
    double h_[3];
    std::vector<std::vector<std::size_t>> cells_;
    std::vector<dem::Vec3> centres_;
};

void validate(const SpecimenSpec& s)
{
    checkDiameter(s.ballDiameter);
    if (!(s.density > 0.0) || !std::isfinite(s.density))
        dem::fail("specimen: density must be positive and finite, got ", s.density);
    if (s.nParticles == 0 && (!(s.packedVoidRatio > 0.0) || !std::isfinite(s.packedVoidRatio)))
        dem::fail("specimen: packed void ratio must be positive, got ", s.packedVoidRatio);
    if (!(s.radiusFactor > 0.0 && s.radiusFactor <= 1.0))
        dem::fail("specimen: radiusFactor (reduced insertion radius / radius) must be in (0, 1], got ",
                  s.radiusFactor);
    if (s.radiusFactor < 1.0 && s.growthSteps == 0)
        dem::fail("specimen: growthSteps must be at least 1 when radiusFactor < 1 (got 0)");
    if (!(s.relaxTolerance >= 0.0)) dem::fail("specimen: relaxTolerance must be >= 0, got ", s.relaxTolerance);
    if (s.relaxStagnationWindow % relaxCheckInterval != 0)
        dem::fail("specimen: relaxStagnationWindow must be a multiple of ", relaxCheckInterval,
                  " steps (the interval of the unbalanced-force checks), got ", s.relaxStagnationWindow);
    if (!(s.relaxStagnationFraction > 0.0 && s.relaxStagnationFraction < 1.0))
        dem::fail("specimen: relaxStagnationFraction must be in (0, 1), got ", s.relaxStagnationFraction);
    if (!std::isfinite(s.generationFriction))
        dem::fail("specimen: generationFriction must be finite (< 0 for the contact law's), got ", s.generationFriction);
    if (s.growth == GrowthProcedure::frictionDecrease)
    {
        if (!(s.generationStress > 0.0) || !std::isfinite(s.generationStress))
            dem::fail("specimen: growth frictionDecrease needs a positive, finite generationStress, got ",
                      s.generationStress);
        if (s.generationFriction >= 0.0)
            dem::fail("specimen: growth frictionDecrease starts from the contact law's friction; generationFriction (",
                      s.generationFriction, ") must not be set");
        if (s.radiusFactor >= 1.0 || s.growthSteps == 0)
            dem::fail("specimen: growth frictionDecrease grows the balls: it needs radiusFactor < 1 and growthSteps "
                      ">= 1 (got ", s.radiusFactor, " and ", s.growthSteps, ")");
    }
}

// The radius servo and friction schedule of growth frictionDecrease (top of
// the file). "Carries the stress": p averaged over a window of steps within
// 5 % of it (single steps of a gas of growing balls hitting the walls reach
// it too; their mean, the gas's kinetic pressure, is tens of Pa).
class FrictionDecrease
{
public:
    FrictionDecrease(double stress, double maxGrowth, double mu)
        : stress_(stress), maxGrowth_(maxGrowth), phi_(std::atan(mu)), mu_(mu) {}

    // Radius change for the next step from the mean wall stress p now.
    double growth(double p)
    {
        sumP_ += p;
        if (mu_ == 0.0) return maxGrowth_;
        const double error = std::clamp(1.0 - p/stress_, -1.0, 1.0);
        return (carried_ ? slowGain : 1.0)*maxGrowth_*error;
    }

    // After a step: true when the friction changed (then mu()). The friction
    // falls only while the packing carries the stress (the balls catch up
    // with each decrease first), or after a long wait (the servo's own
    // error).
    bool afterStep()
    {
        if (++inWindow_ < window) return false;
        const bool carries = sumP_/static_cast<double>(window) >= (1.0 - stressTolerance)*stress_;
        inWindow_ = 0;
        sumP_ = 0.0;
        carried_ = carried_ || carries;
        if (!carried_ || mu_ == 0.0) return false;
        sinceDecrease_ += window;
        if (!(carries && sinceDecrease_ >= decreaseInterval) && sinceDecrease_ < maxWait) return false;
        sinceDecrease_ = 0;
        phi_ *= decreaseFactor;
        mu_ = phi_ < minAngle ? 0.0 : std::tan(phi_);
        return true;
    }
    double mu() const { return mu_; }

private:
    static constexpr std::size_t window = 100;        // [steps]
    static constexpr double stressTolerance = 0.05;
    static constexpr double slowGain = 0.1;           // YADE: finalMaxMultiplier/maxMultiplier
    static constexpr double decreaseFactor = 0.95;    // YADE's triax-tutorial
    static constexpr std::size_t decreaseInterval = 500;
    static constexpr std::size_t maxWait = 20000;     // [steps] without a decrease
    static constexpr double minAngle = 0.01;          // [rad]
    double stress_, maxGrowth_, phi_, mu_;
    bool carried_ = false;
    std::size_t inWindow_ = 0, sinceDecrease_ = 0;
    double sumP_ = 0.0;
};

// The relaxation's stagnation rule (SpecimenSpec::relaxStagnationWindow):
// fed the ratio of every check (relaxCheckInterval steps apart, the first at
// the start of the relaxation), it stops once the smallest ratio of the last
// `window` checks is not `fraction` below the smallest one before them.
// window 0: never.
class Stagnation
{
public:
    Stagnation(std::size_t window, double fraction) : window_(window), fraction_(fraction) {}

    bool stops(double ratio)
    {
        if (window_ == 0) return false;
        ratios_.push_back(ratio);
        if (ratios_.size() <= window_) return false;
        const auto recent = ratios_.end() - static_cast<std::ptrdiff_t>(window_);
        bestBefore_ = std::min(bestBefore_, *(recent - 1));
        return *std::min_element(recent, ratios_.end()) > (1.0 - fraction_)*bestBefore_;
    }

private:
    std::size_t window_;
    double fraction_;
    std::vector<double> ratios_;
    double bestBefore_ = std::numeric_limits<double>::infinity();
};

double meanWallStress(const TriaxialCell& cell)
{
    return (cell.axialContactStress() + 2.0*cell.radialContactStress())/3.0;
}

}

const char* relaxationEndName(RelaxationEnd e)
{
    switch (e)
    {
        case RelaxationEnd::tolerance: return "below relaxTolerance";
        case RelaxationEnd::stagnation: return "on stagnation (relaxStagnationWindow)";
        case RelaxationEnd::maxSteps: break;
    }
    return "at maxRelaxSteps";
}

std::size_t ballNumber(const CellGeometry& cell, double ballDiameter, double voidRatio)
{
    checkGeometry(cell);
    checkBallSize(cell, ballDiameter);
    if (!(voidRatio > 0.0) || !std::isfinite(voidRatio))
        dem::fail("specimen: void ratio must be positive, got ", voidRatio);
    const double v = 0.25*pi*cell.diameter*cell.diameter*cell.height;
    // Rounded down (Table 2); the relative 1e-12 keeps an exact integer ratio
    // from falling to the integer below through rounding errors.
    const double n = v/(ballVolume(ballDiameter)*(1.0 + voidRatio));
    if (n > maxBalls)
        dem::fail("specimen: ball diameter ", ballDiameter, " m and void ratio ", voidRatio, " give ", n,
                  " balls, more than ", maxBalls);
    return static_cast<std::size_t>(std::floor(n*(1.0 + 1e-12)));
}

double voidRatioOf(const CellGeometry& cell, double ballDiameter, std::size_t n)
{
    checkGeometry(cell);
    checkBallSize(cell, ballDiameter);
    if (n == 0) dem::fail("specimen: the void ratio of 0 balls is undefined");
    const double v = 0.25*pi*cell.diameter*cell.diameter*cell.height;
    return v/(static_cast<double>(n)*ballVolume(ballDiameter)) - 1.0;
}

GenerationReport generateSpecimen(TriaxialCell& cell, const SpecimenSpec& spec,
                                  const std::function<void(const GenerationProgress&)>& progress,
                                  const GenerationRanks& ranks)
{
    validate(spec);
    dem::World& world = cell.world();
    dem::Particles& p = world.particles;
    if (!p.empty()) dem::fail("specimen: the world already holds ", p.size(), " particles; generate into an empty world");
    if (!(world.timeStep() > 0.0)) dem::fail("specimen: set the world's time step before generating the specimen");
    for (const dem::Wall* w : {static_cast<dem::Wall*>(&cell.bottom()), static_cast<dem::Wall*>(&cell.top()),
                               static_cast<dem::Wall*>(&cell.cylinder())})
    {
        if (w->controller())
            dem::fail("specimen: wall ", w->name(), " has a controller; the walls must stay fixed during generation");
        if (w->rate() != 0.0)
            dem::fail("specimen: wall ", w->name(), " moves (rate ", w->rate(), "); the walls must stay fixed");
    }

    const double r = 0.5*spec.ballDiameter;
    const double rr = spec.radiusFactor*r;
    const double R = cell.radius(), zBottom = cell.bottomZ(), zTop = cell.topZ();
    const CellGeometry geometry{2.0*R, zTop - zBottom};
    checkBallSize(geometry, spec.ballDiameter);
    if (static_cast<double>(spec.nParticles) > maxBalls)
        dem::fail("specimen: nParticles ", spec.nParticles, " is more than ", maxBalls);
    const std::size_t n = spec.nParticles > 0 ? spec.nParticles : ballNumber(geometry, spec.ballDiameter, spec.packedVoidRatio);

    GenerationReport report;
    report.nParticles = n;
    report.packedVoidRatio = voidRatioOf(geometry, spec.ballDiameter, n);

    // 1. Random sequential insertion at the reduced radius.
    const double rIn = R - rr, zLo = zBottom + rr, zHi = zTop - rr;
    if (!(rIn > 0.0) || !(zHi >= zLo))
        dem::fail("specimen: a ball of reduced radius ", rr, " m does not fit into the cell (radius ", R,
                  " m, height ", zTop - zBottom, " m)");
    InsertionGrid grid(dem::Vec3(-rIn, -rIn, zLo), dem::Vec3(rIn, rIn, zHi), 2.0*rr);
    Uniform uniform(spec.seed);
    for (std::size_t k = 0; k < n; ++k)
    {
        std::size_t attempts = 0;
        for (;;)
        {
            if (attempts == maxAttemptsPerBall)
                dem::fail("specimen: cannot place ball ", k + 1, " of ", n, " at reduced radius ", rr, " m (",
                          spec.radiusFactor, " x ", r, " m) after ", attempts,
                          " random attempts; the cell is too small for N or radiusFactor too large");
            ++attempts;
            const double x = rIn*(2.0*uniform() - 1.0), y = rIn*(2.0*uniform() - 1.0);
            const double z = zLo + (zHi - zLo)*uniform();
            if (x*x + y*y > rIn*rIn) continue;
            const dem::Vec3 c(x, y, z);
            if (!grid.free(c)) continue;
            grid.insert(c);
            break;
        }
        report.insertionAttempts += attempts;
    }

    // The time step must suit the full-size balls (the caller may have set it
    // while the world was empty, when nothing could be checked).
    for (const dem::Vec3& c : grid.centres()) p.add(c, r, spec.density);
    try
    {
        world.setTimeStep(world.timeStep(), spec.forceTimeStep);
    }
    catch (const dem::Error& e)
    {
        dem::fail("specimen: ", e.what(), " (for balls of diameter ", spec.ballDiameter, " m; or set forceTimeStep)");
    }

    // Same mass at every radius during growth (see the top of the file).
    auto setRadiusKeepingMass = [&](std::size_t i, double radius) {
        const double s = r/radius;
        p.density[i] = spec.density*s*s*s;
        p.setRadius(i, radius);
    };
    for (std::size_t i = 0; i < n; ++i) setRadiusKeepingMass(i, rr);
    for (std::size_t i = 0; i < n; ++i) { p.v[i].setZero(); p.omega[i].setZero(); }

    // The contact law during generation (restored on every exit).
    struct RestoreLaw
    {
        dem::World& world;
        dem::ContactModel law;
        std::vector<dem::ContactModel> wallLaws;
        ~RestoreLaw()
        {
            world.particleContact = law;
            for (std::size_t w = 0; w < wallLaws.size(); ++w) world.walls[w]->setContact(wallLaws[w]);
        }
    } restore{world, world.particleContact, {}};
    if (spec.generationFriction >= 0.0) world.particleContact.mu = spec.generationFriction;
    if (!spec.generationRolling) world.particleContact.rolling = dem::RollingType::none;
    if (!spec.generationRolling && !spec.generationWallRolling)
    {
        for (const auto& w : world.walls) restore.wallLaws.push_back(w->contact());
        for (const auto& w : world.walls)
        {
            dem::ContactModel law = w->contact();
            law.rolling = dem::RollingType::none;
            w->setContact(law);
        }
    }

    // 2. Growth. Reference positions for the list criterion, by id (the list
    // may reorder the particles).
    dem::NeighbourList& list = world.neighbours();
    const double skin = list.skin();
    const dem::ParticleId firstId = p.id.empty() ? 0 : *std::min_element(p.id.begin(), p.id.end());

    // Distributed (Specimen.hpp): each rank keeps the balls of its box, whose
    // ghosts' radii it sets as their owners do (the same for every ball).
    const std::unique_ptr<dem::DomainCommunicator> comm = ranks ? ranks(world) : nullptr;
    struct RestoreCommunicator
    {
        dem::World& world;
        const dem::Communicator* previous;
        ~RestoreCommunicator() { world.setCommunicator(previous); }
    } restoreCommunicator{world, world.communicator()};
    if (comm)
    {
        comm->distribute(world);
        world.setCommunicator(comm.get());
    }

    std::vector<dem::Vec3> xRef(n);
    double growthSinceBuild = 0.0;
    auto recordBuild = [&]() {
        for (std::size_t i = 0; i < p.size(); ++i) xRef[static_cast<std::size_t>(p.id[i] - firstId)] = p.x[i];
        growthSinceBuild = 0.0;
    };
    // Serial: the list builds in the next step, at these positions. Distributed:
    // the ranks build together, when any one asks (migrate), and particles
    // move between ranks: the positions are taken right after the build.
    auto markBuild = [&]() {
        list.invalidate();
        if (!comm) recordBuild();
    };
    std::size_t buildsSeen = list.builds();
    auto growthStep = [&]() {
        if (!comm) { world.step(); return; }
        // World::step(Communicator&) with recordBuild after a build
        world.migrateAndUpdateNeighbours(*comm);
        if (list.builds() != buildsSeen) { buildsSeen = list.builds(); recordBuild(); }
        world.stepAfterNeighbours(*comm);
    };
    auto step = [&]() { if (comm) world.step(*comm); else world.step(); };
    markBuild();
    recordBuild();  // (distributed: the positions the first build will see)

    double radiusNow = rr;
    const std::size_t growthSteps = spec.radiusFactor < 1.0 ? spec.growthSteps : 0;
    const bool servo = spec.growth == GrowthProcedure::frictionDecrease;
    FrictionDecrease refd(spec.generationStress, growthSteps > 0 ? (r - rr)/static_cast<double>(growthSteps) : 0.0,
                          world.particleContact.mu);
    std::size_t k = 0;
    for (bool last = growthSteps == 0; !last;)
    {
        ++k;
        double radiusNext;
        if (servo)
        {
            radiusNext = std::max(rr, std::min(r, radiusNow + refd.growth(meanWallStress(cell))));
            last = radiusNext >= r;
        }
        else
        {
            last = k == growthSteps;
            radiusNext = last ? r : rr + (r - rr)*static_cast<double>(k)/static_cast<double>(growthSteps);
        }
        if (last)
            for (std::size_t i = 0; i < p.sizeWithGhosts(); ++i) { p.density[i] = spec.density; p.setRadius(i, r); }
        else
            for (std::size_t i = 0; i < p.sizeWithGhosts(); ++i) setRadiusKeepingMass(i, radiusNext);
        growthSinceBuild += std::max(0.0, radiusNext - radiusNow);
        radiusNow = radiusNext;

        double maxDisp2 = 0.0;
        for (std::size_t i = 0; i < p.size(); ++i)
            maxDisp2 = std::max(maxDisp2, (p.x[i] - xRef[static_cast<std::size_t>(p.id[i] - firstId)]).squaredNorm());
        if (2.0*(growthSinceBuild + std::sqrt(maxDisp2)) >= skin) markBuild();

        growthStep();
        if (servo && refd.afterStep()) world.particleContact.mu = refd.mu();
        if ((spec.velocityResetInterval > 0 && k % spec.velocityResetInterval == 0) || last)
            for (std::size_t i = 0; i < p.size(); ++i) { p.v[i].setZero(); p.omega[i].setZero(); }
        if (progress && k % progressInterval == 0) progress({"growth", k, servo ? 0 : growthSteps, 0.0});
    }
    report.growthSteps = k;
    // From here the radii are fixed and the list's own criterion is exact.
    if (growthSteps == 0)
        for (std::size_t i = 0; i < p.sizeWithGhosts(); ++i) { p.density[i] = spec.density; p.setRadius(i, r); }
    list.invalidate();

    // 3. Relaxation, walls fixed. The ratio needs the forces of one step.
    if (growthSteps == 0) { step(); ++report.relaxSteps; }
    // (distributed: the ratio's contacts with the ghosts at the state reached)
    auto ratio = [&]() {
        if (comm) comm->exchangeGhostPositions(world);
        return unbalancedForceRatio(world);
    };
    report.unbalancedForceRatio = ratio();
    Stagnation stagnation(spec.relaxStagnationWindow/relaxCheckInterval, spec.relaxStagnationFraction);
    bool stagnated = false;
    while (report.unbalancedForceRatio >= spec.relaxTolerance && report.relaxSteps < spec.maxRelaxSteps)
    {
        if ((stagnated = stagnation.stops(report.unbalancedForceRatio))) break;
        const std::size_t steps = std::min(relaxCheckInterval, spec.maxRelaxSteps - report.relaxSteps);
        for (std::size_t s = 0; s < steps; ++s) step();
        report.relaxSteps += steps;
        report.unbalancedForceRatio = ratio();
        if (progress && report.relaxSteps % progressInterval == 0)
            progress({"relaxation", report.relaxSteps, spec.maxRelaxSteps, report.unbalancedForceRatio});
    }
    report.relaxationEnd = report.unbalancedForceRatio < spec.relaxTolerance ? RelaxationEnd::tolerance
                           : stagnated ? RelaxationEnd::stagnation : RelaxationEnd::maxSteps;
    report.finalGenerationFriction = world.particleContact.mu;
    report.meanWallStress = meanWallStress(cell);
    if (comm) gatherWholeSpecimen(world, *comm);
    return report;
}
}
