/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::stabilityEstimate

Description
    Measures meshDarcy's fluid stiffness (fluidStiffness) on the current
    configuration (mesh, porosity): the cell mode 2 sqrt(Kf/(n rho_s))/h,
    h = V/(largest face area), the largest over the cells; and the
    one-ball stiffness k_f: up to 32 balls, each displaced by +-0.2 r along
    x, y, z on a probe map of its own, the solid it moves across faces
    raising p by Kf dVs/(n V) and the pressure pushing it back. Its limits()
    are what the solver is to apply (fluidStiffness::limits()).

SourceFiles
    stabilityEstimate.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_stabilityEstimate_H
#define poroDem_stabilityEstimate_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"

#include "darcyPressure.H"
#include "fluidStiffness.H"

#include "dem/World.hpp"

namespace Foam
{
namespace poroDem
{

class stabilityEstimate
{
    const fvMesh& mesh_;
    //- particleMeshMap entries of the probe's map (the coupling's)
    const dictionary mapDict_;

public:

    stabilityEstimate(const fvMesh& mesh, const dictionary& mapDict);

    //- The water's stiffness now (p, porosity of fluid; the mesh as it is)
    fluidStiffness stiffness(const dem::World& world, const darcyPressure& fluid) const;
};

} // End namespace poroDem
} // End namespace Foam

#endif
