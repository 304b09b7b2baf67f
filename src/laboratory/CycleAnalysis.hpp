// The cycles of a cyclic triaxial test, from its history: fed samples
// (t, axial strain, q, u, p') in time order, it splits them into cycles and
// gives the figures of each (the per-cycle table of cyclic tests, ASTM
// D5311 / D3999, JGS 0542). Independent of any stage: the cyclicTriaxial
// stage feeds it every DEM step; a test can feed it a synthetic history.
//
// A cycle is one full period of the loading: cycle k (1, 2, ...) covers
// [t0 + (k-1) T, t0 + k T). Counting by the period, not by reversals, keeps
// the count right when the strain drifts or a liquefied specimen's response
// reverses several times in one loading cycle. A sample past a boundary is
// split there (linear interpolation), so the loop area does not depend on
// where the samples fall.
//
// Per cycle (compression positive; strains the stage's axial strain):
//   qMax, qMin, strainMax, strainMin          extremes over the cycle
//   doubleAmplitudeStrain = strainMax - strainMin   (ASTM D5311's DA)
//   uMax, ruMax = uMax / sigma'3,0            (sigma'3,0: the effective
//                                              confining stress at the start)
//   pEffMin
//   shearModulus G = (qMax - qMin) / (3 (strainMax - strainMin))
//       (the secant Young's modulus of the loop's single amplitudes,
//       E = q_SA/eps_SA, over 3: undrained, nu = 1/2, E = 3 G)
//   loopArea W_D = closed integral of q d(eps_a)  [J/m3] (trapezoidal)
//   dampingRatio D = W_D / (4 pi W_S), W_S = q_SA eps_SA / 2 the secant
//       triangle's energy, q_SA = (qMax - qMin)/2, eps_SA = (strainMax -
//       strainMin)/2 (JGS 0542, ASTM D3999). For a linear visco-elastic
//       loop q = E eps + eta d(eps)/dt, eps = eps0 sin(w t), this is
//       D = (eta w / 2E) / sqrt(1 + (eta w/E)^2) ~ eta w/(2E).
#pragma once

#include "laboratory/RestartState.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace lab
{
struct CycleSample
{
    double time = 0.0;
    double axialStrain = 0.0;
    double q = 0.0;
    double porePressure = 0.0;
    double pEff = 0.0;
};

struct CycleRecord
{
    std::size_t index = 0;          // 1, 2, ...
    double startTime = 0.0, endTime = 0.0;
    bool complete = false;          // a full period (false: the cycle in progress)
    double qMax = 0.0, qMin = 0.0;
    double strainMax = 0.0, strainMin = 0.0;
    double uMax = 0.0, ruMax = 0.0, pEffMin = 0.0;
    double loopArea = 0.0;          // closed integral of q d(eps_a) so far [J/m3]

    double doubleAmplitudeStrain() const { return strainMax - strainMin; }
    // 0 when the cycle has no strain amplitude
    double shearModulus() const;
    // 0 when the secant triangle has no area
    double dampingRatio() const;
};

// Why a cyclic stage stopped (CyclicTriaxialStage)
enum class CyclicStop { none, porePressureRatio, doubleAmplitudeStrain, maxCycles };
const char* nameOf(CyclicStop s);

// The class of a cyclic test's outcome, after the distinction of Castro
// (1969) and Robertson & Wride (1998) between flow liquefaction (a
// contractive specimen loses its strength: sudden, run-away strain as the
// deviator collapses) and cyclic mobility (r_u transiently near 1 when q
// passes zero, the specimen still carries the load and the strain grows
// gradually, cycle by cycle), as applied to triaxial tests by Yang & Sze
// (2011):
//   noLiquefaction    the stage ended by maxCycles, or by the strain
//                     criterion with r_u below 0.8 throughout (cyclic
//                     failure of a drained or dilative specimen)
//   flowLiquefaction  liquefied (r_u criterion met, or DA with r_u >= 0.8),
//                     the deviator collapsed in the last cycle
//                     (deviatorCollapsed: the stage's judgement, see
//                     CyclicTriaxialStage::deviatorCollapsed) and the strain
//                     ran away: the last cycle's DA >= 2 x the previous one's
//                     (always so in cycle 1)
//   cyclicMobility    liquefied otherwise
enum class CyclicBehaviour { noLiquefaction, flowLiquefaction, cyclicMobility };
const char* nameOf(CyclicBehaviour b);
// The rule above in one line (for the summary)
const char* cyclicBehaviourRule();
// cycles: every cycle to the stop, the last the one the stage stopped in
// (complete or not).
CyclicBehaviour classifyCycles(const std::vector<CycleRecord>& cycles, CyclicStop stop, bool deviatorCollapsed);

class CycleAnalysis
{
public:
    // startTime t0 and period T [s] of the loading; sigma3Eff0 [Pa] > 0 the
    // effective confining stress at the start (for r_u).
    CycleAnalysis(double startTime, double period, double sigma3Eff0);

    // One sample; times must not decrease (dem::Error otherwise).
    void add(const CycleSample& s);

    // The finished cycles, in order.
    const std::vector<CycleRecord>& cycles() const { return done_; }
    // The cycle in progress (complete false; index = finished + 1); its
    // figures are those of the samples so far (all zero before the first).
    const CycleRecord& current() const { return current_; }
    bool started() const { return hasLast_; }
    // Cycles elapsed at time t, (t - t0)/T (fractional)
    double cyclesAt(double t) const { return (t - startTime_)/period_; }

    double period() const { return period_; }
    double startTime() const { return startTime_; }
    double sigma3Eff0() const { return sigma3Eff0_; }

    // Restart: everything (finished cycles, the current one, the last
    // sample) under `prefix`.
    void save(RestartState& s, const std::string& prefix) const;
    void restore(const RestartState& s, const std::string& prefix);

private:
    double startTime_, period_, sigma3Eff0_;
    std::vector<CycleRecord> done_;
    CycleRecord current_;
    CycleSample last_;
    bool hasLast_ = false;
    bool currentEmpty_ = true;  // no sample in current_ yet

    double cycleEnd() const { return startTime_ + double(current_.index)*period_; }
    void include(const CycleSample& s);           // extremes
    void segment(const CycleSample& a, const CycleSample& b);  // loop area of a -> b
    void closeCycle(const CycleSample& boundary);
};
}
