// Measurements of the triaxial laboratory (laboratory/Measurements.hpp,
// TriaxialCell.hpp):
//   - cell geometry: plates at z = 0 and z = H - position(), cylinder radius,
//     volume, wall stresses from the walls' normal forces (exact);
//   - Love-Weber average stress against the wall stresses in a jammed,
//     relaxed specimen of the paper (e = 0.753, 507 balls, fixed walls):
//     sigma_zz vs the mean plate stress and (sigma_xx + sigma_yy)/2 vs the
//     cylinder stress within 5 % (in static equilibrium the two are the same
//     sum, so the difference measures what is left of inertia), off-diagonal
//     terms small, the tensor symmetric;
//   - coordination number of a simple cubic lattice of touching spheres
//     (tiny overlap): interior particles 6, Z = 6 (1 - 1/n) exactly;
//   - unbalanced-force ratio: 0 (to round-off) for a pair squeezed
//     symmetrically between two plates, 1 for a free overlapping pair;
//   - TriaxialMeasurement on a synthetic state: strains from a known plate
//     and cylinder motion, void ratio, MIT s' t and Cambridge p' q from set
//     wall forces and a pore pressure (to round-off).
#include "laboratory/Measurements.hpp"
#include "laboratory/Specimen.hpp"
#include "triaxialTestHelpers.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace
{
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;
constexpr double d = 0.015, r = 0.5*d, rho = 2650.0, kn = 5.0e6;

// Table 1's laws (triaxialTestHelpers.hpp), with or without the rolling spring
dem::ContactModel ballLaw(bool rolling)
{
    labTest::Options o;
    o.rolling = rolling;
    return labTest::ballContact(o);
}

dem::ContactModel wallLaw() { return labTest::wallContact(labTest::Options{}); }

double ballMass() { return rho*pi*d*d*d/6.0; }

void report(const char* what, double measured, double expected)
{
    std::printf("  %-30s % .6e  expected % .6e  rel.err % .2e\n", what, measured, expected,
                expected != 0.0 ? (measured - expected)/expected : measured);
}
}

TEST(TriaxialCell, GeometryAndWallStresses)
{
    dem::World world;
    lab::TriaxialCell cell(world, lab::CellGeometry{0.10, 0.20}, wallLaw());
    ASSERT_EQ(world.walls.size(), 3u);
    EXPECT_EQ(cell.bottomZ(), 0.0);
    EXPECT_EQ(cell.topZ(), 0.2);
    EXPECT_EQ(cell.radius(), 0.05);
    EXPECT_DOUBLE_EQ(cell.volume(), pi*0.05*0.05*0.2);
    // the particles' side of each wall is the inside of the cell
    const Vec3 inside(0.01, -0.02, 0.1);
    for (const auto& w : world.walls) EXPECT_GT(w->closestPoint(inside).distance, 0.0) << w->name();
    EXPECT_NEAR(cell.top().closestPoint(inside).distance, 0.1, 1e-15);
    EXPECT_NEAR(cell.cylinder().closestPoint(inside).distance, 0.05 - std::hypot(0.01, 0.02), 1e-15);

    // the top plate moves down by 0.01 (positive position: along its normal -z),
    // the bottom plate up by 0.002, the cylinder shrinks to 0.045
    cell.top().setPosition(0.01);
    cell.bottom().setPosition(0.002);
    cell.cylinder().setPosition(0.045);
    EXPECT_DOUBLE_EQ(cell.topZ(), 0.19);
    EXPECT_DOUBLE_EQ(cell.bottomZ(), 0.002);
    EXPECT_DOUBLE_EQ(cell.height(), 0.188);
    EXPECT_DOUBLE_EQ(cell.volume(), pi*0.045*0.045*0.188);

    cell.bottom().normalForce = 100.0;
    cell.top().normalForce = 120.0;
    cell.cylinder().normalForce = 300.0;
    EXPECT_DOUBLE_EQ(cell.axialStress(), 110.0/(pi*0.045*0.045));
    EXPECT_DOUBLE_EQ(cell.radialStress(), 300.0/(2.0*pi*0.045*0.188));

    EXPECT_THROW(lab::TriaxialCell(world, lab::CellGeometry{-0.1, 0.2}, wallLaw()), dem::Error);
    EXPECT_THROW(lab::TriaxialCell(world, lab::CellGeometry{0.1, 0.0}, wallLaw()), dem::Error);
}

