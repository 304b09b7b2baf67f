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

    The geometry of the last stretch (cylinder: R, bottom, top; box: lower
    and upper bound per axis) is the restart state's `geometry`: moveTo()
    puts the mesh back onto it bit for bit.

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

class meshStretch
{
protected:

    fvMesh& mesh_;
    //- The blockMesh points the stretch starts from
    const pointField points0_;

public:

    //- Reads constant/polyMesh/points and moves the mesh back onto them if
    //  it was read at a later (stretched) time, so that everything built on
    //  the mesh afterwards (map, probe) starts from the same geometry
    explicit meshStretch(fvMesh& mesh);
    virtual ~meshStretch() = default;

    //- cylinderStretch on the cell's walls, or (cell null) boxStretch on
    //  the scene's plane walls named like patches
    static std::unique_ptr<meshStretch> New
    (
        fvMesh& mesh,
        const dem::World& world,
        const lab::TriaxialCell* cell
    );

    const pointField& points0() const { return points0_; }

    //- Stretch the mesh onto the walls now
    virtual void follow(const dem::World& world) = 0;

    //- The geometry of the last stretch (restart state) and its size
    virtual scalarField geometry() const = 0;
    virtual label geometrySize() const = 0;

    //- Stretch onto a geometry as geometry() returns it (restart)
    virtual void moveTo(const scalarField& g) = 0;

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
    //- radius, bottom, top of the last stretch
    scalar last_[3] = {0, 0, 0};

public:

    cylinderStretch(fvMesh& mesh, const lab::TriaxialCell& cell);

    //- Stretch onto radius R, z from zb to zt
    void moveTo(scalar R, scalar zb, scalar zt);

    void follow(const dem::World&) override;
    scalarField geometry() const override;
    label geometrySize() const override { return 3; }
    void moveTo(const scalarField& g) override;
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
    scalarField last_;          //!< the last stretch (lo, hi per axis)

public:

    boxStretch(fvMesh& mesh, const dem::World& world);

    void follow(const dem::World& world) override;
    scalarField geometry() const override { return last_; }
    label geometrySize() const override { return 6; }
    //- Unchanged geometry: the mesh stays (no movePoints)
    void moveTo(const scalarField& g) override;
    void describe(Ostream& os) const override;

    //- The index in world.walls of the wall bounding axis d on side 0
    //  (lower) or 1 (upper), -1 if none
    label boundingWall(direction d, label side) const { return boundWall_[d][side]; }
};


} // End namespace poroDem
} // End namespace Foam

#endif
