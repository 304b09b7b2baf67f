/*---------------------------------------------------------------------------*\
Namespace
    Foam::poroDem

Description
    couplingModel meshDarcy in the table of couplings
    (src/simulation/couplingModels.C): its reader, which checks
    constant/couplingProperties and builds the coupling on the fvMesh, and
    the output it adds to a run (its fields, restart state and the pore
    pressure at the particles at write times).

SourceFiles
    meshCouplingIO.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshCouplingIO_H
#define poroDem_meshCouplingIO_H

#include "fvMesh.H"
#include "Time.H"

#include "demOutput.H"
#include "dem/World.hpp"
#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>

namespace Foam
{
namespace poroDem
{

//- couplingModel meshDarcy of dict (constant/couplingProperties). It needs
//  the fvMesh (null: refused, the case has no constant/polyMesh); with a
//  triaxial cell it couples the undrained stages, without one (cell null:
//  a static scene of plane walls) it is active from the first step.
std::unique_ptr<lab::PorePressureCoupling> newMeshDarcyCoupling
(
    const dictionary& dict,
    Time& runTime,
    fvMesh* mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
);

//- At write times: p, porosity, epsilonDot, Us on the mesh, the restart
//  state <time>/uniform/meshDarcyState and p at the particles
void connectMeshDarcyOutput
(
    lab::PorePressureCoupling& coupling,
    demIO::demOutput& output,
    const dem::World& world
);

} // End namespace poroDem
} // End namespace Foam

#endif
