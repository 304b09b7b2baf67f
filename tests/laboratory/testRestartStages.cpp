// Restart of the laboratory's stages (Stage::saveState / resume with
// dem/Restart.hpp): a generated specimen (~490 balls) is consolidated and
// sheared drained (cylinder: StressServo with integral action); halfway
// through each stage the world and the stage are written, a second lab set
// up from the same input reads them and resumes, and both continue.
//   - consolidation resumed after 300 steps finishes at the same step with
//     the same particles, bit for bit (zero tolerance);
//   - shearing resumed after 1500 steps: bit-identical after 1500 more steps;
//   - the same shear restart without the servo's integral term (its base
//     rate zeroed) gives a different cylinder radius: the state matters and
//     the test can fail.
#include "dem/Restart.hpp"
#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialTest.hpp"
#include "triaxialTestHelpers.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
// A second lab from the same input, without particles (they come from the restart).
struct Scene
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    explicit Scene(const dem::World& like)
    {
        const labTest::Options o;
        world.particleContact = labTest::ballContact(o);
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{}, labTest::wallContact(o));
        world.neighbours().setSkin(like.neighbours().skin());
        world.neighbours().setSortInterval(20);
        world.setTimeStep(like.timeStep());
    }
};

std::string scratch(const std::string& name)
{
    const std::string dir = ::testing::TempDir() + "testRestartStages_" + std::to_string(::getpid()) + "_" + name;
    ::mkdir(dir.c_str(), 0755);
    return dir;
}

void removeScratch(const std::string& dir)
{
    for (const char* f : {"/demParticles.dat", "/demWalls.dat", "/demContacts.dat"}) std::remove((dir + f).c_str());
    ::rmdir(dir.c_str());
}

template<class T>
bool bitwiseEqual(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size()*sizeof(T)) == 0;
}

bool sameWorld(const dem::World& a, const dem::World& b)
{
    bool same = bitwiseEqual(a.particles.id, b.particles.id) && bitwiseEqual(a.particles.x, b.particles.x)
        && bitwiseEqual(a.particles.v, b.particles.v) && bitwiseEqual(a.particles.omega, b.particles.omega)
        && a.time() == b.time() && a.stepCount() == b.stepCount();
    for (std::size_t w = 0; w < a.walls.size(); ++w)
        same = same && a.walls[w]->position() == b.walls[w]->position()
            && a.walls[w]->normalForce == b.walls[w]->normalForce;
    return same;
}

