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
    double vd = 0.0;
    const double v = totalVolume_;  // sum of V, set with the radii
    for (std::size_t a = 0; a < dEpsV_.size(); ++a) vd += V_[a]*dEpsV_[a];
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
    for (std::size_t k = 0; k < nElementPairs_; ++k)
    {
        const ElementPair& q = elementPairs_[k];
        if (q.bInA) Vs[q.a] += ballVolumeInSphere(R_[q.a], particles.radius[q.b], q.d.norm());
        if (q.aInB) Vs[q.b] += ballVolumeInSphere(R_[q.b], particles.radius[q.a], q.d.norm());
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
    startStrain(particles, velocity.data());
    const ElementPair* q = elementPairs_.data();
    const ElementPair* const end = q + nElementPairs_;
    for (; q != end; ++q) addElementPair(acc_.data(), *q, velocity.data());
    addWallElements();
    fitStrainPressure(dt);
}

void MeasurementSpheres::startStrain(const dem::Particles& particles, const dem::Vec3* velocity)
{
    const std::size_t n = particles.size();
    acc_.resize(n);
    for (std::size_t a = 0; a < n; ++a) acc_[a].start(particles.x[a], velocity[a]);
}

void MeasurementSpheres::addWallElements()
{
    using WE = MeasurementSphereParameters::WallElements;
    if (p_.wallElements == WE::wallVelocity)
        for (const Cut& c : cuts_) acc_[c.sphere].add(c.x, c.point.velocity);
}

void MeasurementSpheres::fitStrainPressure(double dt)
{
    const std::size_t n = acc_.size();
    dEpsV_.resize(n);
    rank_.resize(n);
    elements_.resize(n);
    const double K = waterStiffness();
    for (std::size_t a = 0; a < n; ++a)
    {
        int rank = 0;
        const double rate = acc_[a].volumetricRate(p_.rankTolerance, rank);  // tr B of fit()
        dEpsV_[a] = -rate*dt;  // compression positive
        rank_[a] = rank;
        elements_[a] = acc_[a].size();
        P_[a] += K*dEpsV_[a];
    }
}
}
