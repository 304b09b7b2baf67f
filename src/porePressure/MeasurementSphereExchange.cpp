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
    if (!p_.drained || nPairs_ == 0 || !(p_.conductivity > 0.0)) return std::numeric_limits<double>::infinity();
    // The sum of the conductances per sphere (findElements, in the pairs'
    // order), then one scaling per sphere (this runs every step: no division
    // per pair)
    const std::vector<double>& rate = conductanceSum_;
    const double* invV = invV_.data();
    double maxRate = 0.0;  // of sum c / V; K > 0 multiplies the maximum
    for (std::size_t a = 0; a < rate.size(); ++a) maxRate = std::max(maxRate, rate[a]*invV[a]);
    maxRate *= waterStiffness();
    return maxRate > 0.0 ? 1.0/maxRate : std::numeric_limits<double>::infinity();
}

void MeasurementSpheres::exchange(double dt)
{
    netInflow_ = 0.0;
    if (!p_.drained || nPairs_ == 0 || !(dt > 0.0)) return;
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
    // The pairs come sorted by a: the inflow of a stays in a register for
    // its run (the same additions in the same order; the run's pairs change
    // dP_ of b > a only)
    const Pair* q = pairs_.data();
    const Pair* const end = q + nPairs_;
    while (q != end)
    {
        const std::uint32_t a = q->a;
        const double Pa = P_[a];
        double inA = dP_[a];
        for (; q != end && q->a == a; ++q)
        {
            const double dQ = q->c*(P_[q->b] - Pa)*dt;  // from b into a (eq 8)
            inA += dQ;
            dP_[q->b] -= dQ;
        }
        dP_[a] = inA;
    }
    const double K = waterStiffness();
    for (std::size_t a = 0; a < P_.size(); ++a)
    {
        netInflow_ += dP_[a];
        P_[a] += K*dP_[a]*invV_[a];
    }
}
}
