// MeasurementSpheres, step 3: the forces of the sphere pressures on balls
// and walls (eqs 6-7; poreForces paper or effectiveStress), and the water
// spring of the breathing mode they make.
#include "porePressure/MeasurementSpheres.hpp"

#include "dem/Error.hpp"
#include "dem/SphereGeometry.hpp"

#include <algorithm>
#include <cmath>

namespace porePressure
{
using dem::pi;

void MeasurementSpheres::applyForces(dem::Particles& particles, std::vector<std::unique_ptr<dem::Wall>>& walls) const
{
    if (p_.poreForces == MeasurementSphereParameters::PoreForces::effectiveStress)
    {
        applyEffectiveStressForces(particles, walls);
        return;
    }
    // Only the pairs with an element (elementPairs_): the others carry no
    // force. They come sorted by a: the force on a stays in a register for
    // its run (the same additions in the same order; the run's pairs push
    // b > a only).
    const ElementPair* q = elementPairs_.data();
    const ElementPair* const end = q + nElementPairs_;
    dem::Vec3* force = particles.force.data();
    const double* radius = particles.radius.data();
    const double* P = P_.data();
    while (q != end)
    {
        const std::uint32_t a = q->a;
        const double Pa = P[a], ra = radius[a];
        const double aArea = pi*ra*ra;
        dem::Vec3 fa = force[a];
        for (; q != end && q->a == a; ++q)
        {
            const dem::Vec3 e = q->d*q->inverseDistance;  // from a to b
            const double rb = radius[q->b];
            if (q->bInA) force[q->b] += (Pa*pi*rb*rb)*e;
            if (q->aInB) fa -= (P[q->b]*aArea)*e;
        }
        force[a] = fa;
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
    for (std::size_t k = 0; k < nElementPairs_; ++k)
    {
        const ElementPair& q = elementPairs_[k];
        const dem::Vec3 e = q.d*q.inverseDistance;  // from a to b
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

double MeasurementSpheres::waterSpringFrequency(const dem::Particles& particles) const
{
    // Per sphere: sum pi r_B^2 L_AB and sum m_B L_AB^2 over the balls it pushes
    std::vector<double> num(R_.size(), 0.0), den(R_.size(), 0.0);
    for (std::size_t k = 0; k < nElementPairs_; ++k)
    {
        const ElementPair& q = elementPairs_[k];
        const double L = q.d.norm();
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
}
