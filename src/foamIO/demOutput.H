/*---------------------------------------------------------------------------*\
Class
    Foam::demIO::demOutput

Description
    Writes a DEM run the OpenFOAM way:
    - at write times, the particles as a lagrangian cloud (positions, d, U,
      omega, F, origId) that paraFoam/ParaView opens, when the case has a mesh;
    - at write times, the full state as text in <time>/uniform/ for exact
      restarts (dem/Restart.hpp): demParticles.dat (`id x y z radius v omega
      f`, also for scripts), demWalls.dat, demContacts.dat (neighbour list,
      contact histories, time, step count), and what setStateWriter adds
      (the stages' state);
    - every call of writeLog(), one row of postProcessing/dem/<startTime>/dem.dat
      (time, kinetic energy, contacts, max speed, wall normal forces), flushed
      so the data stay readable if a run stops early;
    - progress lines (step, time, percentage, ETA, key quantities).
    A coupling may add the pore pressure at each particle (cloud field p) and
    its own fields at write times (setParticlePressure, setFieldWriter).

SourceFiles
    demOutput.C

\*---------------------------------------------------------------------------*/

#ifndef demOutput_H
#define demOutput_H

#include "OFstream.H"
#include "Time.H"
#include "autoPtr.H"
#include "clockTime.H"
#include "polyMesh.H"
#include "wordList.H"

#include "dem/World.hpp"

#include <functional>
#include <vector>

namespace Foam
{
namespace demIO
{

class demOutput
{
    const Time& runTime_;
    const dem::World& world_;
    const polyMesh* mesh_;
    word cloudName_;
    autoPtr<OFstream> log_;
    clockTime clock_;
    label progressInterval_;
    label stepsAtStart_;
    std::function<bool(std::vector<double>&)> particlePressure_;
    std::function<wordList()> fieldWriter_;
    std::function<wordList(const fileName&)> stateWriter_;

    //- postProcessing/dem/<t0>/dem.dat, opened at the first row (a run that
    //  stops at start-up leaves an earlier run's log alone)
    void openLog();
    fileName logDir_;

    //- The particles as a lagrangian cloud (needs the mesh)
    void writeCloud(const polyMesh& cloudMesh) const;

public:

    //- mesh may be nullptr (no cloud output then).
    demOutput(const Time& runTime, const dem::World& world, const polyMesh* mesh,
              label progressInterval, const word& cloudName = "demCloud");

    //- Pore pressure at each particle for the cloud field p: f fills one
    //  value per particle and returns false when there is none (no p written).
    void setParticlePressure(std::function<bool(std::vector<double>&)> f)
    {
        particlePressure_ = std::move(f);
    }

    //- Called by writeFields(): a coupling's own fields of the current time;
    //  returns the restart files it wrote into <time>/uniform.
    void setFieldWriter(std::function<wordList()> f) { fieldWriter_ = std::move(f); }

    //- Called by writeFields() with <time>/uniform: the application's own
    //  restart state (loading stages); returns the files it wrote there.
    void setStateWriter(std::function<wordList(const fileName&)> f) { stateWriter_ = std::move(f); }

    //- Write particle state files for the current time (the cloud on
    //  cloudMesh if given, else on the mesh of the constructor): the restart
    //  state between the removal and the rewrite of its completion marker
    //  (restartState.H), which lists the restart files written.
    void writeFields(const polyMesh* cloudMesh = nullptr) const;

    //- Append one row to postProcessing/dem/<t0>/dem.dat.
    void writeLog();

    //- Print progress every progressInterval steps (and at the end).
    void progress(bool force = false) const;
};

} // End namespace demIO
} // End namespace Foam

#endif
