#include "dem/Particles.hpp"
#include "dem/SphereGeometry.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>

namespace dem
{
namespace
{
using dem::pi;

template<class T>
void permute(std::vector<T>& a, const std::vector<std::size_t>& order)
{
    std::vector<T> b(a.size());
    for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
    a.swap(b);
}
}

std::size_t Particles::add(const Vec3& position, double r, double rho,
                           const Vec3& velocity, const Vec3& angularVelocity)
{
    if (!(r > 0.0) || !std::isfinite(r))
        fail("particle ", nextId_, ": radius must be positive and finite, got ", r);
    if (!(rho > 0.0) || !std::isfinite(rho))
        fail("particle ", nextId_, ": density must be positive and finite, got ", rho);
    if (!position.allFinite())
        fail("particle ", nextId_, ": position is not finite");
    if (ghostCount() != 0) fail("Particles::add: particle ", nextId_, " added while ghosts are present");

    append(nextId_++, position, velocity, angularVelocity, r, rho, 0.0, 0.0);
    ++nOwned_;
    setRadius(nOwned_ - 1, r);
    return nOwned_ - 1;
}

void Particles::append(ParticleId newId, const Vec3& position, const Vec3& velocity,
                       const Vec3& angularVelocity, double r, double rho, double m, double i)
{
    x.push_back(position);
    v.push_back(velocity);
    omega.push_back(angularVelocity);
    force.push_back(Vec3::Zero());
    torque.push_back(Vec3::Zero());
    radius.push_back(r);
    density.push_back(rho);
    mass.push_back(m);
    invMass.push_back(0.0);     // owned: set by setRadius; a ghost is not integrated here
    inertia.push_back(i);
    invInertia.push_back(0.0);
    id.push_back(newId);
}

std::size_t Particles::addGhost(ParticleId ghostId, const Vec3& position, const Vec3& velocity,
                                const Vec3& angularVelocity, double r, double rho, double m, double i)
{
    append(ghostId, position, velocity, angularVelocity, r, rho, m, i);
    return x.size() - 1;
}

namespace
{
template<class T>
void truncate(std::vector<T>& a, std::size_t n) { a.resize(n); }

template<class T>
void keepIf(std::vector<T>& a, const std::vector<bool>& keep)
{
    std::size_t k = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (keep[i]) a[k++] = a[i];
    a.resize(k);
}
}

void Particles::removeGhosts()
{
    const std::size_t n = nOwned_;
    truncate(x, n); truncate(v, n); truncate(omega, n); truncate(force, n); truncate(torque, n);
    truncate(radius, n); truncate(density, n); truncate(mass, n); truncate(invMass, n);
    truncate(inertia, n); truncate(invInertia, n); truncate(id, n);
}

void Particles::keepOwned(const std::vector<bool>& keep)
{
    if (ghostCount() != 0) fail("Particles::keepOwned: ghosts are present");
    if (keep.size() != nOwned_) fail("Particles::keepOwned: mask has wrong size");
    keepIf(x, keep); keepIf(v, keep); keepIf(omega, keep); keepIf(force, keep); keepIf(torque, keep);
    keepIf(radius, keep); keepIf(density, keep); keepIf(mass, keep); keepIf(invMass, keep);
    keepIf(inertia, keep); keepIf(invInertia, keep); keepIf(id, keep);
    nOwned_ = x.size();
}

std::size_t Particles::addWithId(ParticleId newId, const Vec3& position, double r, double rho,
                                 const Vec3& velocity, const Vec3& angularVelocity)
{
    if (newId < 0) fail("particle id must be >= 0, got ", newId);
    const ParticleId next = std::max(nextId_, newId + 1);
    nextId_ = newId;  // add() takes this id
    try
    {
        const std::size_t i = add(position, r, rho, velocity, angularVelocity);
        nextId_ = next;
        return i;
    }
    catch (...)
    {
        nextId_ = next;
        throw;
    }
}

void Particles::setRadius(std::size_t i, double r)
{
    if (!(r > 0.0)) fail("particle ", id[i], ": radius must be positive, got ", r);
    const bool translationFixed = invMass[i] == 0.0 && mass[i] > 0.0;
    const bool rotationFixed = invInertia[i] == 0.0 && inertia[i] > 0.0;
    radius[i] = r;
    mass[i] = density[i]*4.0/3.0*pi*r*r*r;
    inertia[i] = 0.4*mass[i]*r*r;
    // A tiny radius (or density) underflows: 1/m would trap or be inf.
    if (!(mass[i] > 0.0) || !(inertia[i] > 0.0) || !std::isfinite(mass[i]) || !std::isfinite(inertia[i])
        || !std::isfinite(1.0/inertia[i]))
        fail("particle ", id[i], ": radius ", r, " m and density ", density[i],
             " kg/m3 give a mass ", mass[i], " kg and moment of inertia ", inertia[i],
             " kg m2 that are not positive finite numbers");
    invMass[i] = translationFixed ? 0.0 : 1.0/mass[i];
    invInertia[i] = rotationFixed ? 0.0 : 1.0/inertia[i];
}

void Particles::reorder(const std::vector<std::size_t>& order)
{
    if (order.size() != sizeWithGhosts()) fail("Particles::reorder: permutation has wrong size");
    permute(x, order); permute(v, order); permute(omega, order);
    permute(force, order); permute(torque, order);
    permute(radius, order); permute(density, order);
    permute(mass, order); permute(invMass, order);
    permute(inertia, order); permute(invInertia, order);
    permute(id, order);
}

double Particles::maxRadius() const
{
    return empty() ? 0.0 : *std::max_element(radius.begin(), radius.begin() + nOwned_);
}

double Particles::minMass() const
{
    return empty() ? 0.0 : *std::min_element(mass.begin(), mass.begin() + nOwned_);
}
}