TEST(RestartStages, ConsolidationAndShearContinueBitIdentical)
{
    labTest::Lab L(0.80, labTest::seed);
    L.world.neighbours().setSortInterval(20);
    lab::ConsolidationSpec cs;
    cs.stress = labTest::sigma3;

    // Consolidation, written after 300 steps.
    lab::ConsolidationStage consolidation(*L.cell, cs);
    consolidation.start();
    for (int k = 0; k < 300; ++k) ASSERT_FALSE(consolidation.step());
    const std::string dir = scratch("stages");
    dem::writeRestart(dir, L.world);
    lab::RestartState state;
    consolidation.saveState(state);

    Scene B(L.world);
    dem::readRestart(dir, B.world, labTest::density);
    lab::ConsolidationStage consolidationB(*B.cell, cs);
    consolidationB.resume(state);
    std::size_t stepsA = 0, stepsB = 0;
    while (!consolidation.step()) ++stepsA;
    while (!consolidationB.step()) ++stepsB;
    std::printf("  consolidation: %zu + %zu steps, %s\n", std::size_t(300), stepsA, consolidation.status().c_str());
    EXPECT_GT(stepsA, 100u);  // the restart was in the middle of it
    EXPECT_EQ(stepsA, stepsB);
    EXPECT_TRUE(sameWorld(L.world, B.world));
    EXPECT_EQ(consolidation.voidRatio(), consolidationB.voidRatio());

    // Drained shearing, written after 1500 steps.
    lab::ShearSpec ss;
    ss.confiningStress = labTest::sigma3;
    auto coupling = std::make_unique<lab::DrainedCoupling>();
    auto couplingB = std::make_unique<lab::DrainedCoupling>();
    auto couplingC = std::make_unique<lab::DrainedCoupling>();
    lab::ShearStage shear(*L.cell, ss, *coupling);
    lab::ShearStage shearB(*B.cell, ss, *couplingB);
    shear.start();
    shearB.start();
    for (int k = 0; k < 1500; ++k) { shear.step(); shearB.step(); }
    ASSERT_TRUE(sameWorld(L.world, B.world));
    dem::writeRestart(dir, L.world);
    lab::RestartState shearState;
    shear.saveState(shearState);
    EXPECT_NE(lab::restartValue(shearState, "cylinderController.0"), 0.0);  // the integral term is active

    Scene C(L.world), D(L.world);
    dem::readRestart(dir, C.world, labTest::density);
    dem::readRestart(dir, D.world, labTest::density);
    removeScratch(dir);
    lab::ShearStage shearC(*C.cell, ss, *couplingC);
    shearC.resume(shearState);
    auto couplingD = std::make_unique<lab::DrainedCoupling>();
    lab::ShearStage shearD(*D.cell, ss, *couplingD);
    lab::RestartState noIntegral = shearState;
    noIntegral["cylinderController.0"] = 0.0;
    shearD.resume(noIntegral);

    for (int k = 0; k < 1500; ++k) { shear.step(); shearC.step(); shearD.step(); }
    std::printf("  shear: 3000 steps, %s\n", shear.status().c_str());
    EXPECT_TRUE(sameWorld(L.world, C.world));
    EXPECT_EQ(shear.axialStrain(), shearC.axialStrain());
    const lab::TriaxialState a = shear.state(), c = shearC.state();
    EXPECT_EQ(a.sigma1, c.sigma1);
    EXPECT_EQ(a.sigma3, c.sigma3);
    EXPECT_EQ(a.volumetricStrain, c.volumetricStrain);
    const double dR = std::abs(L.cell->radius() - D.cell->radius());
    std::printf("  without the servo's integral term: |dR| = %.3g m after 1500 steps\n", dR);
    EXPECT_GT(dR, 1e-10);
}

// A load ramp (loadRate) resumed in its middle: the ramp's start stresses
// are restart state. Resumed as written it finishes bit-identically; with
// the start stresses lost (taken from the restarted walls instead) the
// targets differ and so does the result.
TEST(RestartStages, LoadRampContinuesBitIdentical)
{
    labTest::Lab L(0.80, labTest::seed);
    L.world.neighbours().setSortInterval(20);
    L.consolidate();
    lab::ConsolidationSpec cs;
    cs.stress = 1.5*labTest::sigma3;
    cs.loadRate = 0.5*labTest::sigma3/0.01;   // the ramp lasts 0.01 s
    lab::ConsolidationStage ramp(*L.cell, cs);
    ramp.start();
    for (int k = 0; k < 600; ++k) ASSERT_FALSE(ramp.step());
    const std::string dir = scratch("ramp");
    dem::writeRestart(dir, L.world);
    lab::RestartState state;
    ramp.saveState(state);
    ASSERT_EQ(state.count("rampFrom.1"), 1u);

    Scene B(L.world), C(L.world);
    dem::readRestart(dir, B.world, labTest::density);
    dem::readRestart(dir, C.world, labTest::density);
    removeScratch(dir);
    lab::ConsolidationStage rampB(*B.cell, cs), rampC(*C.cell, cs);
    rampB.resume(state);
    lab::RestartState lost = state;
    for (const char* k : {"rampFrom.0", "rampFrom.1", "rampFrom.2"}) lost[k] = C.cell->radialStress();
    rampC.resume(lost);
    for (int k = 0; k < 600; ++k) { ramp.step(); rampB.step(); rampC.step(); }
    std::printf("  ramp: 1200 steps, %s\n", ramp.status().c_str());
    EXPECT_TRUE(sameWorld(L.world, B.world));
    EXPECT_FALSE(sameWorld(L.world, C.world));
}
}
