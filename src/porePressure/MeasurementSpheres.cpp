// MeasurementSpheres: construction, the update of a step or of a coupling
// interval (held forces), the elements of every sphere, the per-sphere state
// kept by particle id. Strain, forces and exchange are in their own files.
#include "porePressure/MeasurementSpheres.hpp"

#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porePressure
{
using dem::pi;

MeasurementSpheres::MeasurementSpheres(const MeasurementSphereParameters& p) : p_(p)
{
    p_.check();
}

void MeasurementSpheres::addForces(dem::World& world)
{
    update(world.particles, world.walls, world.timeStep());
}

void MeasurementSpheres::update(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls, double dt)
{
    if (p_.couplingInterval > 1)
    {
        updateInterval(particles, walls, dt);
        return;
    }
    findElements(particles, walls);
    addStrainPressure(particles, dt);
    balanceVolume();
    applyForces(particles, walls);  // eqs 6-7 use P' = P + dP (before the exchange)
    exchange(dt);
}

void MeasurementSpheres::updateInterval(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls,
                                        double dt)
{
    ++stepsSinceUpdate_;
    if (hasReference_ && stepsSinceUpdate_ < static_cast<std::size_t>(p_.couplingInterval))
    {
        if (syncIds(particles))  // the held forces follow their balls
        {
            candidates_.invalidate();  // its pairs are by index
            setSphereRadii(particles);
        }
        applyHeldForces(particles, walls);
        return;
    }
    findElements(particles, walls);
    const std::size_t n = particles.size();
    const double elapsed = hasReference_ ? static_cast<double>(stepsSinceUpdate_)*dt : 0.0;
    if (elapsed > 0.0)
    {
        // Each ball's mean velocity since the last update (a new ball: its own)
        meanVelocity_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            meanVelocity_[i] = xUpdate_.size() == n && std::isfinite(xUpdate_[i][0])
                ? dem::Vec3((particles.x[i] - xUpdate_[i])/elapsed) : particles.v[i];
        addStrainPressure(particles, meanVelocity_, elapsed);
        balanceVolume();
    }
    else
    {
        // The reference: no strain yet (the specimen's increment restarts here)
        dEpsV_.assign(n, 0.0);
        rank_.assign(n, 0);
        elements_.assign(n, 0);
        meanTarget_ = 0.0;
        hasMeanTarget_ = false;
        if (p_.strainMeasure == MeasurementSphereParameters::StrainMeasure::solidFraction)
        {
            solidFractionStrain(particles);  // records phi_ only
            dEpsV_.assign(n, 0.0);
        }
    }
    xUpdate_.assign(particles.x.begin(), particles.x.end());

    // The pore forces of this update, kept for the steps up to the next one
    std::vector<dem::Vec3> contactForce(n, dem::Vec3::Zero());
    contactForce.swap(particles.force);
    heldWallForce_.resize(walls.size());
    heldWallNormalForce_.resize(walls.size());
    std::vector<dem::Vec3> wallForce(walls.size());
    std::vector<double> wallNormal(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        wallForce[w] = walls[w]->force;
        wallNormal[w] = walls[w]->normalForce;
        walls[w]->force.setZero();
        walls[w]->normalForce = 0.0;
    }
    applyForces(particles, walls);
    heldForce_.assign(particles.force.begin(), particles.force.end());
    particles.force.swap(contactForce);
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        heldWallForce_[w] = walls[w]->force;
        heldWallNormalForce_[w] = walls[w]->normalForce;
        walls[w]->force = wallForce[w];
        walls[w]->normalForce = wallNormal[w];
    }
    applyHeldForces(particles, walls);

    if (elapsed > 0.0) exchange(elapsed);
    stepsSinceUpdate_ = 0;
    hasReference_ = true;
}

