#include "laboratory/Stages.hpp"
#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace lab
{
using dem::pi;

namespace
{
std::string format(const char* fmt, double a, double b, double c, double d, double e, double f, double g)
{
    char buf[512];
    std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e, f, g);
    return buf;
}
}

bool Stage::step()
{
    if (finished()) return true;
    beginStep();
    world().step();
    return endStep();
}

// ---------------------------------------------------------------- consolidation

ConsolidationStage::ConsolidationStage(TriaxialCell& cell, const ConsolidationSpec& spec,
                                       PorePressureCoupling* coupling)
    : cell_(cell), spec_(spec), coupling_(coupling),
      undrained_(spec.drained ? nullptr : dynamic_cast<UndrainedLoading*>(coupling))
{
    if (!spec_.drained && !undrained_)
        dem::fail("isotropicConsolidation with drained no (undrained isotropic loading) needs a coupling that "
                  "loads the walls with the pore pressure (an UndrainedLoading coupling), not ",
                  coupling_ ? coupling_->type() : "none");
    if (!(spec_.stress > 0.0)) dem::fail("isotropicConsolidation: stress must be positive, got ", spec_.stress);
    if (!(spec_.tolerance > 0.0 && spec_.tolerance < 1.0))
        dem::fail("isotropicConsolidation: tolerance must be in (0, 1), got ", spec_.tolerance);
    if (!(spec_.unbalancedForceRatio > 0.0))
        dem::fail("isotropicConsolidation: unbalancedForceRatio must be positive, got ", spec_.unbalancedForceRatio);
    if (!(spec_.maxTime > 0.0)) dem::fail("isotropicConsolidation: maxTime must be positive, got ", spec_.maxTime);
    if (!(spec_.minTime >= 0.0 && spec_.minTime < spec_.maxTime))
        dem::fail("isotropicConsolidation: minTime must lie in [0, maxTime), got ", spec_.minTime);
    if (spec_.checkInterval == 0) dem::fail("isotropicConsolidation: checkInterval must be at least 1");
    if (!(spec_.stressRatio >= 0.2 && spec_.stressRatio <= 5.0))
        dem::fail(type(), ": stressRatio K = sigma3/sigma1 must be in [0.2, 5], got ", spec_.stressRatio);
    if (spec_.oedometric && spec_.stressRatio != 1.0)
        dem::fail("oedometricLoading: no stressRatio (the ring is rigid: K0 is the result, not a target)");
    if (!(spec_.loadRate >= 0.0) || !std::isfinite(spec_.loadRate))
        dem::fail("isotropicConsolidation: loadRate must be >= 0 (0: a step), got ", spec_.loadRate);
    // (checked by the servos too, but only at start(): after the output is open)
    if (!(spec_.servoAlpha > 0.0 && spec_.servoAlpha <= 1.0))
        dem::fail("isotropicConsolidation: servoAlpha must be in (0, 1], got ", spec_.servoAlpha);
    if (!(spec_.maxWallRate > 0.0) || !std::isfinite(spec_.maxWallRate))
        dem::fail("isotropicConsolidation: maxWallRate must be positive, got ", spec_.maxWallRate);
}

void checkVoidRatio(const TriaxialCell& cell, double solidVolume, const char* stage)
{
    // A cell smaller than its balls: the walls have run through them (a wall
    // rate or stress too large for the contacts). Every result after this is
    // meaningless, so the run stops. O(1): the solid volume is the stage's.
    const double V = cell.volume();
    if (!(V > solidVolume))
    {
        std::ostringstream os;
        os << stage << ": the void ratio V/V_s - 1 = " << V/solidVolume - 1 << " is not positive (cell volume " << V
           << " m3, ball volume " << solidVolume << " m3): the walls have passed through the balls; "
           << "reduce the wall rates or the target stress, or stiffen the contacts";
        throw dem::Error(os.str());
    }
}

bool ConsolidationStage::rampTargets(double t)
{
    if (!(spec_.loadRate > 0.0)) return true;
    bool reached = true;
    StressServo* servos[3] = {bottomServo_.get(), topServo_.get(), radialServo_.get()};
    for (int k = firstRamped(); k < endRamped(); ++k)
    {
        const double gap = target(k) - rampFrom_[k], step = spec_.loadRate*t;
        if (std::abs(gap) > step) reached = false;
        servos[k]->setTarget(std::abs(gap) <= step ? target(k) : rampFrom_[k] + std::copysign(step, gap));
    }
    return reached;
}

