/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::meshStretch

Description
    meshDarcy's mesh motion: the blockMesh points (constant/polyMesh/points)
    stretched affinely onto the walls of the DEM, fvMesh::movePoints.

    - cylinderStretch (a triaxial cell): x, y by R/R0, z from [z0, z1] onto
      [bottom, top]. R0 is the radius of the circle with the mesh's cross-
      section area (the faceted cylinder patch is inscribed in its circle),
      so that the mesh's volume is the cell's.
    - boxStretch (a static scene): along each axis bounded by a plane wall
      whose name is a patch's (normal +e: lower, -e: upper), the mesh bounds
      onto the wall positions; the mesh only moves when those walls move.

    Moving the mesh (movePoints recomputes every face, cell, tet and
    interpolation weight) costed more than the rest of a fluid update, for a
    change of the stretch of ~1e-6 per update. So follow() moves it only when
    the walls' stretch differs from the mesh's by more than `tolerance`
    (meshDarcyCoeffs meshStretchTolerance, relative, default 1e-4); in
    between the mesh is a stretched copy of the cell, and frame() maps the
    cell onto it: x_mesh = offset + scale x (per component). The map is
    exact for the affine stretch (cell centres, volumes, which ball is in
    which cell); the mesh's metric (face areas over distances: the
    Laplacian) is off by at most the tolerance. tolerance 0 moves the mesh
    at every change (the frame is the identity). The cells' volumes the
    water balance uses are cellVolumes(), analytic in the stretch, and the
    kernel of the mapping lives on the blockMesh's cells (referenceFrame()),
    so that a move of the mesh moves no solid volume between cells.

    The restart state holds both geometries (cylinder: R, bottom, top; box:
    lower and upper bound per axis): geometry() of the mesh and
    wallGeometry() of the walls at the last follow(); moveTo() and
    setWallGeometry() put them back bit for bit.

SourceFiles
    meshStretch.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshStretch_H
#define poroDem_meshStretch_H

#include "fvMesh.H"
#include "volFields.H"

#include "dem/World.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>

namespace Foam
{
namespace poroDem
{

//- The affine map from the cell (the walls' stretch) onto the mesh (its
//  last stretch): x_mesh = offset + scale x, per component
struct meshFrame
{
    vector scale = vector::one;
    vector offset = Zero;
    //- The mesh is on the walls: no map (bit for bit the cell's positions)
    bool identity = true;

    point toMesh(const point& x) const { return offset + point(cmptMultiply(scale, x)); }
    //- Cell volume / mesh volume (the same for every cell)
    scalar volumeRatio() const { return 1/(scale.x()*scale.y()*scale.z()); }
};


class meshStretch
{
protected:

    fvMesh& mesh_;
    //- The blockMesh points the stretch starts from, and its cells' volumes
    const pointField points0_;
    const scalarField V0_;
    //- Relative change of the stretch that moves the mesh
    scalar tolerance_;
    //- Geometry of the mesh (its last movePoints) and of the walls (the
    //  last follow); empty before the first
    scalarField meshGeometry_, wallGeometry_;
    meshFrame frame_;

    //- The geometry of the walls now
    virtual scalarField wallGeometryOf(const dem::World& world) const = 0;
    //- The mesh points of a geometry
    virtual pointField pointsOf(const scalarField& g) const = 0;
    //- The map from a wall geometry onto a mesh geometry
    virtual meshFrame frameOf(const scalarField& gMesh, const scalarField& gWalls) const = 0;
    //- Volume of a geometry over that of the blockMesh points
    virtual scalar volumeFactor(const scalarField& g) const = 0;
    //- The geometry of the blockMesh points
    virtual scalarField referenceGeometry() const = 0;

    //- The frame of the two geometries (identity if they are equal)
    void updateFrame();

public:

    //- Reads constant/polyMesh/points and moves the mesh back onto them if
    //  it was read at a later (stretched) time, so that everything built on
    //  the mesh afterwards (map, probe) starts from the same geometry
    meshStretch(fvMesh& mesh, scalar tolerance);
    virtual ~meshStretch() = default;

