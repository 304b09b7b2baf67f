#include "restartState.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <fcntl.h>
#include <unistd.h>

#include <fstream>
#include <string>

namespace Foam
{
namespace demIO
{

const char* const restartCompleteMarker = "poroDemRestart.complete";

const char* const startOverHint =
    "To start a new run deliberately, set `startFrom startTime; startTime 0;` in"
    " system/controlDict (this overwrites postProcessing/ and the time directories),"
    " or remove the time directories after 0";

namespace
{
// The restart files every complete state has (the marker lists the others).
const wordList baseFiles{"demParticles.dat", "demWalls.dat", "demContacts.dat"};

// fsync of a file or directory: the marker must not reach the disk before
// the files it vouches for (a power cut; a killed process needs no sync).
void sync(const fileName& path, bool directory = false)
{
    const int fd = ::open(path.c_str(), O_RDONLY | (directory ? O_DIRECTORY : 0));
    if (fd < 0) return;
    ::fsync(fd);
    ::close(fd);
}

// The files a marker lists (its non-comment lines); false without one.
bool readMarker(const fileName& uniformDir, wordList& files)
{
    std::ifstream in(uniformDir/restartCompleteMarker);
    if (!in) return false;
    DynamicList<word> names;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line[0] == '/') continue;
        names.append(word(line, false));
    }
    files.transfer(names);
    return true;
}
}


void beginStateWrite(const fileName& uniformDir)
{
    const fileName marker = uniformDir/restartCompleteMarker;
    if (isFile(marker, false)) rm(marker);
    // A parallel run: every rank's marker is gone before any rank writes its
    // part, so a time whose markers are all there has every part of this
    // write (a kill in between leaves a marker missing, never a mixture of
    // this write's parts and an earlier write's of the same time).
    if (Pstream::parRun())
    {
        bool removed = !isFile(marker, false);
        reduce(removed, andOp<bool>());
    }
}


wordList stateFiles(const fileName& uniformDir)
{
    wordList files;
    readMarker(uniformDir, files);
    return files;
}


void markStateComplete(const fileName& uniformDir, const wordList& files)
{
    for (const word& f : files) sync(uniformDir/f);
    const fileName marker = uniformDir/restartCompleteMarker;
    const fileName tmp = marker + ".tmp";
    {
        std::ofstream os(tmp);
        os  << "# poroDEM: the restart state of this time is complete; written last, after these files\n";
        for (const word& f : files) os << f.c_str() << '\n';
        if (!os.flush())
        {
            FatalErrorInFunction << "Cannot write " << tmp << exit(FatalError);
        }
    }
    sync(tmp);
    if (!Foam::mv(tmp, marker))
    {
        FatalErrorInFunction << "Cannot rename " << tmp << " to " << marker << exit(FatalError);
    }
    sync(uniformDir, true);
}


fileName missingStatePart(const fileName& uniformDir, const wordList& alsoRequired)
{
    wordList files;
    if (!readMarker(uniformDir, files)) return uniformDir/restartCompleteMarker;
    for (const wordList* list : {&baseFiles, static_cast<const wordList*>(&files), &alsoRequired})
    {
        for (const word& f : *list)
        {
            if (!isFile(uniformDir/f, false)) return uniformDir/f;
        }
    }
    return fileName::null;
}


void selectCompleteStartTime(poroDemTime& runTime)
{
    if (runTime.controlDict().getOrDefault<word>("startFrom", "latestTime") != "latestTime") return;
    if (!(runTime.value() > 0)) return;

    const instantList times = Time::findTimes(runTime.path(), runTime.constant());
    std::string skipped;
    label nSkipped = 0;
    for (label i = times.size() - 1; i >= 0; --i)
    {
        const instant& t = times[i];
        if (t.value() > runTime.value()) continue;
        // A time <= 0 is a new run's initial state, not a continuation. A
        // write that was interrupted has no marker; a marker without a file
        // it lists is damage, not an interruption: checkContinuation stops.
        const bool initial = !(t.value() > 0);
        bool complete = initial || isFile(runTime.path()/t.name()/"uniform"/restartCompleteMarker, false);
        reduce(complete, andOp<bool>());
        if (!complete)
        {
            skipped += (nSkipped++ ? " " : "") + t.name();
            continue;
        }
        if (!nSkipped) return;
        // Only incomplete ones after the initial time: starting over would
        // overwrite the results, which only the user may decide.
        if (initial) break;
        WarningInFunction
            << "startFrom latestTime: skipping the incomplete time director"
            << (nSkipped > 1 ? "ies " : "y ") << skipped.c_str()
            << " (no uniform/" << restartCompleteMarker << ", which is written last:"
            << " a write was interrupted); continuing from the latest complete time "
            << t.name() << nl << endl;
        runTime.moveStartTime(t);
        return;
    }
    FatalErrorInFunction
        << "startFrom latestTime: no complete time directory to continue from in "
        << runTime.path() << " (incomplete: " << skipped.c_str() << ", each without uniform/"
        << restartCompleteMarker << ")." << nl << startOverHint
        << exit(FatalError);
}


void checkContinuation(const Time& runTime, const dictionary& demProperties)
{
    if (!(runTime.value() > 0)) return;
    const dictionary* particles = demProperties.findDict("particles");
    // An explicit read of a written state (older ones included): its reader
    // names what is missing.
    if (particles && particles->getOrDefault<word>("type", word::null) == "state") return;

    const word startFrom = runTime.controlDict().getOrDefault<word>("startFrom", "latestTime");
    if (!isDir(runTime.timePath()))
    {
        FatalErrorInFunction
            << "Start time " << runTime.timeName() << " (startFrom " << startFrom
            << "): there is no time directory " << runTime.timePath()
            << " to continue from. To continue, use startFrom latestTime or a written time." << nl
            << startOverHint << exit(FatalError);
    }
    // A case with loading stages needs their state too.
    wordList also;
    // (constant/ is the case's, also in a parallel run)
    if (isFile(runTime.globalPath()/runTime.constant()/"loadingProperties")) also.append("poroDemStages");
    const fileName missing = missingStatePart(runTime.timePath()/"uniform", also);
    if (missing.empty()) return;
    if (missing.name() == restartCompleteMarker)
    {
        FatalErrorInFunction
            << "Cannot continue from time " << runTime.timeName() << ": its restart state "
            << runTime.timePath()/"uniform" << " is incomplete (no " << missing
            << ", which is written last: the write was interrupted, or the state is not"
            << " poroDemFoam's). Continue from a complete time (startFrom latestTime skips"
            << " incomplete ones, or startTime <an earlier written time>)." << nl
            << startOverHint << exit(FatalError);
    }
    FatalErrorInFunction
        << "Cannot continue from time " << runTime.timeName() << ": the restart file "
        << missing << " is missing (the restart state is incomplete). Continue from"
        << " another written time (startTime <time>), or restore the file." << nl
        << startOverHint << exit(FatalError);
}

} // End namespace demIO
} // End namespace Foam
