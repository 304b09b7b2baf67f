/*---------------------------------------------------------------------------*\
Function
    Foam::poroDem::warnIfLocallyUndrained

Description
    meshDarcy's warning at the start of a coupled stage: the cells are
    undrained on their own (h^2/c_v > 100 fluid steps) and the water's cell
    mode is above the contact frequency, but the particle force is not the
    adjoint of the mapping (pressureInterpolation kernel): the cell-scale
    pressure modes are then not resisted (doc/meshDarcy.md, "k -> 0").

SourceFiles
    locallyUndrainedCells.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_locallyUndrainedCells_H
#define poroDem_locallyUndrainedCells_H

#include "darcyPressure.H"
#include "fluidStiffness.H"
#include "particleMeshMap.H"

namespace Foam
{
namespace poroDem
{

void warnIfLocallyUndrained
(
    const fvMesh& mesh,
    const darcyPressure& fluid,
    particleMeshMap::interpolationMethod interpolation,
    const fluidStiffness& s,
    scalar fluidStep
);

} // End namespace poroDem
} // End namespace Foam

#endif