TEST(LoveWeber, AgreesWithWallStressesInAJammedSpecimen)
{
    dem::World world;
    world.particleContact = ballLaw(true);
    lab::TriaxialCell cell(world, lab::CellGeometry{}, wallLaw());
    world.neighbours().setSkin(0.1*r);
    world.setTimeStep(0.2*std::sqrt(ballMass()/kn));
    lab::SpecimenSpec spec;
    spec.packedVoidRatio = 0.753;  // 507 balls: jammed at full size in the fixed cell
    spec.growthSteps = 2000;
    const lab::GenerationReport g = lab::generateSpecimen(cell, spec);
    ASSERT_EQ(g.nParticles, 507u);
    std::printf("  generated: %zu relaxation steps, unbalanced-force ratio %.3g, Z = %.2f\n",
                g.relaxSteps, g.unbalancedForceRatio, lab::coordinationNumber(world));
    ASSERT_LT(g.unbalancedForceRatio, spec.relaxTolerance) << "the specimen must be relaxed (quasi-static)";

    // One more step: the walls' forces and the contacts are of the same state
    // up to one step.
    world.step();
    const Eigen::Matrix3d s = lab::loveWeberStress(world, cell.volume());
    const double axial = cell.axialStress(), radial = cell.radialStress();
    report("sigma_zz vs plates", s(2, 2), axial);
    report("(sigma_xx+sigma_yy)/2 vs cyl.", 0.5*(s(0, 0) + s(1, 1)), radial);
    std::printf("  off-diagonal: xy %.3e xz %.3e yz %.3e Pa\n", s(0, 1), s(0, 2), s(1, 2));

    ASSERT_GT(axial, 1e4) << "the specimen should be jammed and stressed";
    ASSERT_GT(radial, 1e4);
    EXPECT_NEAR(s(2, 2), axial, 0.05*axial);
    EXPECT_NEAR(0.5*(s(0, 0) + s(1, 1)), radial, 0.05*radial);
    const double mean = s.trace()/3.0;
    EXPECT_LT(std::abs(s(0, 1)), 0.1*mean);
    EXPECT_LT(std::abs(s(0, 2)), 0.1*mean);
    EXPECT_LT(std::abs(s(1, 2)), 0.1*mean);
    EXPECT_EQ((s - s.transpose()).norm(), 0.0);
}

TEST(LoveWeber, SingleColumnBetweenPlatesIsExact)
{
    // Three spheres on the z axis squeezed between two plates: every contact
    // carries F = kn delta along z and every component but zz is zero.
    // sigma_zz = F L/V with L the sum of the branch vectors: 2 (2r - delta)
    // between the balls plus r - delta/2 to each wall contact point (the
    // middle of the overlap, as World::forEachContact reports it), i.e.
    // L = H + delta, compression positive.
    dem::World world;
    dem::ContactModel m;
    m.kn = kn;
    world.particleContact = m;
    const double delta = 1e-5, H = 6.0*r - 4.0*delta;
    world.addWall<dem::PlaneWall>("bottom", Vec3::Zero(), Vec3::UnitZ(), m);
    world.addWall<dem::PlaneWall>("top", Vec3(0.0, 0.0, H), -Vec3::UnitZ(), m);
    for (int k = 0; k < 3; ++k) world.particles.add(Vec3(0.0, 0.0, r - delta + k*(2.0*r - delta)), r, rho);
    world.neighbours().setSkin(0.1*r);
    world.neighbours().update(world.particles, world.walls, true);
    const double V = 1.0e-3;
    const Eigen::Matrix3d s = lab::loveWeberStress(world, V);
    const double F = kn*delta, L = 6.0*r - 3.0*delta;
    report("sigma_zz column", s(2, 2), F*L/V);
    EXPECT_NEAR(s(2, 2), F*L/V, 1e-9*F*L/V);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            if (i != 2 || j != 2) { EXPECT_NEAR(s(i, j), 0.0, 1e-12*F*L/V) << i << j; }
    EXPECT_THROW(lab::loveWeberStress(world, 0.0), dem::Error);
}

