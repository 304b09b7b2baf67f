#include "porePressure/MeasurementSpheres.hpp"

#include "porePressure/StrainRateFit.hpp"

#include "dem/Error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace porePressure
{
namespace
{
constexpr double pi = 3.14159265358979323846;

// Key of a cell of the search grid (21 bits per axis, offset to stay positive).
long long cellKey(long long i, long long j, long long k)
{
    constexpr long long off = 1 << 20;
    return ((i + off) << 42) | ((j + off) << 21) | (k + off);
}
}

void MeasurementSphereParameters::check() const
{
    if (!(radiusRatio > 0.0)) dem::fail("measurement spheres: radiusRatio must be > 0, got ", radiusRatio);
    if (!(waterModulus > 0.0)) dem::fail("measurement spheres: Ew must be > 0, got ", waterModulus);
    if (!(conductivity >= 0.0)) dem::fail("measurement spheres: k must be >= 0, got ", conductivity);
    if (!(waterDensity > 0.0) || !(gravity > 0.0))
        dem::fail("measurement spheres: rho_w and g must be > 0, got ", waterDensity, " and ", gravity);
    if (!(rankTolerance > 0.0 && rankTolerance < 1.0))
        dem::fail("measurement spheres: rankTolerance must be in (0, 1), got ", rankTolerance);
}

double diffusionStabilityLimit(double waterDensity, double gravity, double spacing,
                               double conductivity, double waterModulus)
{
    return waterDensity*gravity*spacing*spacing/(6.0*conductivity*waterModulus);
}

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
    findElements(particles, walls);
    addStrainPressure(particles, dt);
    applyForces(particles, walls);  // eqs 6-7 use P' = P + dP (before the exchange)
    exchange(dt);
}

void MeasurementSpheres::syncIds(const dem::Particles& particles)
{
    if (ids_ == particles.id) return;
    std::unordered_map<dem::ParticleId, double> old;
    old.reserve(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i) old.emplace(ids_[i], P_[i]);
    ids_ = particles.id;
    P_.assign(ids_.size(), 0.0);  // new particles start at zero excess pressure
    for (std::size_t i = 0; i < ids_.size(); ++i)
    {
        const auto it = old.find(ids_[i]);
        if (it != old.end()) P_[i] = it->second;
    }
}

