// Specimen generation (laboratory/Specimen.hpp) in the paper's cell
// (0.10 m x 0.20 m, balls of 0.015 m, Table 1's contact law):
//   - ballNumber reproduces Table 2's ball numbers for all eight packed void
//     ratios (exact: N = floor(V/(V_b (1 + e)))), voidRatioOf the void ratios
//     of NOTES.md (to 1e-3, the precision they are quoted with);
//   - a generated specimen (e = 0.900 -> 467 balls) has exactly N balls, all
//     inside the cell (no centre closer than 0.99 r to a wall), a max overlap
//     below 1 % of r, the contact law restored, and the list's touching pairs
//     equal the brute-force set (the growth never outran the neighbour skin);
//   - same seed -> bitwise identical positions, different seed -> different;
//   - the progress callback reports growth and relaxation, changes nothing;
//   - bad input (diameter, density, void ratio, radiusFactor, N that cannot
//     fit, a time step too large for the balls) throws dem::Error naming it.
#include "laboratory/Specimen.hpp"
#include "triaxialTestHelpers.hpp"
#include "laboratory/Measurements.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace
{
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;
constexpr double d = 0.015, r = 0.5*d, rho = 2650.0;

// Table 1 (triaxialTestHelpers.hpp): Kn = 5e6 N/m everywhere, ks = 1.25e6
// N/m and mu = 0.6 between balls, frictionless walls, rolling Kr = 70.3 N m,
// etaR = 1e-3 N m s. Damping ratio 0.5 (stable at dt = 0.2 sqrt(m/kn) in
// dense packings).
dem::ContactModel ballLaw() { return labTest::ballContact(labTest::Options{}); }
dem::ContactModel wallLaw() { return labTest::wallContact(labTest::Options{}); }
double ballMass() { return rho*pi*d*d*d/6.0; }

struct Lab
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;

    explicit Lab(double dtFactor = 0.2)
    {
        world.particleContact = ballLaw();
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{}, wallLaw());
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(dtFactor*std::sqrt(ballMass()/5.0e6));
    }
};

// A short schedule: growth over 2000 steps, at most 4000 relaxation steps.
lab::SpecimenSpec quickSpec(double e, std::uint64_t seed)
{
    lab::SpecimenSpec s;
    s.packedVoidRatio = e;
    s.seed = seed;
    s.growthSteps = 2000;
    s.maxRelaxSteps = 4000;
    return s;
}

std::vector<Vec3> positionsById(const dem::Particles& p)
{
    std::vector<Vec3> x(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) x.at(static_cast<std::size_t>(p.id[i])) = p.x[i];
    return x;
}

template<class F>
std::string messageOf(F&& f)
{
    try { f(); }
    catch (const dem::Error& e) { return e.what(); }
    return "";
}

// One specimen for the property tests (generated once).
class GeneratedSpecimen : public ::testing::Test
{
protected:
    static void SetUpTestSuite()
    {
        lab_ = new Lab;
        report_ = new lab::GenerationReport(lab::generateSpecimen(*lab_->cell, quickSpec(0.900, 7)));
        std::printf("  e = 0.900: N = %zu, e = %.4f, %zu insertion attempts, %zu relaxation steps, "
                    "unbalanced-force ratio %.3g, %zu list builds\n",
                    report_->nParticles, report_->packedVoidRatio, report_->insertionAttempts,
                    report_->relaxSteps, report_->unbalancedForceRatio, lab_->world.neighbours().builds());
    }
    static void TearDownTestSuite()
    {
        delete report_;
        delete lab_;
    }
    static Lab* lab_;
    static lab::GenerationReport* report_;
};
Lab* GeneratedSpecimen::lab_ = nullptr;
lab::GenerationReport* GeneratedSpecimen::report_ = nullptr;
}

TEST(BallNumber, ReproducesTable2)
{
    const lab::CellGeometry cell;  // 0.10 m x 0.20 m
    const std::vector<std::pair<double, std::size_t>> table2{
        {1.00, 444}, {0.900, 467}, {0.880, 472}, {0.870, 475},
        {0.860, 477}, {0.850, 480}, {0.800, 493}, {0.750, 507}};
    for (const auto& [e, n] : table2)
    {
        EXPECT_EQ(lab::ballNumber(cell, d, e), n) << "packed void ratio " << e;
        std::printf("  e = %.3f -> N = %zu (Table 2: %zu)\n", e, lab::ballNumber(cell, d, e), n);
    }
}

