// The pore-pressure coupling of a triaxial test, selected at run time by
// `couplingModel` in constant/couplingProperties:
//   none            dry / drained: no fluid, u = 0, the cylinder servo holds
//                   the radial stress at the confining stress
//   constantVolume  undrained by constant volume (Ng & Dobry 1994): the
//                   cylinder follows the axial compression so that the volume
//                   stays constant, u = sigma3_total - sigma3' with
//                   sigma3_total = the confining stress
//   measurementSphere  paper mode (Okada & Ochiai 2007): measurement spheres
//                   around the balls (MeasurementSphereCoupling.hpp); their
//                   pore forces act on balls and walls, the cylinder servo
//                   holds the TOTAL radial stress at the confining stress
// The couplings that add fluid forces (measurementSphere, later mesh Darcy)
// do so through addForces and plug in without changes to the solver's loop.
#pragma once

#include "laboratory/RestartState.hpp"
#include "laboratory/TriaxialCell.hpp"
#include "porePressure/MeasurementSpheres.hpp"

#include <memory>
#include <string>
#include <vector>

namespace lab
{
class PorePressureCoupling : public dem::ForceContributor
{
public:
    virtual const char* type() const = 0;

    // Called when shearing starts (the consolidated state).
    virtual void startShearing(TriaxialCell& cell, double confiningStress) = 0;

    // Undrained isotropic loading (isotropicConsolidation with `drained no`):
    // true if the coupling can switch its fluid on for a stage whose three
    // walls are servo-controlled on TOTAL stress (it loads the walls);
    // startUndrainedLoading then switches it on, u = 0 on the current state.
    // The default (drained, constantVolume, measurementSphere) cannot.
    virtual bool couplesIsotropicLoading() const { return false; }
    virtual void startUndrainedLoading(TriaxialCell& cell);
    // ... and continues it from a restart (the coupling's own state); the
    // default refuses with a dem::Error.
    virtual void resumeUndrainedLoading(TriaxialCell& cell);

    // Restart mid-shear: the coupling's own state, and resumeShearing(),
    // which replaces startShearing() when a run continues from a state that
    // saveState() wrote (the wall controller's state is restored separately).
    // A coupling with a fluid state of its own must override both; the
    // default resumeShearing() refuses with a dem::Error.
    virtual void saveState(RestartState&) const {}
    virtual void resumeShearing(TriaxialCell& cell, double confiningStress, const RestartState& state);

    // The controller of the cylinder's radius during shearing.
    virtual std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) = 0;

    // Excess pore pressure of the specimen now [Pa].
    virtual double porePressure(const TriaxialCell& cell) const = 0;

    // Fluid forces on particles and walls (none for these two models).
    void addForces(dem::World&) override {}

    // True if the walls receive the pore-pressure force (couplings that add
    // fluid forces to the walls): wall stresses are then total stresses and
    // effective = wall - u. False for constantVolume, whose walls feel the
    // contacts only: wall stresses are effective and total = wall + u.
    virtual bool wallStressesAreTotal() const { return true; }

    // Gains of a stress servo on the cylinder (drained: the StressServo that
    // holds the confining stress), see Servo.hpp. The defaults hold sigma3
    // of the paper's specimens (~500 balls, 0.01 m/s) to a mean error of
    // ~0.3 % (95 % of the steps within ~1 %); pure proportional control
    // (integralSteps 0, alpha 0.5) lags a dilating specimen by ~8 %.
    double servoAlpha = 0.8;
    double servoMaxRate = 0.05;       // [m/s]
    double servoIntegralSteps = 50.0; // integral action (StressServo::setIntegralSteps), 0 = off

protected:
    // A StressServo with these gains holding the cylinder's wall stress
    // (cell.radialStress(): total when the coupling loads the walls) at target.
    std::shared_ptr<dem::WallController> radialStressServo(TriaxialCell& cell, double target) const;
};

// "none", "constantVolume", "measurementSphere"
const std::vector<std::string>& couplingModelNames();

// The coefficients of the couplings that have any (the others ignore them).
struct CouplingParameters
{
    porePressure::MeasurementSphereParameters measurementSphere;
};

// Throws dem::Error listing the valid names for an unknown one; the
// one-argument form uses the default CouplingParameters.
std::unique_ptr<PorePressureCoupling> makeCoupling(const std::string& name);
std::unique_ptr<PorePressureCoupling> makeCoupling(const std::string& name, const CouplingParameters& parameters);
}
