#include "locallyUndrainedCells.H"

namespace Foam
{
namespace poroDem
{

void warnIfLocallyUndrained
(
    const fvMesh& mesh,
    const darcyPressure& fluid,
    const particleMeshMap::interpolationMethod interpolation,
    const fluidStiffness& s,
    const scalar fluidStep
)
{
    // The cells are undrained on their own when the pore pressure of a cell
    // relaxes (t_c = h^2/c_v, c_v = k Kf/(rhoW g n)) over many fluid steps;
    // if the water is also stiffer than the contacts (the cell mode above
    // the contact frequency), nothing damps the cell-scale pressure modes
    // of the mapping that an interpolated gradient does not see: measured at
    // Kf 2.1e8 and 2.1e9 Pa, k 1e-7 m/s (doc/meshDarcy.md, "k -> 0")
    if (interpolation == particleMeshMap::interpolationMethod::kernel) return;
    const scalar h = Foam::cbrt(gAverage(mesh.V()));
    const scalar n = max(gAverage(fluid.porosity().primitiveField()), SMALL);
    const scalar tc = sqr(h)/fluid.consolidationCoefficient(n);
    if (tc > 100*fluidStep && s.cellOmega > s.contactOmega)
    {
        WarningInFunction
            << "the cells are undrained on their own (pressure relaxation time of a cell h^2/c_v = "
            << tc << " s = " << tc/fluidStep << " fluid steps, h = " << h << " m, c_v = k Kf/(rhoW g n) = "
            << fluid.consolidationCoefficient(n) << " m2/s) and the water is stiffer than the contacts "
            << "(cell mode " << s.cellOmega << " 1/s, contacts " << s.contactOmega << " 1/s): with "
            << "pressureInterpolation " << particleMeshMap::interpolationMethodNames[interpolation]
            << " the cell-scale pressure modes of the mapping are not resisted and the specimen drifts "
            << "(dilation, large suction). Use pressureInterpolation kernel in constant/couplingProperties "
            << "meshDarcyCoeffs (the adjoint of the mapping; doc/meshDarcy.md)" << endl;
    }
}

} // End namespace poroDem
} // End namespace Foam
