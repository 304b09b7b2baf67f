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
                                (isotropicConsolidation, triaxialShear);
                                without it the scene runs to endTime

    One DEM step is World::step() (src/dem/World.cpp); a stage decides when
    it is finished. Output: lagrangian cloud + text state at write times and
    at the end of every stage, postProcessing/dem/<startTime>/dem.dat,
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
#include "IOdictionary.H"
#include "polyMesh.H"
#include "fvMesh.H"
#include "clockTime.H"

#include "caseLock.H"
#include "demDictionaries.H"
#include "demGuard.H"
#include "restartState.H"
#include "demOutput.H"
#include "triaxialIO.H"
#include "meshCouplingIO.H"
#include "meshDarcyCoupling.H"

#include "dem/Error.hpp"
#include <cstdio>
#include "laboratory/StageRolling.hpp"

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
    #include "createScene.H"

    try
    {
        if (stages.empty())
        {
            // Free run of the scene to endTime
            while (runTime.run())
            {
                ++runTime;
                world.step();
                output.progress();
                if (runTime.writeTime())
                {
                    output.writeLog();
                    output.writeFields();
                }
            }
        }
        // A continued run starts at the stage it was in.
        for (std::size_t k = std::size_t(progress.stage); k < stages.size(); ++k)
        {
            #include "runStage.H"
        }
        if (stoppedAtEndTime)
        {
            output.writeLog();
            output.writeFields();
            WarningInFunction
                << "endTime " << runTime.endTime().value() << " s reached before stage "
                << progress.stage + 1 << " (" << stages[progress.stage]->type() << ") finished: "
                << stages[progress.stage]->status().c_str() << nl
                << "    The state at t = " << world.time() << " s is written to " << runTime.timeName()
                << "/uniform; to continue, increase endTime in system/controlDict and run again"
                << " with startFrom latestTime" << endl;
        }
    }
    catch (const dem::Error& e)
    {
        // Results written so far stay valid; say what went wrong.
        FatalErrorInFunction
            << "DEM step " << label(world.stepCount()) << " at t = " << world.time()
            << " s: " << e.what() << exit(FatalError);
    }

    if (stages.empty()) output.progress(true);
    if (triaxial)
    {
        triaxial->writeSummary
        (
            label(world.particles.size()),
            progress.voidRatioPacked,
            progress.voidRatioInitial,
            coupling->type(),
            progress.wallClockConsolidation,
            progress.wallClockShear
        );
        Info<< "Summary written to postProcessing/triaxial/summary" << nl;
    }
    Info<< nl << "End" << nl << endl;
    return 0;
}
