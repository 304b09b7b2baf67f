/*---------------------------------------------------------------------------*\
Namespace
    Foam::poroDem

Description
    Creation of the pore-pressure coupling named in constant/couplingProperties
    when the couplings that solve on the mesh are available: meshDarcy is
    built here (it needs the fvMesh), every other name is delegated to
    demIO::readCoupling (src/foamIO, which knows nothing of this library).
    An unknown name lists all valid ones, meshDarcy included.

SourceFiles
    meshCouplingIO.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_meshCouplingIO_H
#define poroDem_meshCouplingIO_H

#include "fvMesh.H"
#include "Time.H"
#include "wordList.H"

#include "dem/World.hpp"
#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>

namespace Foam
{
namespace poroDem
{

//- lab::couplingModelNames() and meshDarcy
wordList couplingModelNames();

//- True if constant/couplingProperties selects a coupling that solves on
//  the mesh (meshDarcy): the solver then reads the mesh as an fvMesh
//  (system/fvSchemes and fvSolution needed), otherwise as a polyMesh.
bool couplingNeedsFvMesh(const Time& runTime);

//- The coupling of constant/couplingProperties (none if absent).
//  meshDarcy needs the fvMesh; with a triaxial cell it couples the
//  undrained stages, without one (cell null: a static scene of plane walls)
//  it is active from the first step. mesh may be null for the other models.
std::unique_ptr<lab::PorePressureCoupling> readCoupling
(
    Time& runTime,
    fvMesh* mesh,
    const dem::World& world,
    const lab::TriaxialCell* cell
);

} // End namespace poroDem
} // End namespace Foam

#endif
