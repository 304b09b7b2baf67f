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
    if (couplingInterval < 1)
        dem::fail("measurement spheres: couplingInterval must be >= 1 (DEM steps per update), got ", couplingInterval);
}

namespace
{
// The enum value at the position of `name` in `names` (same order as the
// enum's values); dem::Error listing the valid names otherwise.
template<class E>
E parseChoice(const char* entry, const std::string& name, const std::vector<std::string>& names)
{
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return static_cast<E>(i);
    std::string valid;
    for (const auto& n : names) valid += " " + n;
    dem::fail("measurement spheres: unknown ", entry, " '", name, "'; valid:", valid);
    return E{};
}
}

// Name lists in the order of the enums' values (parseChoice relies on it).
const std::vector<std::string>& wallElementNames()
{
    static const std::vector<std::string> names{"wallVelocity", "none"};
    return names;
}

MeasurementSphereParameters::WallElements parseWallElements(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::WallElements>("wallElements", name, wallElementNames());
}

const std::vector<std::string>& strainMeasureNames()
{
    static const std::vector<std::string> names{"velocityFit", "solidFraction"};
    return names;
}

MeasurementSphereParameters::StrainMeasure parseStrainMeasure(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::StrainMeasure>("strainMeasure", name, strainMeasureNames());
}

const std::vector<std::string>& waterStrainNames()
{
    static const std::vector<std::string> names{"sphere", "pores"};
    return names;
}

MeasurementSphereParameters::WaterStrain parseWaterStrain(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::WaterStrain>("waterStrain", name, waterStrainNames());
}

const std::vector<std::string>& poreForceNames()
{
    static const std::vector<std::string> names{"paper", "effectiveStress"};
    return names;
}

MeasurementSphereParameters::PoreForces parsePoreForces(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::PoreForces>("poreForces", name, poreForceNames());
}

const std::vector<std::string>& volumeBalanceNames()
{
    static const std::vector<std::string> names{"none", "specimen"};
    return names;
}

MeasurementSphereParameters::VolumeBalance parseVolumeBalance(const std::string& name)
{
    return parseChoice<MeasurementSphereParameters::VolumeBalance>("volumeBalance", name, volumeBalanceNames());
}

void MeasurementSpheres::setPorosity(double n)
{
    if (!(n > 0.0 && n <= 1.0)) dem::fail("measurement spheres: porosity must be in (0, 1], got ", n);
    porosity_ = n;
}

double MeasurementSpheres::waterStiffness() const
{
    return p_.waterStrain == MeasurementSphereParameters::WaterStrain::pores ? p_.waterModulus/porosity_
                                                                            : p_.waterModulus;
}

double ballVolumeInSphere(double R, double r, double d)
{
    if (d >= R + r) return 0.0;
    if (d <= R - r) return 4.0/3.0*pi*r*r*r;
    // Lens of two spheres (d > R - r >= 0, so d > 0)
    const double s = R + r - d;
    return pi*s*s*(d*d + 2.0*d*r - 3.0*r*r + 2.0*d*R + 6.0*r*R - 3.0*R*R)/(12.0*d);
}

double sphereCapVolume(double R, double h)
{
    if (h >= R) return 0.0;
    h = std::max(h, -R);
    return pi*(R - h)*(R - h)*(2.0*R + h)/3.0;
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
            candidatesValid_ = false;  // its pairs are by index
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
    if (ids_ == particles.id) return false;
    std::unordered_map<dem::ParticleId, std::size_t> old;  // id -> index before
    old.reserve(ids_.size());
    for (std::size_t i = 0; i < ids_.size(); ++i) old.emplace(ids_[i], i);
    ids_ = particles.id;
    std::vector<std::size_t> from(ids_.size(), std::size_t(-1));
    for (std::size_t i = 0; i < ids_.size(); ++i)
    {
        const auto it = old.find(ids_[i]);
        if (it != old.end()) from[i] = it->second;
    }
    // Every per-sphere state by id; `fresh` for a particle that was not there
    auto remap = [&from](auto& values, auto fresh)
    {
        auto before = values;
        values.assign(from.size(), fresh);
        for (std::size_t i = 0; i < from.size(); ++i)
            if (from[i] < before.size()) values[i] = before[from[i]];
    };
    remap(P_, 0.0);     // new particles start at zero excess pressure
    remap(phi_, -1.0);  // and with no solid fraction yet (no strain on their first step)
    // couplingInterval > 1: no reference position (its own velocity), no held force
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (!xUpdate_.empty()) remap(xUpdate_, dem::Vec3(nan, nan, nan));
    if (!heldForce_.empty()) remap(heldForce_, dem::Vec3(dem::Vec3::Zero()));
    // the last update's diagnostics, so that they follow the particles between updates
    if (!dEpsV_.empty()) remap(dEpsV_, 0.0);
    if (!rank_.empty()) remap(rank_, 0);
    if (!elements_.empty()) remap(elements_, 0);
    return true;
}

