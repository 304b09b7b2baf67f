// Basic vector type of the DEM core: Eigen's fixed-size 3-vector (no alignment
// requirements, so it can live in std::vector without an aligned allocator).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace dem
{
using Vec3 = Eigen::Vector3d;
}
