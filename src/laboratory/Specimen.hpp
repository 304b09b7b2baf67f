// Specimen generation as in the paper: N balls from the requested packed void
// ratio of the full cylinder (N = floor(V / (V_b (1 + e))): truncation, not
// rounding, reproduces all of Table 2's ball numbers), random
// non-overlapping positions at a reduced radius, then radius growth back to
// full size with relaxation, walls fixed. Seeded: a case is reproducible.
#pragma once

#include "dem/DomainCommunicator.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <cstdint>
#include <functional>
#include <memory>

namespace lab
{
// How the radii grow back to full size (Specimen.cpp).
enum class GrowthProcedure
{
    linear,           // over growthSteps, at generationFriction (the procedure before the option)
    frictionDecrease  // YADE's triaxial compaction (REFD): growth servoed to generationStress,
                      // then the friction lowered step by step until the balls reach full size
};

struct SpecimenSpec
{
    double ballDiameter = 0.015;   // [m]
    double density = 2650.0;       // [kg/m3] (quartz; NOTES.md)
    double packedVoidRatio = 0.753;
    std::size_t nParticles = 0;    // 0: from packedVoidRatio
    double radiusFactor = 0.625;   // reduced radius for the random insertion
    std::uint64_t seed = 1;
    std::size_t growthSteps = 4000;     // steps over which radii grow back
    std::size_t maxRelaxSteps = 20000;  // relaxation after growth (at most)
    double relaxTolerance = 1e-2;       // stop relaxing below this unbalanced-force ratio
    // Stagnation (off unless relaxStagnationWindow > 0): the relaxation also
    // stops once the smallest ratio of its last relaxStagnationWindow steps
    // is not relaxStagnationFraction below the smallest one before them
    // (a loose packing whose ratio has settled at 0.1-0.4: large specimens
    // spent 83 % of their steps there, Specimen.cpp). Off by default: the
    // small specimens of the tutorials and cases end at maxRelaxSteps too,
    // and stay as they were.
    std::size_t relaxStagnationWindow = 0;   // [steps], a multiple of 20 (the check interval)
    double relaxStagnationFraction = 0.1;
    // Growth quench: velocities and spins are zeroed every this many growth
    // steps and once at the end of growth (0: only at the end).
    std::size_t velocityResetInterval = 100;
    // The world's time step is checked against World::maxTimeStepFactor x the
    // critical step of the full-size balls unless this is set (as
    // World::setTimeStep(dt, force)).
    bool forceTimeStep = false;
    // Ball-ball friction coefficient during growth and relaxation; < 0: the
    // world's contact law's mu. The law's mu is restored at the end.
    double generationFriction = -1.0;
    // Rolling resistance during generation. Off by default (our reading of
    // Table 2: tests with and without rolling restraint start from identical
    // void ratios, so the packing was made without it). When off, the rolling
    // axis is restored at the end with all rolling moments zero.
    bool generationRolling = false;
    // With generationRolling off: whether the ball-wall laws keep their
    // rolling resistance during generation (yes, the default: only the
    // ball-ball rolling is off, as before) or lose it too (no: no rolling
    // resistance anywhere while the balls grow; cases/okada2007, where the
    // wall springs alone made test 8's e0 0.79 against test 14's 0.76).
    // The walls' laws are restored at the end.
    bool generationWallRolling = true;
    // frictionDecrease: the radii grow under a servo on the mean wall stress
    // (generationStress), starting at the contact law's mu (generationFriction
    // must then be < 0); the friction angle falls by 5 % at most every 500
    // steps while the packing carries the stress, until the balls are full
    // size: the packing then ends near its jamming point at the packed void
    // ratio, with the friction it needed (a packing looser than the law's
    // friction can hold stays a gas, as with linear growth; Specimen.cpp).
    // For poroDemFoam -parallel: generate over the ranks (GenerationRanks,
    // below; another specimen for each rank count) instead of the same
    // serial specimen on every rank (the default: a parallel run starts from
    // the serial run's specimen). Ignored in a serial run.
    bool distributed = false;
    GrowthProcedure growth = GrowthProcedure::linear;
    double generationStress = 0.0;  // [Pa], > 0 with frictionDecrease
};

// Number of balls that give void ratio e in the whole cell (rounded down, so
// the void ratio of the specimen is e or slightly above).
std::size_t ballNumber(const CellGeometry& cell, double ballDiameter, double voidRatio);
// Void ratio of n balls filling the whole cell.
double voidRatioOf(const CellGeometry& cell, double ballDiameter, std::size_t n);

// Why the relaxation ended
enum class RelaxationEnd
{
    tolerance,    // ratio below relaxTolerance
    stagnation,   // the ratio stopped falling (relaxStagnationWindow)
    maxSteps      // maxRelaxSteps reached
};
const char* relaxationEndName(RelaxationEnd e);

struct GenerationReport
{
    std::size_t nParticles = 0;
    double packedVoidRatio = 0.0;
    std::size_t insertionAttempts = 0;
    std::size_t relaxSteps = 0;
    double unbalancedForceRatio = 0.0;
    RelaxationEnd relaxationEnd = RelaxationEnd::tolerance;
    std::size_t growthSteps = 0;          // steps of the growth (frictionDecrease: as it took)
    double finalGenerationFriction = 0.0; // ball-ball mu at the end of growth and relaxation
    double meanWallStress = 0.0;          // (sigma_a + 2 sigma_r)/3 on the fixed walls at the end [Pa]
};

// Inserts the balls into `cell` (whose world must be empty of particles and
// have its contact law, neighbour skin and time step set; walls without
// controllers, at rest) and grows them to full size (details and our
// readings in Specimen.cpp). Throws dem::Error if the balls cannot be placed
// (N too large for the cell at the reduced radius), a parameter is invalid
// or the time step exceeds World::maxTimeStepFactor x the critical step of
// the full-size balls (unless forceTimeStep). After an error the world's
// particles are unspecified. A specimen that is not jammed at full size
// (loose: few contacts) relaxes for maxRelaxSteps and reports a ratio near 1.
//
// `progress`, if set, is called every progressInterval steps of growth and
// of relaxation, for a caller that shows long generations (10^5 balls and
// more) as they go: the phase ("growth" or "relaxation"), the steps done and
// the most the phase takes (0: not known, growth frictionDecrease), and the unbalanced-force ratio (relaxation only;
// 0 in growth).
struct GenerationProgress
{
    const char* phase;
    std::size_t step, steps;
    double unbalancedForceRatio;
};
constexpr std::size_t progressInterval = 500;
// A generation distributed over the ranks of a parallel run: called on every
// rank once the balls are inserted (the same set everywhere), it returns the
// communicator (its boxes splitting the inserted set) through whose
// distributed step the balls grow and relax; at the end every rank holds the
// whole specimen again (in id order, contact histories included), to be
// distributed as any whole set. Deterministic for a seed and a rank count;
// another rank count gives another specimen (round-off, grown chaotically).
// Empty: serial (the same specimen on every rank, whatever their number).
using GenerationRanks = std::function<std::unique_ptr<dem::DomainCommunicator>(const dem::World&)>;
GenerationReport generateSpecimen(TriaxialCell& cell, const SpecimenSpec& spec,
                                  const std::function<void(const GenerationProgress&)>& progress = {},
                                  const GenerationRanks& ranks = {});
}
