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
    are what the solver is to apply (fluidStiffness::limits()). A parallel
    run probes the same balls on every rank (by id) across the ranks' cells
    and takes maxima over the ranks: every rank gets the same limits.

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

    //- A ball probed: position, radius, density, mass
    struct probeBall { dem::Vec3 x; double radius, density, mass; };

    //- Up to 32 balls: serial, at equal strides of the storage order;
    //  parallel, of the ids over all ranks (the same on every rank)
    static std::vector<probeBall> probeBalls(const dem::Particles& P);

public:

    stabilityEstimate(const fvMesh& mesh, const dictionary& mapDict);

    //- The water's stiffness now (p, porosity of fluid; the mesh as it is)
    fluidStiffness stiffness(const dem::World& world, const darcyPressure& fluid) const;
};

} // End namespace poroDem
} // End namespace Foam

#endif
