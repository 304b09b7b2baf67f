// The stages of a triaxial test, each advanced one DEM step at a time by the
// application (which writes output between steps). A step of a stage is
//   if (finished()) no step;  beginStep();  <one DEM step>;  done = endStep();
// step() runs exactly that with World::step(); the coupled step of the
// solver (poroDem::simulation::step()) runs the DEM phases itself between
// beginStep() and endStep().
//   Consolidation  isotropic: both plates and the cylinder servo-controlled to
//                  the target stress (anisotropic: the plates to stress/K,
//                  K = stressRatio = sigma3/sigma1) (StressServo, Servo.hpp: plates on their
//                  own normal force over pi R^2, the cylinder on
//                  TriaxialCell::radialStress()); done when all three wall
//                  stresses are within `tolerance` of the target and the
//                  unbalanced-force ratio (checked every checkInterval steps,
//                  it is O(N)) is below `unbalancedForceRatio`; throws
//                  dem::Error after maxTime of simulated time.
//                  drained = false (undrained isotropic loading, e.g. for
//                  Skempton's B): at start() the coupling switches its fluid
//                  on (UndrainedLoading::startUndrainedLoading, Coupling.hpp,
//                  u = 0 on the current state); the walls then feel the
//                  water, so the servos hold the TOTAL stress and
//                  u = coupling.porePressure()
//   Shearing       the top plate moves down at axialRate (ConstantRate), the
//                  bottom plate is fixed (ConstantRate(0)), the coupling's
//                  controller drives the cylinder; done at maxAxialStrain
// Once finished, step() returns true without stepping the world again.
// A coupling that adds fluid forces must be registered with the world
// (World::addForceContributor) by the application: the stage only uses it
// for the cylinder's controller and the pore pressure.
//
// Specimen note (tests/laboratory/triaxialTestHelpers.hpp): grown with the
// ball friction (mu 0.6), a packed-e 0.75 specimen in the paper's cell is
// left at ~7 MPa (13 MPa with rolling springs during growth); releasing that
// blows it apart in consolidation and it re-forms as a loose frame (e 0.75 ->
// 0.96; 1.04 from 13 MPa). Grown frictionless (SpecimenSpec::generationFriction = 0) the specimens
// consolidate to e0 close to Table 2's (0.753 -> 0.752-0.754 for seeds 1-3,
// paper 0.766; 1.00 -> 0.915-0.943, paper 0.914).
#pragma once

#include "laboratory/Coupling.hpp"
#include "laboratory/Measurements.hpp"
#include "laboratory/Servo.hpp"

