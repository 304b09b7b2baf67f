// MeasurementSpheres, step 4: the Darcy exchange between overlapping
// spheres (eqs 8-9), sub-cycled below its explicit limit, and the limits.
#include "porePressure/MeasurementSphereExchange.hpp"
#include "porePressure/MeasurementSpheres.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace porePressure
{
double diffusionStabilityLimit(double waterDensity, double gravity, double spacing,
                               double conductivity, double waterModulus)
{
    return waterDensity*gravity*spacing*spacing/(6.0*conductivity*waterModulus);
}

double MeasurementSpheres::stableTimeStep() const
{
    if (!p_.drained || pairs_.empty() || !(p_.conductivity > 0.0)) return std::numeric_limits<double>::infinity();
    // Sum of the conductances per sphere, then one scaling per sphere (this
    // runs every step: no division per pair)
    std::vector<double>& rate = rate_;
    rate.assign(P_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        rate[q.a] += q.c;
        rate[q.b] += q.c;
    }
    double maxRate = 0.0;
    for (std::size_t a = 0; a < rate.size(); ++a) maxRate = std::max(maxRate, waterStiffness()*rate[a]/sphereVolume(a));
    return maxRate > 0.0 ? 1.0/maxRate : std::numeric_limits<double>::infinity();
}

void MeasurementSpheres::exchange(double dt)
{
    netInflow_ = 0.0;
    if (!p_.drained || pairs_.empty() || !(dt > 0.0)) return;
    const double limit = stableTimeStep();
    const double sub = std::ceil(dt/limit);
    const int steps = std::isfinite(sub) ? std::max(1, static_cast<int>(sub)) : 1;
    for (int s = 0; s < steps; ++s) exchangeStep(dt/steps);
}

void MeasurementSpheres::exchangeStep(double dt)
{
    // dP_ holds the volume that flows into each sphere (Jacobi: all dQ from
    // the same pressures), then turns into pressure through Ew / V (eq 9).
    dP_.assign(P_.size(), 0.0);
    for (const Pair& q : pairs_)
    {
        const double dQ = q.c*(P_[q.b] - P_[q.a])*dt;  // from b into a (eq 8)
        dP_[q.a] += dQ;
        dP_[q.b] -= dQ;
    }
    for (std::size_t a = 0; a < P_.size(); ++a)
    {
        netInflow_ += dP_[a];
        P_[a] += waterStiffness()*dP_[a]/sphereVolume(a);
    }
}
}
