#include "wallWaterStiffness.H"

#include <cmath>

namespace Foam
{
namespace poroDem
{

// (c_v = k Kf/(rhoW g n): T = H^2/c_v the drainage time over the cell's height)
std::function<double()> waterKappa
(
    const darcyPressure& fluid,
    const storageSource& storage,
    const lab::TriaxialCell& cell,
    const bool& active
)
{
    return [&fluid, &storage, &cell, &active]
    {
        const scalar V = storage.voidVolume();
        if (!active || !(V > 0)) return 0.0;
        bool closed = true;
        for (const fvPatchScalarField& pp : fluid.p().boundaryField())
        {
            if (pp.fixesValue()) closed = false;
        }
        closed = returnReduce(closed, andOp<bool>());
        scalar w = 1;
        if (!closed)
        {
            const scalar Vmesh = gSum(storage.V());
            const scalar cv = fluid.consolidationCoefficient(V/max(Vmesh, VSMALL));
            const scalar T = cv > 0 ? sqr(cell.height())/cv : GREAT;
            w = T/(T + cell.world().timeStep());
        }
        return double(w*fluid.fluidBulkModulus()/V);
    };
}

// The water a wall of area A compresses on its own within a DEM step dt
// (undrainedWalls::setLocalKappa): that of the layer the pressure spreads
// over in one implicit step, l = sqrt(c_v dt) (at least one cell, h = cbrt
// of the mean cell volume), w Kf/min(Vvoid, n A l); kappa when the whole
// water is within reach. Measured (doc/meshDarcy.md, "Real water")
std::function<double(double, double, double)> localWaterKappa
(
    const darcyPressure& fluid,
    const storageSource& storage
)
{
    return [&fluid, &storage](const double A, const double dt, const double k)
    {
        const scalar V = storage.voidVolume();
        if (!(k > 0) || !(V > 0)) return 0.0;
        const scalar Vmesh = gSum(storage.V());
        const scalar n = V/max(Vmesh, VSMALL);
        const scalar h = std::cbrt(Vmesh/max(returnReduce(storage.V().size(), sumOp<label>()), 1));
        const scalar l = max(std::sqrt(fluid.consolidationCoefficient(n)*dt), h);
        return double(k*V/min(V, n*A*l));
    };
}

} // End namespace poroDem
} // End namespace Foam
