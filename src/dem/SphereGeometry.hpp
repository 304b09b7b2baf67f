// pi and the volume of a sphere, in one place for the couplings
// (porePressure's measurement spheres, coupling's particle-mesh map).
// Header only, no OpenFOAM types. Same expression as before the move
// (4/3 pi r r r, in that order), so results are bit-identical.
#pragma once

namespace dem
{
constexpr double pi = 3.14159265358979323846;

inline double sphereVolume(double r)
{
    return 4.0/3.0*pi*r*r*r;
}
}
