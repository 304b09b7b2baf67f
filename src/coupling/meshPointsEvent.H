/*---------------------------------------------------------------------------*\
Function
    Foam::poroDem::meshPointsEvent

Description
    The event number of a mesh's points: fvMesh::movePoints (polyMesh::
    movePoints) gives them a new one, so that the coupling's caches of the
    mesh geometry (Laplacian coefficients, cell hints, octree) see a mesh
    motion in O(1) instead of comparing every point. -1 when the points are
    not registered under their usual name: compare them then.

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshPointsEvent_H
#define poroDem_meshPointsEvent_H

#include "polyMesh.H"
#include "pointIOField.H"

namespace Foam
{
namespace poroDem
{

inline label meshPointsEvent(const polyMesh& mesh)
{
    const pointIOField* points = mesh.cfindObject<pointIOField>("points");
    return points ? points->eventNo() : -1;
}

} // End namespace poroDem
} // End namespace Foam

#endif
