#include "laboratory/CyclicTriaxialStage.hpp"
#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace lab
{
using dem::pi;

CyclicTriaxialStage::CyclicTriaxialStage(TriaxialCell& cell, const CyclicSpec& spec, PorePressureCoupling& coupling)
    : cell_(cell), spec_(spec), coupling_(coupling)
{
    const char* t = "cyclicTriaxial";
    if (spec_.control == CyclicSpec::Control::stress)
    {
        if ((spec_.csr > 0.0) == (spec_.deviatorAmplitude > 0.0))
            dem::fail(t, ": stress control needs exactly one positive amplitude, csr or deviatorAmplitude, got csr ",
                      spec_.csr, " and deviatorAmplitude ", spec_.deviatorAmplitude);
        if (!(spec_.csr >= 0.0) || !(spec_.deviatorAmplitude >= 0.0) || !std::isfinite(spec_.csr)
            || !std::isfinite(spec_.deviatorAmplitude))
            dem::fail(t, ": csr and deviatorAmplitude must be positive, got ", spec_.csr, " and ",
                      spec_.deviatorAmplitude);
    }
    else if (!(spec_.strainAmplitude > 0.0 && spec_.strainAmplitude < 0.5))
        dem::fail(t, ": strainAmplitude must be in (0, 0.5), got ", spec_.strainAmplitude);
    if (!(spec_.period > 0.0) || !std::isfinite(spec_.period))
        dem::fail(t, ": period must be positive, got ", spec_.period);
    if (!(spec_.confiningStress > 0.0)) dem::fail(t, ": confiningStress must be positive, got ", spec_.confiningStress);
    if (!(spec_.porePressureRatio >= 0.0 && spec_.porePressureRatio <= 2.0))
        dem::fail(t, ": porePressureRatio must be in (0, 2] (0: not used), got ", spec_.porePressureRatio);
    if (!(spec_.doubleAmplitudeStrain >= 0.0 && spec_.doubleAmplitudeStrain < 1.0))
        dem::fail(t, ": doubleAmplitudeStrain must be in (0, 1) (0: not used), got ", spec_.doubleAmplitudeStrain);
    if (spec_.maxCycles == 0) dem::fail(t, ": maxCycles must be at least 1");
    if (!(spec_.servoAlpha > 0.0 && spec_.servoAlpha <= 1.0))
        dem::fail(t, ": servoAlpha must be in (0, 1], got ", spec_.servoAlpha);
    if (!(spec_.maxWallRate > 0.0) || !std::isfinite(spec_.maxWallRate))
        dem::fail(t, ": maxWallRate must be positive, got ", spec_.maxWallRate);
    if (!(spec_.integralSteps >= 0.0) || !std::isfinite(spec_.integralSteps))
        dem::fail(t, ": integralSteps must be >= 0 (0: no integral action), got ", spec_.integralSteps);
}

double CyclicTriaxialStage::waveform(double x) const
{
    if (spec_.waveform == CyclicSpec::Waveform::sine) return std::sin(2.0*pi*x);
    // Triangle with the sine's phase: 0 -> +1 at x = 1/4 -> -1 at 3/4 -> 0
    const double y = x - std::floor(x);
    if (y < 0.25) return 4.0*y;
    if (y < 0.75) return 2.0 - 4.0*y;
    return 4.0*y - 4.0;
}

double CyclicTriaxialStage::target(double t) const
{
    const double f = waveform((t - t0_)/spec_.period);
    return spec_.control == CyclicSpec::Control::stress ? q0_ + qCyc_*f : spec_.strainAmplitude*f;
}

CycleSample CyclicTriaxialStage::sample() const
{
    // The walls' stresses are total when the coupling loads them, else
    // effective (constantVolume): q is the same either way.
    const double u = coupling_.porePressure(cell_);
    const double s1 = cell_.axialStress(), s3 = cell_.radialStress();
    const double shift = coupling_.wallStressesAreTotal() ? u : 0.0;
    CycleSample c;
    c.time = cell_.world().time();
    c.axialStrain = axialStrain();
    c.q = deviatorNow();
    c.porePressure = u;
    c.pEff = (s1 + 2.0*s3)/3.0 - shift;
    return c;
}

void CyclicTriaxialStage::attachControllers()
{
    dem::PlaneWall& bottom = cell_.bottom();
    bottom.setController(std::make_shared<dem::ConstantRate>(0.0));
    const TriaxialCell* c = &cell_;
    if (spec_.control == CyclicSpec::Control::stress)
    {
        servo_ = std::make_shared<DeviatorServo>([c] { return contactDeviator(*c); },
                                                 [c] { return pi*c->radius()*c->radius(); }, spec_.servoAlpha,
                                                 spec_.maxWallRate, spec_.integralSteps);
        servo_->setContactMass(maxParticleMass(cell_.world()));
        servo_->setTarget(q0_);
        cell_.top().setController(servo_);
    }
    else
    {
        const double t0 = t0_, T = spec_.period;
        cell_.top().setController(std::make_shared<AxialStrainPath>(
            cell_, h0_, [this, t0, T](double t) { return spec_.strainAmplitude*waveform((t - t0)/T); }));
    }
}

void CyclicTriaxialStage::start()
{
    solidVolume_ = solidVolume(cell_.world());
    // The consolidated state: the references of strain, q0, sigma'3,0
    measurement_.setReference(cell_);
    h0_ = cell_.height();
    t0_ = cell_.world().time();
    q0_ = deviatorNow();
    const double u0 = coupling_.wallStressesAreTotal() ? coupling_.porePressure(cell_) : 0.0;
    sigma3Eff0_ = cell_.radialStress() - u0;
    if (!(sigma3Eff0_ > 0.0))
        dem::fail("cyclicTriaxial: the effective radial stress at the start is ", sigma3Eff0_,
                  " Pa: the specimen must be consolidated first (isotropicConsolidation)");
    qCyc_ = spec_.control == CyclicSpec::Control::stress
                ? (spec_.deviatorAmplitude > 0.0 ? spec_.deviatorAmplitude : 2.0*spec_.csr*sigma3Eff0_)
                : 0.0;
    cell_.bottom().setRate(0.0);
    cell_.top().setRate(0.0);
    attachControllers();
    coupling_.startShearing(cell_, spec_.confiningStress);
    cell_.cylinder().setController(coupling_.radialController(cell_, spec_.confiningStress));
    analysis_ = std::make_unique<CycleAnalysis>(t0_, spec_.period, sigma3Eff0_);
    analysis_->add(sample());
    stop_ = CyclicStop::none;
    tracking_ = tracking1_ = 1.0;
    trackingCycle_ = 1;
    started_ = true;
}

void CyclicTriaxialStage::saveState(RestartState& s) const
{
    if (!started_) dem::fail("cyclicTriaxial: saveState() before start()");
    s["h0"] = h0_;
    s["t0"] = t0_;
    s["q0"] = q0_;
    s["sigma3Eff0"] = sigma3Eff0_;
    s["deviatorAmplitude"] = qCyc_;
    s["referenceHeight"] = measurement_.referenceHeight();
    s["referenceVolume"] = measurement_.referenceVolume();
    s["stop"] = double(static_cast<int>(stop_));
    s["stopCycle"] = double(stopCycle_);
    s["stopCycles"] = stopCycles_;
    s["cyclesToPorePressureRatio"] = toRu_;
    s["cyclesToDoubleAmplitude"] = toDa_;
    s["tracking"] = tracking_;
    s["tracking1"] = tracking1_;
    s["trackingCycle"] = double(trackingCycle_);
    saveController(s, "topController", cell_.top().controller());
    saveController(s, "cylinderController", cell_.cylinder().controller());
    analysis_->save(s, "cycles.");
    RestartState c;
    coupling_.saveState(c);
    for (const auto& [key, value] : c) s["coupling." + key] = value;
}

void CyclicTriaxialStage::resume(const RestartState& s)
{
    // As start(), with the references of the original start and the wall
    // rates and controller states as restored.
    solidVolume_ = solidVolume(cell_.world());
    h0_ = restartValue(s, "h0");
    t0_ = restartValue(s, "t0");
    q0_ = restartValue(s, "q0");
    sigma3Eff0_ = restartValue(s, "sigma3Eff0");
    qCyc_ = restartValue(s, "deviatorAmplitude");
    measurement_.setReference(restartValue(s, "referenceHeight"), restartValue(s, "referenceVolume"));
    const double stop = restartValue(s, "stop");
    if (!(stop >= 0.0 && stop <= 3.0 && stop == std::floor(stop)))
        dem::fail("restart state: entry 'stop' = ", stop, " is not a stop criterion (0-3)");
    stop_ = static_cast<CyclicStop>(int(stop));
    stopCycle_ = restartCount(s, "stopCycle");
    stopCycles_ = restartValue(s, "stopCycles");
    toRu_ = restartValue(s, "cyclesToPorePressureRatio");
    toDa_ = restartValue(s, "cyclesToDoubleAmplitude");
    tracking_ = restartValue(s, "tracking");
    tracking1_ = restartValue(s, "tracking1");
    trackingCycle_ = restartCount(s, "trackingCycle");
    attachControllers();
    if (servo_) restoreController(s, "topController", *servo_);
    RestartState c;
    for (const auto& [key, value] : s)
        if (key.rfind("coupling.", 0) == 0) c[key.substr(9)] = value;
    coupling_.resumeShearing(cell_, spec_.confiningStress, c);
    auto controller = coupling_.radialController(cell_, spec_.confiningStress);
    restoreController(s, "cylinderController", *controller);
    cell_.cylinder().setController(controller);
    analysis_ = std::make_unique<CycleAnalysis>(t0_, spec_.period, sigma3Eff0_);
    analysis_->restore(s, "cycles.");
    started_ = true;
}

bool CyclicTriaxialStage::finished() const
{
    if (!started_) dem::fail("cyclicTriaxial: step() before start()");
    return stop_ != CyclicStop::none;
}

void CyclicTriaxialStage::beginStep()
{
    // The deviator the forces of this step (positions at t) should give
    if (servo_) servo_->setTarget(target(cell_.world().time()));
}

bool CyclicTriaxialStage::endStep()
{
    checkVoidRatio(cell_, solidVolume_, type());
    const CycleSample s = sample();
    analysis_->add(s);
    if (analysis_->current().index != trackingCycle_)
    {
        if (trackingCycle_ == 1) tracking1_ = tracking_;
        trackingCycle_ = analysis_->current().index;
        tracking_ = 1.0;
    }
    if (servo_)
    {
        // The target of the forces of this step (beginStep())
        const double wanted = servo_->target() - q0_;
        if (std::abs(wanted) >= 0.5*qCyc_) tracking_ = std::min(tracking_, (s.q - q0_)/wanted);
    }
    const double n = analysis_->cyclesAt(s.time);
    const double ru = s.porePressure/sigma3Eff0_;
    const double da = analysis_->current().doubleAmplitudeStrain();
    if (toRu_ < 0.0 && spec_.porePressureRatio > 0.0 && ru >= spec_.porePressureRatio) toRu_ = n;
    if (toDa_ < 0.0 && spec_.doubleAmplitudeStrain > 0.0 && da >= spec_.doubleAmplitudeStrain) toDa_ = n;
    // The first criterion met stops the stage (r_u before DA on the same step)
    if (toRu_ >= 0.0) stop_ = CyclicStop::porePressureRatio;
    else if (toDa_ >= 0.0) stop_ = CyclicStop::doubleAmplitudeStrain;
    else if (analysis_->cycles().size() >= spec_.maxCycles) stop_ = CyclicStop::maxCycles;
    if (stop_ != CyclicStop::none)
    {
        stopCycles_ = n;
        stopCycle_ = stop_ == CyclicStop::maxCycles ? analysis_->cycles().size() : analysis_->current().index;
        return true;
    }
    return false;
}

TriaxialState CyclicTriaxialStage::state() const
{
    return shearState(measurement_, cell_, coupling_);
}

std::vector<CycleRecord> CyclicTriaxialStage::allCycles() const
{
    std::vector<CycleRecord> all = analysis_->cycles();
    // (stopped by maxCycles: one step into the next cycle, not a cycle)
    const CycleRecord& c = analysis_->current();
    if (c.endTime > c.startTime && stop_ != CyclicStop::maxCycles) all.push_back(c);
    return all;
}

bool CyclicTriaxialStage::deviatorCollapsed() const
{
    if (spec_.control == CyclicSpec::Control::stress) return tracking_ < 0.5;
    const auto peak = [this](const CycleRecord& c) { return std::max(c.qMax - q0_, q0_ - c.qMin); };
    const std::vector<CycleRecord> all = allCycles();
    return all.size() > 1 && peak(all.back()) < 0.5*peak(all.front());
}

CyclicBehaviour CyclicTriaxialStage::behaviour() const
{
    return classifyCycles(allCycles(), stop_, deviatorCollapsed());
}

std::string CyclicTriaxialStage::status() const
{
    if (!started_) return "cyclicTriaxial: not started";
    const CycleSample s = sample();
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "cycle %zu (%.3f cycles)  q %.5g Pa (target %.5g)  eps_a %.4g %%  DA %.4g %%  u %.5g Pa  r_u %.4f"
                  "  p' %.5g Pa",
                  analysis_->current().index, analysis_->cyclesAt(s.time), s.q,
                  spec_.control == CyclicSpec::Control::stress ? target(s.time) : 0.0, 100.0*s.axialStrain,
                  100.0*analysis_->current().doubleAmplitudeStrain(), s.porePressure, s.porePressure/sigma3Eff0_,
                  s.pEff);
    return buf;
}

