// Shared set-up of the triaxial laboratory tests: the paper's contact law
// (Table 1, NOTES.md), the paper's cell and a generated, consolidated specimen.
#pragma once

#include "laboratory/Specimen.hpp"
#include "laboratory/TriaxialTest.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

// The specimens' seed (override with -DLAB_TEST_SEED=n to check that the
// physics expectations do not hang on one random packing).
#ifndef LAB_TEST_SEED
#define LAB_TEST_SEED 1
#endif

namespace labTest
{
constexpr std::uint64_t seed = LAB_TEST_SEED;
constexpr double pi = 3.14159265358979323846;
constexpr double ballDiameter = 0.015;  // m
constexpr double density = 2650.0;      // kg/m3
constexpr double kn = 5.0e6;            // N/m, ball-ball and ball-wall
constexpr double ks = 1.25e6;           // N/m, ball-ball (0 at walls)
constexpr double mu = 0.6;              // ball-ball (0 at walls)
constexpr double kr = 70.3;             // N m, ks r^2
constexpr double etaR = 1.0e-3;         // N m s
constexpr double sigma3 = 20.0e3;       // Pa

struct Options
{
    bool rolling = true;          // the paper's tests 1-8
    double dampingRatio = 0.5;    // eq 35 with a damping ratio (our reading)
    double timeStepFactor = 0.2;  // dt = factor * sqrt(m/kn)
    double skinFactor = 0.2;      // skin = factor * r
    // Ball-ball friction during radius growth. With mu = 0.6 the growth of
    // lab::generateSpecimen locks the balls of a packed-e 0.75 specimen into
    // a frame that it then compresses elastically: ~7 MPa on the walls (13 MPa
    // if rolling springs act during growth too), which consolidation releases
    // explosively (e 0.75 -> 0.96; 1.04 from 13 MPa). Frictionless growth,
    // the friction restored before consolidation, gives e0 close to the paper's (0.75 ->
    // 0.752-0.754, 1.00 -> 0.915-0.943 for seeds 1-3; Table 2: 0.766, 0.914).
    double generationMu = 0.0;
    std::size_t maxRelaxSteps = 2000;  // consolidation follows anyway
    double rollingLimit = 0.0;    // mu_r of the rolling springs (0: no plastic limit)
    bool wallRolling = false;     // the rolling spring at the walls too (cases/okada2007)
};

inline dem::ContactModel ballContact(const Options& o)
{
    dem::ContactModel m;
    m.kn = kn;
    m.tangential = dem::TangentialType::linearCoulomb;
    m.ks = ks;
    m.mu = mu;
    if (o.rolling)
    {
        m.rolling = dem::RollingType::linearSpring;
        m.kr = kr;
        m.etaR = etaR;
        m.rollingLimit = o.rollingLimit;
    }
    m.setDampingRatio(o.dampingRatio);
    return m;
}

// Table 1's wall: no tangential spring, no friction
inline dem::ContactModel wallContact(const Options& o)
{
    dem::ContactModel m;
    m.kn = kn;
    m.setDampingRatio(o.dampingRatio);
    if (o.wallRolling)
    {
        m.rolling = dem::RollingType::linearSpring;
        m.kr = kr;
        m.etaR = etaR;
        m.rollingLimit = o.rollingLimit;
    }
    return m;
}

inline double ballMass() { return density*pi*ballDiameter*ballDiameter*ballDiameter/6.0; }

inline double seconds(std::chrono::steady_clock::time_point since)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// The paper's cell (0.10 m x 0.20 m) with a generated specimen.
struct Lab
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    lab::GenerationReport generation;
    double generationSeconds = 0.0;

