/*---------------------------------------------------------------------------*\
Description
    One solver per case: <case>/.poroDemFoam.lock.

    Two solvers in the same case would interleave their time directories
    and tables. The lock is created atomically (O_CREAT|O_EXCL) and holds
    the owner's pid, host and process start time. A second run stops with
    a FatalError naming the lock and its holder; a lock whose holder is
    gone (same host, pid not alive or a reused pid) is a killed run's and is
    taken over with a warning. Released on every exit path: the end of
    main, exit() after a FatalError (std::atexit), and the terminating
    signals (a handler removes it and passes the signal on to the handler
    it replaced: OpenFOAM's sigInt/sigQuit/sigFpe/sigSegv, or the default).
    Signals that OpenFOAM turns into a normal stop (stopAtWriteNowSignal,
    writeNowSignal) are left to it: the run then ends through main. SIGKILL
    cannot be caught: that lock is stale and the next run takes it over.
    In a parallel run only the master rank holds it.

SourceFiles
    caseLock.C

\*---------------------------------------------------------------------------*/

#ifndef caseLock_H
#define caseLock_H

#include "fileName.H"

namespace Foam
{
namespace demIO
{

//- The lock's file name in the case directory
extern const char* const caseLockName;

//- Take the lock of caseDir (master rank only; FatalError if another live
//  run holds it) and arrange its release on every exit path.
void lockCase(const fileName& caseDir);

//- Remove the lock if this process holds it (idempotent, async-signal-safe).
void unlockCase();

} // End namespace demIO
} // End namespace Foam

#endif
