// couplingModel measurementSphere: the paper-mode pore-pressure coupling
// (Okada & Ochiai 2007) of a triaxial test, porePressure::MeasurementSpheres
// (src/porePressure) behind the lab::PorePressureCoupling interface.
//
//  - Consolidation: the coupling is inactive (addForces does nothing, no
//    fluid forces, u = 0): the specimen is consolidated drained.
//  - startShearing: the spheres are (re)built on the consolidated
//    configuration with P = 0 (the excess pore pressure is measured from the
//    consolidated state) and the coupling switches on.
//  - Shearing: every step the spheres' addForces (strain pressure, Darcy
//    exchange, forces on balls and walls; with couplingInterval N an update
//    every N steps and the forces of the last update in between). The pore
//    forces reach the walls' normalForce, so the wall stresses are TOTAL
//    (wallStressesAreTotal() is true) and effective = total - u.
//  - The cylinder is a StressServo on the total radial stress with target
//    the confining stress (as for the drained coupling: integral action and
//    contact mass of the heaviest ball).
//  - volumeBalance specimen: each step the cell's volumetric strain
//    increment ln(V_old/V) is handed to the spheres (MeasurementSpheres.hpp);
//    every step the specimen's porosity 1 - V_balls/V (waterStrain pores).
//  - porePressure(): the sphere-volume-weighted mean P of all spheres
//    (MeasurementSpheres::meanPressure(); with equal balls the plain mean).
#pragma once

#include "laboratory/Coupling.hpp"
#include "porePressure/MeasurementSpheres.hpp"

namespace lab
{
class MeasurementSphereCoupling : public PorePressureCoupling
{
public:
    explicit MeasurementSphereCoupling(const porePressure::MeasurementSphereParameters& p = {});

    const char* type() const override { return "measurementSphere"; }

    void startShearing(TriaxialCell& cell, double confiningStress) override;
    std::shared_ptr<dem::WallController> radialController(TriaxialCell& cell, double confiningStress) override;
    double porePressure(const TriaxialCell& cell) const override;
    void addForces(dem::World& world) override;
    bool wallStressesAreTotal() const override { return true; }

    bool active() const { return active_; }
    const porePressure::MeasurementSpheres& spheres() const { return spheres_; }
    porePressure::MeasurementSpheres& spheres() { return spheres_; }

    // The explicit Darcy exchange on the world's current configuration:
    // limit = MeasurementSpheres::stableTimeStep() of spheres built there,
    // subCycles = ceil(exchange step / limit) (what the exchange will do).
    struct ExchangeLimit
    {
        double limit;      // [s], infinite without overlapping spheres
        double timeStep;   // of one exchange: the DEM step x couplingInterval [s]
        int subCycles;
        std::size_t pairs;
    };
    ExchangeLimit exchangeLimit(const dem::World& world) const;

    // The mechanical limit: the water spring of the spheres built on the
    // world's current configuration (MeasurementSpheres::waterSpringFrequency,
    // omega_w; porosity n for waterStrain pores) against the DEM step. The
    // spring acts with the contacts every step, and with couplingInterval N
    // its force is updated from the displacement of N steps and held, i.e.
    // it is integrated with step N dt. With the DEM's factor f =
    // World::maxTimeStepFactor (0.5) and omega_c = 1/World::criticalTimeStep():
    //     dt <= f / sqrt(omega_c^2 + omega_w^2)   and   N dt <= f / omega_w.
    struct WaterSpringLimit
    {
        double omega;            // omega_w [1/s] (0: no spring)
        double stiffness;        // m_min omega_w^2 [N/m], for messages
        double timeStepLimit;    // the largest allowed DEM step [s] (infinite without a spring)
        double maxWaterModulus;  // the largest Ew the current DEM step and N allow [Pa]
        bool exceeded;           // the world's time step is above timeStepLimit
    };
    WaterSpringLimit waterSpringLimit(const dem::World& world, double porosity = 1.0) const;

private:
    porePressure::MeasurementSpheres spheres_;
    bool active_ = false;
    const TriaxialCell* cell_ = nullptr;  // for volumeBalance specimen
    double lastVolume_ = 0.0;
    double solidVolume_ = 0.0;  // of the balls, for the specimen's porosity (waterStrain pores)
};
}
