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
    - constant/couplingProperties selects the pore-pressure coupling
      (`couplingModel none | constantVolume;`);
    - constant/loadingProperties lists the stages (isotropicConsolidation,
      triaxialShear) and the output interval of
      postProcessing/triaxial/0/triaxial.dat; a summary dictionary
      postProcessing/triaxial/summary is written at the end.

SourceFiles
    triaxialIO.C

\*---------------------------------------------------------------------------*/

#ifndef triaxialIO_H
#define triaxialIO_H

#include "dictionary.H"
#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"

#include "laboratory/Specimen.hpp"
#include "laboratory/TriaxialTest.hpp"

#include <memory>
#include <vector>

namespace Foam
{
namespace demIO
{

//- The cell of a `type triaxialCell` wall entry.
lab::CellGeometry readCellGeometry(const dictionary& dict);

//- specimenCoeffs of `particles { type specimen; }`.
lab::SpecimenSpec readSpecimenSpec(const dictionary& particles);

//- The coupling named in constant/couplingProperties (none if absent).
//  measurementSphere reads measurementSphereCoeffs (all five entries
//  required) and prints the limit of the explicit Darcy exchange on the
//  world's current configuration.
std::unique_ptr<lab::PorePressureCoupling> readCoupling(const Time& runTime, const dem::World& world);

//- The stages of constant/loadingProperties, in order.
std::vector<std::unique_ptr<lab::Stage>> readStages
(
    const dictionary& loading,
    lab::TriaxialCell& cell,
    lab::PorePressureCoupling& coupling
);

//- postProcessing/triaxial: the table of the shearing stage and the summary.
class triaxialOutput
{
    const Time& runTime_;
    fileName dir_;
    autoPtr<OFstream> table_;
    std::vector<lab::TriaxialState> history_;

public:

    explicit triaxialOutput(const Time& runTime);

    //- Append one row (and keep it for the summary).
    void write(const lab::TriaxialState& s);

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
