/*---------------------------------------------------------------------------*\
Application
    darcyFoam

Description
    Fluid-only poroDEM solver: the excess pore pressure p of a rigid or
    prescribed-strain-rate skeleton on a static mesh,

        (n/Kf) dp/dt - div((k/(rhoW g)) grad(p)) = -epsilonDot,

    advanced with runTime's deltaT by Foam::poroDem::darcyPressure (the
    fluid part of couplingModel meshDarcy; doc/meshDarcy.md).

    constant/transportProperties    permeability, fluidBulkModulus, rhoW, g
                                    [, porosity]
    0/p                             initial p and boundary conditions
    0/porosity, 0/epsilonDot        optional (else uniform porosity, zero)

    One line per step: time, linear solver, residuals, iterations.

Usage
    darcyFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "IOmanip.H"
#include "darcyPressure.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Fluid-only poroDEM solver: implicit Darcy storage equation for the"
        " excess pore pressure p"
    );
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    poroDem::darcyPressure darcy(mesh);

    const scalar nMean = darcy.porosity().weightedAverage(mesh.V()).value();
    Info<< setprecision(4) << "k/(rhoW g) = " << darcy.conductivity() << " m2/(Pa s), Kf = "
        << darcy.fluidBulkModulus() << " Pa, mean porosity " << nMean
        << ": c_v = k Kf/(rhoW g n) = " << darcy.consolidationCoefficient(nMean)
        << " m2/s" << setprecision(IOstream::defaultPrecision()) << nl << endl;

    // The per-step line below replaces the linear solver's own report
    solverPerformance::debug = 0;

    while (runTime.loop())
    {
        const solverPerformance perf = darcy.solve(runTime.deltaTValue());

        Info<< "Time = " << runTime.timeName() << setprecision(3)
            << "  " << perf.solverName() << ": p initial residual "
            << perf.initialResidual() << ", final " << perf.finalResidual()
            << ", " << perf.nIterations() << " iterations"
            << (perf.converged() ? "" : " (NOT CONVERGED)")
            << setprecision(IOstream::defaultPrecision()) << nl;

        runTime.write();
    }

    Info<< nl << "ExecutionTime = " << runTime.elapsedCpuTime() << " s"
        << "  ClockTime = " << runTime.elapsedClockTime() << " s" << nl
        << "End" << nl << endl;

    return 0;
}