void ConsolidationStage::start()
{
    solidVolume_ = solidVolume(cell_.world());
    const TriaxialCell* c = &cell_;
    auto plateArea = [c] { return pi*c->radius()*c->radius(); };
    auto plateStress = [c, plateArea](const dem::Wall* w) { return [w, plateArea] { return w->normalForce/plateArea(); }; };
    const dem::Wall* bottom = &cell_.bottom();
    const dem::Wall* top = &cell_.top();

    bottomServo_ = std::make_shared<StressServo>(plateStress(bottom), plateArea, 1.0, target(0),
                                                 spec_.servoAlpha, spec_.maxWallRate);
    topServo_ = std::make_shared<StressServo>(plateStress(top), plateArea, 1.0, target(1),
                                              spec_.servoAlpha, spec_.maxWallRate);
    radialServo_ = std::make_shared<StressServo>(
        [c] { return c->radialStress(); }, [c] { return 2.0*pi*c->radius()*c->height(); }, -1.0,
        target(2), spec_.servoAlpha, spec_.maxWallRate);
    const double m = maxParticleMass(cell_.world());
    for (auto* servo : {bottomServo_.get(), topServo_.get(), radialServo_.get()}) servo->setContactMass(m);
    cell_.bottom().setController(bottomServo_);
    cell_.top().setController(topServo_);
    cell_.cylinder().setController(radialServo_);
    if (spec_.oedometric)
    {
        // Rigid ring on a fixed base: only the top plate moves
        for (dem::Wall* w : {static_cast<dem::Wall*>(&cell_.bottom()), static_cast<dem::Wall*>(&cell_.cylinder())})
        {
            w->setController(std::make_shared<dem::ConstantRate>(0.0));
            w->setRate(0.0);
        }
    }
    if (!spec_.drained)
    {
        if (resuming_) undrained_->resumeUndrainedLoading(cell_);
        else undrained_->startUndrainedLoading(cell_);
    }

    startTime_ = cell_.world().time();
    steps_ = 0;
    maxError_ = 1.0;
    ufr_ = 1.0;
    done_ = false;
    rampFrom_[0] = bottomStress();
    rampFrom_[1] = topStress();
    rampFrom_[2] = cell_.radialStress();
    rampTargets(0.0);
}

void ConsolidationStage::saveState(RestartState& s) const
{
    if (!bottomServo_) dem::fail("isotropicConsolidation: saveState() before start()");
    s["startTime"] = startTime_;
    s["steps"] = static_cast<double>(steps_);
    s["maxError"] = maxError_;
    s["unbalancedForceRatio"] = ufr_;
    s["done"] = done_ ? 1.0 : 0.0;
    if (spec_.loadRate > 0.0)
        for (int k = 0; k < 3; ++k) s["rampFrom." + std::to_string(k)] = rampFrom_[k];
    saveController(s, "bottomServo", bottomServo_.get());
    saveController(s, "topServo", topServo_.get());
    saveController(s, "radialServo", radialServo_.get());
}

void ConsolidationStage::resume(const RestartState& s)
{
    // An undrained loading: the coupling reads its own fluid state back.
    resuming_ = true;
    start();
    resuming_ = false;
    startTime_ = restartValue(s, "startTime");
    steps_ = restartCount(s, "steps");
    maxError_ = restartValue(s, "maxError");
    ufr_ = restartValue(s, "unbalancedForceRatio");
    done_ = restartValue(s, "done") != 0.0;
    if (spec_.loadRate > 0.0)
    {
        for (int k = 0; k < 3; ++k) rampFrom_[k] = restartValue(s, "rampFrom." + std::to_string(k));
        rampTargets(cell_.world().time() - startTime_);
    }
    restoreController(s, "bottomServo", *bottomServo_);
    restoreController(s, "topServo", *topServo_);
    restoreController(s, "radialServo", *radialServo_);
}

double ConsolidationStage::maxError() const
{
    if (spec_.oedometric) return std::abs(topServo_->error());
    return std::max({std::abs(bottomServo_->error()), std::abs(topServo_->error()),
                     std::abs(radialServo_->error())});
}

