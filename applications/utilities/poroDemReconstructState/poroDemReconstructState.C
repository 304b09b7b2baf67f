/*---------------------------------------------------------------------------*\
Application
    poroDemReconstructState

Description
    Merges the restart state of a parallel poroDemFoam run, one part per
    processor directory (processor<k>/<t>/uniform: rank k's particles, the
    contact rows it owns, the walls; dem/Restart.hpp), into <t>/uniform in
    the serial format, from which a serial run continues. Run it after
    reconstructPar, which copies processor0's uniform directory (a part)
    into <t>/uniform: the other files there (demWalls.dat, poroDemStages,
    meshDarcyStateWhole ...) stay as reconstructPar copied them; a time
    without <t>/uniform gets processor0's copied first. Every part must be
    complete (uniform/poroDemRestart.complete); the merged directory gets
    its own marker last. A state that is already whole (a decomposed serial
    one) is left as it is.

Usage
    poroDemReconstructState [-time <ranges> | -latestTime | -withZero ...]
    (times as reconstructPar selects them: of processor0, 0 excluded)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "timeSelector.H"
#include "OSspecific.H"
#include "fileOperation.H"

#include "restartState.H"
#include "dem/Error.hpp"
#include "dem/Restart.hpp"

using namespace Foam;

int main(int argc, char* argv[])
{
    argList::addNote
    (
        "Merge the per-processor parts of poroDemFoam's restart state"
        " (processor*/<time>/uniform) into <time>/uniform, for a serial run"
    );
    timeSelector::addOptions(false, true);
    argList::noParallel();
    #include "setRootCase.H"
    #include "createTime.H"

    const label nProcs = fileHandler().nProcs(args.path());
    if (!nProcs)
    {
        FatalErrorInFunction
            << "No processor* directories in " << args.path() << exit(FatalError);
    }
    const Time proc0(Time::controlDictName, args.rootPath(), args.caseName()/"processor0");
    const instantList times = timeSelector::select(proc0.times(), args);

    // First every selected time is checked (all parts there and complete),
    // then merged: a refused time leaves the case as it was.
    DynamicList<instant> toMerge;
    for (const instant& t : times)
    {
        const fileName part0 = args.path()/"processor0"/t.name()/"uniform";
        if (!isFile(part0/"demParticles.dat")) continue;
        const dem::RestartPart h = dem::restartPart(part0);
        if (h.parts == 0)
        {
            Info<< "Time " << t.name() << ": " << part0 << " holds a whole state (not parts): left as it is" << nl;
            continue;
        }
        if (h.parts != nProcs)
        {
            FatalErrorInFunction
                << part0/"demParticles.dat" << " is part 0 of " << h.parts << " but the case has "
                << nProcs << " processor directories" << exit(FatalError);
        }
        for (label k = 0; k < nProcs; ++k)
        {
            const fileName dir = args.path()/("processor" + Foam::name(k))/t.name()/"uniform";
            const fileName missing = demIO::missingStatePart(dir);
            if (!missing.empty())
            {
                FatalErrorInFunction
                    << "Time " << t.name() << ": the restart state part " << dir << " is incomplete (no "
                    << missing << ": the write was interrupted, or the file was removed). Merge complete"
                    << " times only (-time <t>)." << exit(FatalError);
            }
        }
        toMerge.append(t);
    }

    label merged = 0;
    for (const instant& t : toMerge)
    {
        const fileName part0 = args.path()/"processor0"/t.name()/"uniform";
        const fileName out = args.path()/t.name()/"uniform";
        if (!isDir(out))
        {
            mkDir(out.path());
            cp(part0, out.path());
        }
        demIO::beginStateWrite(out);
        std::size_t n = 0;
        try
        {
            n = dem::mergeRestartParts(part0, out);
        }
        catch (const dem::Error& e)
        {
            FatalErrorInFunction << e.what() << exit(FatalError);
        }
        demIO::markStateComplete(out, demIO::stateFiles(part0));
        Info<< "Time " << t.name() << ": merged the " << nProcs << " parts of the restart state, "
            << label(n) << " particles, into " << out << nl;
        ++merged;
    }
    if (!merged)
    {
        Info<< "No restart state parts to merge in the selected times" << nl;
    }
    Info<< "End" << nl;
    return 0;
}