TEST(CoordinationNumber, SimpleCubicLattice)
{
    // n^3 spheres at spacing 2r(1 - 1e-6): each touches its (up to) six
    // lattice neighbours only. Contacts 3 n^2 (n - 1), Z = 6 (1 - 1/n).
    constexpr int n = 6;
    dem::World world;
    dem::ContactModel m;
    m.kn = kn;
    world.particleContact = m;
    const double a = 2.0*r*(1.0 - 1e-6);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) world.particles.add(Vec3(i*a, j*a, k*a), r, rho);
    world.neighbours().setSkin(0.2*r);
    world.neighbours().update(world.particles, world.walls, true);

    std::map<std::size_t, int> perParticle;
    std::size_t contacts = 0;
    world.forEachContact([&](const dem::ContactRecord& c) {
        ++contacts;
        ++perParticle[c.a];
        ++perParticle[c.b];
    });
    EXPECT_EQ(contacts, static_cast<std::size_t>(3*n*n*(n - 1)));
    const double z = lab::coordinationNumber(world);
    report("Z simple cubic (n = 6)", z, 6.0*(1.0 - 1.0/n));
    EXPECT_DOUBLE_EQ(z, 6.0*(1.0 - 1.0/n));
    // interior particles have exactly six contacts
    for (std::size_t p = 0; p < world.particles.size(); ++p)
    {
        const Vec3 x = world.particles.x[p]/a;
        const bool interior = x.minCoeff() > 0.5 && x.maxCoeff() < n - 1.5;
        if (interior) { EXPECT_EQ(perParticle[p], 6) << "particle at " << x.transpose(); }
    }
    dem::World empty;
    EXPECT_EQ(lab::coordinationNumber(empty), 0.0);
}

TEST(UnbalancedForceRatio, SymmetricStaticPairAndFreePair)
{
    // Pair on the z axis between two plates, all three contacts overlapping by
    // delta (same kn): every ball is in equilibrium.
    {
        dem::World world;
        dem::ContactModel m;
        m.kn = kn;
        m.setDampingRatio(0.5);
        world.particleContact = m;
        const double delta = 1e-5, H = 4.0*r - 3.0*delta;
        world.addWall<dem::PlaneWall>("bottom", Vec3::Zero(), Vec3::UnitZ(), m);
        world.addWall<dem::PlaneWall>("top", Vec3(0.0, 0.0, H), -Vec3::UnitZ(), m);
        world.particles.add(Vec3(0.0, 0.0, r - delta), r, rho);
        world.particles.add(Vec3(0.0, 0.0, H - r + delta), r, rho);
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.2*std::sqrt(ballMass()/kn));
        world.step();
        const double ufr = lab::unbalancedForceRatio(world);
        std::printf("  static symmetric pair: ratio %.3e\n", ufr);
        EXPECT_LT(ufr, 1e-9);
    }
    // A free overlapping pair: the net force on each ball is its contact force.
    {
        dem::World world;
        dem::ContactModel m;
        m.kn = kn;
        world.particleContact = m;
        world.particles.add(Vec3::Zero(), r, rho);
        world.particles.add(Vec3(2.0*r - 1e-5, 0.0, 0.0), r, rho);
        world.neighbours().setSkin(0.1*r);
        world.setTimeStep(0.01*std::sqrt(ballMass()/kn));
        world.step();
        const double ufr = lab::unbalancedForceRatio(world);
        std::printf("  free pair: ratio %.6f\n", ufr);
        // the contact force is re-evaluated one (tiny) step later than the net force
        EXPECT_NEAR(ufr, 1.0, 1e-3);
    }
    dem::World empty;
    EXPECT_EQ(lab::unbalancedForceRatio(empty), 0.0);
}

