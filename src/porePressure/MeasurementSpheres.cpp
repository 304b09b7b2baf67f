// MeasurementSpheres: construction, the update of a step or of a coupling
// interval (held forces), the elements of every sphere, the per-sphere state
// kept by particle id. Strain, forces and exchange are in their own files.
#include "porePressure/MeasurementSpheres.hpp"

#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <typeinfo>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    // (member scratch: no allocation per update)
    contactForce_.assign(n, dem::Vec3::Zero());
    contactForce_.swap(particles.force);
    heldWallForce_.resize(walls.size());
    heldWallNormalForce_.resize(walls.size());
    wallForceScratch_.resize(walls.size());
    wallNormalScratch_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        wallForceScratch_[w] = walls[w]->force;
        wallNormalScratch_[w] = walls[w]->normalForce;
        walls[w]->force.setZero();
        walls[w]->normalForce = 0.0;
    }
    applyForces(particles, walls);
    heldForce_.assign(particles.force.begin(), particles.force.end());
    particles.force.swap(contactForce_);
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        heldWallForce_[w] = walls[w]->force;
        heldWallNormalForce_[w] = walls[w]->normalForce;
        walls[w]->force = wallForceScratch_[w];
        walls[w]->normalForce = wallNormalScratch_[w];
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
    V_.resize(particles.size());
    invV_.resize(particles.size());
    totalVolume_ = 0.0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        R_[i] = p_.radiusRatio*particles.radius[i];
        V_[i] = dem::sphereVolume(R_[i]);
        invV_[i] = 1.0/V_[i];
        totalVolume_ += V_[i];
    }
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

void MeasurementSpheres::setCandidates(const dem::Particles& particles)
{
    const std::vector<SpherePairCandidates::Pair>& cand = candidates_.pairs();
    const double cPerR2 = p_.conductivity*pi/(p_.waterDensity*p_.gravity);  // k pi / (rho_w g)
    const double* r = particles.radius.data();
    const double* R = R_.data();
    candidateList_.resize(cand.size());
    for (std::size_t k = 0; k < cand.size(); ++k)
    {
        const std::size_t a = cand[k].first, b = cand[k].second;
        Candidate& q = candidateList_[k];
        q.a = static_cast<std::uint32_t>(a);
        q.b = static_cast<std::uint32_t>(b);
        const double reach = R[a] + R[b];
        const double inA = p_.intersectingBalls ? R[a] + r[b] : R[a];
        const double inB = p_.intersectingBalls ? R[b] + r[a] : R[b];
        const double rab = 0.5*(r[a] + r[b]);
        q.reach2 = reach*reach;
        q.inA2 = inA*inA;
        q.inB2 = inB*inB;
        q.conductance = cPerR2*rab*rab;
    }
    // Room for every candidate: the per-update filter writes without allocating
    pairs_.resize(cand.size());
    elementPairs_.resize(cand.size());
}

void MeasurementSpheres::findElements(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    if (syncIds(particles)) candidates_.invalidate();  // its pairs are by index
    updateCandidates(particles, walls);
    findPairs(particles);
    findCuts(particles, walls);
}

void MeasurementSpheres::updateCandidates(const dem::Particles& particles,
                                          const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    // (after syncIds: a reordering invalidated the candidates)
    const std::size_t n = particles.size();
    if (n > std::numeric_limits<std::uint32_t>::max())
        dem::fail("measurement spheres: more than 2^32 - 1 particles");
    // The radii change only with a rebuild of the candidates (stale when a
    // radius changed): R_, V_ and the per-candidate values are set there
    if (R_.size() != n || candidates_.stale(particles))
    {
        setSphereRadii(particles);
        candidates_.build(particles, R_);
        setCandidates(particles);
        buildCutCandidates(particles, walls);
    }
    else if (!cutCandidatesValid(walls))
        buildCutCandidates(particles, walls);
}

