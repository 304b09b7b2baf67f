#include "caseLock.H"
#include "error.H"
#include "Pstream.H"
#include "sigStopAtWriteNow.H"
#include "sigWriteNow.H"

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace Foam
{
namespace demIO
{

const char* const caseLockName = ".poroDemFoam.lock";

namespace
{
// What the signal handler needs, set before it is installed.
char lockPath[4096] = {0};
volatile sig_atomic_t lockHeld = 0;
pid_t lockOwner = 0;

// The terminating signals handled, and the actions they replace.
const int handled[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGABRT, SIGSEGV, SIGFPE, SIGBUS, SIGPIPE};
struct sigaction previous[NSIG];

void onSignal(int sig)
{
    unlockCase();
    // Hand the signal on: OpenFOAM's handler (which ends the process its
    // way) or the default action, delivered when this handler returns.
    sigaction(sig, &previous[sig], nullptr);
    raise(sig);
}

void releaseAtExit() { unlockCase(); }

// Start time of a process (clock ticks after boot, /proc/<pid>/stat field
// 22): tells a reused pid from the lock's owner. 0 if unknown.
unsigned long long startTicks(pid_t pid)
{
    std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
    std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto paren = s.rfind(')');
    if (paren == std::string::npos) return 0;
    std::istringstream is(s.substr(paren + 2));
    std::string field;
    // fields 3 .. 21, then 22
    for (int k = 3; k < 22 && is >> field; ++k) {}
    unsigned long long t = 0;
    is >> t;
    return t;
}

std::string hostname()
{
    char buf[256] = {0};
    if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

std::string readAll(const char* path)
{
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct holder
{
    int64_t pid = -1;
    std::string host;
    unsigned long long started = 0;
};

holder parse(const std::string& text)
{
    holder h;
    std::istringstream is(text);
    std::string key;
    while (is >> key)
    {
        if (key == "pid") is >> h.pid;
        else if (key == "host") is >> h.host;
        else if (key == "started") is >> h.started;
        else is.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
    }
    return h;
}

bool alive(const holder& h)
{
    if (::kill(pid_t(h.pid), 0) != 0 && errno != EPERM) return false;
    // The same pid, but a different process since (the owner was killed)
    const unsigned long long now = startTicks(pid_t(h.pid));
    return !(h.started && now && now != h.started);
}

void installHandlers()
{
    for (const int sig : handled)
    {
        // OpenFOAM turns these into a stop with a write: the run ends
        // through main (atexit releases the lock).
        if (sig == sigStopAtWriteNow::signalNumber() || sig == sigWriteNow::signalNumber()) continue;
        struct sigaction old;
        if (sigaction(sig, nullptr, &old) != 0 || old.sa_handler == SIG_IGN) continue;
        struct sigaction action;
        std::memset(&action, 0, sizeof action);
        action.sa_handler = onSignal;
        sigemptyset(&action.sa_mask);
        sigaction(sig, &action, &previous[sig]);
    }
}
}


void unlockCase()
{
    if (lockHeld && ::getpid() == lockOwner)
    {
        lockHeld = 0;
        ::unlink(lockPath);
    }
}


void lockCase(const fileName& caseDir)
{
    if (!Pstream::master()) return;
    const fileName path = caseDir/caseLockName;
    if (path.size() >= sizeof lockPath)
    {
        FatalErrorInFunction << "Case path too long for the lock file: " << path << exit(FatalError);
    }
    const pid_t me = ::getpid();
    const std::string myHost = hostname();
    std::ostringstream content;
    content << "pid " << me << "\nhost " << myHost << "\nstarted " << startTicks(me)
            << "\n# poroDemFoam runs in this case; removed when it ends\n";
    const std::string text = content.str();

    for (int attempt = 0; attempt < 20; ++attempt)
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
        if (fd >= 0)
        {
            const bool ok = ::write(fd, text.data(), text.size()) == ssize_t(text.size());
            ::fsync(fd);
            ::close(fd);
            std::strcpy(lockPath, path.c_str());
            lockOwner = me;
            lockHeld = 1;
            std::atexit(releaseAtExit);
            installHandlers();
            if (!ok)
            {
                FatalErrorInFunction << "Cannot write the lock file " << path << exit(FatalError);
            }
            return;
        }
        if (errno != EEXIST)
        {
            FatalErrorInFunction
                << "Cannot create the lock file " << path << ": " << std::strerror(errno)
                << exit(FatalError);
        }
        const std::string held = readAll(path.c_str());
        const holder h = parse(held);
        if (h.pid <= 0 || h.host.empty())
        {
            // Being written by a run starting right now, or not a lock
            if (attempt < 5)
            {
                ::usleep(100000);
                continue;
            }
            FatalErrorInFunction
                << "The case is locked by " << path << ", which does not say which process holds it."
                << " Remove it if no poroDemFoam runs in " << caseDir << exit(FatalError);
        }
        if (h.host != myHost)
        {
            FatalErrorInFunction
                << "Another poroDemFoam may run in this case: the lock " << path << " is held by pid "
                << h.pid << " on host " << h.host.c_str() << " (not checkable from " << myHost.c_str()
                << "). Remove it if no solver runs there." << exit(FatalError);
        }
        if (alive(h))
        {
            FatalErrorInFunction
                << "Another poroDemFoam runs in this case: the lock " << path << " is held by pid "
                << h.pid << " on host " << h.host.c_str() << ". Two solvers in one case would"
                << " interleave their time directories: wait for it to end or stop it"
                << " (a lock left by a killed run is taken over automatically)." << exit(FatalError);
        }
        // Stale: set it aside under a name of ours, and check that what was
        // set aside is still the dead run's (not a lock just taken by a run
        // that took it over first, which is put back).
        const std::string aside = path + ".stale." + std::to_string(me);
        if (std::rename(path.c_str(), aside.c_str()) != 0) continue;
        if (readAll(aside.c_str()) != held)
        {
            if (::link(aside.c_str(), path.c_str()) == 0) ::unlink(aside.c_str());
            continue;
        }
        ::unlink(aside.c_str());
        WarningInFunction
            << "Taking over the stale lock " << path << " of pid " << h.pid << " on host "
            << h.host.c_str() << ", which no longer runs (a killed run)" << endl;
    }
    FatalErrorInFunction << "Cannot take the lock " << path << exit(FatalError);
}

} // End namespace demIO
} // End namespace Foam