TEST(TriaxialMeasurement, SyntheticStateGivesExactStrainsAndStressMeasures)
{
    dem::World world;
    world.particleContact.kn = kn;
    lab::TriaxialCell cell(world, lab::CellGeometry{0.10, 0.20}, wallLaw());
    // 100 balls far apart (no contacts): only their solid volume matters
    for (int k = 0; k < 100; ++k)
        world.particles.add(Vec3(0.02*std::cos(0.3*k), 0.02*std::sin(0.3*k), 0.01 + 0.0018*k), 0.0005, rho);
    world.neighbours().setSkin(1e-4);
    world.neighbours().update(world.particles, world.walls, true);
    world.setTime(1.25);

    lab::TriaxialMeasurement tm;
    tm.setReference(cell);
    const double H0 = 0.2, R0 = 0.05, V0 = pi*R0*R0*H0;

    // Shear: the top plate moves down by 2 mm, the cylinder widens to 50.2 mm.
    cell.top().setPosition(0.002);
    cell.cylinder().setPosition(0.0502);
    const double H = 0.198, R = 0.0502, V = pi*R*R*H;
    const double Fbottom = 180.0, Ftop = 176.0, Fcyl = 1300.0, u = 3500.0;
    cell.bottom().normalForce = Fbottom;
    cell.top().normalForce = Ftop;
    cell.cylinder().normalForce = Fcyl;

    const lab::TriaxialState s = tm.measure(cell, u);
    const double s1 = 0.5*(Fbottom + Ftop)/(pi*R*R), s3 = Fcyl/(2.0*pi*R*H);
    const double s1e = s1 - u, s3e = s3 - u;
    const double vs = 100.0*4.0/3.0*pi*0.0005*0.0005*0.0005;
    report("axial strain", s.axialStrain, 0.01);
    report("volumetric strain", s.volumetricStrain, (V0 - V)/V0);
    report("sigma1", s.sigma1, s1);
    report("sigma3", s.sigma3, s3);
    EXPECT_NEAR(s.axialStrain, 0.01, 1e-14);
    EXPECT_NEAR(s.volumetricStrain, (V0 - V)/V0, 1e-14);
    EXPECT_NEAR(s.voidRatio, V/vs - 1.0, 1e-10*(V/vs));
    EXPECT_EQ(s.time, 1.25);
    EXPECT_DOUBLE_EQ(s.sigma1, s1);
    EXPECT_DOUBLE_EQ(s.sigma3, s3);
    EXPECT_EQ(s.porePressure, u);
    EXPECT_DOUBLE_EQ(s.sigma1Eff, s1e);
    EXPECT_DOUBLE_EQ(s.sigma3Eff, s3e);
    EXPECT_DOUBLE_EQ(s.sEff, 0.5*(s1e + s3e));  // MIT
    EXPECT_DOUBLE_EQ(s.t, 0.5*(s1e - s3e));
    EXPECT_DOUBLE_EQ(s.pEff, (s1e + 2.0*s3e)/3.0);  // Cambridge
    EXPECT_DOUBLE_EQ(s.q, s1e - s3e);
    EXPECT_EQ(s.coordination, 0.0);

    // Before setReference the strains are zero; the rest is measured.
    lab::TriaxialMeasurement fresh;
    const lab::TriaxialState f = fresh.measure(cell, 0.0);
    EXPECT_EQ(f.axialStrain, 0.0);
    EXPECT_EQ(f.volumetricStrain, 0.0);
    EXPECT_DOUBLE_EQ(f.sigma1Eff, s1);
}
