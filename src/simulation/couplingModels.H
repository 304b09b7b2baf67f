/*---------------------------------------------------------------------------*\
Namespace
    Foam::poroDem

Description
    The one table of pore-pressure couplings: `couplingModel` of
    constant/couplingProperties selects a row, name -> reader + factory.
    A new coupling is one row in couplingModels.C (and its class).

        none               dry / drained (also without couplingProperties)
        constantVolume     undrained by constant volume (Ng & Dobry)
        measurementSphere  paper mode (Okada & Ochiai 2007)
        meshDarcy          Darcy flow on the mesh (needs an fvMesh)

    An unknown name stops with the valid ones listed.

SourceFiles
    couplingModels.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_couplingModels_H
#define poroDem_couplingModels_H

#include "fvMesh.H"
#include "IOdictionary.H"
#include "Time.H"
#include "wordList.H"

#include "demOutput.H"
#include "dem/World.hpp"
#include "laboratory/Coupling.hpp"
#include "laboratory/TriaxialCell.hpp"

#include <memory>

namespace Foam
{
namespace poroDem
{

//- What a coupling is built from
struct couplingInput
{
    //- constant/couplingProperties (an empty dictionary without the file)
    const dictionary& dict;
    Time& runTime;
    //- The mesh as an fvMesh when the model needs one (else null)
    fvMesh* mesh;
    const dem::World& world;
    //- The triaxial cell (null: a static scene)
    const lab::TriaxialCell* cell;
};

//- One row of the table
struct couplingModel
{
    word name;
    //- The solver reads the mesh as an fvMesh (system/fvSchemes, fvSolution)
    bool needsFvMesh;
    //- The coupling is a lab::UndrainedLoading (isotropicConsolidation with
    //  drained no), for the message of a stage that needs one
    bool undrainedLoading;
    //- It runs in a parallel run (poroDemFoam -parallel): its quantities are
    //  local to each rank's particles or reduced over the ranks
    bool parallel;
    //- Reads and checks its entries of dict, builds the coupling
    std::unique_ptr<lab::PorePressureCoupling> (*create)(const couplingInput&);
    //- Optional (null: none): the coupling's own output at write times
    void (*connectOutput)(lab::PorePressureCoupling&, demIO::demOutput&, const dem::World&);
};

//- The table
const std::vector<couplingModel>& couplingModels();

//- The names of the rows (for messages), and of those with undrainedLoading
wordList couplingModelNames();
wordList undrainedLoadingCouplings();

//- The row that dict (constant/couplingProperties, null if absent: none)
//  selects; an unknown name is refused listing the valid ones
const couplingModel& selectCouplingModel(const dictionary* dict);

} // End namespace poroDem
} // End namespace Foam

#endif
