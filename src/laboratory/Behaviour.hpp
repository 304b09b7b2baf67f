// Behaviour classification of a shearing history (loose, medium, dense).
#pragma once

#include "laboratory/Measurements.hpp"

#include <vector>

namespace lab
{
// Behaviour class after NOTES.md (Table 2, paper Figs 5, 7, 8).
//
// Undrained, classify(): from the pore-pressure history u at increasing axial
// strain eps (measured from the first state), p'_0 = the first state's pEff
// (Cambridge), noise = noiseFraction*p'_0 (u at or below it counts as zero).
// A "final" value is the mean over the states in the last finalFraction (10 %)
// of the strain range (a ~500-ball specimen is noisy); u_max is the largest u.
//   loose   u rises to its maximum near the end -- the peak of u lies in the
//           last lateFraction (20 %) of the strain range, or
//           u_final >= keptFraction (0.8) * u_max, with u_max > noise -- and
//           p'_final < liquefiedFraction (0.25) * p'_0 (quasi-liquefaction)
//   dense   u_final < 0 and t does not soften while u is positive: at no
//           state up to the last one with u > noise does t fall below
//           (1 - softeningFraction) (1/2) of its running maximum by more
//           than noise. t is averaged over smoothingStrain (0.25 %) first:
//           single samples of a ~500-ball specimen jump by ~1 kPa (stick-
//           slip), a phase transformation softens over more than 1 %. The
//           paper names t as the discriminator: its test 5, whose u rises
//           before it falls, is dense because "the effective deviator
//           stress monotonically increased" (Fig. 9 text).
//   medium  otherwise: u rises, peaks, then falls, and t passes a minimum
//           (phase transformation), or any history that is neither of the
//           above
//
// Drained, classifyDrained(): the volumetric strain eps_v (compression
// positive, from the first state) is the proxy of u -- a drained specimen
// contracts where an undrained one builds up positive pore pressure.
// noise = noiseFraction * max|eps_v|:
//   loose   eps_v rises to its maximum near the end (same test as for u;
//           no p' condition: p' grows in a drained test)
//   dense   eps_v_final < 0 (net dilation; usually after a small contraction)
//   medium  otherwise (contracts, then dilates but stays net contractive)
//
// classify() falls back to classifyDrained() when u is exactly zero in every
// state (a dry or drained history, coupling "none"), so it can be called on
// any history. Both throw dem::Error for fewer than 3 states, a decreasing
// axial strain or (undrained) p'_0 <= 0.
enum class Behaviour { loose, medium, dense };
const char* nameOf(Behaviour b);

namespace classification
{
constexpr double noiseFraction = 0.02;
constexpr double lateFraction = 0.2;
constexpr double keptFraction = 0.8;
constexpr double finalFraction = 0.1;
constexpr double liquefiedFraction = 0.25;
constexpr double softeningFraction = 0.5;
constexpr double smoothingStrain = 0.0025;
}
}

namespace lab
{
// The figures the undrained rule decides on, for the summary (p'_0 > 0 and
// the history checks as for classify()).
struct UndrainedFeatures
{
    double positiveUntil = -1.0;   // last axial strain with u > noise (-1: never)
    double softening = 0.0;        // largest fall of the smoothed t below its running
                                   // maximum up to there, over that maximum (0: none)
};
UndrainedFeatures undrainedFeatures(const std::vector<TriaxialState>& history);

// Mean of a state quantity over the states in the last finalFraction (10 %)
// of the strain range (at least the last state): the "final" value the rule
// uses, and the steady state of a noisy ~500-ball specimen.
double finalMean(const std::vector<TriaxialState>& history, double TriaxialState::*quantity);

// Classify a shearing history (states at increasing axial strain).
Behaviour classify(const std::vector<TriaxialState>& history);
Behaviour classifyDrained(const std::vector<TriaxialState>& history);
}
