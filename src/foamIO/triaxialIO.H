/*---------------------------------------------------------------------------*\
Namespace
    Foam::demIO

Description
    The triaxial laboratory in a case directory:
    - `walls { cell { type triaxialCell; diameter 0.1; height 0.2; } }` in
      demProperties adds the bottom plate, top plate and cylinder;
    - `particles { type specimen; specimenCoeffs { ... } }` generates the
      specimen inside it (after the paper: N from the packed void ratio,
      random insertion at a reduced radius, radius growth with relaxation);
    - the reader of couplingModel measurementSphere (the table of
      couplings is src/simulation/couplingModels.C);
    - constant/loadingProperties lists the stages (isotropicConsolidation,
      anisotropicConsolidation, oedometricLoading, triaxialShear,
      cyclicTriaxial; isotropicConsolidation with `drained no;` is an
      undrained isotropic loading with the coupling's fluid on) and the
      output interval of postProcessing/triaxial/0/triaxial.dat (the end of
      each consolidation stage: consolidation.dat; a cyclic stage's cycles:
      cycles.dat); a summary dictionary postProcessing/triaxial/summary is
      written at the end.

SourceFiles
    triaxialIO.C
    stageModels.C

\*---------------------------------------------------------------------------*/

#ifndef triaxialIO_H
#define triaxialIO_H

#include "dictionary.H"
#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"

#include "laboratory/CyclicTriaxialStage.hpp"
#include "laboratory/Specimen.hpp"
#include "laboratory/TriaxialTest.hpp"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace demIO
{

//- The cell of a `type triaxialCell` wall entry.
lab::CellGeometry readCellGeometry(const dictionary& dict);

//- specimenCoeffs of `particles { type specimen; }`.
lab::SpecimenSpec readSpecimenSpec(const dictionary& particles);

//- couplingModel measurementSphere of constant/couplingProperties (dict):
//  reads measurementSphereCoeffs (all five entries required), prints the
//  limit of the explicit Darcy exchange on the world's current
//  configuration, and refuses a DEM step above the limit of the water
//  spring (MeasurementSphereCoupling::waterSpringLimit; the cell, if any,
//  gives the porosity for waterStrain pores). A reader of the table of
//  couplings (src/simulation/couplingModels.C).
std::unique_ptr<lab::PorePressureCoupling> newMeasurementSphereCoupling
(
    const dictionary& dict,
    const Time& runTime,        // constant/transportProperties: the water
    const dem::World& world,
    const lab::TriaxialCell* cell
);

//- What a stage is built from: its sub-dictionary of loadingProperties
//  stages, the cell, the coupling, and the couplings that can couple an
//  undrained isotropic loading (for messages)
struct stageInput
{
    const dictionary& dict;
    lab::TriaxialCell& cell;
    lab::PorePressureCoupling& coupling;
    const wordList& undrainedCouplings;
};

//- A stage type: its name (`type` in loadingProperties) and its reader,
//  which checks the entries and builds it
struct stageModel
{
    word name;
    std::unique_ptr<lab::Stage> (*create)(const stageInput&);
};

//- The one table of stage types (stageModels.C; a new stage: one row there)
const std::vector<stageModel>& stageModels();

//- The stages of constant/loadingProperties, in order (an unknown type
//  lists the valid ones).
std::vector<std::unique_ptr<lab::Stage>> readStages
(
    const dictionary& loading,
    lab::TriaxialCell& cell,
    lab::PorePressureCoupling& coupling,
    const wordList& undrainedCouplings
);

//- Where a run of loading stages is, for a restart: written with the world's
//  restart files as <time>/uniform/poroDemStages (a dictionary, 17 digits).
struct stageProgress
{
    //- Index of the stage being run (the number of stages when all are done)
    label stage = 0;
    //- The stage has started (its state is in stageState)
    bool started = false;
    //- Its type (checked against loadingProperties on a restart)
    word stageType;
    //- The stage's step() has returned true (its last table row and
    //  end-of-stage output are still to come)
    bool done = false;
    //- Time of the next row of the triaxial table
    scalar nextOutput = 0;
    //- Rows of the triaxial table written so far (kept on a restart)
    label tableRows = 0;
    //- For the summary
    scalar voidRatioPacked = -1;
    scalar voidRatioInitial = -1;
    scalar wallClockConsolidation = 0;
    scalar wallClockShear = 0;
    lab::RestartState stageState;
};

void writeStageProgress(const fileName& uniformDir, const stageProgress& p);

//- False if <uniformDir>/poroDemStages does not exist.
bool readStageProgress(const fileName& uniformDir, stageProgress& p);

//- postProcessing/triaxial: the table of the shearing stage and the summary.
//  A run that continues from a written time keeps the first keepRows rows
//  of 0/triaxial.dat (those written before that time; keepRows >= 0) and
//  appends to it, so the table stays one file over restarts. In a parallel
//  run the master writes the files of the case (as OpenFOAM's function
//  objects do); the measurements written are already global.
class triaxialOutput
{
    const Time& runTime_;
    //- <case>/postProcessing/triaxial, also in a parallel run
    fileName dir_;
    //- Only the master writes (every rank keeps the history: the stages'
    //  state and the restart's row count are the same on every rank)
    const bool writes_;
    mutable autoPtr<OFstream> table_;
    autoPtr<OFstream> consolidation_;
    std::vector<lab::TriaxialState> history_;
    //- Rows of a continued run's table, until it is rewritten
    mutable std::vector<std::string> kept_;
    //- The cyclic stage of the run (null: none), for cycles.dat and the summary
    const lab::CyclicTriaxialStage* cyclic_ = nullptr;
    std::size_t cyclesWritten_ = 0;

    //- The cyclic stage's entries of the summary
    void writeCyclicSummary(Ostream& os) const;

    //- Open 0/triaxial.dat (truncated) with the kept rows
    void openTable() const;

public:

    explicit triaxialOutput(const Time& runTime, label keepRows = -1);

    ~triaxialOutput();

    //- Rows written so far (including those kept)
    label rows() const { return label(history_.size()); }

    //- Append one row (and keep it for the summary).
    void write(const lab::TriaxialState& s);

    //- One row of postProcessing/triaxial/0/consolidation.dat: the state
    //  at the end of isotropicConsolidation stage number `stage` (volume,
    //  void ratio, porosity, wall stresses, pore pressure) at full precision
    void writeConsolidation
    (
        label stage,
        const lab::ConsolidationStage& c,
        const lab::TriaxialCell& cell
    );

    //- postProcessing/triaxial/0/cycles.dat of a cyclicTriaxial stage, one
    //  row per finished cycle: rewritten whole (a small file) when a cycle
    //  has finished since the last call, so that it always matches the
    //  stage's restart state; final (the stage's end): with the cycle the
    //  stage stopped in (complete 0 if it is not a full period). The stage
    //  is then also summarised by writeSummary.
    void writeCycles(const lab::CyclicTriaxialStage& stage, bool final = false);

    //- Write the summary dictionary.
    void writeSummary
    (
        label nParticles,
        scalar voidRatioPacked,
        scalar voidRatioInitial,
        const word& couplingModel,
        scalar wallClockConsolidation,
        scalar wallClockShear
    ) const;

    const std::vector<lab::TriaxialState>& history() const { return history_; }
};

} // End namespace demIO
} // End namespace Foam

#endif