    Lab(double packedVoidRatio, std::uint64_t seed, const Options& o = Options{},
        const lab::CellGeometry& geometry = lab::CellGeometry{})
    {
        world.particleContact = ballContact(o);
        cell = std::make_unique<lab::TriaxialCell>(world, geometry, wallContact(o));
        const double r = 0.5*ballDiameter;
        const double m = density*pi*ballDiameter*ballDiameter*ballDiameter/6.0;
        world.neighbours().setSkin(o.skinFactor*r);
        world.setTimeStep(o.timeStepFactor*std::sqrt(m/kn));

        lab::SpecimenSpec spec;
        spec.ballDiameter = ballDiameter;
        spec.density = density;
        spec.packedVoidRatio = packedVoidRatio;
        spec.seed = seed;
        spec.maxRelaxSteps = o.maxRelaxSteps;
        spec.generationFriction = o.generationMu;  // the law's mu (0.6) is restored afterwards
        const auto t0 = std::chrono::steady_clock::now();
        generation = lab::generateSpecimen(*cell, spec);
        generationSeconds = seconds(t0);
        std::printf("  specimen: N = %zu, packed e = %.4f, relax steps %zu, ufr %.3g, %.2f s wall-clock\n",
                    generation.nParticles, generation.packedVoidRatio, generation.relaxSteps,
                    generation.unbalancedForceRatio, generationSeconds);
    }

    // Isotropic consolidation to sigma3; returns the stage (finished).
    struct Consolidation
    {
        double e0 = 0.0, seconds = 0.0, simulatedTime = 0.0;
        std::size_t steps = 0;
        double bottom = 0.0, top = 0.0, radial = 0.0, ufr = 0.0, progress = 0.0;
    };

    Consolidation consolidate(const lab::ConsolidationSpec& spec = lab::ConsolidationSpec{})
    {
        lab::ConsolidationStage stage(*cell, spec);
        stage.start();
        Consolidation c;
        const double t0 = world.time();
        const auto w0 = std::chrono::steady_clock::now();
        while (!stage.step()) ++c.steps;
        ++c.steps;
        c.seconds = seconds(w0);
        c.simulatedTime = world.time() - t0;
        c.e0 = stage.voidRatio();
        c.bottom = stage.bottomStress();
        c.top = stage.topStress();
        c.radial = cell->radialStress();
        c.ufr = stage.unbalancedForceRatio();
        c.progress = stage.progress();
        std::printf("  consolidated: %s\n", stage.status().c_str());
        std::printf("  consolidation: %zu steps, %.4f s simulated, %.2f s wall-clock\n", c.steps, c.simulatedTime,
                    c.seconds);
        return c;
    }
};

// A shear run: states every `sampleStrain` of axial strain, and a callback
// after every step (for per-step checks).
struct ShearRun
{
    std::vector<lab::TriaxialState> history;
    double seconds = 0.0;
    std::size_t steps = 0;
};

template<class PerStep>
ShearRun shear(Lab& L, lab::PorePressureCoupling& coupling, const lab::ShearSpec& spec, double sampleStrain,
               PerStep&& perStep)
{
    lab::ShearStage stage(*L.cell, spec, coupling);
    stage.start();
    ShearRun run;
    run.history.push_back(stage.state());
    double next = sampleStrain;
    const auto w0 = std::chrono::steady_clock::now();
    for (bool done = false; !done;)
    {
        done = stage.step();
        ++run.steps;
        perStep(stage);
        if (stage.axialStrain() >= next || done)
        {
            run.history.push_back(stage.state());
            next += sampleStrain;
        }
    }
    run.seconds = seconds(w0);
    std::printf("  shear (%s) to %.2f %%: %zu steps, %.2f s wall-clock, %.2f s per %% axial strain\n",
                coupling.type(), 100.0*spec.maxAxialStrain, run.steps, run.seconds,
                run.seconds/(100.0*spec.maxAxialStrain));
    std::printf("  final: %s\n", stage.status().c_str());
    return run;
}

inline void printHistory(const std::vector<lab::TriaxialState>& h, double every)
{
    std::printf("    eps_a %%   eps_v %%    sigma3      q        p'         u        e       Z\n");
    double next = 0.0;
    for (const auto& s : h)
        if (s.axialStrain >= next - 1e-12 || &s == &h.back())
        {
            std::printf("   %7.3f  %7.3f  %9.1f  %9.1f  %9.1f  %9.1f  %.4f  %.2f\n", 100.0*s.axialStrain,
                        100.0*s.volumetricStrain, s.sigma3, s.q, s.pEff, s.porePressure, s.voidRatio, s.coordination);
            next += every;
        }
}
}
