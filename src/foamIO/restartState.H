/*---------------------------------------------------------------------------*\
Description
    Complete or incomplete restart states, and the choice of the start time.

    A time's restart state (<time>/uniform: demParticles.dat, demWalls.dat,
    demContacts.dat, poroDemStages, meshDarcyState, beside the mesh fields
    and the cloud) is written as several files; a run killed while writing
    them leaves a mixture. demOutput::writeFields removes the marker
    uniform/poroDemRestart.complete first and writes it last, listing the
    restart files it wrote, after they are on disk (fsync). So:
    - a directory with the marker and every file it lists is complete;
    - any other is incomplete and is never continued from:
      selectCompleteStartTime skips it (startFrom latestTime, with a
      warning), checkContinuation stops the run (FatalError naming the
      missing file and how to start over deliberately).
    In a parallel run the rule holds for every processor* directory (each
    rank checks its own; a time is complete when it is on every rank). Each
    rank's directory holds its part of the state (dem/Restart.hpp); the
    ranks remove their markers together before any part is written, so
    complete markers on every rank mean every part is of the same write.

SourceFiles
    restartState.C

\*---------------------------------------------------------------------------*/

#ifndef restartState_H
#define restartState_H

#include "Time.H"
#include "wordList.H"

namespace Foam
{
namespace demIO
{

//- The marker's file name in <time>/uniform
extern const char* const restartCompleteMarker;

//- Time that can move its start time back (OpenFOAM's Time fixes it when
//  it reads controlDict; write times count from it).
class poroDemTime
:
    public Time
{
public:

    poroDemTime(const word& controlDictName, const argList& args)
    :
        Time(controlDictName, args)
    {}

    //- Start from the written time t (an earlier one than controlDict chose)
    void moveStartTime(const instant& t)
    {
        startTime_ = t.value();
        startTimeIndex_ = 0;
        setTime(t, 0);
    }
};

//- Start of a write of uniformDir's restart state: the marker goes first
//  (a crash from here on leaves the directory recognisably incomplete); in
//  a parallel run on every rank before any rank goes on (a barrier).
void beginStateWrite(const fileName& uniformDir);

//- The files the marker of uniformDir lists (empty without a marker)
wordList stateFiles(const fileName& uniformDir);

//- End of it: the files (names in uniformDir) are synced to disk, then the
//  marker listing them is written and synced.
void markStateComplete(const fileName& uniformDir, const wordList& files);

//- Empty if uniformDir's state is complete, else what is missing (the
//  marker or a file it lists, as a path).
fileName missingStatePart(const fileName& uniformDir, const wordList& alsoRequired = wordList());

//- startFrom latestTime: an incomplete latest time directory (no marker: an
//  interrupted write) is skipped with a warning naming it, back to the latest complete one (or to a time
//  <= 0, a new run); FatalError when none is left. Call right after the
//  Time is created, before anything is read at the start time.
void selectCompleteStartTime(poroDemTime& runTime);

//- A start time > 0 continues the run from its restart state, which must
//  be there and complete (FatalError naming the missing directory or file
//  and how to start a new run deliberately), unless demProperties reads a
//  state directory explicitly (particles { type state; }). Call before
//  anything is written.
void checkContinuation(const Time& runTime, const dictionary& demProperties);

//- How to start over deliberately (for messages)
extern const char* const startOverHint;

} // End namespace demIO
} // End namespace Foam

#endif
