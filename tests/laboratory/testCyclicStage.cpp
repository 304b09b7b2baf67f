// The cyclicTriaxial stage (CyclicTriaxialStage.hpp) and the anisotropic
// consolidation before it, on the paper's cell with a generated specimen
// (packed e 0.85, the tutorial's):
//   anisotropic   consolidation with K = sigma3/sigma1 = 2/3 to sigma3 =
//                 20 kPa: the plates at 30 kPa, the cylinder at 20 kPa (to
//                 the stage's 1 % tolerance); the drained cyclic stage that
//                 follows loads about that static offset q0 (10 kPa): each
//                 full cycle's peaks q0 +- q_cyc (5 kPa) within 5 % at 16000
//                 steps a period (K = 0.5 at constant volume collapses in
//                 the first compression: a static liquefaction)
//   first met     the stage stops at the first criterion met: r_u 0.3 before
//                 DA 5 % and maxCycles; DA 0.03 % before r_u 0.95; the stop
//                 is at the step the criterion is met (r_u of the last
//                 sample >= 0.3, the sample before < 0.3)
//   bad input     the stage's constructor refuses a zero or negative
//                 amplitude or period, both or no stress amplitude, zero
//                 maxCycles; the consolidation a K outside [0.2, 5]
#include "laboratory/CyclicTriaxialStage.hpp"
#include "triaxialTestHelpers.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

using labTest::Lab;

namespace
{
// A period of 16000 DEM steps (the application's floor is 15000: below it
// the peaks miss the target by more than 5 %, stageModels.C); NSTEPS=n to
// measure the accuracy at another period
double period(const Lab& L)
{
    return (std::getenv("NSTEPS") ? std::atof(std::getenv("NSTEPS")) : 16000.0)*L.world.timeStep();
}

struct CyclicRun
{
    std::size_t steps = 0;
    double lastRu = 0.0, previousRu = 0.0;
};

CyclicRun runCyclic(lab::CyclicTriaxialStage& stage)
{
    CyclicRun r;
    stage.start();
    for (bool done = false; !done && r.steps < 10000000;)
    {
        done = stage.step();
        ++r.steps;
        r.previousRu = r.lastRu;
        const lab::TriaxialState s = stage.state();
        r.lastRu = s.porePressure/stage.sigma3Eff0();
    }
    std::printf("  %s\n  %s\n", stage.status().c_str(), stage.endMessage().c_str());
    return r;
}
}

TEST(CyclicStage, AnisotropicConsolidationAndStaticOffset)
{
    Lab L(0.85, labTest::seed);
    lab::ConsolidationSpec c;
    c.stress = labTest::sigma3;
    c.stressRatio = 2.0/3.0;
    c.anisotropic = true;
    const auto k = L.consolidate(c);
    EXPECT_NEAR(k.bottom, 1.5*labTest::sigma3, 0.01*1.5*labTest::sigma3);
    EXPECT_NEAR(k.top, 1.5*labTest::sigma3, 0.01*1.5*labTest::sigma3);
    EXPECT_NEAR(k.radial, labTest::sigma3, 0.01*labTest::sigma3);

    lab::DrainedCoupling coupling;
    lab::CyclicSpec spec;
    spec.deviatorAmplitude = 5e3;
    spec.period = period(L);
    spec.confiningStress = labTest::sigma3;
    spec.maxCycles = 2;
    lab::CyclicTriaxialStage stage(*L.cell, spec, coupling);
    runCyclic(stage);
    const double q0 = stage.deviator0();
    std::printf("  q0 %.1f Pa (sigma1 - sigma3 of the consolidated state)\n", q0);
    EXPECT_NEAR(q0, 0.5*labTest::sigma3, 0.03*0.5*labTest::sigma3);
    EXPECT_EQ(stage.stopReason(), lab::CyclicStop::maxCycles);
    ASSERT_EQ(stage.cycles().cycles().size(), 2u);
    for (const lab::CycleRecord& r : stage.cycles().cycles())
    {
        std::printf("  cycle %zu: q %.1f .. %.1f Pa (target %.1f .. %.1f), DA %.3g, r_u max %.3f\n", r.index, r.qMin,
                    r.qMax, q0 - 5e3, q0 + 5e3, r.doubleAmplitudeStrain(), r.ruMax);
        EXPECT_NEAR(r.qMax - q0, 5e3, 0.05*5e3);
        EXPECT_NEAR(q0 - r.qMin, 5e3, 0.05*5e3);
    }
}

