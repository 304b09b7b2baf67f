// The numerical triaxial apparatus of the reference paper (Fig. 3): a bottom
// plate at z = 0 (normal +z), a top plate at z = H (normal -z) and a cylinder
// of radius D/2 about the z axis with the particles inside. Stresses are
// compression-positive and taken from what the walls receive, which includes
// any pore-pressure force a coupling adds to the walls (so they are TOTAL
// stresses when a fluid is present).
#pragma once

#include "dem/World.hpp"

#include <vector>

namespace lab
{
struct CellGeometry
{
    double diameter = 0.10;  // [m]
    double height = 0.20;    // [m]
};

class TriaxialCell
{
public:
    // Adds the three walls to `world` with the given contact law.
    TriaxialCell(dem::World& world, const CellGeometry& geometry, const dem::ContactModel& wallContact);

    dem::PlaneWall& bottom() const;
    dem::PlaneWall& top() const;
    dem::CylinderWall& cylinder() const;

    double bottomZ() const;
    double topZ() const;
    double height() const { return topZ() - bottomZ(); }
    double radius() const;
    double volume() const;  // pi R^2 H

    // Mean of the two plates' normal forces over pi R^2 [Pa].
    double axialStress() const;
    // Cylinder normal force over 2 pi R H [Pa].
    double radialStress() const;
    // The same of the contacts alone (without a coupling's load on the
    // walls): the effective stresses the skeleton carries at the walls.
    double axialContactStress() const;
    double radialContactStress() const;

    // Area of each of the world's walls (world.walls order): pi R^2 for the
    // plates, 2 pi R H for the cylinder, 0 for any other wall.
    std::vector<double> wallAreas() const;

    dem::World& world() const { return world_; }

private:
    dem::World& world_;
    std::size_t bottom_, top_, cylinder_;  // wall indices in world.walls
};
}
