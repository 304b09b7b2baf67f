#include "particleTets.H"
#include "cellPointWeight.H"
#include "polyMeshTetDecomposition.H"

namespace Foam
{
namespace poroDem
{

void particleTets::cache(cachedTet& t) const
{
    // tetrahedron::pointToBarycentric: e_k = (a, b, c) - d as columns
    const tetPointRef tp(t.tet.tet(mesh_));
    const vector e0(tp.a() - tp.d()), e1(tp.b() - tp.d()), e2(tp.c() - tp.d());
    const tensor m(e0.x(), e1.x(), e2.x(), e0.y(), e1.y(), e2.y(), e0.z(), e1.z(), e2.z());
    const scalar detT = det(m);
    t.d = tp.d();
    t.tri = t.tet.faceTriIs(mesh_);
    t.usable =
        !(mag(detT) < SMALL)
     && mag(detT/mesh_.cellVolumes()[t.tet.cell()]) > cellPointWeight::tol;
    t.inverse = t.usable ? inv(m, detT) : tensor(Zero);
}


bool particleTets::coordinates(const cachedTet& t, const point& x, barycentric& w)
{
    if (!t.usable) return false;
    const vector res = t.inverse & (x - t.d);
    w[0] = res.x();
    w[1] = res.y();
    w[2] = res.z();
    w[3] = 1 - cmptSum(res);
    return true;
}


bool particleTets::inside(const barycentric& w)
{
    const scalar tol = cellPointWeight::tol;
    return w[0] + tol > 0 && w[1] + tol > 0 && w[2] + tol > 0 && w[0] + w[1] + w[2] < 1 + tol;
}


void particleTets::find(const point& x, const label celli, cachedTet& t, barycentric& w) const
{
    const List<tetIndices> cellTets(polyMeshTetDecomposition::cellTetIndices(mesh_, celli));
    for (const tetIndices& c : cellTets)
    {
        t.tet = c;
        cache(t);
        if (coordinates(t, x, w) && inside(w)) return;
    }
    // None holds it (round-off at the cell's faces): the nearest
    scalar best = VGREAT;
    for (const tetIndices& c : cellTets)
    {
        const scalar dist = c.tet(mesh_).nearestPoint(x).distance();
        if (dist < best)
        {
            best = dist;
            t.tet = c;
        }
    }
    cache(t);
    w = t.tet.tet(mesh_).pointToBarycentric(x);
}


bool particleTets::holds(const std::size_t i, const point& x, barycentric& w) const
{
    const cachedTet& t = tets_[i];
    return t.tet.face() >= 0 && coordinates(t, x, w) && inside(w);
}


void particleTets::locate(const std::size_t i, const point& x, const label celli, barycentric& w)
{
    cachedTet& t = tets_[i];
    if (t.tet.cell() == celli && t.tet.face() >= 0 && coordinates(t, x, w) && inside(w)) return;
    find(x, celli, t, w);
}

} // End namespace poroDem
} // End namespace Foam