bool ConsolidationStage::finished() const
{
    if (!bottomServo_) dem::fail("isotropicConsolidation: step() before start()");
    return done_;
}

void ConsolidationStage::beginStep()
{
    ramped_ = rampTargets(cell_.world().time() - startTime_);
}

bool ConsolidationStage::endStep()
{
    dem::World& world = cell_.world();
    const bool ramped = ramped_;
    ++steps_;
    checkVoidRatio(cell_, solidVolume_, type());
    maxError_ = maxError();

    // The unbalanced-force ratio is O(N): evaluate it every checkInterval steps.
    if (steps_ % spec_.checkInterval == 0)
    {
        ufr_ = lab::unbalancedForceRatio(world);
        if (ramped && maxError_ < spec_.tolerance && ufr_ < spec_.unbalancedForceRatio
            && world.time() - startTime_ >= spec_.minTime)
        {
            done_ = true;
            return true;
        }
    }
    const double elapsed = world.time() - startTime_;
    if (elapsed > spec_.maxTime)
    {
        std::ostringstream os;
        os << "consolidation did not converge in " << spec_.maxTime << " s: errors bottom "
           << bottomServo_->error() << ", top " << topServo_->error() << ", radial " << radialServo_->error()
           << " (tolerance " << spec_.tolerance << "), unbalanced force ratio " << ufr_ << " (limit "
           << spec_.unbalancedForceRatio << ")";
        throw dem::Error(os.str());
    }
    return false;
}

double ConsolidationStage::bottomStress() const
{
    return cell_.bottom().normalForce/(pi*cell_.radius()*cell_.radius());
}

double ConsolidationStage::topStress() const
{
    return cell_.top().normalForce/(pi*cell_.radius()*cell_.radius());
}

double ConsolidationStage::porePressure() const
{
    return spec_.drained ? 0.0 : coupling_->porePressure(cell_);
}

std::string ConsolidationStage::status() const
{
    if (!bottomServo_) return "isotropicConsolidation: not started";
    std::string s = format("t = %.5g s  sigma bottom %.5g top %.5g radial %.5g Pa  max error %.3g  ufr %.3g  e %.5g",
                           cell_.world().time() - startTime_, bottomStress(), topStress(), cell_.radialStress(),
                           maxError_, ufr_, voidRatio());
    if (!spec_.drained) s += format("  u %.5g Pa (undrained)", porePressure(), 0, 0, 0, 0, 0, 0);
    return s;
}

double ConsolidationStage::progress() const
{
    if (done_) return 1.0;
    // Stress error on a log scale from 100 % down to the tolerance; held
    // below 1 while the unbalanced force is still too high.
    const double e = std::clamp(maxError_, spec_.tolerance, 1.0);
    double p = std::log(e)/std::log(spec_.tolerance);
    if (!(ufr_ < spec_.unbalancedForceRatio)) p = std::min(p, 0.95);
    // A stage held for minTime (a consolidation running its course) is as
    // far as its clock, whatever the stresses say
    if (spec_.minTime > 0.0)
        p = std::min(p, std::min((cell_.world().time() - startTime_)/spec_.minTime, 0.99));
    if (spec_.loadRate > 0.0)
    {
        // and a ramp as far as its targets
        const double t = cell_.world().time() - startTime_;
        for (int k = firstRamped(); k < endRamped(); ++k)
            if (std::abs(target(k) - rampFrom_[k]) > 0.0)
                p = std::min(p, std::min(spec_.loadRate*t/std::abs(target(k) - rampFrom_[k]), 0.99));
    }
    return std::clamp(p, 0.0, 1.0);
}

double ConsolidationStage::voidRatio() const
{
    return cell_.volume()/solidVolume(cell_.world()) - 1.0;
}

// ---------------------------------------------------------------- shearing

ShearStage::ShearStage(TriaxialCell& cell, const ShearSpec& spec, PorePressureCoupling& coupling)
    : cell_(cell), spec_(spec), coupling_(coupling)
{
    if (!(spec_.axialRate > 0.0)) dem::fail("triaxialShear: axialRate must be positive, got ", spec_.axialRate);
    if (!(spec_.maxAxialStrain > 0.0 && spec_.maxAxialStrain < 1.0))
        dem::fail("triaxialShear: maxAxialStrain must be in (0, 1), got ", spec_.maxAxialStrain);
    if (!(spec_.confiningStress > 0.0))
        dem::fail("triaxialShear: confiningStress must be positive, got ", spec_.confiningStress);
}

