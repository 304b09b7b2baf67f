#include "stepTiming.H"
#include "OFstream.H"
#include "OSspecific.H"

namespace Foam
{
namespace poroDem
{

void writeStepTiming(const Time& runTime, const dem::PhaseTimers& step, const dem::PhaseTimers* coupling)
{
    // (a parallel run: the master's parts, in the case)
    if (!Pstream::master()) return;
    const fileName dir = runTime.globalPath()/"postProcessing"/"timing"/Time::timeName(runTime.startTime().value());
    mkDir(dir);
    OFstream os(dir/"timing.dat");
    os.precision(6);
    os  << "# poroDEM timing (demProperties timing yes): wall-clock per part;"
        << " <part>.total [s], <part>.calls, <part>.perCall [s]" << nl;
    Info<< nl << "Timing (" << (dir/"timing.dat") << "):" << nl;
    auto report = [&os](const dem::PhaseTimers& t)
    {
        for (std::size_t k = 0; k < t.size(); ++k)
        {
            const double perCall = t.count(k) ? t.seconds(k)/double(t.count(k)) : 0.0;
            const word n(t.name(k));
            os  << n << ".total: " << t.seconds(k) << " s" << nl
                << n << ".calls: " << label(t.count(k)) << nl
                << n << ".perCall: " << perCall << " s" << nl;
            Info<< "    " << n << ": " << t.seconds(k) << " s in " << label(t.count(k))
                << " calls, " << perCall << " s per call" << nl;
        }
    };
    report(step);
    if (coupling) report(*coupling);
}

} // End namespace poroDem
} // End namespace Foam
