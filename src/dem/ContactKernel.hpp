// One contact, evaluated: the force and moment that body b exerts on body a.
// Used by the particle-particle and particle-wall loops, templated on the active
// axes so the hot loop has no branches for unused parts of the law.
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/ContactModel.hpp"

#include <cmath>

namespace dem
{

// Geometry and kinematics of one contact, from a's point of view.
struct ContactState
{
    Vec3 n;             // unit normal from a towards b
    double overlap;     // > 0 in contact (eq 14)
    Vec3 vRel;          // velocity of b's contact point relative to a's (eq 18)
    Vec3 omegaRel;      // omega_a - omega_b (rolling axis)
    double spinNormal;  // mean spin about n, 1/2 (omega_a + omega_b).n (eq 24); 0 at walls
    double mEff;        // effective mass
    double rEff;        // effective radius (rolling limit)
};

struct ContactResult
{
    Vec3 force;    // on a; b receives -force
    Vec3 tangent;  // tangential part of force (for the lever-arm torques)
    Vec3 moment;   // rolling moment on a; b receives -moment
    double normalForce;  // |Fn| >= 0
};

inline double dashpot(const DashpotCoefficient& c, double mEff)
{
    double eta = c.constant + c.perMass*mEff;
    if (c.perSqrtMass != 0.0) eta += c.perSqrtMass*std::sqrt(mEff);
    return eta;
}

// Turn a stored vector into the current tangent plane keeping its magnitude,
// after rotating it about n by the mean spin (eq 23). For a rigidly rotating
// stuck pair this keeps |shear| exactly.
inline void rotateIntoTangentPlane(Vec3& s, const Vec3& n, double spin, double dt)
{
    const double s2 = s.squaredNorm();
    if (s2 == 0.0) return;
    if (spin != 0.0) s += (spin*dt)*n.cross(s);
    s -= n.dot(s)*n;
    const double t2 = s.squaredNorm();
    if (t2 > 0.0) s *= std::sqrt(s2/t2);
}

template<bool Tangential, bool Rolling>
inline ContactResult evaluateContact(const ContactModel& m, const ContactState& c,
                                     ContactHistory& h, double dt)
{
    ContactResult r;
    const Vec3& n = c.n;

    // Normal: spring on the overlap, dashpot on its rate, no tension (eqs 15-16).
    const double vn = n.dot(c.vRel);  // > 0 when separating
    double fn = m.kn*c.overlap - dashpot(m.normalDashpot, c.mEff)*vn;
    if (fn < 0.0) fn = 0.0;
    r.normalForce = fn;
    r.force = -fn*n;
    r.tangent.setZero();
    r.moment.setZero();

    if constexpr (Tangential)
    {
        const Vec3 vt = c.vRel - vn*n;
        rotateIntoTangentPlane(h.shear, n, c.spinNormal, dt);
        h.shear += (m.ks*dt)*vt;  // eqs 21-22, 25
        const double etaS = dashpot(m.tangentialDashpot, c.mEff);
        Vec3 ft = h.shear + etaS*vt;  // eq 26
        // Coulomb: the total tangential force never exceeds mu*|Fn|; the spring
        // keeps what is left after the dashpot, so sliding resumes smoothly.
        const double fMax = m.mu*fn;
        const double ft2 = ft.squaredNorm();
        if (ft2 > fMax*fMax)
        {
            ft *= fMax/std::sqrt(ft2);
            h.shear = ft - etaS*vt;
        }
        r.tangent = ft;
        r.force += ft;
    }

    if constexpr (Rolling)
    {
        const Vec3 wr = c.omegaRel - n.dot(c.omegaRel)*n;  // rolling part only
        rotateIntoTangentPlane(h.rolling, n, c.spinNormal, dt);
        h.rolling -= (m.kr*dt)*wr;  // eq 27, incremental
        Vec3 mr = h.rolling - m.etaR*wr;  // eq 28
        if (m.rollingLimit > 0.0)
        {
            const double mMax = m.rollingLimit*c.rEff*fn;
            const double m2 = mr.squaredNorm();
            if (m2 > mMax*mMax)
            {
                mr *= mMax/std::sqrt(m2);
                h.rolling = mr + m.etaR*wr;
            }
        }
        r.moment = mr;
    }
    return r;
}

// Stored elastic energy of a contact (for energy balances).
inline double elasticEnergy(const ContactModel& m, double overlap, const ContactHistory& h)
{
    double e = 0.5*m.kn*overlap*overlap;
    if (m.ks > 0.0) e += 0.5*h.shear.squaredNorm()/m.ks;
    if (m.kr > 0.0) e += 0.5*h.rolling.squaredNorm()/m.kr;
    return e;
}

}
