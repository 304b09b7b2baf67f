/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::fluidStiffness, Foam::poroDem::couplingLimits

Description
    The stability of meshDarcy's explicit exchange (doc/meshDarcy.md): the
    water acts as an extra spring on the solid, of angular frequency omega_f
    (the larger of the measured one-ball stiffness sqrt(k_f/m) and the cell
    mode 2 sqrt(Kf/(n rho_s))/h of the cells that cannot drain within it,
    omega h^2/c_v >= 1; measured by stabilityEstimate; the fluid step
    keeps the cell mode of all cells, drained or not). Held over a
    fluid step T it adds a negative damping ~ k_f T/4 m; the stable fluid
    step is taken as
        T_max = min(1/omega_f, 2 zeta omega_c/omega_f^2)
    (zeta, omega_c: contact damping ratio and frequency), and the DEM step
    as 0.5/sqrt(omega_c^2 + omega_f^2).

    No OpenFOAM type: tests/coupling/testFluidStiffness.

SourceFiles
    fluidStiffness.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_fluidStiffness_H
#define poroDem_fluidStiffness_H

#include "dem/World.hpp"

namespace Foam
{
namespace poroDem
{

//- The limits the water sets (the solver applies them, not the coupling)
struct couplingLimits
{
    //- No limit (OpenFOAM's GREAT)
    static constexpr double none = 1e15;

    double timeStep = none;         //!< largest stable DEM step [s]
    double couplingStep = none;     //!< largest stable fluid step T_max [s]

    //- The couplingInterval (DEM steps of dt per fluid step) that keeps the
    //  fluid step within couplingStep: floor(couplingStep/dt), at least 1
    long stableInterval(double dt) const;
};


//- The water as a spring on the solid (see Description)
struct fluidStiffness
{
    double particleStiffness = 0;   //!< largest measured k_f of a ball [N/m]
    double particleOmega = 0;       //!< its sqrt(k_f/m) [1/s]
    long sampled = 0;               //!< balls measured
    double cellOmega = 0;           //!< 2 sqrt(Kf/(n rho_s))/h, largest over the cells that cannot drain within it [1/s]
    double drainedCellOmega = 0;    //!< the cell mode over all cells, drained or not: the fluid step's limit, not the DEM step's
    double contactOmega = 0;        //!< 1/World::criticalTimeStep() [1/s]
    double dampingRatio = 0;        //!< of the particle contacts

    double omega() const { return particleOmega > cellOmega ? particleOmega : cellOmega; }

    //- Stable fluid step T_max [s] and DEM step [s]
    double couplingStepLimit() const;
    double timeStepLimit() const;
    couplingLimits limits() const { return {timeStepLimit(), couplingStepLimit()}; }
};


//- The normal damping ratio of the particle contact (World::criticalTimeStep's
//  reading); 0 without particles or normal stiffness
double contactDampingRatio(const dem::World& world);

//- contactDampingRatio and the contact frequency 1/World::criticalTimeStep()
//  of the world: a fluidStiffness without the water's part
fluidStiffness contactStiffness(const dem::World& world);

} // End namespace poroDem
} // End namespace Foam

#endif
