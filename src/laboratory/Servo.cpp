#include "laboratory/Servo.hpp"
#include "dem/SphereGeometry.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>

namespace lab
{
using dem::pi;

// ---------------------------------------------------------------- StressServo

StressServo::StressServo(std::function<double()> stress, std::function<double()> area, double inward,
                         double target, double alpha, double maxRate)
    : stress_(std::move(stress)), area_(std::move(area)), inward_(inward), target_(target),
      alpha_(alpha), maxRate_(maxRate), approachRate_(0.1*maxRate)
{
    if (!stress_ || !area_) dem::fail("StressServo: the stress and area functions must be set");
    if (inward_ != 1.0 && inward_ != -1.0) dem::fail("StressServo: inward must be +1 or -1, got ", inward_);
    if (!(target_ > 0.0) || !std::isfinite(target_))
        dem::fail("StressServo: the target stress must be positive, got ", target_);
    if (!(alpha_ > 0.0 && alpha_ <= 1.0)) dem::fail("StressServo: alpha must be in (0, 1], got ", alpha_);
    if (!(maxRate_ > 0.0) || !std::isfinite(maxRate_))
        dem::fail("StressServo: maxRate must be positive, got ", maxRate_);
}

void StressServo::setTarget(double target)
{
    if (!(target > 0.0) || !std::isfinite(target))
        dem::fail("StressServo: the target stress must be positive, got ", target);
    target_ = target;
}

void StressServo::setApproachRate(double rate)
{
    if (!(rate >= 0.0) || !std::isfinite(rate)) dem::fail("StressServo: approach rate must be >= 0, got ", rate);
    approachRate_ = std::min(rate, maxRate_);
}

void StressServo::setIntegralSteps(double steps)
{
    if (!(steps >= 0.0) || !std::isfinite(steps)) dem::fail("StressServo: integralSteps must be >= 0, got ", steps);
    integralSteps_ = steps;
    if (steps == 0.0) baseRate_ = 0.0;
}

void StressServo::setState(const std::vector<double>& s)
{
    if (s.size() != 2) dem::fail("StressServo: a restart state has 2 values (base rate, error), got ", s.size());
    baseRate_ = s[0];
    lastError_ = s[1];
}

void StressServo::setContactMass(double mass)
{
    if (!(mass >= 0.0) || !std::isfinite(mass)) dem::fail("StressServo: contact mass must be >= 0, got ", mass);
    contactMass_ = mass;
}

double wallContactStiffness(const dem::Wall& wall, double mass, double dt)
{
    const dem::ContactModel& m = wall.contact();
    double k = m.kn;
    if (m.damping != dem::DampingType::none)
    {
        const dem::DashpotCoefficient& d = m.normalDashpot;
        k += (d.perSqrtMass*std::sqrt(mass) + d.perMass*mass + d.constant)/dt;
    }
    return k;
}

double StressServo::contactStiffness(const dem::Wall& wall, double dt) const
{
    return wallContactStiffness(wall, contactMass_, dt);
}

void StressServo::update(dem::Wall& wall, double, double dt)
{
    const double measured = stress_();
    const double error = measured - target_;
    lastError_ = error/target_;

    if (wall.contacts == 0 && error < 0.0)
    {
        // Nothing touches the wall: approach the specimen gently (the
        // integral action holds its value meanwhile).
        wall.setRate(inward_*approachRate_);
        return;
    }
    if (!(wall.contact().kn > 0.0))
        dem::fail("StressServo on wall ", wall.name(), ": the wall contact stiffness kn is zero");

    // Compressive displacement of this step (> 0 compresses the specimen):
    // the wall's contacts as parallel springs, a displacement error*A/(n k)
    // would remove the error; move by the fraction alpha of it.
    const double k = contactStiffness(wall, dt);
    const double n = static_cast<double>(std::max<std::size_t>(wall.contacts, 1));
    const double compression = -alpha_*error*area_()/(n*k);
    const double pRate = inward_*compression/dt;
    // Integral action: a base rate that follows the proportional rate with a
    // time constant of integralSteps steps (removes the steady tracking
    // error of a wall that must keep moving, e.g. a dilating specimen).
    if (integralSteps_ > 0.0)
        baseRate_ = std::clamp(baseRate_ + pRate/integralSteps_, -maxRate_, maxRate_);
    wall.setRate(std::clamp(baseRate_ + pRate, -maxRate_, maxRate_));
}

double maxParticleMass(const dem::World& world)
{
    const auto& m = world.particles.mass;
    return world.maxOverRanks(m.empty() ? 0.0 : *std::max_element(m.begin(), m.end()));
}

// ---------------------------------------------------------------- DeviatorServo

DeviatorServo::DeviatorServo(std::function<double()> deviator, std::function<double()> area, double alpha,
                             double maxRate, double integralSteps)
    : deviator_(std::move(deviator)), area_(std::move(area)), alpha_(alpha), maxRate_(maxRate),
      integralSteps_(integralSteps), approachRate_(0.1*maxRate)
{
    if (!deviator_ || !area_) dem::fail("DeviatorServo: the deviator and area functions must be set");
    if (!(alpha_ > 0.0 && alpha_ <= 1.0)) dem::fail("DeviatorServo: alpha must be in (0, 1], got ", alpha_);
    if (!(maxRate_ > 0.0) || !std::isfinite(maxRate_))
        dem::fail("DeviatorServo: maxRate must be positive, got ", maxRate_);
    if (!(integralSteps_ >= 0.0) || !std::isfinite(integralSteps_))
        dem::fail("DeviatorServo: integralSteps must be >= 0, got ", integralSteps_);
}

void DeviatorServo::setContactMass(double mass)
{
    if (!(mass >= 0.0) || !std::isfinite(mass)) dem::fail("DeviatorServo: contact mass must be >= 0, got ", mass);
    contactMass_ = mass;
}

void DeviatorServo::setState(const std::vector<double>& s)
{
    if (s.size() != 2) dem::fail("DeviatorServo: a restart state has 2 values (base rate, error), got ", s.size());
    baseRate_ = s[0];
    lastError_ = s[1];
}

void DeviatorServo::update(dem::Wall& wall, double, double dt)
{
    const double error = deviator_() - target_;
    lastError_ = error;
    if (wall.contacts == 0)
    {
        // Off the specimen: approach it if more load is wanted, else stay
        // (a plate cannot pull); the integral action holds its value.
        wall.setRate(error < 0.0 ? approachRate_ : 0.0);
        return;
    }
    if (!(wall.contact().kn > 0.0))
        dem::fail("DeviatorServo on wall ", wall.name(), ": the wall contact stiffness kn is zero");
    const double k = wallContactStiffness(wall, contactMass_, dt);
    const double n = static_cast<double>(wall.contacts);
    const double pRate = -alpha_*error*area_()/(n*k)/dt;
    if (integralSteps_ > 0.0) baseRate_ = std::clamp(baseRate_ + pRate/integralSteps_, -maxRate_, maxRate_);
    wall.setRate(std::clamp(baseRate_ + pRate, -maxRate_, maxRate_));
}

// ---------------------------------------------------------------- AxialStrainPath

AxialStrainPath::AxialStrainPath(const TriaxialCell& cell, double h0, std::function<double(double)> strain)
    : cell_(cell), h0_(h0), strain_(std::move(strain))
{
    if (!(h0_ > 0.0)) dem::fail("AxialStrainPath: the reference height must be positive, got ", h0_);
    if (!strain_) dem::fail("AxialStrainPath: the strain function must be set");
}

void AxialStrainPath::update(dem::Wall& wall, double time, double dt)
{
    // The bottom plate is fixed: the top plate alone closes the gap between
    // the height now and the target height at the end of this step.
    const double hTarget = h0_*(1.0 - strain_(time + dt));
    wall.setRate((cell_.height() - hTarget)/dt);
}

// ---------------------------------------------------------------- ConstantVolumeRadius

ConstantVolumeRadius::ConstantVolumeRadius(const TriaxialCell& cell)
    : cell_(cell), volume_(cell.volume())
{
    if (!(volume_ > 0.0)) dem::fail("ConstantVolumeRadius: the cell volume must be positive, got ", volume_);
}

void ConstantVolumeRadius::setState(const std::vector<double>& s)
{
    if (s.size() != 1 || !(s[0] > 0.0))
        dem::fail("ConstantVolumeRadius: a restart state is one positive volume, got ", s.size(), " values");
    volume_ = s[0];
}

void ConstantVolumeRadius::update(dem::Wall& wall, double, double dt)
{
    // Height after this step's plate motion: the top plate (normal -z) moves
    // down by rate*dt, the bottom plate (normal +z) up by rate*dt. The plates'
    // rates are those their controllers set this step if they come before the
    // cylinder in world.walls (TriaxialCell's order), else last step's; the
    // radius is recomputed from the actual height every step, so a stale rate
    // costs one step of error that the next step removes.
    const double hNext = cell_.height() - (cell_.top().rate() + cell_.bottom().rate())*dt;
    if (!(hNext > 0.0)) dem::fail("ConstantVolumeRadius: the specimen height would become ", hNext, " m");
    const double rNext = std::sqrt(volume_/(pi*hNext));
    wall.setRate((rNext - wall.position())/dt);
}
}