#include "dem/ContactModel.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace lab
{
class Stage
{
public:
    virtual ~Stage() = default;
    // The rolling model of the ball-ball and ball-wall laws during this
    // stage; unset: the case's laws. Applied by StageRolling (the
    // application, before start() or resume()).
    std::optional<dem::RollingType> rolling;
    // The plastic limit of the rolling moment (ContactModel::rollingLimit,
    // both laws) during this stage; unset: the case's.
    std::optional<double> rollingLimit;
    virtual const char* type() const = 0;
    virtual void start() = 0;
    // Advance one DEM step (World::step()); true when the stage is finished.
    bool step();
    // The parts of step() around the DEM step:
    // true if the stage is finished already (no DEM step is taken then);
    virtual bool finished() const = 0;
    // before the DEM step: ramps, servo targets;
    virtual void beginStep() {}
    // after it: the stage's checks; true when the stage is finished.
    virtual bool endStep() = 0;
    // The world the stage steps.
    virtual dem::World& world() = 0;
    // One line of progress figures for logs.
    virtual std::string status() const = 0;
    // Fraction done in [0, 1] (an estimate for consolidation), for ETAs.
    virtual double progress() const = 0;
    // Restart: the state of a started stage (counters, references, its wall
    // controllers), and resume(), which replaces start() when a run
    // continues from such a state: the world (particles, walls, contacts)
    // must have been restored first (dem/Restart.hpp).
    virtual void saveState(RestartState& state) const = 0;
    virtual void resume(const RestartState& state) = 0;
    // What the application logs when the stage has finished (why it
    // stopped, warnings); empty: nothing.
    virtual std::string endMessage() const { return {}; }
};

// A stage that loads the consolidated specimen and is measured as a
// triaxial test (the rows of triaxial.dat): triaxialShear, cyclicTriaxial.
class LoadingStage : public Stage
{
public:
    // The state now (strains from the start of this stage). For a coupling
    // whose walls feel the contacts only (constantVolume) the wall stresses
    // are the effective ones and total = effective + u. O(N).
    virtual TriaxialState state() const = 0;
};

struct ConsolidationSpec
{
    double stress = 20e3;              // [Pa]
    double tolerance = 0.01;           // relative, on each wall stress
    double unbalancedForceRatio = 0.01;
    double maxTime = 5.0;              // [s] of simulated time; error if exceeded
    double servoAlpha = 0.5;
    double maxWallRate = 0.05;         // [m/s]
    std::size_t checkInterval = 50;    // steps between unbalanced-force checks (O(N) each)
    bool drained = true;               // false: undrained, the coupling active (see above)
    // Oedometric (type oedometricLoading): the bottom plate and the cylinder
    // are fixed (rigid ring), only the top plate is servo-controlled to
    // `stress`; with drained = false and a drained patch the water
    // consolidates the specimen 1D (Terzaghi).
    bool oedometric = false;
    double minTime = 0.0;              // [s] the stage runs at least this long (consolidation to finish)
    // Load-controlled ramp [Pa/s]: each servo's target moves from the wall's
    // stress at the start towards `stress` at this rate (0: a step, the
    // targets are `stress` at once). The stage ends only after the ramp.
    double loadRate = 0.0;
    // Anisotropic (type anisotropicConsolidation): K = sigma3/sigma1, the
    // cylinder's target `stress` (sigma3), the plates' stress/K (sigma1);
    // 1: isotropic. The deviator it leaves, q0 = sigma1 - sigma3, is the
    // static offset of a cyclic stage that follows.
    double stressRatio = 1.0;
    bool anisotropic = false;          // the stage's type name
};

class ConsolidationStage : public Stage
{
public:
    // An undrained stage (spec.drained false) needs a coupling that is an
    // UndrainedLoading (dem::Error otherwise).
    ConsolidationStage(TriaxialCell& cell, const ConsolidationSpec& spec, PorePressureCoupling* coupling = nullptr);
    const char* type() const override
    {
        return spec_.oedometric ? "oedometricLoading"
             : spec_.anisotropic ? "anisotropicConsolidation" : "isotropicConsolidation";
    }
    void start() override;
    bool finished() const override;
    void beginStep() override;
    bool endStep() override;
    dem::World& world() override { return cell_.world(); }
    std::string status() const override;
    double progress() const override;
    void saveState(RestartState& state) const override;
    void resume(const RestartState& state) override;

    double voidRatio() const;  // e0 when finished
    bool drained() const { return spec_.drained; }
    // Excess pore pressure [Pa]: the coupling's when undrained, else 0.
    double porePressure() const;

    // Plate stresses (each plate's normal force over pi R^2) [Pa].
    double bottomStress() const;
    double topStress() const;
    // Largest |relative stress error| of the three servos at the last step.
    double maxError() const;
    // Unbalanced-force ratio at the last check (every checkInterval steps).
    double unbalancedForceRatio() const { return ufr_; }
    // The servos (after start()).
    const StressServo& bottomServo() const { return *bottomServo_; }
    const StressServo& topServo() const { return *topServo_; }
    const StressServo& radialServo() const { return *radialServo_; }

private:
    TriaxialCell& cell_;
    ConsolidationSpec spec_;
    PorePressureCoupling* coupling_;
    UndrainedLoading* undrained_ = nullptr;  // the coupling's, when spec.drained is false
    double startTime_ = 0.0;
    bool ramped_ = true;      // the targets have reached spec_.stress (beginStep())
    double maxError_ = 1.0;
    double ufr_ = 1.0;
    std::size_t steps_ = 0;
    bool done_ = false;
    bool resuming_ = false;   // in resume(): the coupling resumes its undrained loading
    double solidVolume_ = 0.0;  // of the balls (constant radii), for the void ratio check
    std::shared_ptr<StressServo> bottomServo_, topServo_, radialServo_;
    double rampFrom_[3] = {0.0, 0.0, 0.0};  // loadRate: the stresses (bottom, top, radial) at the start

    // loadRate: set the servos' targets for the time t since the start;
    // true once every target has reached spec_.stress
    bool rampTargets(double t);
    // The target of servo k (0 bottom, 1 top, 2 radial): stress/K on the plates
    double target(int k) const { return k < 2 ? spec_.stress/spec_.stressRatio : spec_.stress; }
    // The ramped servos, indices into rampFrom_ (oedometric: only the top plate's)
    int firstRamped() const { return spec_.oedometric ? 1 : 0; }
    int endRamped() const { return spec_.oedometric ? 2 : 3; }
};

struct ShearSpec
{
    double axialRate = 0.01;        // [m/s], top plate moving down
    double maxAxialStrain = 0.10;
    double confiningStress = 20e3;  // [Pa], total radial stress
};

class ShearStage : public LoadingStage
{
public:
    ShearStage(TriaxialCell& cell, const ShearSpec& spec, PorePressureCoupling& coupling);
    const char* type() const override { return "triaxialShear"; }
    void start() override;
    bool finished() const override;
    bool endStep() override;
    dem::World& world() override { return cell_.world(); }
    std::string status() const override;
    double progress() const override;
    void saveState(RestartState& state) const override;
    void resume(const RestartState& state) override;

    TriaxialState state() const override;
    // (H0 - H)/H0, O(1) (state() is O(N)).
    double axialStrain() const;

private:
    TriaxialCell& cell_;
    ShearSpec spec_;
    PorePressureCoupling& coupling_;
    TriaxialMeasurement measurement_;
    double h0_ = 0.0;
    double solidVolume_ = 0.0;  // of the balls, for the void ratio check
    bool started_ = false;
};

// Throws dem::Error when the cell's volume is not above solidVolume (void
// ratio <= 0): checked by the stages after every step.
void checkVoidRatio(const TriaxialCell& cell, double solidVolume, const char* stage);

// The state of a shearing stage (ShearStage, CyclicTriaxialStage) with the
// coupling's pore pressure u: when the walls feel the water
// (coupling.wallStressesAreTotal()) their stresses are total and effective =
// total - u; otherwise the walls feel the contacts only, their stresses are
// effective and total = effective + u.
TriaxialState shearState(const TriaxialMeasurement& measurement, const TriaxialCell& cell,
                         const PorePressureCoupling& coupling);
}
