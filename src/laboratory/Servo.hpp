// Wall controllers of the triaxial laboratory.
#pragma once

#include "laboratory/TriaxialCell.hpp"

#include <functional>
#include <vector>

namespace lab
{
// Moves a wall so that a measured stress approaches a target: each step the
// wall moves by a fraction `alpha` of the displacement that would remove the
// stress error if the wall's current contacts were linear springs of
// stiffness kn (Itasca-style gain from the contact stiffness). Rates are
// limited to maxRate.
//
//   error = measured - target
//   k     = kn_wall + eta_n(m)/dt
//   c     = -alpha * error * A / (max(contacts, 1) * k)
//           (compressive displacement this step: > 0 when the stress is
//           below target, so the wall then moves into the specimen)
//   rate  = clamp(inward * c/dt, -maxRate, +maxRate)   (+ optional integral
//           action, setIntegralSteps)
//
// kn_wall and the normal dashpot eta_n are the wall's own contact law
// (wall.contact()), m the particle mass set by setContactMass (default 0:
// then only a mass-independent dashpot constant counts), contacts the number
// of particles touching the wall this step. Why the dashpot: over one step a
// particle barely moves (m/dt^2 >> kn), so a wall displacement dx changes the
// contact force by (kn + eta_n/dt) dx, and eta_n/dt is several kn with
// critical-order damping at dt ~ 0.2 sqrt(m/kn). A gain from kn alone then
// overshoots and diverges; with k as above the one-step loop is stable for
// 0 < alpha < 1 (errors obey e' = (1 - alpha) e + alpha b/k e_prev, b =
// eta_n/dt). The stiffness the wall feels over many steps (contacts in series
// through the specimen) is lower still, so the servo never overshoots a
// quasi-static specimen. A wall that touches nothing while its stress is
// below target moves towards the specimen at the approach rate (default
// 0.1*maxRate).
class StressServo : public dem::WallController
{
public:
    // `stress` returns the measured stress [Pa]; `area` the wall area [m2];
    // `inward` = +1 if a positive wall rate compresses the specimen (plates,
    // whose normal points inside) or -1 (the cylinder: positive dR/dt expands).
    StressServo(std::function<double()> stress, std::function<double()> area, double inward,
                double target, double alpha = 0.5, double maxRate = 0.1);

