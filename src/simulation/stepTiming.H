/*---------------------------------------------------------------------------*\
Description
    The report of demProperties `timing yes`: the wall-clock totals of the
    parts of a step (simulation::step) and of the coupling's own update
    (e.g. meshDarcy's fluid step: mesh motion, mapping, solve, forces), one
    `name: value unit` line each, in postProcessing/timing/<startTime>/timing.dat
    and in the log (read by benchmarks/coupledStep and the studies).

SourceFiles
    stepTiming.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_stepTiming_H
#define poroDem_stepTiming_H

#include "Time.H"
#include "dem/PhaseTimers.hpp"

namespace Foam
{
namespace poroDem
{

void writeStepTiming(const Time& runTime, const dem::PhaseTimers& step, const dem::PhaseTimers* coupling);

} // End namespace poroDem
} // End namespace Foam

#endif
