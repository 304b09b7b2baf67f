/*---------------------------------------------------------------------------*\
Application
    poroDemFoam

Description
    DEM solver for saturated granular soils (poroDEM).

    constant/demProperties      particles (file, lattice or a generated
                                triaxial specimen), contact law, walls
    constant/couplingProperties pore-pressure coupling: none (dry/drained) |
                                constantVolume (undrained, Ng & Dobry) |
                                measurementSphere (paper mode) |
                                meshDarcy (Darcy flow on the mesh)
    constant/loadingProperties  optional: the stages of a triaxial test
                                (isotropicConsolidation, oedometricLoading,
                                triaxialShear); without it the scene runs
                                to endTime

    The run is a poroDem::simulation (src/simulation): one coupled step is
    simulation::step(), a stage decides when it is finished. Output:
    lagrangian cloud + text state at write times and at the end of every
    stage, postProcessing/dem/<startTime>/dem.dat,
    postProcessing/triaxial/0/triaxial.dat and postProcessing/triaxial/summary.

    Restart: a run whose start time (startFrom latestTime, or startTime) is a
    written time continues exactly from <time>/uniform (particles, contact
    histories, walls, time, the stage and its servo state); endTime reached
    before the last stage finished stops the run with that state written.
    A start time > 0 whose state is missing or incomplete (no
    uniform/poroDemRestart.complete, written last) stops the run before
    anything is written; startFrom latestTime skips incomplete directories.
    <case>/.poroDemFoam.lock keeps a second solver out of the case.

Usage
    poroDemFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"

#include "caseLock.H"
#include "demDictionaries.H"
#include "demGuard.H"
#include "restartState.H"
#include "simulation.H"

#include "dem/Error.hpp"
#include <cstdio>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("DEM solver for saturated granular soils (poroDEM)");
    demIO::reportEscapedDemErrors();
    // Line-buffered even into a file: a killed run keeps its last progress lines.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    #include "setRootCase.H"
    // (before Time, which traps on writeInterval 0)
    demIO::checkControlDict(args.path()/"system"/"controlDict");
    // createTime.H with a Time that can move its start time back
    Info<< "Create time\n" << endl;
    demIO::poroDemTime runTime(Time::controlDictName, args);
    // One solver per case, before anything is read or written; then the
    // start time: startFrom latestTime skips incomplete time directories.
    demIO::lockCase(runTime.globalPath());
    demIO::selectCompleteStartTime(runTime);

    // Every input read and checked, then the output opened
    poroDem::simulation sim(runTime);
    try
    {
        // Stage by stage (a continued run from the one it was in), or the
        // free run of the scene to endTime
        while (sim.nextStage())
        {
            while (!sim.stageDone() && sim.running())
            {
                sim.step();
            }
            sim.endStage();
        }
    }
    catch (const dem::Error& e)
    {
        // Results written so far stay valid; say what went wrong.
        FatalErrorInFunction
            << "DEM step " << label(sim.world().stepCount()) << " at t = " << sim.world().time()
            << " s: " << e.what() << exit(FatalError);
    }
    sim.end();

    Info<< nl << "End" << nl << endl;
    return 0;
}