void ShearStage::start()
{
    solidVolume_ = solidVolume(cell_.world());
    dem::PlaneWall& bottom = cell_.bottom();
    dem::PlaneWall& top = cell_.top();
    bottom.setController(std::make_shared<dem::ConstantRate>(0.0));
    bottom.setRate(0.0);
    // The top plate's normal points down: a positive rate moves it down.
    top.setController(std::make_shared<dem::ConstantRate>(spec_.axialRate));
    top.setRate(spec_.axialRate);
    // The reference state before the coupling's controller (which may record
    // the volume) is attached.
    measurement_.setReference(cell_);
    h0_ = cell_.height();
    coupling_.startShearing(cell_, spec_.confiningStress);
    cell_.cylinder().setController(coupling_.radialController(cell_, spec_.confiningStress));
    started_ = true;
}

void ShearStage::saveState(RestartState& s) const
{
    if (!started_) dem::fail("triaxialShear: saveState() before start()");
    s["h0"] = h0_;
    s["referenceHeight"] = measurement_.referenceHeight();
    s["referenceVolume"] = measurement_.referenceVolume();
    saveController(s, "cylinderController", cell_.cylinder().controller());
    RestartState c;
    coupling_.saveState(c);
    for (const auto& [key, value] : c) s["coupling." + key] = value;
}

void ShearStage::resume(const RestartState& s)
{
    // As start(), with the references of the original start and the wall
    // rates as restored.
    cell_.bottom().setController(std::make_shared<dem::ConstantRate>(0.0));
    cell_.top().setController(std::make_shared<dem::ConstantRate>(spec_.axialRate));
    solidVolume_ = solidVolume(cell_.world());
    measurement_.setReference(restartValue(s, "referenceHeight"), restartValue(s, "referenceVolume"));
    h0_ = restartValue(s, "h0");
    RestartState c;
    for (const auto& [key, value] : s)
        if (key.rfind("coupling.", 0) == 0) c[key.substr(9)] = value;
    coupling_.resumeShearing(cell_, spec_.confiningStress, c);
    auto controller = coupling_.radialController(cell_, spec_.confiningStress);
    restoreController(s, "cylinderController", *controller);
    cell_.cylinder().setController(controller);
    started_ = true;
}

double ShearStage::axialStrain() const
{
    return started_ ? (h0_ - cell_.height())/h0_ : 0.0;
}

bool ShearStage::finished() const
{
    if (!started_) dem::fail("triaxialShear: step() before start()");
    return axialStrain() >= spec_.maxAxialStrain;
}

bool ShearStage::endStep()
{
    checkVoidRatio(cell_, solidVolume_, type());
    return axialStrain() >= spec_.maxAxialStrain;
}

TriaxialState shearState(const TriaxialMeasurement& measurement, const TriaxialCell& cell,
                         const PorePressureCoupling& coupling)
{
    const double u = coupling.porePressure(cell);
    if (coupling.wallStressesAreTotal()) return measurement.measure(cell, u);
    // The walls feel the contacts only: their stresses are effective.
    TriaxialState s = measurement.measure(cell, 0.0);
    s.porePressure = u;
    s.sigma1 = s.sigma1Eff + u;
    s.sigma3 = s.sigma3Eff + u;
    return s;
}

TriaxialState ShearStage::state() const
{
    return shearState(measurement_, cell_, coupling_);
}

std::string ShearStage::status() const
{
    if (!started_) return "triaxialShear: not started";
    const TriaxialState s = state();
    return format("axial strain %.4g %%  vol. strain %.4g %%  sigma3 %.5g Pa  q %.5g Pa  p' %.5g Pa  u %.5g Pa"
                  "  e %.5g",
                  100.0*s.axialStrain, 100.0*s.volumetricStrain, s.sigma3, s.q, s.pEff, s.porePressure, s.voidRatio);
}

double ShearStage::progress() const
{
    return std::clamp(axialStrain()/spec_.maxAxialStrain, 0.0, 1.0);
}
}
