// The pore-pressure coupling of a triaxial test. The models of this layer:
//   none            dry / drained: no fluid, u = 0, the cylinder servo holds
//                   the radial stress at the confining stress (DrainedCoupling)
//   constantVolume  undrained by constant volume (Ng & Dobry 1994): the
//                   cylinder follows the axial compression so that the volume
//                   stays constant, u = sigma3_total - sigma3' with
//                   sigma3_total = the confining stress (ConstantVolumeCoupling)
//   measurementSphere  paper mode (Okada & Ochiai 2007): measurement spheres
//                   around the balls (MeasurementSphereCoupling.hpp); their
//                   pore forces act on balls and walls, the cylinder servo
//                   holds the TOTAL radial stress at the confining stress
// A coupling is selected by name in the application's one table of
// couplings (src/simulation/couplingModels.C), which also holds those of
// layers above this one (they plug in through this interface).
#pragma once

#include "dem/PhaseTimers.hpp"
#include "laboratory/RestartState.hpp"
#include "laboratory/Servo.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <limits>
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

    // The coupling's own update (a fluid step), called by the coupled step
    // every DEM step before the coupling's forces, on the positions of the
    // step's start; the coupling decides whether one is due. Default: none.
    virtual void update(dem::World&) {}

    // Fluid forces on particles and walls (none for the drained and
    // constant-volume models).
    void addForces(dem::World&) override {}

    // The largest stable DEM step [s] that the coupling allows on the
    // current configuration (its stability limit; infinite: none). The
    // solver (poroDem::simulation::limitTimeStep), not the coupling, sets
    // the time step from it.
    virtual double maxTimeStep(const dem::World&) const { return std::numeric_limits<double>::infinity(); }

    // The timers of the coupling's own update, if it has any (meshDarcy:
    // mesh motion, mapping, solve, forces); the solver switches them on with
    // its own (demProperties `timing yes`) and reports them.
    virtual dem::PhaseTimers* timers() { return nullptr; }

    // True if the walls receive the pore-pressure force (couplings that add
    // fluid forces to the walls): wall stresses are then total stresses and
    // effective = wall - u. False for constantVolume, whose walls feel the
    // contacts only: wall stresses are effective and total = wall + u.
    virtual bool wallStressesAreTotal() const { return true; }

protected:
    // A StressServo with the cylinder's gains (Servo.hpp, CylinderServoGains)
    // holding the cylinder's wall stress (cell.radialStress(): total when
    // the coupling loads the walls) at target.
    std::shared_ptr<dem::WallController> radialStressServo(TriaxialCell& cell, double target) const;
};

// A coupling that can switch its fluid on for an undrained isotropic
// loading stage (isotropicConsolidation with `drained no`), whose three
// walls are servo-controlled on TOTAL stress (the coupling loads the walls):
// startUndrainedLoading switches it on, u = 0 on the current state;
// resumeUndrainedLoading continues it from a restart (the coupling's own
// state). A coupling without this interface cannot couple such a stage.
class UndrainedLoading
{
public:
    virtual ~UndrainedLoading() = default;
    virtual void startUndrainedLoading(TriaxialCell& cell) = 0;
    virtual void resumeUndrainedLoading(TriaxialCell& cell) = 0;
};

// Dry or drained: no fluid; the cylinder holds the radial stress.
class DrainedCoupling : public PorePressureCoupling
{
public:
    const char* type() const override { return "none"; }
    void startShearing(TriaxialCell&, double) override {}
    void resumeShearing(TriaxialCell&, double, const RestartState&) override {}
    std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) override
    {
        return radialStressServo(cell, confiningStress);
    }
    double porePressure(const TriaxialCell&) const override { return 0.0; }
};

// Undrained by constant volume (Ng & Dobry 1994): u = sigma3 - sigma3'.
class ConstantVolumeCoupling : public PorePressureCoupling
{
public:
    const char* type() const override { return "constantVolume"; }
    void startShearing(TriaxialCell&, double confiningStress) override;
    // No state besides the confining stress (the volume is the controller's).
    void resumeShearing(TriaxialCell& cell, double confiningStress, const RestartState&) override
    {
        startShearing(cell, confiningStress);
    }
    std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) override;
    // Before shearing starts there is no excess pore pressure.
    double porePressure(const TriaxialCell& cell) const override;
    bool wallStressesAreTotal() const override { return false; }

private:
    double confiningStress_ = 0.0;
    bool started_ = false;
};
}