TEST(BallNumber, VoidRatioOfReproducesNotes)
{
    const lab::CellGeometry cell;
    const std::vector<std::pair<std::size_t, double>> notes{
        {444, 1.002}, {467, 0.903}, {472, 0.883}, {475, 0.871},
        {477, 0.864}, {480, 0.852}, {493, 0.803}, {507, 0.753}};
    for (const auto& [n, e] : notes)
    {
        const double eN = lab::voidRatioOf(cell, d, n);
        std::printf("  N = %zu -> e = %.5f (NOTES.md: %.3f)\n", n, eN, e);
        EXPECT_NEAR(eN, e, 1e-3) << "N = " << n;
        // round trip: the void ratio of N balls gives back N
        EXPECT_EQ(lab::ballNumber(cell, d, eN), n);
    }
}

TEST_F(GeneratedSpecimen, HasExactlyNBallsOfFullSize)
{
    const dem::Particles& p = lab_->world.particles;
    ASSERT_EQ(report_->nParticles, 467u);
    ASSERT_EQ(p.size(), 467u);
    EXPECT_NEAR(report_->packedVoidRatio, 0.9034, 1e-4);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        EXPECT_EQ(p.radius[i], r);
        EXPECT_EQ(p.density[i], rho);
        EXPECT_NEAR(p.mass[i], ballMass(), 1e-15);
    }
    EXPECT_NEAR(lab::solidVolume(lab_->world), 467*pi*d*d*d/6.0, 1e-15);
}

TEST_F(GeneratedSpecimen, AllBallsInsideTheCellWithSmallOverlaps)
{
    const dem::World& w = lab_->world;
    const lab::TriaxialCell& cell = *lab_->cell;
    const dem::Particles& p = w.particles;
    double minWall = 1e9;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const Vec3& x = p.x[i];
        const double distance = std::min({x.z() - cell.bottomZ(), cell.topZ() - x.z(),
                                          cell.radius() - std::hypot(x.x(), x.y())});
        minWall = std::min(minWall, distance);
        EXPECT_GE(distance, 0.99*r) << "ball " << p.id[i] << " at " << x.transpose();
    }
    double maxOverlap = 0.0;
    w.forEachContact([&](const dem::ContactRecord& c) { maxOverlap = std::max(maxOverlap, c.overlap); });
    std::printf("  closest centre-wall distance %.6f r, max overlap %.3e r\n", minWall/r, maxOverlap/r);
    EXPECT_LT(maxOverlap, 0.01*r);
    // the cell did not move
    EXPECT_EQ(cell.bottomZ(), 0.0);
    EXPECT_EQ(cell.topZ(), 0.2);
    EXPECT_EQ(cell.radius(), 0.05);
}

TEST_F(GeneratedSpecimen, ContactLawRestored)
{
    const dem::ContactModel& m = lab_->world.particleContact;
    EXPECT_EQ(m.rolling, dem::RollingType::linearSpring);
    EXPECT_EQ(m.kr, 70.3);
    EXPECT_EQ(m.mu, 0.6);
    // rolling was off during generation: no rolling moment is stored
    for (const auto& h : lab_->world.neighbours().history) EXPECT_TRUE(h.rolling.isZero(0.0));
}

TEST_F(GeneratedSpecimen, NeighbourListHoldsEveryTouchingPair)
{
    const dem::World& w = lab_->world;
    const dem::Particles& p = w.particles;
    std::set<std::pair<std::size_t, std::size_t>> list, brute;
    w.forEachContact([&](const dem::ContactRecord& c) {
        if (!c.wall) list.emplace(std::min(c.a, c.b), std::max(c.a, c.b));
    });
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j)
            if ((p.x[i] - p.x[j]).norm() < p.radius[i] + p.radius[j]) brute.emplace(i, j);
    std::printf("  touching pairs: %zu (brute force %zu)\n", list.size(), brute.size());
    EXPECT_EQ(list, brute);
}

TEST(Specimen, SameSeedSamePositionsOtherSeedDifferent)
{
    Lab a, b, c;
    lab::SpecimenSpec s = quickSpec(0.900, 11);
    s.growthSteps = 500;   // the insertion and the DEM are what is compared;
    s.maxRelaxSteps = 200; // a short schedule is enough
    lab::generateSpecimen(*a.cell, s);
    lab::generateSpecimen(*b.cell, s);
    s.seed = 12;
    lab::generateSpecimen(*c.cell, s);
    const auto xa = positionsById(a.world.particles), xb = positionsById(b.world.particles),
               xc = positionsById(c.world.particles);
    ASSERT_EQ(xa.size(), xb.size());
    ASSERT_EQ(xa.size(), xc.size());
    std::size_t same = 0, differentFromC = 0;
    for (std::size_t k = 0; k < xa.size(); ++k)
    {
        same += xa[k] == xb[k];
        differentFromC += (xa[k] - xc[k]).norm() > 0.1*r;
    }
    EXPECT_EQ(same, xa.size()) << "same seed, same binary: positions must agree bit for bit";
    EXPECT_GT(differentFromC, xa.size()*9/10) << "another seed must give another specimen";
}

