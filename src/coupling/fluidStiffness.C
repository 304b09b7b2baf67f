#include "fluidStiffness.H"

#include "dem/ContactKernel.hpp"

#include <algorithm>
#include <cmath>

namespace Foam
{
namespace poroDem
{

// (The comparisons are written as OpenFOAM's min and max are, so that the
// limits are bit for bit the ones of the OpenFOAM-typed original.)

long couplingLimits::stableInterval(const double dt) const
{
    const double M = std::floor(couplingStep/dt);
    return M > 1 ? long(M) : 1;
}


double fluidStiffness::couplingStepLimit() const
{
    // The exchange held over a fluid step still sees the undrained cell
    // mode: measured at Kf 2.1e9, k 1e-3 (doc/meshDarcy.md, "Real water"),
    // a fluid step of 3 DEM steps of 6e-6 s lets sigma3 run away, 1 holds it
    const double w = std::max(omega(), drainedCellOmega);
    if (!(w > 0)) return couplingLimits::none;
    const double a = 1/w, b = 2*dampingRatio*contactOmega/(w*w);
    return a < b ? a : b;
}


double fluidStiffness::timeStepLimit() const
{
    const double w = omega();
    const double w2 = w*w + contactOmega*contactOmega;
    return w2 > 0 ? dem::World::maxTimeStepFactor/std::sqrt(w2) : couplingLimits::none;
}


double contactDampingRatio(const dem::World& world)
{
    // World's own formula (the DEM step's), not a copy of it
    return world.particleDampingRatio();
}


fluidStiffness contactStiffness(const dem::World& world)
{
    fluidStiffness s;
    s.dampingRatio = contactDampingRatio(world);
    const double crit = world.criticalTimeStep();
    s.contactOmega = std::isfinite(crit) && crit > 0 ? 1/crit : 0;
    return s;
}

} // End namespace poroDem
} // End namespace Foam
