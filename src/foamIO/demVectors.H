/*---------------------------------------------------------------------------*\
Description
    The one conversion between the DEM's dem::Vec3 (Eigen) and OpenFOAM's
    vector, for every OpenFOAM-side file (foamIO, coupling, applications).

\*---------------------------------------------------------------------------*/

#ifndef demVectors_H
#define demVectors_H

#include "vector.H"
#include "dem/Vec3.hpp"

namespace Foam
{
namespace demIO
{

inline dem::Vec3 toVec3(const vector& v) { return dem::Vec3(v.x(), v.y(), v.z()); }
inline vector toVector(const dem::Vec3& v) { return vector(v.x(), v.y(), v.z()); }

} // End namespace demIO
} // End namespace Foam

#endif
