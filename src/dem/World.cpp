#include "dem/World.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

World::World()
{
    particleContact.normal = NormalType::linear;
}

// ---------------------------------------------------------------- time step

double World::criticalTimeStep() const
{
    if (particles.empty()) return std::numeric_limits<double>::infinity();
    double mMin = particles.minMass();
    double iMin = *std::min_element(particles.inertia.begin(), particles.inertia.end());
    double kn = 0.0, ks = 0.0, kr = 0.0, zeta = 0.0;
    // Normal damping ratio of a contact of effective mass mEff.
    auto dampingRatio = [](const ContactModel& m, double mEff) {
        return dashpot(m.normalDashpot, mEff)/(2.0*std::sqrt(mEff*m.kn));
    };
    auto consider = [&](const ContactModel& m, double mEff) {
        if (m.normal == NormalType::none) return;
        kn = std::max(kn, m.kn);
        zeta = std::max(zeta, dampingRatio(m, mEff));
        if (m.hasTangential()) ks = std::max(ks, m.ks);
        if (m.hasRolling()) kr = std::max(kr, m.kr);
    };
    consider(particleContact, 0.5*mMin);
    for (const auto& w : walls) consider(w->contact(), mMin);

    double dt = std::numeric_limits<double>::infinity();
    if (kn > 0.0) dt = std::min(dt, std::sqrt(mMin/kn));
    // A tangential spring at lever r drives translation and rotation together:
    // 1/m + r^2/I = 3.5/m for a solid sphere.
    if (ks > 0.0) dt = std::min(dt, std::sqrt(mMin/(3.5*ks)));
    if (kr > 0.0) dt = std::min(dt, std::sqrt(iMin/kr));
    // An explicit dashpot shrinks the stable step of a damped oscillator by
    // sqrt(1 + zeta^2) - zeta (0.41 at critical damping).
    return dt*(std::sqrt(1.0 + zeta*zeta) - zeta);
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
    if (!(dt_ > 0.0)) fail("World::step: the time step has not been set");
    Particles& p = particles;

    // 1. neighbours (may reorder particles; history follows the ids)
    neighbours_.update(p, walls);

    // 2. reset accumulators, body force
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        p.force[i] = p.mass[i]*gravity;
        p.torque[i].setZero();
    }
    for (auto& w : walls) w->resetForces();

    // 3. particle-particle contacts, specialised on the active axes
    if (particleContact.normal != NormalType::none)
    {
        const bool t = particleContact.hasTangential(), r = particleContact.hasRolling();
        if (t && r) particleContacts<true, true>();
        else if (t) particleContacts<true, false>();
        else if (r) particleContacts<false, true>();
        else particleContacts<false, false>();
    }

    // 4. particle-wall contacts; walls record the reaction
    allWallContacts();

    // 5. external forces (pore pressure, fluid coupling)
    for (auto& c : contributors_) c->addForces(*this);

    // 6. wall controllers set the walls' rates from the forces they received
    for (auto& w : walls)
        if (w->controller()) w->controller()->update(*w, time_, dt_);

    // 7. leapfrog (eqs 31-34) for particles, first-order motion for walls
    integrate();
    for (auto& w : walls) w->advance(dt_);

    // 8. time
    time_ += dt_;
    ++steps_;
}

