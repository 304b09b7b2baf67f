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


meshStretch::meshStretch(fvMesh& mesh, const scalar tolerance)
:
    mesh_(mesh),
    points0_(blockMeshPoints(mesh)),
    V0_(mesh.V().field()),
    tolerance_(tolerance)
{}


std::unique_ptr<meshStretch> meshStretch::New
(
    fvMesh& mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell,
    const scalar tolerance
)
{
    if (cell) return std::make_unique<cylinderStretch>(mesh, *cell, tolerance);
    return std::make_unique<boxStretch>(mesh, world, tolerance);
}


void meshStretch::updateFrame()
{
    frame_ = meshGeometry_ == wallGeometry_ ? meshFrame() : frameOf(meshGeometry_, wallGeometry_);
}


bool meshStretch::follow(const dem::World& world)
{
    wallGeometry_ = wallGeometryOf(world);
    if (wallGeometry_ == meshGeometry_)
    {
        frame_ = meshFrame();
        return false;
    }
    // A translation is exact in the frame; only the scale changes the metric
    bool move = meshGeometry_.empty() || tolerance_ <= 0;
    if (!move)
    {
        const meshFrame f(frameOf(meshGeometry_, wallGeometry_));
        move = cmptMax(cmptMag(f.scale - vector::one)) > tolerance_;
    }
    if (move)
    {
        moveTo(wallGeometry_);
        return true;
    }
    updateFrame();
    return false;
}


void meshStretch::place(const dem::World& world)
{
    wallGeometry_ = wallGeometryOf(world);
    moveTo(wallGeometry_);
}


void meshStretch::moveTo(const scalarField& g)
{
    if (g != meshGeometry_)
    {
        mesh_.movePoints(pointsOf(g));
        meshGeometry_ = g;
    }
    if (wallGeometry_.empty()) wallGeometry_ = g;
    updateFrame();
}


void meshStretch::setWallGeometry(const scalarField& g)
{
    wallGeometry_ = g;
    updateFrame();
}


// * * * * * * * * * * * * * * * cylinderStretch * * * * * * * * * * * * * * //

cylinderStretch::cylinderStretch(fvMesh& mesh, const lab::TriaxialCell& cell, const scalar tolerance)
:
    meshStretch(mesh, tolerance),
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
    // (parallel: the whole mesh's)
    reduce(rMax_, maxOp<scalar>());
    reduce(z0_, minOp<scalar>());
    reduce(z1_, maxOp<scalar>());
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


scalarField cylinderStretch::wallGeometryOf(const dem::World&) const
{
    scalarField g(3);
    g[0] = cell_.radius();
    g[1] = cell_.bottomZ();
    g[2] = cell_.topZ();
    return g;
}


pointField cylinderStretch::pointsOf(const scalarField& g) const
{
    const scalar R = g[0], zb = g[1], zt = g[2];
    pointField x(points0_);
    const scalar fr = R/radius0_;
    const scalar fz = (zt - zb)/(z1_ - z0_);
    forAll(x, i)
    {
        x[i] = point(fr*points0_[i].x(), fr*points0_[i].y(), zb + fz*(points0_[i].z() - z0_));
    }
    return x;
}


meshFrame cylinderStretch::frameOf(const scalarField& gm, const scalarField& gw) const
{
    meshFrame f;
    const scalar sr = gm[0]/gw[0];
    const scalar sz = (gm[2] - gm[1])/(gw[2] - gw[1]);
    f.scale = vector(sr, sr, sz);
    f.offset = vector(0, 0, gm[1] - sz*gw[1]);
    f.identity = false;
    return f;
}


scalar cylinderStretch::volumeFactor(const scalarField& g) const
{
    return sqr(g[0]/radius0_)*(g[2] - g[1])/(z1_ - z0_);
}


scalarField cylinderStretch::referenceGeometry() const
{
    scalarField g(3);
    g[0] = radius0_;
    g[1] = z0_;
    g[2] = z1_;
    return g;
}


void cylinderStretch::describe(Ostream& os) const
{
    os  << "blockMesh radius " << rMax_ << " m, of equal area " << radius0_
        << " m, z " << z0_ << " to " << z1_ << " m";
}


// * * * * * * * * * * * * * * * * boxStretch  * * * * * * * * * * * * * * * //

boxStretch::boxStretch(fvMesh& mesh, const dem::World& world, const scalar tolerance)
:
    meshStretch(mesh, tolerance),
    lo0_(point::uniform(GREAT)),
    hi0_(point::uniform(-GREAT))
{
    for (const point& x : points0_)
    {
        lo0_ = min(lo0_, x);
        hi0_ = max(hi0_, x);
    }
    reduce(lo0_, minOp<point>());    // (parallel: the whole mesh's)
    reduce(hi0_, maxOp<point>());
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


scalarField boxStretch::wallGeometryOf(const dem::World& world) const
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
    return map;
}


pointField boxStretch::pointsOf(const scalarField& map) const
{
    pointField x(points0_);
    forAll(x, i)
    {
        for (label d = 0; d < 3; ++d)
        {
            const scalar f = (map[2*d + 1] - map[2*d])/(hi0_[d] - lo0_[d]);
            x[i][d] = map[2*d] + f*(points0_[i][d] - lo0_[d]);
        }
    }
    return x;
}


meshFrame boxStretch::frameOf(const scalarField& gm, const scalarField& gw) const
{
    meshFrame f;
    for (label d = 0; d < 3; ++d)
    {
        f.scale[d] = (gm[2*d + 1] - gm[2*d])/(gw[2*d + 1] - gw[2*d]);
        f.offset[d] = gm[2*d] - f.scale[d]*gw[2*d];
    }
    f.identity = false;
    return f;
}


scalar boxStretch::volumeFactor(const scalarField& g) const
{
    scalar f = 1;
    for (label d = 0; d < 3; ++d) f *= (g[2*d + 1] - g[2*d])/(hi0_[d] - lo0_[d]);
    return f;
}


scalarField boxStretch::referenceGeometry() const
{
    scalarField g(6);
    for (label d = 0; d < 3; ++d)
    {
        g[2*d] = lo0_[d];
        g[2*d + 1] = hi0_[d];
    }
    return g;
}


void boxStretch::describe(Ostream& os) const
{
    os  << "bounds " << lo0_ << " to " << hi0_ << " m";
}


} // End namespace poroDem
} // End namespace Foam
