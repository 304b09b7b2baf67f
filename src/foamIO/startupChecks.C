// Checks of the scene as built, before the run (demDictionaries.H):
// controlDict's writeInterval (before Time), and how far walls, loading and
// gravity move things in one DEM step.
#include "demDictionaries.H"
#include "IOstreams.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "demGuard.H"
#include "triaxialIO.H"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

namespace Foam
{
namespace demIO
{

void checkControlDict(const fileName& path)
{
    // Before Time is constructed: Time's own check covers writeControl
    // timeStep only, writeInterval 0 traps (SIGFPE) in Time::readDict and a
    // negative one never writes. A file that does not parse is left to Time.
    if (!isFile(path)) return;
    IFstream is(path);
    const dictionary dict(is);
    if (!dict.found("writeInterval")) return;  // Time's default
    const scalar w = dict.get<scalar>("writeInterval");
    if (!(w > 0) || !std::isfinite(w))
    {
        FatalIOErrorInFunction(dict)
            << "writeInterval " << w << " in system/controlDict must be positive (the interval"
            << " of the particle output and restart files: time, or steps for writeControl timeStep)"
            << exit(FatalIOError);
    }
}


scalar minRadius(const dem::World& world)
{
    const auto& r = world.particles.radius;
    return r.empty() ? 0 : *std::min_element(r.begin(), r.end());
}


void checkMotion(const dictionary& demProperties, const Time& runTime, const dem::World& world)
{
    const scalar dt = world.timeStep();
    const scalar rMin = minRadius(world);
    if (!(rMin > 0) || !(dt > 0)) return;
    const scalar dxMax = maxStepMotion*rMin;

    // Wall motions: refused, a wall that jumps into the balls is not a
    // loading but a numerical artefact (contact forces from the jump).
    const dictionary& walls = demProperties.subDict("walls");
    for (const entry& e : walls)
    {
        if (!e.isDict()) continue;
        const dictionary* motion = e.dict().findDict("motion");
        if (!motion || motion->getOrDefault<word>("type", "fixed") != "constantRate") continue;
        const scalar rate = motion->get<scalar>("rate");
        if (!(mag(rate)*dt <= dxMax))
        {
            FatalIOErrorInFunction(*motion)
                << "rate " << rate << " m/s of wall '" << e.keyword() << "' in " << motion->name()
                << " moves it " << mag(rate)*dt << " m per DEM step (deltaT " << dt << " s), more than "
                << maxStepMotion*100 << " % of the smallest ball radius " << rMin << " m" << nl
                << "    The limit is |rate| <= " << dxMax/dt << " m/s at this deltaT" << exit(FatalIOError);
        }
    }

    // Gravity: warned. The speed after falling the scene's height H,
    // sqrt(2 g H), times dt; the contacts may still stop the balls in time
    // (the time step limit is checked on its own), but a fall that fast is
    // worth a word.
    const dem::Vec3 g = world.gravity;
    const scalar gMag = g.norm();
    if (gMag > 0 && world.particles.size())
    {
        const dem::Vec3 down = g/gMag;
        scalar lo = GREAT, hi = -GREAT;
        for (const auto& x : world.particles.x)
        {
            lo = min(lo, scalar(x.dot(down)));
            hi = max(hi, scalar(x.dot(down)));
        }
        // plane walls facing against gravity below the balls (a floor)
        for (const auto& w : world.walls)
        {
            if (const auto* p = dynamic_cast<const dem::PlaneWall*>(w.get()))
            {
                if (p->normal().dot(down) < -0.5) hi = max(hi, scalar(p->point().dot(down)));
            }
        }
        const scalar H = hi - lo;
        const scalar v = std::sqrt(2*gMag*max(H, scalar(0)));
        if (v*dt > dxMax)
        {
            IOWarningInFunction(demProperties)
                << "gravity " << toVector(g) << " in " << demProperties.name() << ": a ball falling the"
                << " scene's height " << H << " m reaches sqrt(2 g H) = " << v << " m/s and moves "
                << v*dt << " m per DEM step (deltaT " << dt << " s), more than " << maxStepMotion*100
                << " % of the smallest ball radius " << rMin << " m; reduce deltaT below "
                << dxMax/v << " s for resolved impacts" << endl;
        }
    }

    // A forced time step above the limit: warned (forcing is deliberate).
    if (demProperties.getOrDefault<bool>("forceTimeStep", false))
    {
        const scalar crit = world.criticalTimeStep();
        if (std::isfinite(crit) && dt > dem::World::maxTimeStepFactor*crit)
        {
            IOWarningInFunction(demProperties)
                << "forceTimeStep yes in " << demProperties.name() << ": deltaT " << dt << " s is "
                << dt/crit << " x the critical step sqrt(m_min/k_max) = " << crit << " s, above the limit "
                << dem::World::maxTimeStepFactor << " x; contacts are not resolved and the run may"
                << " blow up (the results are not checked for it)" << endl;
        }
    }
}

} // End namespace demIO
} // End namespace Foam