TEST(CyclicStage, StopsAtTheFirstCriterionMet)
{
    Lab L(0.85, labTest::seed);
    L.consolidate();
    {
        // r_u 0.3 comes first
        lab::ConstantVolumeCoupling coupling;
        lab::CyclicSpec spec;
        spec.csr = 0.2;
        spec.period = period(L);
        spec.confiningStress = labTest::sigma3;
        spec.porePressureRatio = 0.3;
        spec.doubleAmplitudeStrain = 0.05;
        spec.maxCycles = 10;
        lab::CyclicTriaxialStage stage(*L.cell, spec, coupling);
        const CyclicRun r = runCyclic(stage);
        EXPECT_EQ(stage.stopReason(), lab::CyclicStop::porePressureRatio);
        EXPECT_GE(r.lastRu, 0.3);
        EXPECT_LT(r.previousRu, 0.3);
        EXPECT_EQ(stage.cyclesToPorePressureRatio(), stage.stopCycles());
        EXPECT_LT(stage.cyclesToDoubleAmplitude(), 0.0);
        EXPECT_GT(stage.stopCycles(), 0.0);
        EXPECT_LT(stage.stopCycles(), 10.0);
        EXPECT_EQ(stage.stopCycle(), stage.cycles().current().index);
    }
}

TEST(CyclicStage, StopsAtDoubleAmplitudeFirst)
{
    Lab L(0.85, labTest::seed);
    L.consolidate();
    lab::ConstantVolumeCoupling coupling;
    lab::CyclicSpec spec;
    spec.csr = 0.2;
    spec.period = period(L);
    spec.confiningStress = labTest::sigma3;
    spec.porePressureRatio = 0.95;
    spec.doubleAmplitudeStrain = 3e-4;   // about the first cycle's DA
    spec.maxCycles = 10;
    lab::CyclicTriaxialStage stage(*L.cell, spec, coupling);
    runCyclic(stage);
    EXPECT_EQ(stage.stopReason(), lab::CyclicStop::doubleAmplitudeStrain);
    EXPECT_GE(stage.cycles().current().doubleAmplitudeStrain(), 3e-4);
    EXPECT_LT(stage.cyclesToPorePressureRatio(), 0.0);
    EXPECT_EQ(stage.cyclesToDoubleAmplitude(), stage.stopCycles());
}

TEST(CyclicStage, BadInput)
{
    dem::World world;
    lab::TriaxialCell cell(world, lab::CellGeometry{}, labTest::wallContact(labTest::Options{}));
    lab::ConstantVolumeCoupling coupling;
    auto make = [&](auto edit) {
        lab::CyclicSpec s;
        s.csr = 0.2;
        s.period = 0.1;
        s.maxCycles = 5;
        edit(s);
        return lab::CyclicTriaxialStage(cell, s, coupling);
    };
    EXPECT_NO_THROW(make([](lab::CyclicSpec&) {}));
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.csr = -0.2; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.csr = 0; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.deviatorAmplitude = 5e3; }), dem::Error);  // both
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.period = 0; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.period = -1; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.maxCycles = 0; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.control = lab::CyclicSpec::Control::strain; }), dem::Error);
    EXPECT_THROW(make([](lab::CyclicSpec& s) { s.porePressureRatio = -1; }), dem::Error);
    lab::ConsolidationSpec c;
    c.stressRatio = 0.1;
    EXPECT_THROW(lab::ConsolidationStage(cell, c), dem::Error);
    c.stressRatio = 2.0/3.0;
    c.oedometric = true;
    EXPECT_THROW(lab::ConsolidationStage(cell, c), dem::Error);
}