// The progress callback sees every progressInterval-th growth step and the
// relaxation's checks at that interval, in order, and changes nothing: the
// specimen is bit for bit the one generated without it.
TEST(Specimen, ProgressReportsThePhasesAndChangesNothing)
{
    Lab a, b;
    lab::SpecimenSpec s = quickSpec(0.900, 11);
    s.growthSteps = 2000;
    s.maxRelaxSteps = 1000;
    s.relaxTolerance = 1e-9;  // (never reached: the relaxation runs its 1000 steps)
    std::vector<lab::GenerationProgress> seen;
    lab::generateSpecimen(*a.cell, s, [&](const lab::GenerationProgress& g) { seen.push_back(g); });
    lab::generateSpecimen(*b.cell, s);
    ASSERT_EQ(seen.size(), 2000/lab::progressInterval + 1000/lab::progressInterval);
    for (std::size_t k = 0; k < 4; ++k)
    {
        EXPECT_STREQ(seen[k].phase, "growth");
        EXPECT_EQ(seen[k].step, (k + 1)*lab::progressInterval);
        EXPECT_EQ(seen[k].steps, 2000u);
    }
    for (std::size_t k = 4; k < seen.size(); ++k)
    {
        EXPECT_STREQ(seen[k].phase, "relaxation");
        EXPECT_EQ(seen[k].step, (k - 3)*lab::progressInterval);
        EXPECT_GT(seen[k].unbalancedForceRatio, 0.0);
    }
    EXPECT_EQ(positionsById(a.world.particles), positionsById(b.world.particles));
}

TEST(Specimen, BadInputThrowsNamingTheProblem)
{
    const lab::CellGeometry cell;
    EXPECT_THROW(lab::ballNumber(cell, -0.015, 0.8), dem::Error);
    EXPECT_THROW(lab::ballNumber(cell, 0.0, 0.8), dem::Error);
    EXPECT_THROW(lab::ballNumber(cell, d, 0.0), dem::Error);
    EXPECT_THROW(lab::ballNumber(cell, d, -0.5), dem::Error);
    EXPECT_THROW(lab::voidRatioOf(cell, d, 0), dem::Error);

    auto generate = [](lab::SpecimenSpec s) {
        Lab l;
        lab::generateSpecimen(*l.cell, s);
    };
    lab::SpecimenSpec s = quickSpec(0.8, 1);
    s.ballDiameter = -0.015;
    std::string m = messageOf([&] { generate(s); });
    std::printf("  negative diameter: %s\n", m.c_str());
    EXPECT_NE(m.find("diameter"), std::string::npos);

    s = quickSpec(0.8, 1);
    s.density = 0.0;
    m = messageOf([&] { generate(s); });
    EXPECT_NE(m.find("density"), std::string::npos) << m;

    s = quickSpec(0.0, 1);
    m = messageOf([&] { generate(s); });
    EXPECT_NE(m.find("void ratio"), std::string::npos) << m;

    s = quickSpec(0.8, 1);
    s.radiusFactor = 1.5;
    m = messageOf([&] { generate(s); });
    std::printf("  radiusFactor 1.5: %s\n", m.c_str());
    EXPECT_NE(m.find("radiusFactor"), std::string::npos);
    s.radiusFactor = 0.0;
    EXPECT_NE(messageOf([&] { generate(s); }).find("radiusFactor"), std::string::npos);

    s = quickSpec(0.8, 1);
    s.nParticles = 5000;  // 5000 balls at 0.625 r would fill 137 % of the cell
    m = messageOf([&] { generate(s); });
    std::printf("  N = 5000: %s\n", m.c_str());
    EXPECT_NE(m.find("cannot place ball"), std::string::npos);
    EXPECT_NE(m.find("of 5000"), std::string::npos);
    EXPECT_NE(m.find("too small for N or radiusFactor too large"), std::string::npos);
}

TEST(Specimen, RefusesTimeStepTooLargeForTheBallsAndAFilledWorld)
{
    // The time step set on the empty world cannot be checked there; the
    // generator checks it against the full-size balls (0.6 > 0.5 x critical).
    {
        Lab l(0.6);
        const std::string m = messageOf([&] { lab::generateSpecimen(*l.cell, quickSpec(0.8, 1)); });
        std::printf("  dt = 0.6 sqrt(m/kn): %s\n", m.c_str());
        EXPECT_NE(m.find("time step"), std::string::npos);
    }
    {
        Lab l;
        l.world.particles.add(Vec3(0.0, 0.0, 0.1), r, rho);
        EXPECT_THROW(lab::generateSpecimen(*l.cell, quickSpec(0.8, 1)), dem::Error);
    }
}
