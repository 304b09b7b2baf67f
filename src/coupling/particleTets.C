#include "particleTets.H"
#include "cellPointWeight.H"
#include "polyMeshTetDecomposition.H"

namespace Foam
{
namespace poroDem
{

void particleTets::sync(const std::vector<dem::ParticleId>& ids)
{
    if (order_.sync(ids)) order_.remap(tets_, tetIndices());
}


bool particleTets::inside(const tetIndices& t, const point& x, barycentric& w) const
{
    const scalar tol = cellPointWeight::tol;
    const scalar det = t.tet(mesh_).pointToBarycentric(x, w);
    if (!(mag(det/mesh_.cellVolumes()[t.cell()]) > tol)) return false;
    return w[0] + tol > 0 && w[1] + tol > 0 && w[2] + tol > 0 && w[0] + w[1] + w[2] < 1 + tol;
}


void particleTets::find(const point& x, const label celli, tetIndices& t, barycentric& w) const
{
    const List<tetIndices> cellTets(polyMeshTetDecomposition::cellTetIndices(mesh_, celli));
    for (const tetIndices& c : cellTets)
    {
        if (inside(c, x, w))
        {
            t = c;
            return;
        }
    }
    // None holds it (round-off at the cell's faces): the nearest
    scalar best = VGREAT;
    for (const tetIndices& c : cellTets)
    {
        const scalar d = c.tet(mesh_).nearestPoint(x).distance();
        if (d < best)
        {
            best = d;
            t = c;
        }
    }
    w = t.tet(mesh_).pointToBarycentric(x);
}


const tetIndices& particleTets::tetOf(const std::size_t i, const point& x, const label celli, barycentric& w)
{
    tetIndices& t = tets_[i];
    if (t.cell() != celli || t.face() < 0 || !inside(t, x, w))
    {
        find(x, celli, t, w);
    }
    return t;
}

} // End namespace poroDem
} // End namespace Foam
