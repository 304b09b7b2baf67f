#ifndef poroDem_wallWaterStiffness_H
#define poroDem_wallWaterStiffness_H
/*---------------------------------------------------------------------------*\
Description
    The pore water's stiffness that meshDarcy's wall control
    (waterStiffenedServo.H) solves the stress servos with: the whole water's
    (waterKappa) and the water a wall compresses on its own within one DEM
    step (localWaterKappa). Functions of the coupling's live state, evaluated
    when the walls are solved.

SourceFiles
    wallWaterStiffness.C
\*---------------------------------------------------------------------------*/

#include "darcyPressure.H"
#include "storageSource.H"
#include "laboratory/TriaxialCell.hpp"

#include <functional>

namespace Foam
{
namespace poroDem
{

//- kappa = w Kf/Vvoid [Pa/m3] (0 while the fluid is off): w = 1 if every
//  patch of p is impermeable (closed), else T/(T + dt), T = H^2/c_v
std::function<double()> waterKappa
(
    const darcyPressure& fluid,
    const storageSource& storage,
    const lab::TriaxialCell& cell,
    const bool& active
);

//- localKappa(A, dt, kappa) [Pa/m3] of undrainedWalls::setLocalKappa: the
//  water of the layer a wall of area A drains over within dt (kappa: the
//  whole water's of the step, waterKappa's value)
std::function<double(double, double, double)> localWaterKappa
(
    const darcyPressure& fluid,
    const storageSource& storage
);

} // End namespace poroDem
} // End namespace Foam

#endif