bool MeasurementSpheres::candidatesStale(const dem::Particles& particles) const
{
    const std::size_t n = particles.size();
    if (!candidatesValid_ || xRef_.size() != n || rRef_.size() != n) return true;
    for (std::size_t i = 0; i < n; ++i)
        if (particles.radius[i] != rRef_[i]) return true;
    // Every pair now closer than R_a + R_b was closer than R_a + R_b + skin at
    // the build as long as no ball moved more than skin/2.
    const double lim2 = 0.25*skin_*skin_;
    for (std::size_t i = 0; i < n; ++i)
    {
        const dem::Vec3 d = particles.x[i] - xRef_[i];
        if (!(d.squaredNorm() <= lim2)) return true;  // also catches NaN
    }
    return false;
}

void MeasurementSpheres::buildCandidates(const dem::Particles& particles)
{
    const std::size_t n = particles.size();
    xRef_.assign(particles.x.begin(), particles.x.end());
    rRef_.assign(particles.radius.begin(), particles.radius.end());
    candidates_.clear();
    candidatesValid_ = true;

    double Rmax = 0.0, rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rmax = std::max(Rmax, R_[i]);
        rmax = std::max(rmax, particles.radius[i]);
    }
    skin_ = 0.25*rmax;
    if (n < 2 || !(Rmax > 0.0)) return;

    // Flat grid over the bounding box, cells >= 2 Rmax + skin wide, so all
    // candidates lie in the 27 cells around a ball; at most ~2n cells.
    dem::Vec3 lo = particles.x[0], hi = particles.x[0];
    for (std::size_t i = 1; i < n; ++i)
    {
        lo = lo.cwiseMin(particles.x[i]);
        hi = hi.cwiseMax(particles.x[i]);
    }
    double h = 2.0*Rmax + skin_;
    const dem::Vec3 ext = hi - lo;
    const double cap = 2.0*static_cast<double>(n) + 8.0;
    const bool finite = ext.allFinite();  // else one cell: all pairs tested
    for (; finite;)
    {
        double cells = 1.0;
        for (int d = 0; d < 3; ++d) cells *= std::floor(ext[d]/h) + 1.0;
        if (cells <= cap) break;
        h *= 1.25;
    }
    std::size_t dim[3];
    for (int d = 0; d < 3; ++d) dim[d] = finite ? static_cast<std::size_t>(std::floor(ext[d]/h)) + 1 : 1;
    const std::size_t nCells = dim[0]*dim[1]*dim[2];
    auto cellCoord = [&](const dem::Vec3& x, int d)
    {
        const double f = std::floor((x[d] - lo[d])/h);
        if (!(f > 0.0)) return std::size_t(0);  // also NaN
        return std::min(static_cast<std::size_t>(std::min(f, 1e15)), dim[d] - 1);
    };

    cellOf_.resize(n);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t c = (cellCoord(particles.x[i], 0)*dim[1] + cellCoord(particles.x[i], 1))*dim[2]
                            + cellCoord(particles.x[i], 2);
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    cellItems_.resize(n);
    {
        std::vector<std::size_t>& cursor = cellStart_;  // advanced then restored
        for (std::size_t i = 0; i < n; ++i) cellItems_[cursor[cellOf_[i]]++] = i;
        for (std::size_t c = nCells; c > 0; --c) cursor[c] = cursor[c - 1];
        cursor[0] = 0;
    }

    for (std::size_t a = 0; a < n; ++a)
    {
        const std::size_t c = cellOf_[a];
        const std::size_t ci = c/(dim[1]*dim[2]), cj = (c/dim[2])%dim[1], ck = c%dim[2];
        for (std::size_t i = (ci > 0 ? ci - 1 : 0); i <= std::min(ci + 1, dim[0] - 1); ++i)
        for (std::size_t j = (cj > 0 ? cj - 1 : 0); j <= std::min(cj + 1, dim[1] - 1); ++j)
        for (std::size_t k = (ck > 0 ? ck - 1 : 0); k <= std::min(ck + 1, dim[2] - 1); ++k)
        {
            const std::size_t cc = (i*dim[1] + j)*dim[2] + k;
            for (std::size_t s = cellStart_[cc]; s < cellStart_[cc + 1]; ++s)
            {
                const std::size_t b = cellItems_[s];
                if (b <= a) continue;
                const double reach = R_[a] + R_[b] + skin_;
                if ((particles.x[b] - particles.x[a]).squaredNorm() < reach*reach)
                    candidates_.emplace_back(a, b);
            }
        }
    }
    std::sort(candidates_.begin(), candidates_.end());  // grid-independent order
}