template<bool Tangential, bool Rolling>
void World::particleContacts()
{
    Particles& p = particles;
    NeighbourList& nl = neighbours_;
    const ContactModel& m = particleContact;
    const double dt = dt_;
    const std::size_t n = p.size();

    for (std::size_t i = 0; i < n; ++i)
    {
        const Vec3 xi = p.x[i], vi = p.v[i], wi = p.omega[i];
        const double ri = p.radius[i], mi = p.mass[i];
        Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
        for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
        {
            const Index j = nl.partner[k];
            ContactHistory& h = nl.history[k];
            const Vec3 d = p.x[j] - xi;
            const double rj = p.radius[j];
            const double dist2 = d.squaredNorm(), rsum = ri + rj;
            if (dist2 >= rsum*rsum)
            {
                if constexpr (Tangential || Rolling) h = ContactHistory{};
                continue;
            }
            const double dist = std::sqrt(dist2);
            ContactState c;
            c.n = d/dist;
            c.overlap = rsum - dist;
            const double la = ri - 0.5*c.overlap, lb = rj - 0.5*c.overlap;
            const Vec3& wj = p.omega[j];
            c.vRel = (p.v[j] - vi) - (la*wi + lb*wj).cross(c.n);
            c.omegaRel = wi - wj;
            c.spinNormal = 0.5*(wi + wj).dot(c.n);
            c.mEff = mi*p.mass[j]/(mi + p.mass[j]);
            c.rEff = ri*rj/rsum;

            const ContactResult r = evaluateContact<Tangential, Rolling>(m, c, h, dt);
            fi += r.force;
            p.force[j] -= r.force;
            if constexpr (Tangential)
            {
                const Vec3 nxt = c.n.cross(r.tangent);
                ti += la*nxt;
                p.torque[j] += lb*nxt;
            }
            if constexpr (Rolling)
            {
                ti += r.moment;
                p.torque[j] -= r.moment;
            }
        }
        p.force[i] += fi;
        p.torque[i] += ti;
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
    Particles& p = particles;
    Wall& wall = *walls[w];
    const ContactModel& m = wall.contact();
    auto& list = neighbours_.wallContacts;
    for (; k < list.size() && list[k].wall == w; ++k)
    {
        const std::size_t i = list[k].particle;
        ContactHistory& h = list[k].history;
        const WallPoint wp = wall.closestPoint(p.x[i]);
        const double overlap = p.radius[i] - wp.distance;
        if (overlap <= 0.0)
        {
            if constexpr (Tangential || Rolling) h = ContactHistory{};
            continue;
        }
        ContactState c;
        c.n = -wp.normal;
        c.overlap = overlap;
        const double la = p.radius[i] - 0.5*overlap;
        c.vRel = wp.velocity - p.v[i] - la*p.omega[i].cross(c.n);
        c.omegaRel = p.omega[i];
        c.spinNormal = 0.0;  // the wall does not spin: the contact frame is fixed
        c.mEff = p.mass[i];
        c.rEff = p.radius[i];

        const ContactResult r = evaluateContact<Tangential, Rolling>(m, c, h, dt_);
        p.force[i] += r.force;
        wall.force -= r.force;
        wall.normalForce += r.normalForce;
        ++wall.contacts;
        if constexpr (Tangential) p.torque[i] += la*c.n.cross(r.tangent);
        if constexpr (Rolling) p.torque[i] += r.moment;
    }
}

void World::integrate()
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
    if (nl.rowStart.size() != p.size() + 1) return;  // no list yet: no contacts known

    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
        {
            const std::size_t j = nl.partner[k];
            const Vec3 d = p.x[j] - p.x[i];
            const double rsum = p.radius[i] + p.radius[j];
            if (d.squaredNorm() >= rsum*rsum || m.normal == NormalType::none) continue;
            const double dist = d.norm();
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

Energies World::energies() const
{
    Energies e;
    const Particles& p = particles;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        e.translational += 0.5*p.mass[i]*p.v[i].squaredNorm();
        e.rotational += 0.5*p.inertia[i]*p.omega[i].squaredNorm();
        e.gravitational -= p.mass[i]*gravity.dot(p.x[i]);
    }
    const NeighbourList& nl = neighbours_;
    if (nl.rowStart.size() == p.size() + 1)
        for (std::size_t i = 0; i < p.size(); ++i)
            for (Index k = nl.rowStart[i]; k < nl.rowStart[i + 1]; ++k)
            {
                const std::size_t j = nl.partner[k];
                const double overlap = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
                if (overlap > 0.0) e.elastic += elasticEnergy(particleContact, overlap, nl.history[k]);
            }
    for (const auto& wc : nl.wallContacts)
    {
        if (wc.wall >= walls.size()) continue;
        const double overlap = p.radius[wc.particle] - walls[wc.wall]->closestPoint(p.x[wc.particle]).distance;
        if (overlap > 0.0) e.elastic += elasticEnergy(walls[wc.wall]->contact(), overlap, wc.history);
    }
    return e;
}

void World::checkInitialState(double tol) const
{
    const Particles& p = particles;
    NeighbourList probe(0.0);
    Particles copy = p;  // the probe must not reorder the caller's particles
    probe.update(copy, walls, true);
    for (std::size_t i = 0; i < copy.size(); ++i)
        for (Index k = probe.rowStart[i]; k < probe.rowStart[i + 1]; ++k)
        {
            const std::size_t j = probe.partner[k];
            const double overlap = copy.radius[i] + copy.radius[j] - (copy.x[j] - copy.x[i]).norm();
            if (overlap > tol*std::min(copy.radius[i], copy.radius[j]))
                fail("particles ", copy.id[i], " and ", copy.id[j], " overlap by ", overlap,
                     " m, more than ", tol, " of the smaller radius");
        }
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            const double dist = walls[w]->closestPoint(p.x[i]).distance;
            if (dist < 0.0)
                fail("particle ", p.id[i], " at (", p.x[i].transpose(), ") is outside wall ", walls[w]->name());
            if (p.radius[i] - dist > tol*p.radius[i])
                fail("particle ", p.id[i], " overlaps wall ", walls[w]->name(), " by ", p.radius[i] - dist, " m");
        }
}

}
