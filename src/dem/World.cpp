#include "dem/World.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

namespace
{
// Cold path of the contact loops: two centres at the same point.
[[noreturn]] void failCoincident(const Particles& p, std::size_t i, std::size_t j, double t)
{
    fail("particles ", p.id[i], " and ", p.id[j], " are at the same position (", p.x[i].transpose(),
         ") at t = ", t, " s: their contact has no normal");
}
}

World::World()
{
    particleContact.normal = NormalType::linear;
}

// ---------------------------------------------------------------- time step

double World::dampingRatio(const ContactModel& m, double mEff)
{
    return dashpot(m.normalDashpot, mEff)/(2.0*std::sqrt(mEff*m.kn));
}

double World::particleDampingRatio() const
{
    const ContactModel& m = particleContact;
    const double mMin = globalMinimum(particles.empty() ? std::numeric_limits<double>::infinity() : particles.minMass());
    if (!std::isfinite(mMin) || m.normal == NormalType::none || !(m.kn > 0.0)) return 0.0;
    return dampingRatio(m, 0.5*mMin);
}

double World::globalMinimum(double x) const
{
    return communicator_ ? communicator_->min(x) : x;
}

std::size_t World::globalParticleCount() const
{
    return static_cast<std::size_t>(sumOverRanks(static_cast<double>(particles.size())) + 0.5);
}

double World::criticalTimeStep() const
{
    // (over all ranks: every rank takes the same step)
    const double inf = std::numeric_limits<double>::infinity();
    const double mMin = globalMinimum(particles.empty() ? inf : particles.minMass());
    const double iMin = globalMinimum(particles.empty() ? inf :
        *std::min_element(particles.inertia.begin(), particles.inertia.begin() + particles.size()));
    if (!std::isfinite(mMin)) return inf;
    double kn = 0.0, ks = 0.0, kr = 0.0, zeta = 0.0;
    double rollingDashpotStep = std::numeric_limits<double>::infinity();
    auto consider = [&](const ContactModel& m, double mEff, double iEff) {
        if (m.normal == NormalType::none) return;
        kn = std::max(kn, m.kn);
        zeta = std::max(zeta, dampingRatio(m, mEff));
        if (m.hasTangential()) ks = std::max(ks, m.ks);
        if (m.hasRolling())
        {
            kr = std::max(kr, m.kr);
            // The rolling dashpot etaR damps the rotation like the normal one
            // the translation: its ratio etaR/(2 sqrt(I kr)) counts too (a
            // rolling dashpot not scaled with the balls made small balls blow up).
            if (m.kr > 0.0) zeta = std::max(zeta, m.etaR/(2.0*std::sqrt(iEff*m.kr)));
            else if (m.etaR > 0.0) rollingDashpotStep = std::min(rollingDashpotStep, iEff/m.etaR);
        }
    };
    consider(particleContact, 0.5*mMin, 0.5*iMin);
    for (const auto& w : walls) consider(w->contact(), mMin, iMin);

    double dt = std::numeric_limits<double>::infinity();
    if (kn > 0.0) dt = std::min(dt, std::sqrt(mMin/kn));
    // A tangential spring at lever r drives translation and rotation together:
    // 1/m + r^2/I = 3.5/m for a solid sphere.
    if (ks > 0.0) dt = std::min(dt, std::sqrt(mMin/(3.5*ks)));
    if (kr > 0.0) dt = std::min(dt, std::sqrt(iMin/kr));
    // An explicit dashpot shrinks the stable step of a damped oscillator by
    // sqrt(1 + zeta^2) - zeta (0.41 at critical damping).
    return std::min(dt*(std::sqrt(1.0 + zeta*zeta) - zeta), rollingDashpotStep);
}

