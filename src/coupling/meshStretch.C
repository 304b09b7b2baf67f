#include "meshStretch.H"

#include "pointIOField.H"
#include "mathematicalConstants.H"

namespace Foam
{
namespace poroDem
{

namespace
{
pointField blockMeshPoints(fvMesh& mesh)
{
    const pointIOField x
    (
        IOobject("points", mesh.time().constant(), polyMesh::meshSubDir, mesh, IOobject::MUST_READ,
                 IOobject::NO_WRITE, false)
    );
    if (x.size() != mesh.nPoints())
    {
        FatalErrorInFunction
            << x.objectPath() << " has " << x.size() << " points, the mesh " << mesh.nPoints()
            << exit(FatalError);
    }
    if (x != mesh.points()) mesh.movePoints(x);
    return x;
}
}


meshStretch::meshStretch(fvMesh& mesh)
:
    mesh_(mesh),
    points0_(blockMeshPoints(mesh))
{}


std::unique_ptr<meshStretch> meshStretch::New
(
    fvMesh& mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
)
{
    if (cell) return std::make_unique<cylinderStretch>(mesh, *cell);
    return std::make_unique<boxStretch>(mesh, world);
}


// * * * * * * * * * * * * * * * cylinderStretch * * * * * * * * * * * * * * //

cylinderStretch::cylinderStretch(fvMesh& mesh, const lab::TriaxialCell& cell)
:
    meshStretch(mesh),
    cell_(cell),
    radius0_(0),
    z0_(GREAT),
    z1_(-GREAT),
    rMax_(0)
{
    for (const point& x : points0_)
    {
        rMax_ = max(rMax_, std::hypot(x.x(), x.y()));
        z0_ = min(z0_, x.z());
        z1_ = max(z1_, x.z());
    }
    // The radius of the circle with the mesh's cross-section area: the
    // polygon of the cylinder patch (16 facets: 2.5 % less area than its
    // circle) is stretched to the same volume as the cell, so that the void
    // volume and its changes are the cell's.
    if (z1_ > z0_)
    {
        radius0_ = std::sqrt(gSum(mesh.V().field())/(constant::mathematical::pi*(z1_ - z0_)));
    }
    if (!(radius0_ > 0) || !(z1_ > z0_))
    {
        FatalErrorInFunction
            << "couplingModel meshDarcy: the mesh (radius " << radius0_ << ", z from "
            << z0_ << " to " << z1_ << ") is not a cylinder about the z axis"
            << exit(FatalError);
    }
}


void cylinderStretch::moveTo(const scalar R, const scalar zb, const scalar zt)
{
    last_[0] = R;
    last_[1] = zb;
    last_[2] = zt;
    pointField x(points0_);
    const scalar fr = R/radius0_;
    const scalar fz = (zt - zb)/(z1_ - z0_);
    forAll(x, i)
    {
        x[i] = point(fr*points0_[i].x(), fr*points0_[i].y(), zb + fz*(points0_[i].z() - z0_));
    }
    mesh_.movePoints(x);
}


void cylinderStretch::follow(const dem::World&)
{
    moveTo(cell_.radius(), cell_.bottomZ(), cell_.topZ());
}


scalarField cylinderStretch::geometry() const
{
    scalarField g(3);
    for (label i = 0; i < 3; ++i) g[i] = last_[i];
    return g;
}


void cylinderStretch::moveTo(const scalarField& g)
{
    moveTo(g[0], g[1], g[2]);
}


void cylinderStretch::describe(Ostream& os) const
{
    os  << "blockMesh radius " << rMax_ << " m, of equal area " << radius0_
        << " m, z " << z0_ << " to " << z1_ << " m";
}


// * * * * * * * * * * * * * * * * boxStretch  * * * * * * * * * * * * * * * //

boxStretch::boxStretch(fvMesh& mesh, const dem::World& world)
:
    meshStretch(mesh),
    lo0_(point::uniform(GREAT)),
    hi0_(point::uniform(-GREAT)),
    last_(6, GREAT)
{
    for (const point& x : points0_)
    {
        lo0_ = min(lo0_, x);
        hi0_ = max(hi0_, x);
    }
    // A plane wall named like a patch and normal to an axis bounds the box
    // along it: lower if its normal points along +e (particles above it),
    // upper if along -e. (fluidLoads refuses other walls named like patches.)
    for (label d = 0; d < 3; ++d) boundWall_[d][0] = boundWall_[d][1] = -1;
    const polyBoundaryMesh& pbm = mesh_.boundaryMesh();
    for (std::size_t i = 0; i < world.walls.size(); ++i)
    {
        const auto* plane = dynamic_cast<const dem::PlaneWall*>(world.walls[i].get());
        if (!plane || pbm.findPatchID(plane->name()) < 0) continue;
        for (label d = 0; d < 3; ++d)
        {
            const scalar c = plane->normal()[d];
            if (c > 1 - 1e-9) boundWall_[d][0] = label(i);
            if (c < -1 + 1e-9) boundWall_[d][1] = label(i);
        }
    }
}


void boxStretch::follow(const dem::World& world)
{
    // Each axis from the mesh bounds onto its bounding walls (if any)
    scalarField map(6);
    for (label d = 0; d < 3; ++d)
    {
        map[2*d] = lo0_[d];
        map[2*d + 1] = hi0_[d];
        for (label side = 0; side < 2; ++side)
        {
            const label wi = boundWall_[d][side];
            if (wi < 0) continue;
            map[2*d + side] = static_cast<const dem::PlaneWall&>(*world.walls[wi]).point()[d];
        }
    }
    moveTo(map);
}


void boxStretch::moveTo(const scalarField& map)
{
    if (map == last_) return;   // the walls have not moved: the mesh stays
    last_ = map;
    pointField x(points0_);
    forAll(x, i)
    {
        for (label d = 0; d < 3; ++d)
        {
            const scalar f = (map[2*d + 1] - map[2*d])/(hi0_[d] - lo0_[d]);
            x[i][d] = map[2*d] + f*(points0_[i][d] - lo0_[d]);
        }
    }
    mesh_.movePoints(x);
}


void boxStretch::describe(Ostream& os) const
{
    os  << "bounds " << lo0_ << " to " << hi0_ << " m";
}


} // End namespace poroDem
} // End namespace Foam