void MeasurementSpheres::findElements(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    const bool reordered = syncIds(particles);
    const std::size_t n = particles.size();
    setSphereRadii(particles);

    if (reordered || candidatesStale(particles)) buildCandidates(particles);

    pairs_.clear();
    for (const auto& ab : candidates_)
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

void MeasurementSpheres::balanceVolume()
{
    const bool use = hasMeanTarget_ && p_.volumeBalance == MeasurementSphereParameters::VolumeBalance::specimen;
    const double target = meanTarget_;
    hasMeanTarget_ = false;
    meanTarget_ = 0.0;
    if (!use || dEpsV_.empty()) return;
    double vd = 0.0, v = 0.0;
    for (std::size_t a = 0; a < dEpsV_.size(); ++a)
    {
        vd += sphereVolume(a)*dEpsV_[a];
        v += sphereVolume(a);
    }
    const double shift = target - vd/v;
    for (std::size_t a = 0; a < dEpsV_.size(); ++a)
    {
        dEpsV_[a] += shift;
        P_[a] += waterStiffness()*shift;
    }
}

void MeasurementSpheres::solidFractionStrain(const dem::Particles& particles)
{
    const std::size_t n = particles.size();
    std::vector<double>& Vs = rate_;   // scratch: no allocation per step
    std::vector<double>& Vin = dP_;    // free until the exchange
    Vs.resize(n);
    Vin.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        Vs[a] = 4.0/3.0*pi*particles.radius[a]*particles.radius[a]*particles.radius[a];
        Vin[a] = sphereVolume(a);
    }
    for (const Pair& q : pairs_)
    {
        if (q.bInA) Vs[q.a] += ballVolumeInSphere(R_[q.a], particles.radius[q.b], q.distance);
        if (q.aInB) Vs[q.b] += ballVolumeInSphere(R_[q.b], particles.radius[q.a], q.distance);
    }
    for (const Cut& c : cuts_) Vin[c.sphere] -= sphereCapVolume(R_[c.sphere], c.point.distance);
    phi_.resize(n, -1.0);
    for (std::size_t a = 0; a < n; ++a)
    {
        const double phi = Vs[a]/std::max(Vin[a], 1e-3*sphereVolume(a));
        dEpsV_[a] = phi_[a] > 0.0 ? std::log(phi/phi_[a]) : 0.0;
        phi_[a] = phi;
    }
}

void MeasurementSpheres::addStrainPressure(const dem::Particles& particles, double dt)
{
    addStrainPressure(particles, particles.v, dt);
}

void MeasurementSpheres::addStrainPressure(const dem::Particles& particles, const std::vector<dem::Vec3>& velocity,
                                           double dt)
{
    const std::size_t n = particles.size();
    if (p_.strainMeasure == MeasurementSphereParameters::StrainMeasure::solidFraction)
    {
        dEpsV_.resize(n);
        rank_.assign(n, 3);
        elements_.assign(n, 0);
        solidFractionStrain(particles);
        for (std::size_t a = 0; a < n; ++a) P_[a] += waterStiffness()*dEpsV_[a];
        return;
    }
    acc_.assign(n, StrainRateAccumulator());
    for (std::size_t a = 0; a < n; ++a) acc_[a].add(particles.x[a], velocity[a]);
    for (const Pair& q : pairs_)
    {
        if (q.bInA) acc_[q.a].add(particles.x[q.b], velocity[q.b]);
        if (q.aInB) acc_[q.b].add(particles.x[q.a], velocity[q.a]);
    }
    using WE = MeasurementSphereParameters::WallElements;
    if (p_.wallElements == WE::wallVelocity)
        for (const Cut& c : cuts_) acc_[c.sphere].add(c.x, c.point.velocity);

    dEpsV_.resize(n);
    rank_.resize(n);
    elements_.resize(n);
    for (std::size_t a = 0; a < n; ++a)
    {
        const StrainRateFit f = acc_[a].fit(p_.rankTolerance);
        dEpsV_[a] = -f.volumetricRate()*dt;  // compression positive
        rank_[a] = f.rank;
        elements_[a] = f.elements;
        P_[a] += waterStiffness()*dEpsV_[a];
    }
}