void World::setTimeStep(double dt, bool force)
{
    if (!(dt > 0.0) || !std::isfinite(dt)) fail("time step must be positive and finite, got ", dt);
    const double crit = criticalTimeStep();
    if (!force && dt > maxTimeStepFactor*crit)
        fail("time step ", dt, " s exceeds the stability limit ", maxTimeStepFactor, " x sqrt(m_min/k_max) = ",
             maxTimeStepFactor*crit, " s (sqrt(m_min/k_max) = ", crit,
             " s); reduce deltaT or force it explicitly");
    dt_ = dt;
}

// ---------------------------------------------------------------- the step

void World::step()
{
    updateNeighbours();
    resetForces();
    contactForces();
    externalForces();
    controlWalls();
    integrate();
    advanceTime();
}

void World::step(Communicator& c)
{
    migrateAndUpdateNeighbours(c);
    stepAfterNeighbours(c);
}

void World::migrateAndUpdateNeighbours(Communicator& c)
{
    c.migrate(*this);
    updateNeighbours();
}

void World::stepAfterNeighbours(Communicator& c)
{
    c.exchangeGhostPositions(*this);
    resetForces();
    contactForces();
    externalForces();
    c.returnGhostForces(*this);
    c.sumWallForces(*this);
    controlWalls();
    integrate();
    advanceTime();
}

void World::updateNeighbours()
{
    if (!(dt_ > 0.0)) fail("World::step: the time step has not been set");
    neighbours_.update(particles, walls);
}

void World::resetForces()
{
    Particles& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.force[i] = p.mass[i]*gravity;
        p.torque[i].setZero();
    }
    // ghosts collect only the contact forces that go back to their owners
    for (std::size_t i = p.size(); i < p.sizeWithGhosts(); ++i)
    {
        p.force[i].setZero();
        p.torque[i].setZero();
    }
    for (auto& w : walls) w->resetForces();
}

void World::contactForces()
{
    // particle-particle contacts, specialised on the active axes
    if (particleContact.normal != NormalType::none)
    {
        const bool t = particleContact.hasTangential(), r = particleContact.hasRolling();
        if (t && r) particleContacts<true, true>();
        else if (t) particleContacts<true, false>();
        else if (r) particleContacts<false, true>();
        else particleContacts<false, false>();
    }
    // particle-wall contacts; walls record the reaction
    allWallContacts();
}

void World::externalForces()
{
    for (auto& c : contributors_) c->addForces(*this);
}

void World::controlWalls()
{
    for (auto& w : walls)
        if (w->controller()) w->controller()->update(*w, time_, dt_);
}

void World::integrate()
{
    integrateParticles();
    for (auto& w : walls) w->advance(dt_);
}

void World::advanceTime()
{
    time_ += dt_;
    ++steps_;
}