double CyclicTriaxialStage::progress() const
{
    if (stop_ != CyclicStop::none) return 1.0;
    // maxCycles bounds the stage: the fraction of it done (an upper bound of the ETA)
    const double n = analysis_ ? analysis_->cyclesAt(cell_.world().time()) : 0.0;
    return std::clamp(n/double(spec_.maxCycles), 0.0, 1.0);
}

std::string CyclicTriaxialStage::endMessage() const
{
    if (!started_ || stop_ == CyclicStop::none) return {};
    std::ostringstream os;
    os << "cyclicTriaxial stopped by " << nameOf(stop_) << " in cycle " << stopCycle_ << " after "
       << stopCycles_ << " cycles";
    if (stop_ == CyclicStop::porePressureRatio) os << " (r_u >= " << spec_.porePressureRatio << ")";
    if (stop_ == CyclicStop::doubleAmplitudeStrain) os << " (DA >= " << spec_.doubleAmplitudeStrain << ")";
    if (stop_ == CyclicStop::maxCycles) os << " (no other criterion met)";
    const double a = firstCycleTracking();
    if (spec_.control == CyclicSpec::Control::stress && a < 0.5)
        os << "\n    Warning: the deviator amplitude " << qCyc_ << " Pa exceeds what the specimen carried in its "
           << "first cycle (q - q0 fell to " << 100.0*a << " % of the target q* - q0 while |q* - q0| >= q_cyc/2): "
           << "it failed in the first cycle; lower csr or deviatorAmplitude for a liquefaction test";
    return os.str();
}
}