void MeasurementSpheres::applyHeldForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    const std::size_t n = std::min(particles.size(), heldForce_.size());
    for (std::size_t i = 0; i < n; ++i) particles.force[i] += heldForce_[i];
    for (std::size_t w = 0; w < std::min(walls.size(), heldWallForce_.size()); ++w)
    {
        walls[w]->force += heldWallForce_[w];
        walls[w]->normalForce += heldWallNormalForce_[w];
    }
}

void MeasurementSpheres::setSphereRadii(const dem::Particles& particles)
{
    R_.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) R_[i] = p_.radiusRatio*particles.radius[i];
}

bool MeasurementSpheres::syncIds(const dem::Particles& particles)
{
    if (!order_.sync(particles.id)) return false;
    // Every per-sphere state by id; `fresh` for a particle that was not there
    order_.remap(P_, 0.0);     // new particles start at zero excess pressure
    order_.remap(phi_, -1.0);  // and with no solid fraction yet (no strain on their first step)
    // couplingInterval > 1: no reference position (its own velocity), no held force
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!xUpdate_.empty()) order_.remap(xUpdate_, dem::Vec3(nan, nan, nan));
    if (!heldForce_.empty()) order_.remap(heldForce_, dem::Vec3(dem::Vec3::Zero()));
    // the last update's diagnostics, so that they follow the particles between updates
    if (!dEpsV_.empty()) order_.remap(dEpsV_, 0.0);
    if (!rank_.empty()) order_.remap(rank_, 0);
    if (!elements_.empty()) order_.remap(elements_, 0);
    return true;
}

void MeasurementSpheres::findElements(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    const bool reordered = syncIds(particles);
    const std::size_t n = particles.size();
    setSphereRadii(particles);

    if (reordered || candidates_.stale(particles)) candidates_.build(particles, R_);

    pairs_.clear();
    for (const auto& ab : candidates_.pairs())
    {
        const std::size_t a = ab.first, b = ab.second;
        // Most candidates are out of reach: reject them on the squared distance
        // (with a margin, so that the exact test below decides every pair in)
        const double L2 = (particles.x[b] - particles.x[a]).squaredNorm();
        const double reach = R_[a] + R_[b];
        if (!(L2 < 1.000001*reach*reach)) continue;
        const double L = std::sqrt(L2);
        if (!(L < reach) || !(L > 0.0)) continue;  // coincident centres: no direction, no gradient
        const double rab = 0.5*(particles.radius[a] + particles.radius[b]);
        const double c = p_.conductivity*pi*rab*rab/(p_.waterDensity*p_.gravity*L);
        const double reachA = p_.intersectingBalls ? R_[a] + particles.radius[b] : R_[a];
        const double reachB = p_.intersectingBalls ? R_[b] + particles.radius[a] : R_[b];
        pairs_.push_back({a, b, L, L < reachA, L < reachB, c});
    }

    cuts_.clear();
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        for (std::size_t a = 0; a < n; ++a)
        {
            const dem::WallPoint wp = walls[w]->closestPoint(particles.x[a]);
            if (std::abs(wp.distance) < R_[a])
                cuts_.push_back({a, w, wp, particles.x[a] - wp.distance*wp.normal});
        }
    }
}

void MeasurementSpheres::setUniformPressure(double P)
{
    std::fill(P_.begin(), P_.end(), P);
}

double MeasurementSpheres::sphereVolume(std::size_t i) const
{
    return dem::sphereVolume(R_[i]);
}

double MeasurementSpheres::meanPressure() const
{
    double vp = 0.0, v = 0.0;
    for (std::size_t i = 0; i < P_.size(); ++i)
    {
        vp += sphereVolume(i)*P_[i];
        v += sphereVolume(i);
    }
    return v > 0.0 ? vp/v : 0.0;
}

double MeasurementSpheres::storedWaterVolume() const
{
    double s = 0.0;
    for (std::size_t i = 0; i < P_.size(); ++i) s += sphereVolume(i)*P_[i];
    return s/p_.waterModulus;
}
}
