#include "laboratory/TriaxialCell.hpp"
#include "dem/SphereGeometry.hpp"
#include "dem/Error.hpp"

#include <cmath>

namespace lab
{
using dem::pi;

// Bottom plate: origin (0,0,0), normal +z, so its z is position().
// Top plate: origin (0,0,H), normal -z, so its z is H - position().
// Cylinder: axis z through the origin, radius D/2, particles inside.
TriaxialCell::TriaxialCell(dem::World& world, const CellGeometry& geometry, const dem::ContactModel& wallContact)
    : world_(world)
{
    if (!(geometry.diameter > 0.0) || !std::isfinite(geometry.diameter))
        dem::fail("triaxial cell: diameter must be positive and finite, got ", geometry.diameter);
    if (!(geometry.height > 0.0) || !std::isfinite(geometry.height))
        dem::fail("triaxial cell: height must be positive and finite, got ", geometry.height);

    bottom_ = world.walls.size();
    world.addWall<dem::PlaneWall>("bottom", dem::Vec3::Zero(), dem::Vec3::UnitZ(), wallContact);
    top_ = world.walls.size();
    world.addWall<dem::PlaneWall>("top", dem::Vec3(0.0, 0.0, geometry.height), -dem::Vec3::UnitZ(), wallContact);
    cylinder_ = world.walls.size();
    world.addWall<dem::CylinderWall>("cylinder", dem::Vec3::Zero(), dem::Vec3::UnitZ(), 0.5*geometry.diameter,
                                     dem::CylinderWall::Side::inside, wallContact);
}

dem::PlaneWall& TriaxialCell::bottom() const { return static_cast<dem::PlaneWall&>(*world_.walls[bottom_]); }
dem::PlaneWall& TriaxialCell::top() const { return static_cast<dem::PlaneWall&>(*world_.walls[top_]); }
dem::CylinderWall& TriaxialCell::cylinder() const
{
    return static_cast<dem::CylinderWall&>(*world_.walls[cylinder_]);
}

double TriaxialCell::bottomZ() const { return bottom().point().z(); }
double TriaxialCell::topZ() const { return top().point().z(); }
double TriaxialCell::radius() const { return cylinder().radius(); }

double TriaxialCell::volume() const
{
    const double r = radius();
    return pi*r*r*height();
}

std::vector<double> TriaxialCell::wallAreas() const
{
    std::vector<double> a(world_.walls.size(), 0.0);
    const double r = radius();
    a[bottom_] = a[top_] = pi*r*r;
    a[cylinder_] = 2.0*pi*r*height();
    return a;
}

double TriaxialCell::axialStress() const
{
    const double r = radius();
    return 0.5*(bottom().normalForce + top().normalForce)/(pi*r*r);
}

double TriaxialCell::radialStress() const
{
    return cylinder().normalForce/(2.0*pi*radius()*height());
}

double TriaxialCell::axialContactStress() const
{
    const double r = radius();
    return 0.5*(bottom().contactNormalForce() + top().contactNormalForce())/(pi*r*r);
}

double TriaxialCell::radialContactStress() const
{
    return cylinder().contactNormalForce()/(2.0*pi*radius()*height());
}
}