void MeasurementSpheres::findElements(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    syncIds(particles);
    const std::size_t n = particles.size();
    R_.resize(n);
    double Rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        R_[i] = p_.radiusRatio*particles.radius[i];
        Rmax = std::max(Rmax, R_[i]);
    }

    // Overlapping spheres are closer than 2 Rmax: a hashed grid of that cell
    // size finds all of them in the 27 surrounding cells.
    pairs_.clear();
    if (n > 1 && Rmax > 0.0)
    {
        const double h = 2.0*Rmax;
        std::unordered_map<long long, std::vector<std::size_t>> cells;
        std::vector<std::array<long long, 3>> cellOf(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            for (int d = 0; d < 3; ++d) cellOf[i][d] = static_cast<long long>(std::floor(particles.x[i][d]/h));
            cells[cellKey(cellOf[i][0], cellOf[i][1], cellOf[i][2])].push_back(i);
        }
        for (std::size_t a = 0; a < n; ++a)
        {
            for (long long di = -1; di <= 1; ++di)
            for (long long dj = -1; dj <= 1; ++dj)
            for (long long dk = -1; dk <= 1; ++dk)
            {
                const auto it = cells.find(cellKey(cellOf[a][0] + di, cellOf[a][1] + dj, cellOf[a][2] + dk));
                if (it == cells.end()) continue;
                for (const std::size_t b : it->second)
                {
                    if (b <= a) continue;
                    const double L = (particles.x[b] - particles.x[a]).norm();
                    if (!(L < R_[a] + R_[b]) || !(L > 0.0)) continue;  // coincident centres: no direction, no gradient
                    const double rab = 0.5*(particles.radius[a] + particles.radius[b]);
                    const double c = p_.conductivity*pi*rab*rab/(p_.waterDensity*p_.gravity*L);
                    const double reachA = p_.intersectingBalls ? R_[a] + particles.radius[b] : R_[a];
                    const double reachB = p_.intersectingBalls ? R_[b] + particles.radius[a] : R_[b];
                    pairs_.push_back({a, b, L, L < reachA, L < reachB, c});
                }
            }
        }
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

void MeasurementSpheres::addStrainPressure(const dem::Particles& particles, double dt)
{
    const std::size_t n = particles.size();
    std::vector<StrainRateAccumulator> acc(n);
    for (std::size_t a = 0; a < n; ++a) acc[a].add(particles.x[a], particles.v[a]);
    for (const Pair& q : pairs_)
    {
        if (q.bInA) acc[q.a].add(particles.x[q.b], particles.v[q.b]);
        if (q.aInB) acc[q.b].add(particles.x[q.a], particles.v[q.a]);
    }
    if (p_.wallsInFit)
        for (const Cut& c : cuts_) acc[c.sphere].add(c.x, c.point.velocity);

    dEpsV_.assign(n, 0.0);
    rank_.assign(n, 0);
    elements_.assign(n, 0);
    for (std::size_t a = 0; a < n; ++a)
    {
        const StrainRateFit f = acc[a].fit(p_.rankTolerance);
        dEpsV_[a] = -f.volumetricRate()*dt;  // compression positive
        rank_[a] = f.rank;
        elements_[a] = f.elements;
        P_[a] += p_.waterModulus*dEpsV_[a];
    }
}

void MeasurementSpheres::applyForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    for (const Pair& q : pairs_)
    {
        const dem::Vec3 e = (particles.x[q.b] - particles.x[q.a])/q.distance;  // from a to b
        if (q.bInA) particles.force[q.b] += (P_[q.a]*pi*particles.radius[q.b]*particles.radius[q.b])*e;
        if (q.aInB) particles.force[q.a] -= (P_[q.b]*pi*particles.radius[q.a]*particles.radius[q.a])*e;
    }
    for (const Cut& c : cuts_)
    {
        const double L = c.point.distance;
        const double F = P_[c.sphere]*pi*(R_[c.sphere]*R_[c.sphere] - L*L);
        dem::Wall& w = *walls[c.wall];
        w.force -= F*c.point.normal;  // the normal points into the specimen
        w.normalForce += F;
    }
}

double MeasurementSpheres::stableTimeStep() const
{
    if (!p_.drained || pairs_.empty() || !(p_.conductivity > 0.0)) return std::numeric_limits<double>::infinity();
    std::vector<double> rate(P_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        rate[q.a] += p_.waterModulus*q.c/sphereVolume(q.a);
        rate[q.b] += p_.waterModulus*q.c/sphereVolume(q.b);
    }
    const double maxRate = *std::max_element(rate.begin(), rate.end());
    return maxRate > 0.0 ? 1.0/maxRate : std::numeric_limits<double>::infinity();
}

void MeasurementSpheres::exchange(double dt)
{
    netInflow_ = 0.0;
    if (!p_.drained || pairs_.empty() || !(dt > 0.0)) return;
    const double limit = stableTimeStep();
    const double sub = std::ceil(dt/limit);
    const int steps = std::isfinite(sub) ? std::max(1, static_cast<int>(sub)) : 1;
    for (int s = 0; s < steps; ++s) exchangeStep(dt/steps);
}

void MeasurementSpheres::exchangeStep(double dt)
{
    // dP_ holds the volume that flows into each sphere (Jacobi: all dQ from
    // the same pressures), then turns into pressure through Ew / V (eq 9).
    dP_.assign(P_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        const double dQ = q.c*(P_[q.b] - P_[q.a])*dt;  // from b into a (eq 8)
        dP_[q.a] += dQ;
        dP_[q.b] -= dQ;
    }
    for (std::size_t a = 0; a < P_.size(); ++a)
    {
        netInflow_ += dP_[a];
        P_[a] += p_.waterModulus*dP_[a]/sphereVolume(a);
    }
}

void MeasurementSpheres::setUniformPressure(double P)
{
    std::fill(P_.begin(), P_.end(), P);
}

double MeasurementSpheres::sphereVolume(std::size_t i) const
{
    return 4.0/3.0*pi*R_[i]*R_[i]*R_[i];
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