void MeasurementSpheres::findPairs(const dem::Particles& particles)
{
    // The pairs of the candidates now in reach, in the candidates' order; per
    // sphere the sum of its conductances (stableTimeStep) in the same order
    // as a loop over the pairs. L and 1/L of two candidates at a time (one
    // square root and one division for both), in or out of reach, and every
    // pair written to the next slot, kept (m advances) when in reach: no
    // data-dependent branch (a mispredicted branch would expose the latency
    // of the square root and the division).
    const std::size_t n = particles.size();
    conductanceSum_.assign(n, 0.0);
    const dem::Vec3* x = particles.x.data();
    const Candidate* cand = candidateList_.data();
    const std::size_t nc = candidateList_.size();
    Pair* out = pairs_.data();
    ElementPair* elements = elementPairs_.data();
    double* csum = conductanceSum_.data();
    std::size_t m = 0, me = 0;
    // The candidates come sorted by a: the conductance sum of a stays in a
    // register for its run (a pair of the run adds to b > a only)
    std::uint32_t runA = nc > 0 ? cand[0].a : 0;
    double sumA = 0.0;
    const auto keep = [&](const Candidate& q, const dem::Vec3& d, double L2, double invL)
    {
        const std::uint32_t a = q.a, b = q.b;
        const bool in = (L2 < q.reach2) & (L2 > 0.0);  // coincident centres: no direction, no gradient
        const double c = in ? q.conductance*invL : 0.0;
        Pair& o = out[m];
        o.a = a;
        o.b = b;
        o.c = c;
        m += in;
        if (a != runA)  // once per run
        {
            csum[runA] = sumA;
            runA = a;
            sumA = csum[a];
        }
        sumA += c;  // + 0 out of reach: no change
        csum[b] += c;
        ElementPair& e = elements[me];
        e.a = a;
        e.b = b;
        e.bInA = L2 < q.inA2;
        e.aInB = L2 < q.inB2;
        e.inverseDistance = invL;
        e.d = d;
        me += in & (e.bInA | e.aInB);
    };
    std::size_t k = 0;
#if defined(__SSE2__)
    const __m128d one = _mm_set1_pd(1.0);
    for (; k + 1 < nc; k += 2)
    {
        const Candidate& q0 = cand[k];
        const Candidate& q1 = cand[k + 1];
        const dem::Vec3 d0 = x[q0.b] - x[q0.a];
        const dem::Vec3 d1 = x[q1.b] - x[q1.a];
        const double L20 = d0.squaredNorm(), L21 = d1.squaredNorm();
        alignas(16) double invL[2];
        // (an out-of-reach or coincident lane gives a value never used)
        _mm_store_pd(invL, _mm_div_pd(one, _mm_sqrt_pd(_mm_set_pd(L21, L20))));
        keep(q0, d0, L20, invL[0]);
        keep(q1, d1, L21, invL[1]);
    }
#endif
    for (; k < nc; ++k)
    {
        const Candidate& q = cand[k];
        const dem::Vec3 d = x[q.b] - x[q.a];
        const double L2 = d.squaredNorm();
        keep(q, d, L2, 1.0/std::sqrt(L2));
    }
    if (nc > 0) csum[runA] = sumA;
    nPairs_ = m;
    nElementPairs_ = me;
}

void MeasurementSpheres::findCuts(const dem::Particles& particles, const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    // The walls that cut a sphere, in the order (wall, sphere) of a test of
    // every sphere against every wall
    cuts_.clear();
    for (const auto& wa : cutCandidates_)
    {
        const std::size_t w = wa.first, a = wa.second;
        const dem::WallPoint wp = walls[w]->closestPoint(particles.x[a]);
        if (std::abs(wp.distance) < R_[a])
            cuts_.push_back({a, w, wp, particles.x[a] - wp.distance*wp.normal});
    }
}

void MeasurementSpheres::buildCutCandidates(const dem::Particles& particles,
                                            const std::vector<std::unique_ptr<dem::Wall>>& walls)
{
    const std::size_t n = particles.size();
    const double skin = candidates_.skin();
    cutCandidates_.clear();
    cutWalls_.resize(walls.size());
    cutWallPositions_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        const dem::Wall& wall = *walls[w];
        cutWalls_[w] = &wall;
        cutWallPositions_[w] = wall.position();
        const bool bounded = typeid(wall) == typeid(dem::PlaneWall) || typeid(wall) == typeid(dem::CylinderWall);
        for (std::size_t a = 0; a < n; ++a)
        {
            if (!bounded || std::abs(wall.closestPoint(particles.x[a]).distance) < R_[a] + skin)
                cutCandidates_.emplace_back(static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(a));
        }
    }
}

bool MeasurementSpheres::cutCandidatesValid(const std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    if (walls.size() != cutWalls_.size()) return false;
    const double limit = 0.25*candidates_.skin();
    for (std::size_t w = 0; w < walls.size(); ++w)
    {
        if (walls[w].get() != cutWalls_[w]) return false;
        if (!(std::abs(walls[w]->position() - cutWallPositions_[w]) <= limit)) return false;  // also NaN
    }
    return true;
}

void MeasurementSpheres::setUniformPressure(double P)
{
    std::fill(P_.begin(), P_.end(), P);
}

double MeasurementSpheres::sphereVolume(std::size_t i) const
{
    return V_[i];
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
