// Cyclic triaxial loading (ASTM D5311, load-controlled cyclic triaxial
// strength; or strain-controlled, D3999), after a consolidation stage:
//   control stress  the top plate is servo-controlled (DeviatorServo,
//                   Servo.hpp) so that the deviator follows
//                   q*(t) = q0 + q_cyc f((t - t0)/T), q0 the deviator of the
//                   consolidated state, q_cyc = deviatorAmplitude or
//                   2 csr sigma'3,0 (CSR = q_cyc/(2 sigma'3,0))
//   control strain  the top plate moves so that the axial strain from the
//                   start is eps_cyc f((t - t0)/T) (AxialStrainPath)
// f is sin(2 pi x) (sine) or the triangle wave of the same phase and peaks;
// both start towards compression. The bottom plate is fixed; the cylinder
// is driven by the coupling's controller, as in monotonic shearing (the
// confining-stress servo, or constantVolume's volume control).
// Every DEM step a sample (t, eps_a, q, u, p') goes to a CycleAnalysis
// (CycleAnalysis.hpp: a cycle is one period T). The stage stops at the
// first criterion met, and records which:
//   porePressureRatio       r_u = u/sigma'3,0 >= the value (0: not used)
//   doubleAmplitudeStrain   DA of the cycle in progress >= the value (0: not used)
//   maxCycles               that many full cycles done (required)
#pragma once

#include "laboratory/CycleAnalysis.hpp"
#include "laboratory/Stages.hpp"

#include <memory>
#include <optional>
#include <string>

namespace lab
{
struct CyclicSpec
{
    enum class Control { stress, strain };
    enum class Waveform { sine, triangle };
    Control control = Control::stress;
    Waveform waveform = Waveform::sine;
    // stress control: the amplitude as CSR = q_cyc/(2 sigma'3,0), or
    // deviatorAmplitude q_cyc [Pa] (exactly one of the two > 0)
    double csr = 0.0;
    double deviatorAmplitude = 0.0;
    double strainAmplitude = 0.0;      // strain control: eps_cyc
    double period = 0.1;               // [s]
    double confiningStress = 20e3;     // [Pa], total radial stress
    double porePressureRatio = 0.0;    // r_u criterion, 0: not used
    double doubleAmplitudeStrain = 0.0;  // DA criterion, 0: not used
    std::size_t maxCycles = 0;         // required (>= 1)
    // The plate servo (stress control)
    double servoAlpha = 0.5;
    double maxWallRate = 0.05;         // [m/s]
    double integralSteps = 50.0;
};

class CyclicTriaxialStage : public LoadingStage
{
public:
    CyclicTriaxialStage(TriaxialCell& cell, const CyclicSpec& spec, PorePressureCoupling& coupling);
    const char* type() const override { return "cyclicTriaxial"; }
    void start() override;
    bool finished() const override;
    void beginStep() override;
    bool endStep() override;
    dem::World& world() override { return cell_.world(); }
    std::string status() const override;
    double progress() const override;
    void saveState(RestartState& state) const override;
    void resume(const RestartState& state) override;
    std::string endMessage() const override;
    TriaxialState state() const override;

    const CyclicSpec& spec() const { return spec_; }
    const CycleAnalysis& cycles() const { return *analysis_; }
    // After start(): the consolidated deviator q0, sigma'3,0 and the
    // deviator amplitude q_cyc (stress control; strain control: 0) [Pa]
    double deviator0() const { return q0_; }
    double sigma3Eff0() const { return sigma3Eff0_; }
    double deviatorAmplitude() const { return qCyc_; }
    // The waveform f(x), x = (t - t0)/T: sine or triangle, f(0) = 0, peaks +-1
    double waveform(double x) const;
    // The target deviator (stress control) or axial strain (strain control) at time t
    double target(double t) const;

    // The criterion that stopped the stage (none while running), and when:
    // the cycle it was met in (1, 2, ...) and the cycles elapsed (t - t0)/T.
    CyclicStop stopReason() const { return stop_; }
    std::size_t stopCycle() const { return stopCycle_; }
    double stopCycles() const { return stopCycles_; }
    // The first time each criterion was met, in cycles elapsed (-1: not met)
    double cyclesToPorePressureRatio() const { return toRu_; }
    double cyclesToDoubleAmplitude() const { return toDa_; }

    // How far the specimen followed the target in the first cycle: the
    // smallest (q - q0)/(q* - q0) over its steps with |q* - q0| >= q_cyc/2
    // (1: followed; stress control only, 1 for strain control). Below 0.5
    // the amplitude exceeds what the specimen carries: warned in
    // endMessage().
    double firstCycleTracking() const { return trackingCycle_ == 1 ? tracking_ : tracking1_; }
    // Every cycle to now: the finished ones and the one in progress (if it
    // has begun); and the class of the outcome (classifyCycles) once stopped
    std::vector<CycleRecord> allCycles() const;
    CyclicBehaviour behaviour() const;
    // The deviator collapsed in the cycle in progress: stress control, q - q0
    // fell below half the target q* - q0 at a step where |q* - q0| >= q_cyc/2
    // (the specimen could not carry the load); strain control, the cycle's
    // peak |q - q0| is below half the first cycle's.
    bool deviatorCollapsed() const;

private:
    TriaxialCell& cell_;
    CyclicSpec spec_;
    PorePressureCoupling& coupling_;
    TriaxialMeasurement measurement_;
    std::shared_ptr<DeviatorServo> servo_;
    std::unique_ptr<CycleAnalysis> analysis_;
    double h0_ = 0.0, t0_ = 0.0, q0_ = 0.0, sigma3Eff0_ = 0.0, qCyc_ = 0.0;
    double solidVolume_ = 0.0;
    bool started_ = false;
    CyclicStop stop_ = CyclicStop::none;
    std::size_t stopCycle_ = 0;
    double stopCycles_ = 0.0, toRu_ = -1.0, toDa_ = -1.0;
    // Stress control: the smallest (q - q0)/(q* - q0) of the cycle in
    // progress over its steps with |q* - q0| >= q_cyc/2 (1: none yet)
    double tracking_ = 1.0, tracking1_ = 1.0;  // tracking1_: the first cycle's
    std::size_t trackingCycle_ = 1;

    // O(1) measurements of the walls: q, u, effective stresses
    CycleSample sample() const;
    double axialStrain() const { return (h0_ - cell_.height())/h0_; }
    // The deviator the skeleton carries at the walls (their contacts alone):
    // the controlled and the analysed q. Not the walls' total stresses:
    // with a drained top the bottom plate alone carries the water's u, so
    // the plates' mean would put u/2 into q, a positive feedback of the
    // servo that stiff water makes unstable (doc/triaxial.md, "Control").
    // Equal to the total deviator when the water's pressure is uniform, and
    // bit for bit when the walls feel the contacts only.
    double deviatorNow() const { return contactDeviator(cell_); }
    static double contactDeviator(const TriaxialCell& cell)
    {
        return cell.axialContactStress() - cell.radialContactStress();
    }
    void attachControllers();
};
}