template<bool Tangential, bool Rolling>
void World::particleContacts()
{
    using lanes::Lanes2;
    using lanes::Vec3x2;
    Particles& p = particles;
    NeighbourList& nl = neighbours_;
    // A local copy, so that the compiler may keep the law's constants out of
    // the loop (a store to a particle array could alias the member).
    const ContactModel m = particleContact;
    const double dt = dt_;
    const std::size_t n = p.size();

    // Blocks of rows in two passes. Pass 1 sorts the block's candidate pairs
    // into touching and apart without branching on it: in a dense bed about a
    // third of the list is apart, in no pattern a branch predictor could learn.
    // Pass 2 evaluates the touching pairs two at a time (Lanes.hpp).
    constexpr std::size_t blockRows = 64;
    for (std::size_t b0 = 0; b0 < n; b0 += blockRows)
    {
        const std::size_t b1 = std::min(n, b0 + blockRows);
        const std::size_t candidates = nl.rowStart[b1] - nl.rowStart[b0];
        if (touching_.size() < candidates) touching_.resize(candidates);
        if (apart_.size() < candidates) apart_.resize(candidates);
        std::size_t nTouching = 0, nApart = 0;
        for (std::size_t i = b0; i < b1; ++i)
        {
            const Vec3 xi = p.x[i];
            const double ri = p.radius[i];
            for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            {
                const Index j = nl.partner[k];
                const double rsum = ri + p.radius[j];
                const bool touching = (p.x[j] - xi).squaredNorm() < rsum*rsum;
                touching_[nTouching] = {static_cast<Index>(i), k};
                apart_[nApart] = k;
                nTouching += touching;
                nApart += !touching;
            }
        }

        // Pairs apart forget their history.
        if constexpr (Tangential || Rolling)
            for (std::size_t a = 0; a < nApart; ++a) nl.history[apart_[a]] = ContactHistory{};

        for (std::size_t t = 0; t < nTouching; t += 2)
        {
            // lanes 0 and 1: pairs t and t + 1 (t again if t is the last one)
            const bool second = t + 1 < nTouching;
            const TouchingPair& A = touching_[t];
            const TouchingPair& B = touching_[second ? t + 1 : t];
            const Index iA = A.i, iB = B.i, jA = nl.partner[A.k], jB = nl.partner[B.k];
            const Vec3x2 d = Vec3x2(p.x[jA], p.x[jB]) - Vec3x2(p.x[iA], p.x[iB]);
            const Vec3x2 wi(p.omega[iA], p.omega[iB]), wj(p.omega[jA], p.omega[jB]);
            const Lanes2 ri(p.radius[iA], p.radius[iB]), rj(p.radius[jA], p.radius[jB]);
            const Lanes2 mi(p.mass[iA], p.mass[iB]), mj(p.mass[jA], p.mass[jB]);
            const Lanes2 dist2 = lanes::dot(d, d), rsum = ri + rj;
            const Lanes2 dist = lanes::sqrt(dist2);
            BasicContactState<Lanes2, Vec3x2> c;
            // 1/dist as dist*(1/dist2): the division runs beside the square
            // root instead of after it, shortening the chain of the contact.
            c.n = (dist*(1.0/dist2))*d;
            c.overlap = rsum - dist;
            const Lanes2 la = ri - 0.5*c.overlap, lb = rj - 0.5*c.overlap;
            c.vRel = (Vec3x2(p.v[jA], p.v[jB]) - Vec3x2(p.v[iA], p.v[iB])) - lanes::cross(la*wi + lb*wj, c.n);
            c.omegaRel = wi - wj;
            c.spinNormal = 0.5*lanes::dot(wi + wj, c.n);
            c.mEff = mi*mj/(mi + mj);
            c.rEff = ri*rj/rsum;

            ContactHistory& hA = nl.history[A.k];
            ContactHistory& hB = nl.history[B.k];
            ContactHistory2 h;
            if constexpr (Tangential) h.shear = Vec3x2(hA.shear, hB.shear);
            if constexpr (Rolling) h.rolling = Vec3x2(hA.rolling, hB.rolling);

            const BasicContactResult<Lanes2, Vec3x2> r = evaluateContact<Tangential, Rolling>(m, c, h, dt);
            Vec3x2 torqueI, torqueJ;
            if constexpr (Tangential)
            {
                const Vec3x2 nxt = lanes::cross(c.n, r.tangent);
                torqueI = la*nxt;
                torqueJ = lb*nxt;
            }

            // Scatter lane by lane: the two pairs may share a particle.
            for (int l = 0; l < (second ? 2 : 1); ++l)
            {
                const Index i = l ? iB : iA, j = l ? jB : jA;
                ContactHistory& hl = l ? hB : hA;
                const Vec3 f = r.force.lane(l);
                p.force[i] += f;
                p.force[j] -= f;
                if constexpr (Tangential)
                {
                    hl.shear = h.shear.lane(l);
                    p.torque[i] += torqueI.lane(l);
                    p.torque[j] += torqueJ.lane(l);
                }
                if constexpr (Rolling)
                {
                    hl.rolling = h.rolling.lane(l);
                    const Vec3 mr = r.moment.lane(l);
                    p.torque[i] += mr;
                    p.torque[j] -= mr;
                }
            }
        }
    }
}