void MeasurementSpheres::applyForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    if (p_.poreForces == MeasurementSphereParameters::PoreForces::effectiveStress)
    {
        applyEffectiveStressForces(particles, walls);
        return;
    }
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

double MeasurementSpheres::cutDisc(const Cut& c) const
{
    const double L = c.point.distance;
    return pi*(R_[c.sphere]*R_[c.sphere] - L*L);
}

void MeasurementSpheres::applyEffectiveStressForces(dem::Particles& particles,
                                                    std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    for (const Pair& q : pairs_)
    {
        const dem::Vec3 e = (particles.x[q.b] - particles.x[q.a])/q.distance;  // from a to b
        double net = 0.0;  // eq 6's net force on the pair, along e
        if (q.bInA) net += P_[q.a]*pi*particles.radius[q.b]*particles.radius[q.b];
        if (q.aInB) net -= P_[q.b]*pi*particles.radius[q.a]*particles.radius[q.a];
        const dem::Vec3 half = (0.5*net)*e;
        particles.force[q.a] += half;
        particles.force[q.b] += half;
    }
    if (cuts_.empty()) return;
    // Per wall: the disc area of its cuts and the disc-weighted pressure sum,
    // then its force, area x the mean pressure, shared by the cuts in
    // proportion to their discs along their own normals.
    discSum_.assign(walls.size(), 0.0);
    wallForce_.assign(walls.size(), 0.0);
    for (const Cut& c : cuts_)
    {
        const double disc = cutDisc(c);
        discSum_[c.wall] += disc;
        wallForce_[c.wall] += P_[c.sphere]*disc;
    }
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        if (!(discSum_[w] > 0.0)) continue;
        if (w >= wallAreas_.size() || !(wallAreas_[w] > 0.0))
            dem::fail("measurement spheres: poreForces effectiveStress needs the area of wall '",
                      walls[w]->name(), "' (setWallAreas)");
        wallForce_[w] = wallAreas_[w]*wallForce_[w]/discSum_[w];
        walls[w]->normalForce += wallForce_[w];
    }
    for (const Cut& c : cuts_)
        walls[c.wall]->force -= (wallForce_[c.wall]*cutDisc(c)/discSum_[c.wall])*c.point.normal;
}

double MeasurementSpheres::stableTimeStep() const
{
    if (!p_.drained || pairs_.empty() || !(p_.conductivity > 0.0)) return std::numeric_limits<double>::infinity();
    // Sum of the conductances per sphere, then one scaling per sphere (this
    // runs every step: no division per pair)
    std::vector<double>& rate = rate_;
    rate.assign(P_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        rate[q.a] += q.c;
        rate[q.b] += q.c;
    }
    double maxRate = 0.0;
    for (std::size_t a = 0; a < rate.size(); ++a) maxRate = std::max(maxRate, waterStiffness()*rate[a]/sphereVolume(a));
    return maxRate > 0.0 ? 1.0/maxRate : std::numeric_limits<double>::infinity();
}

double MeasurementSpheres::waterSpringFrequency(const dem::Particles& particles) const
{
    // Per sphere: sum pi r_B^2 L_AB and sum m_B L_AB^2 over the balls it pushes
    std::vector<double> num(R_.size(), 0.0), den(R_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        const double L = q.distance;
        if (q.bInA)
        {
            num[q.a] += pi*particles.radius[q.b]*particles.radius[q.b]*L;
            den[q.a] += particles.mass[q.b]*L*L;
        }
        if (q.aInB)
        {
            num[q.b] += pi*particles.radius[q.a]*particles.radius[q.a]*L;
            den[q.b] += particles.mass[q.a]*L*L;
        }
    }
    double w2 = 0.0;
    for (std::size_t a = 0; a < num.size(); ++a)
        if (den[a] > 0.0) w2 = std::max(w2, 3.0*waterStiffness()*num[a]/den[a]);
    return std::sqrt(w2);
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
        P_[a] += waterStiffness()*dP_[a]/sphereVolume(a);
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
