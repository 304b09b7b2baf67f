// MeasurementSpheres, step 2: the volumetric strain increment of every
// sphere (velocityFit, eqs 1-5; solidFraction), the specimen's volume
// balance, and the pressure it adds (dP = K d_eps_v, K = waterStiffness()).
#include "porePressure/MeasurementSphereStrain.hpp"
#include "porePressure/MeasurementSpheres.hpp"

#include "porePressure/StrainRateFit.hpp"

#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>

namespace porePressure
{
using dem::pi;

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
    if (d <= R - r) return dem::sphereVolume(r);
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
    const double dP = waterStiffness()*shift;
    for (std::size_t a = 0; a < dEpsV_.size(); ++a)
    {
        dEpsV_[a] += shift;
        P_[a] += dP;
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
        Vs[a] = dem::sphereVolume(particles.radius[a]);
        Vin[a] = sphereVolume(a);
    }
    for (const Pair& q : pairRange())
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
        const double K = waterStiffness();
        for (std::size_t a = 0; a < n; ++a) P_[a] += K*dEpsV_[a];
        return;
    }
    // Sphere a's elements relative to its own ball, the first one added
    // (the accumulator's origin): ball b at d = x_b - x_a, and ball a in
    // sphere b at -d (the same values as add(x, v) computes).
    acc_.resize(n);
    for (std::size_t a = 0; a < n; ++a) acc_[a].start(particles.x[a], velocity[a]);
    const Pair* pairs = pairs_.data();
    const dem::Vec3* x = particles.x.data();
    for (std::size_t k = 0; k < nElementPairs_; ++k)
    {
        const Pair& q = pairs[elementPairs_[k]];
        const dem::Vec3 d = x[q.b] - x[q.a];
        if (q.bInA && q.aInB)
            StrainRateAccumulator::addPair(acc_[q.a], acc_[q.b], d, velocity[q.b], velocity[q.a]);
        else if (q.bInA)
            acc_[q.a].addOffset(d, velocity[q.b]);
        else
            acc_[q.b].addOffset(-d, velocity[q.a]);  // -(x_b - x_a) = x_a - x_b exactly
    }
    using WE = MeasurementSphereParameters::WallElements;
    if (p_.wallElements == WE::wallVelocity)
        for (const Cut& c : cuts_) acc_[c.sphere].add(c.x, c.point.velocity);

    dEpsV_.resize(n);
    rank_.resize(n);
    elements_.resize(n);
    const double K = waterStiffness();
    for (std::size_t a = 0; a < n; ++a)
    {
        const StrainRateFit f = acc_[a].fit(p_.rankTolerance);
        dEpsV_[a] = -f.volumetricRate()*dt;  // compression positive
        rank_[a] = f.rank;
        elements_[a] = f.elements;
        P_[a] += K*dEpsV_[a];
    }
}
}