    void update(dem::Wall& wall, double time, double dt) override;
    void setTarget(double target);
    double target() const { return target_; }
    double error() const { return lastError_; }  // (measured - target)/target, of the last update
    // Speed towards the specimen while nothing touches the wall (<= maxRate).
    void setApproachRate(double rate);
    double approachRate() const { return approachRate_; }
    double maxRate() const { return maxRate_; }
    // The servo's measurement and geometry (read-only; controllers that
    // wrap the servo, e.g. meshDarcy's undrainedWalls, use them).
    double measuredStress() const { return stress_(); }
    double area() const { return area_(); }
    double inward() const { return inward_; }
    double alpha() const { return alpha_; }
    double baseRate() const { return baseRate_; }  // the integral action's base rate
    // Mass for the wall dashpot eta_n(m) in the gain: the (largest) mass of
    // the particles that touch the wall.
    void setContactMass(double mass);
    double contactMass() const { return contactMass_; }
    // The per-contact stiffness the gain uses: kn + eta_n(m)/dt.
    double contactStiffness(const dem::Wall& wall, double dt) const;
    // Integral action (0 = off, the default): the rate is base + the
    // proportional rate above, and base += proportional rate/integralSteps
    // each step (clamped at +-maxRate; held while the wall touches nothing),
    // so a wall that must keep moving at a rate v (a specimen that dilates
    // under constant confining stress) does so at zero steady error instead
    // of at the error v*dt*n*k/(alpha*A). On the stiff one-step model above
    // (fixed particles, b = 5 kn) the loop is stable for integralSteps >= 2
    // at alpha = 0.8; the paper's specimens shear smoothly with 10 or more.
    void setIntegralSteps(double steps);
    double integralSteps() const { return integralSteps_; }
    // Restart: {base rate of the integral action, last relative error}.
    std::vector<double> state() const override { return {baseRate_, lastError_}; }
    void setState(const std::vector<double>& s) override;

private:
    std::function<double()> stress_, area_;
    double inward_, target_, alpha_, maxRate_, approachRate_;
    double contactMass_ = 0.0;
    double integralSteps_ = 0.0;
    double baseRate_ = 0.0;
    double lastError_ = 1.0;
};

// The per-contact stiffness a wall servo's gain uses: kn + eta_n(m)/dt of
// the wall's contact law for a particle of mass m (StressServo, above).
double wallContactStiffness(const dem::Wall& wall, double mass, double dt);

// The top plate of a cyclic triaxial test, driven so that the deviator
// q = sigma_axial - sigma_radial (a function, the walls' stresses) follows a
// target the stage sets every step (setTarget; any sign: extension is
// q < 0). The gain is StressServo's, on the deviator error:
//   compression = -alpha (q - q*) A/(max(n, 1) k),  k = kn + eta_n(m)/dt,
//   rate = clamp(base + compression/dt, -maxRate, maxRate)
// with the same integral action (base += proportional rate/integralSteps):
// it makes the loop follow a moving target (a sine) without the lag of a
// pure proportional servo. A plate that touches nothing approaches the
// specimen (q below target) at approachRate or stays (q above target: it
// cannot pull). The plate normal points inside (a positive rate compresses).
class DeviatorServo : public dem::WallController
{
public:
    DeviatorServo(std::function<double()> deviator, std::function<double()> area, double alpha,
                  double maxRate, double integralSteps);
    void update(dem::Wall& wall, double time, double dt) override;
    void setTarget(double q) { target_ = q; }
    double target() const { return target_; }
    // q - q* of the last update [Pa]
    double error() const { return lastError_; }
    void setContactMass(double mass);
    double maxRate() const { return maxRate_; }
    // Restart: {base rate of the integral action, last error}.
    std::vector<double> state() const override { return {baseRate_, lastError_}; }
    void setState(const std::vector<double>& s) override;

private:
    std::function<double()> deviator_, area_;
    double alpha_, maxRate_, integralSteps_, approachRate_;
    double target_ = 0.0, contactMass_ = 0.0, baseRate_ = 0.0, lastError_ = 0.0;
};

// The top plate of a strain-controlled cyclic test: it moves so that the
// axial strain (h0 - H)/h0 is strain(t) at the end of every step (bottom
// plate fixed), i.e. rate = (H - h0 (1 - strain(t + dt)))/dt.
class AxialStrainPath : public dem::WallController
{
public:
    AxialStrainPath(const TriaxialCell& cell, double h0, std::function<double(double)> strain);
    void update(dem::Wall& wall, double time, double dt) override;

private:
    const TriaxialCell& cell_;
    double h0_;
    std::function<double(double)> strain_;
};

// The largest particle mass of the world (0 if empty): the contact mass of
// the servos on the cell's walls.
double maxParticleMass(const dem::World& world);

// Gains of the stress servo on the cylinder during shearing (drained and
// every coupling whose walls feel the water: the StressServo that holds the
// confining stress). They hold sigma3 of the paper's specimens (~500 balls,
// 0.01 m/s) to a mean error of ~0.3 % (95 % of the steps within ~1 %); pure
// proportional control (integralSteps 0, alpha 0.5) lags a dilating
// specimen by ~8 %.
struct CylinderServoGains
{
    double alpha = 0.8;
    double maxRate = 0.05;       // [m/s]
    double integralSteps = 50.0; // integral action (StressServo::setIntegralSteps), 0 = off
};

// Undrained constant volume (Ng & Dobry): the cylinder's radius follows the
// axial compression so that pi R^2 H stays at its value when constructed.
// Each step it sets the cylinder's rate so that, after this step's motion of
// both plates (their current rates), R_next = sqrt(V0/(pi H_next)). The plates
// should come before the cylinder in world.walls (TriaxialCell's order) so
// that their rates of this step are already set; otherwise each change of a
// plate rate costs one step of volume error, removed the next step.
class ConstantVolumeRadius : public dem::WallController
{
public:
    explicit ConstantVolumeRadius(const TriaxialCell& cell);
    void update(dem::Wall& wall, double time, double dt) override;
    // Restart: {the volume held}.
    std::vector<double> state() const override { return {volume_}; }
    void setState(const std::vector<double>& s) override;

private:
    const TriaxialCell& cell_;
    double volume_;
};
}
