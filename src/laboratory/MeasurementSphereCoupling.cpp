#include "laboratory/MeasurementSphereCoupling.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lab
{
MeasurementSphereCoupling::MeasurementSphereCoupling(const porePressure::MeasurementSphereParameters& p)
    : spheres_(p)
{
    p.check();
}

void MeasurementSphereCoupling::startShearing(TriaxialCell& cell, double)
{
    // Fresh spheres on the consolidated state, all at P = 0.
    spheres_ = porePressure::MeasurementSpheres(spheres_.parameters());
    spheres_.findElements(cell.world().particles, cell.world().walls);
    spheres_.setUniformPressure(0.0);
    active_ = true;
    cell_ = &cell;
    lastVolume_ = cell.volume();
    solidVolume_ = 0.0;
    for (double r : cell.world().particles.radius) solidVolume_ += dem::sphereVolume(r);
}

std::shared_ptr<dem::WallController> MeasurementSphereCoupling::radialController(TriaxialCell& cell,
                                                                                 double confiningStress)
{
    // cell.radialStress() is the cylinder's normalForce / area, which holds
    // the pore force of the spheres: the servo holds the TOTAL stress.
    return radialStressServo(cell, confiningStress);
}

double MeasurementSphereCoupling::porePressure(const TriaxialCell&) const
{
    return active_ ? spheres_.meanPressure() : 0.0;
}

void MeasurementSphereCoupling::addForces(dem::World& world)
{
    if (!active_) return;
    if (cell_)
    {
        const double V = cell_->volume();
        spheres_.setMeanStrainIncrement(std::log(lastVolume_/V));
        lastVolume_ = V;
        spheres_.setPorosity(std::max(1e-3, 1.0 - solidVolume_/V));
        if (spheres_.parameters().poreForces == porePressure::MeasurementSphereParameters::PoreForces::effectiveStress)
            spheres_.setWallAreas(cell_->wallAreas());
    }
    spheres_.addForces(world);
}

MeasurementSphereCoupling::ExchangeLimit MeasurementSphereCoupling::exchangeLimit(const dem::World& world) const
{
    porePressure::MeasurementSpheres s(spheres_.parameters());
    s.findElements(world.particles, world.walls);
    ExchangeLimit e;
    e.limit = s.stableTimeStep();
    e.timeStep = world.timeStep()*spheres_.parameters().couplingInterval;  // one exchange per update
    e.pairs = s.pairCount();
    const double sub = std::ceil(e.timeStep/e.limit);
    e.subCycles = std::isfinite(sub) ? std::max(1, static_cast<int>(sub)) : 1;
    return e;
}

MeasurementSphereCoupling::WaterSpringLimit MeasurementSphereCoupling::waterSpringLimit(const dem::World& world,
                                                                                       double porosity) const
{
    porePressure::MeasurementSpheres s(spheres_.parameters());
    s.findElements(world.particles, world.walls);
    if (spheres_.parameters().waterStrain == porePressure::MeasurementSphereParameters::WaterStrain::pores)
        s.setPorosity(porosity);
    const double inf = std::numeric_limits<double>::infinity();
    const double f = dem::World::maxTimeStepFactor;
    const double N = spheres_.parameters().couplingInterval;
    const double crit = world.criticalTimeStep();
    const double wc = std::isfinite(crit) && crit > 0.0 ? 1.0/crit : 0.0;
    WaterSpringLimit l;
    l.omega = s.waterSpringFrequency(world.particles);
    l.stiffness = world.particles.empty() ? 0.0 : world.particles.minMass()*l.omega*l.omega;
    l.timeStepLimit = l.omega > 0.0 ? std::min(f/std::sqrt(wc*wc + l.omega*l.omega), f/(N*l.omega)) : inf;
    const double dt = world.timeStep();
    // The largest omega_w this step allows, and Ew ~ omega_w^2
    const double wMax = dt > 0.0 ? std::min(std::sqrt(std::max(0.0, f*f/(dt*dt) - wc*wc)), f/(N*dt)) : inf;
    l.maxWaterModulus = l.omega > 0.0 ? spheres_.parameters().waterModulus*(wMax/l.omega)*(wMax/l.omega) : inf;
    l.exceeded = dt > l.timeStepLimit;
    return l;
}
}
