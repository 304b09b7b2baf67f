/*---------------------------------------------------------------------------*\
Description
    The DEM's spatial decomposition of a parallel run, from
    system/decomposeParDict (the dictionary decomposePar reads for the mesh):

        numberOfSubdomains  2;          // must be the number of ranks
        method              simple;     // the only one the DEM knows
        simpleCoeffs        { n (2 1 1); }

    The DEM splits the bounding box of the particles as built at the start
    (every rank generates or reads the whole set) into n[0] x n[1] x n[2]
    equal boxes, rank ix + n[0]*(iy + n[1]*iz) (dem/Decomposition.hpp); the
    outer boxes reach to infinity, so no particle is ever without an owner.
    The mesh's decomposition is decomposePar's own: the two are not
    co-located in this version (doc/parallel.md).

SourceFiles
    demDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_demDecomposition_H
#define poroDem_demDecomposition_H

#include "Time.H"
#include "dem/Decomposition.hpp"
#include "dem/Error.hpp"
#include "dem/World.hpp"

namespace Foam
{
namespace poroDem
{

//- Read and check system/decomposeParDict against the ranks of this run;
//  the box is that of the particles of `world` (the whole set).
dem::BoxDecomposition readDemDecomposition(const Time& runTime, const dem::World& world);

} // End namespace poroDem
} // End namespace Foam

#endif