    //- cylinderStretch on the cell's walls, or (cell null) boxStretch on
    //  the scene's plane walls named like patches
    static std::unique_ptr<meshStretch> New
    (
        fvMesh& mesh,
        const dem::World& world,
        const lab::TriaxialCell* cell,
        scalar tolerance
    );

    const pointField& points0() const { return points0_; }
    scalar tolerance() const { return tolerance_; }

    //- The walls' geometry now; the mesh moves onto it if it differs by
    //  more than the tolerance (true if it moved)
    bool follow(const dem::World& world);

    //- Move the mesh onto the walls now, whatever the tolerance
    void place(const dem::World& world);

    //- The map from the cell onto the mesh at the last follow()
    const meshFrame& frame() const { return frame_; }

    //- The map from the mesh (where it is) back onto the blockMesh points
    meshFrame referenceFrame() const { return frameOf(referenceGeometry(), meshGeometry_); }

    //- The mesh points on the walls' geometry (what paraFoam should show)
    pointField wallPoints() const { return pointsOf(wallGeometry_); }

    //- The cells' volumes on the walls' geometry: the blockMesh volumes
    //  times the stretch's volume factor. Not the moved mesh's own volumes:
    //  with warped faces (the O-grid's arcs) movePoints' volumes are not
    //  exactly affine in the stretch (~2e-7), and the closed water saw that
    //  as a jump of u by 1-2 kPa (Kf 2.1e9) at every move.
    tmp<scalarField> cellVolumes() const { return V0_*volumeFactor(wallGeometry_); }

    //- The geometry of the mesh and of the walls (restart state) and its size
    const scalarField& geometry() const { return meshGeometry_; }
    const scalarField& wallGeometry() const { return wallGeometry_; }
    virtual label geometrySize() const = 0;

    //- Move the mesh onto a geometry as geometry() returns it (restart)
    void moveTo(const scalarField& g);
    //- The walls' geometry at the last follow() (restart)
    void setWallGeometry(const scalarField& g);

    //- One line about the blockMesh geometry for the log
    virtual void describe(Ostream& os) const = 0;
};


class cylinderStretch
:
    public meshStretch
{
    const lab::TriaxialCell& cell_;
    //- blockMesh radius of equal area, bottom and top; largest point radius
    scalar radius0_, z0_, z1_, rMax_;

    scalarField wallGeometryOf(const dem::World&) const override;
    pointField pointsOf(const scalarField& g) const override;
    meshFrame frameOf(const scalarField& gMesh, const scalarField& gWalls) const override;
    scalar volumeFactor(const scalarField& g) const override;
    scalarField referenceGeometry() const override;

public:

    cylinderStretch(fvMesh& mesh, const lab::TriaxialCell& cell, scalar tolerance);

    label geometrySize() const override { return 3; }
    void describe(Ostream& os) const override;

    scalar radius0() const { return radius0_; }
};


class boxStretch
:
    public meshStretch
{
    //- Mesh bounds and, per axis, the lower/upper bounding wall (-1: none)
    point lo0_, hi0_;
    label boundWall_[3][2];

    scalarField wallGeometryOf(const dem::World& world) const override;
    pointField pointsOf(const scalarField& g) const override;
    meshFrame frameOf(const scalarField& gMesh, const scalarField& gWalls) const override;
    scalar volumeFactor(const scalarField& g) const override;
    scalarField referenceGeometry() const override;

public:

    boxStretch(fvMesh& mesh, const dem::World& world, scalar tolerance);

    label geometrySize() const override { return 6; }
    void describe(Ostream& os) const override;

    //- The index in world.walls of the wall bounding axis d on side 0
    //  (lower) or 1 (upper), -1 if none
    label boundingWall(direction d, label side) const { return boundWall_[d][side]; }
};


} // End namespace poroDem
} // End namespace Foam

#endif
