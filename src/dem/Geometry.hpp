// pi and the sphere volume, in one place for every layer (src/dem and
// above; OpenFOAM code may use constant::mathematical::pi, the same double).
#pragma once

namespace dem
{
inline constexpr double pi = 3.14159265358979323846;

// 4/3 pi r^3, evaluated left to right as everywhere before (bit-identical)
inline constexpr double sphereVolume(double r) { return 4.0/3.0*pi*r*r*r; }
}
