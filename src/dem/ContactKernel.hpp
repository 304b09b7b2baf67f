// One contact, evaluated: the force and moment that body b exerts on body a.
// Used by the particle-particle and particle-wall loops, templated on the active
// axes so the hot loop has no branches for unused parts of the law.
//
// The law is written once over a scalar type S and a vector type V:
// (double, Vec3) for one contact, (lanes::Lanes2, lanes::Vec3x2) for two
// contacts at once in the particle loop (see Lanes.hpp for why). Where one
// contact would branch, the two-lane version takes each lane's branch with
// select(); any() skips work that no lane needs. Both sides of a select are
// evaluated, so a lane that takes the other side gets a harmless denominator
// (1) instead of a zero: OpenFOAM traps division by zero and invalid
// operations.
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/ContactModel.hpp"
#include "dem/Lanes.hpp"

#include <cmath>

namespace dem
{

// Geometry and kinematics of one contact, from a's point of view.
template<class S, class V>
struct BasicContactState
{
    V n;             // unit normal from a towards b
    S overlap;       // > 0 in contact (eq 14)
    V vRel;          // velocity of b's contact point relative to a's (eq 18)
    V omegaRel;      // omega_a - omega_b (rolling axis)
    S spinNormal;    // mean spin about n, 1/2 (omega_a + omega_b).n (eq 24); 0 at walls
    S mEff;          // effective mass
    S rEff;          // effective radius (rolling limit)
};

template<class S, class V>
struct BasicContactResult
{
    V force;    // on a; b receives -force
    V tangent;  // tangential part of force (for the lever-arm torques)
    V moment;   // rolling moment on a; b receives -moment
    S normalForce;  // |Fn| >= 0
};

using ContactState = BasicContactState<double, Vec3>;
using ContactResult = BasicContactResult<double, Vec3>;

// Contact history of two contacts side by side (the particle loop's lanes).
struct ContactHistory2
{
    lanes::Vec3x2 shear, rolling;
};

template<class S>
inline S dashpot(const DashpotCoefficient& c, const S& mEff)
{
    S eta = c.constant + c.perMass*mEff;
    if (c.perSqrtMass != 0.0) eta = eta + c.perSqrtMass*lanes::sqrt(mEff);
    return eta;
}

// Turn a stored vector into the current tangent plane keeping its magnitude,
// after rotating it about n by the mean spin (eq 23). For a rigidly rotating
// stuck pair this keeps |shear| exactly.
template<class S, class V>
inline void rotateIntoTangentPlane(V& s, const V& n, const S& spin, double dt)
{
    using namespace lanes;
    const S s2 = dot(s, s);
    const auto stored = s2 != 0.0;
    if (!any(stored)) return;
    V t = s;
    // a lane without spin adds exactly zero
    if (any(spin != 0.0)) t = t + (spin*dt)*cross(n, t);
    t = t - dot(n, t)*n;
    const S t2 = dot(t, t);
    const auto inPlane = t2 > 0.0;
    // (a lane with s2 = 0 next to one without has s = 0, hence t = 0 here:
    // it needs no select of its own)
    s = select(inPlane, V(sqrt(s2/select(inPlane, t2, S(1.0)))*t), t);
}

template<bool Tangential, bool Rolling, class S, class V, class History>
inline BasicContactResult<S, V> evaluateContact(const ContactModel& m, const BasicContactState<S, V>& c,
                                                History& h, double dt)
{
    using namespace lanes;
    BasicContactResult<S, V> r;
    const V& n = c.n;

    // Normal: spring on the overlap, dashpot on its rate, no tension (eqs 15-16).
    const S vn = dot(n, c.vRel);  // > 0 when separating
    S fn = m.kn*c.overlap - dashpot(m.normalDashpot, c.mEff)*vn;
    fn = select(fn < 0.0, S(0.0), fn);
    r.normalForce = fn;
    r.force = (-fn)*n;
    setZero(r.tangent);
    setZero(r.moment);

    if constexpr (Tangential)
    {
        const V vt = c.vRel - vn*n;
        rotateIntoTangentPlane(h.shear, n, c.spinNormal, dt);
        h.shear = h.shear + (m.ks*dt)*vt;  // eqs 21-22, 25
        const S etaS = dashpot(m.tangentialDashpot, c.mEff);
        V ft = h.shear + etaS*vt;  // eq 26
        // Coulomb: the total tangential force never exceeds mu*|Fn|; the spring
        // keeps what is left after the dashpot, so sliding resumes smoothly.
        const S fMax = m.mu*fn;
        const S ft2 = dot(ft, ft);
        const auto sliding = ft2 > fMax*fMax;
        if (any(sliding))
        {
            ft = select(sliding, V((fMax/sqrt(select(sliding, ft2, S(1.0))))*ft), ft);
            h.shear = select(sliding, V(ft - etaS*vt), h.shear);
        }
        r.tangent = ft;
        r.force = r.force + ft;
    }

    if constexpr (Rolling)
    {
        const V wr = c.omegaRel - dot(n, c.omegaRel)*n;  // rolling part only
        rotateIntoTangentPlane(h.rolling, n, c.spinNormal, dt);
        h.rolling = h.rolling - (m.kr*dt)*wr;  // eq 27, incremental
        V mr = h.rolling - m.etaR*wr;  // eq 28
        if (m.rollingLimit > 0.0)
        {
            const S mMax = m.rollingLimit*c.rEff*fn;
            const S m2 = dot(mr, mr);
            const auto limited = m2 > mMax*mMax;
            if (any(limited))
            {
                mr = select(limited, V((mMax/sqrt(select(limited, m2, S(1.0))))*mr), mr);
                h.rolling = select(limited, V(mr + m.etaR*wr), h.rolling);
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
    if (m.hasRolling() && m.kr > 0.0) e += 0.5*h.rolling.squaredNorm()/m.kr;
    return e;
}

}