void World::allWallContacts()
{
    std::size_t k = 0;
    auto& list = neighbours_.wallContacts;
    while (k < list.size())
    {
        const std::size_t w = list[k].wall;
        const ContactModel& m = walls[w]->contact();
        if (m.normal == NormalType::none)
        {
            while (k < list.size() && list[k].wall == w) ++k;
            continue;
        }
        const bool t = m.hasTangential(), r = m.hasRolling();
        if (t && r) wallContacts<true, true>(w, k);
        else if (t) wallContacts<true, false>(w, k);
        else if (r) wallContacts<false, true>(w, k);
        else wallContacts<false, false>(w, k);
    }
}

template<bool Tangential, bool Rolling>
void World::wallContacts(std::size_t w, std::size_t& k)
{
    using lanes::Lanes2;
    using lanes::Vec3x2;
    Particles& p = particles;
    Wall& wall = *walls[w];
    const ContactModel m = wall.contact();  // a local copy, as in particleContacts()
    auto& list = neighbours_.wallContacts;

    // As particleContacts(): the touching candidates of this wall are listed
    // without branching, then evaluated two at a time.
    const std::size_t begin = k;
    while (k < list.size() && list[k].wall == w) ++k;
    if (wallTouching_.size() < k - begin) wallTouching_.resize(k - begin);
    if (apart_.size() < k - begin) apart_.resize(k - begin);
    std::size_t nTouching = 0, nApart = 0;
    for (std::size_t q = begin; q < k; ++q)
    {
        const std::size_t i = list[q].particle;
        const WallPoint wp = wall.closestPoint(p.x[i]);
        const double overlap = p.radius[i] - wp.distance;
        const bool touching = overlap > 0.0;
        wallTouching_[nTouching] = {static_cast<Index>(q), overlap, wp.normal, wp.velocity};
        apart_[nApart] = static_cast<Index>(q);
        nTouching += touching;
        nApart += !touching;
    }

    if constexpr (Tangential || Rolling)
        for (std::size_t a = 0; a < nApart; ++a) list[apart_[a]].history = ContactHistory{};

    for (std::size_t t = 0; t < nTouching; t += 2)
    {
        const bool second = t + 1 < nTouching;
        const WallTouch& A = wallTouching_[t];
        const WallTouch& B = wallTouching_[second ? t + 1 : t];
        const Index iA = list[A.entry].particle, iB = list[B.entry].particle;
        BasicContactState<Lanes2, Vec3x2> c;
        c.n = Vec3x2(-A.normal, -B.normal);
        c.overlap = Lanes2(A.overlap, B.overlap);
        const Lanes2 ri(p.radius[iA], p.radius[iB]);
        const Lanes2 la = ri - 0.5*c.overlap;
        const Vec3x2 wi(p.omega[iA], p.omega[iB]);
        c.vRel = Vec3x2(A.velocity, B.velocity) - Vec3x2(p.v[iA], p.v[iB]) - la*lanes::cross(wi, c.n);
        c.omegaRel = wi;
        c.spinNormal = 0.0;  // the wall does not spin: the contact frame is fixed
        c.mEff = Lanes2(p.mass[iA], p.mass[iB]);
        c.rEff = ri;

        ContactHistory& hA = list[A.entry].history;
        ContactHistory& hB = list[B.entry].history;
        ContactHistory2 h;
        if constexpr (Tangential) h.shear = Vec3x2(hA.shear, hB.shear);
        if constexpr (Rolling) h.rolling = Vec3x2(hA.rolling, hB.rolling);

        const BasicContactResult<Lanes2, Vec3x2> r = evaluateContact<Tangential, Rolling>(m, c, h, dt_);
        Vec3x2 torque;
        if constexpr (Tangential) torque = la*lanes::cross(c.n, r.tangent);

        for (int l = 0; l < (second ? 2 : 1); ++l)
        {
            const Index i = l ? iB : iA;
            ContactHistory& hl = l ? hB : hA;
            const Vec3 f = r.force.lane(l);
            p.force[i] += f;
            wall.force -= f;
            wall.normalForce += r.normalForce[l];
            ++wall.contacts;
            if constexpr (Tangential)
            {
                hl.shear = h.shear.lane(l);
                p.torque[i] += torque.lane(l);
            }
            if constexpr (Rolling)
            {
                hl.rolling = h.rolling.lane(l);
                p.torque[i] += r.moment.lane(l);
            }
        }
    }
}

