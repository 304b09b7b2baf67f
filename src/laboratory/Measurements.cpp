#include "laboratory/Measurements.hpp"
#include "dem/SphereGeometry.hpp"
#include "dem/Error.hpp"

#include <cmath>
#include <vector>

namespace lab
{
using dem::pi;

double solidVolume(const dem::World& world)
{
    // (the owned particles: the arrays hold the ghosts after them)
    const std::vector<double>& radius = world.particles.radius;
    double v = 0.0;
    for (std::size_t i = 0; i < world.particles.size(); ++i) v += radius[i]*radius[i]*radius[i];
    return 4.0/3.0*pi*world.sumOverRanks(v);
}

// Touching particle-particle pairs (overlap > 0) as seen through the
// neighbour list; each pair once (in a distributed run by the rank that
// owns the smaller id), so Z = 2 contacts / N.
double coordinationNumber(const dem::World& world)
{
    std::size_t contacts = 0;
    world.forEachContact([&](const dem::ContactRecord& c) {
        if (!c.wall) ++contacts;
    });
    std::vector<double> sums{static_cast<double>(contacts), static_cast<double>(world.particles.size())};
    world.sumOverRanks(sums);
    if (sums[1] == 0.0) return 0.0;
    return 2.0*sums[0]/sums[1];
}

// Mean |net force| over the free particles (the force array holds the forces
// of the last step, including gravity and coupling forces) divided by the
// mean |contact force| over all touching contacts, particle-particle and
// particle-wall, evaluated at the current state. 0 without contacts.
double unbalancedForceRatio(const dem::World& world)
{
    const dem::Particles& p = world.particles;
    double sumNet = 0.0;
    std::size_t nFree = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.invMass[i] == 0.0) continue;  // fixed particles carry reactions
        sumNet += p.force[i].norm();
        ++nFree;
    }
    double sumContact = 0.0;
    std::size_t nContacts = 0;
    world.forEachContact([&](const dem::ContactRecord& c) {
        sumContact += c.force.norm();
        ++nContacts;
    });
    std::vector<double> sums{sumNet, static_cast<double>(nFree), sumContact, static_cast<double>(nContacts)};
    world.sumOverRanks(sums);
    if (sums[1] == 0.0 || sums[3] == 0.0 || !(sums[2] > 0.0)) return 0.0;
    return (sums[0]/sums[1])/(sums[2]/sums[3]);
}

// sigma = -(1/V) sum_particles sum_contacts f_c (x) (x_c - x_a), symmetrised.
// A particle pair contributes f_a (x) (x_b - x_a) once (f_b = -f_a); a wall
// contact f (x) (x_c - x_a). The minus sign makes compression positive: a
// compressive force on a points from b to a, against the branch vector.
Eigen::Matrix3d loveWeberStress(const dem::World& world, double volume)
{
    if (!(volume > 0.0)) dem::fail("loveWeberStress: volume must be positive, got ", volume);
    const dem::Particles& p = world.particles;
    Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
    world.forEachContact([&](const dem::ContactRecord& c) {
        const dem::Vec3 branch = c.wall ? dem::Vec3(c.contactPoint - p.x[c.a]) : dem::Vec3(p.x[c.b] - p.x[c.a]);
        s.noalias() += c.force*branch.transpose();
    });
    std::vector<double> sums(s.data(), s.data() + 9);
    world.sumOverRanks(sums);
    s = Eigen::Map<const Eigen::Matrix3d>(sums.data());
    const Eigen::Matrix3d symmetric = -0.5*(s + s.transpose())/volume;  // no aliasing: s.transpose() into s
    return symmetric;
}

void TriaxialMeasurement::setReference(const TriaxialCell& cell)
{
    h0_ = cell.height();
    v0_ = cell.volume();
}

// Strains are 0 until setReference has been called.
TriaxialState TriaxialMeasurement::measure(const TriaxialCell& cell, double u) const
{
    const dem::World& world = cell.world();
    TriaxialState s;
    s.time = world.time();
    const double h = cell.height(), v = cell.volume();
    s.axialStrain = h0_ > 0.0 ? (h0_ - h)/h0_ : 0.0;
    s.volumetricStrain = v0_ > 0.0 ? (v0_ - v)/v0_ : 0.0;
    const double vs = solidVolume(world);
    s.voidRatio = vs > 0.0 ? v/vs - 1.0 : 0.0;
    s.sigma1 = cell.axialStress();
    s.sigma3 = cell.radialStress();
    s.porePressure = u;
    s.sigma1Eff = s.sigma1 - u;
    s.sigma3Eff = s.sigma3 - u;
    s.sEff = 0.5*(s.sigma1Eff + s.sigma3Eff);
    s.t = 0.5*(s.sigma1Eff - s.sigma3Eff);
    s.pEff = (s.sigma1Eff + 2.0*s.sigma3Eff)/3.0;
    s.q = s.sigma1Eff - s.sigma3Eff;
    s.coordination = coordinationNumber(world);
    return s;
}
}