void World::integrateParticles()
{
    Particles& p = particles;
    const double dt = dt_;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.v[i] += (dt*p.invMass[i])*p.force[i];
        p.x[i] += dt*p.v[i];
        p.omega[i] += (dt*p.invInertia[i])*p.torque[i];
    }
}

// ---------------------------------------------------------------- measurements

namespace
{
// The force of the current state (dt = 0: no new increment), with the same
// active axes as the step, so a disabled axis contributes nothing here either.
ContactResult currentContactForce(const ContactModel& m, const ContactState& c, ContactHistory h)
{
    const bool t = m.hasTangential(), r = m.hasRolling();
    if (t && r) return evaluateContact<true, true>(m, c, h, 0.0);
    if (t) return evaluateContact<true, false>(m, c, h, 0.0);
    if (r) return evaluateContact<false, true>(m, c, h, 0.0);
    return evaluateContact<false, false>(m, c, h, 0.0);
}
}

void World::forEachContact(const std::function<void(const ContactRecord&)>& visit) const
{
    const Particles& p = particles;
    const NeighbourList& nl = neighbours_;
    const ContactModel& m = particleContact;
    if (nl.rowStart.size() != p.sizeWithGhosts() + 1) return;  // no list yet: no contacts known

    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
        {
            const std::size_t j = nl.partner[k];
            const Vec3 d = p.x[j] - p.x[i];
            const double rsum = p.radius[i] + p.radius[j];
            if (d.squaredNorm() >= rsum*rsum || m.normal == NormalType::none) continue;
            const double dist = d.norm();
            if (dist == 0.0) failCoincident(p, i, j, time_);
            ContactState c;
            c.n = d/dist;
            c.overlap = rsum - dist;
            const double la = p.radius[i] - 0.5*c.overlap, lb = p.radius[j] - 0.5*c.overlap;
            c.vRel = (p.v[j] - p.v[i]) - (la*p.omega[i] + lb*p.omega[j]).cross(c.n);
            c.omegaRel = p.omega[i] - p.omega[j];
            c.spinNormal = 0.0;
            c.mEff = p.mass[i]*p.mass[j]/(p.mass[i] + p.mass[j]);
            c.rEff = p.radius[i]*p.radius[j]/rsum;
            const ContactResult r = currentContactForce(m, c, nl.history[k]);
            visit({i, j, false, p.x[i] + la*c.n, c.n, r.force, c.overlap});
        }

    for (const auto& wc : nl.wallContacts)
    {
        if (wc.wall >= walls.size()) continue;
        const Wall& wall = *walls[wc.wall];
        const std::size_t i = wc.particle;
        const WallPoint wp = wall.closestPoint(p.x[i]);
        const double overlap = p.radius[i] - wp.distance;
        if (overlap <= 0.0 || wall.contact().normal == NormalType::none) continue;
        ContactState c;
        c.n = -wp.normal;
        c.overlap = overlap;
        const double la = p.radius[i] - 0.5*overlap;
        c.vRel = wp.velocity - p.v[i] - la*p.omega[i].cross(c.n);
        c.omegaRel = p.omega[i];
        c.spinNormal = 0.0;
        c.mEff = p.mass[i];
        c.rEff = p.radius[i];
        const ContactResult r = currentContactForce(wall.contact(), c, wc.history);
        visit({i, wc.wall, true, p.x[i] + la*c.n, c.n, r.force, overlap});
    }
}


}
