/*---------------------------------------------------------------------------*\
Application
    poroDemFoam

Description
    DEM solver for saturated granular soils (poroDEM).

    constant/demProperties      particles (file, lattice or a generated
                                triaxial specimen), contact law, walls
    constant/couplingProperties pore-pressure coupling: none (dry/drained) |
                                constantVolume (undrained, Ng & Dobry) |
                                measurementSphere (paper mode) |
                                meshDarcy (Darcy flow on the mesh)
    constant/loadingProperties  optional: the stages of a triaxial test
                                (isotropicConsolidation, triaxialShear);
                                without it the scene runs to endTime

    One DEM step is World::step() (src/dem/World.cpp); a stage decides when
    it is finished. Output: lagrangian cloud + text state at write times and
    at the end of every stage, postProcessing/dem/0/dem.dat,
    postProcessing/triaxial/0/triaxial.dat and postProcessing/triaxial/summary.

Usage
    poroDemFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "polyMesh.H"
#include "fvMesh.H"
#include "clockTime.H"

#include "demDictionaries.H"
#include "demOutput.H"
#include "triaxialIO.H"
#include "meshCouplingIO.H"
#include "meshDarcyCoupling.H"

#include "dem/Error.hpp"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("DEM solver for saturated granular soils (poroDEM)");
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createScene.H"

    try
    {
        if (stages.empty())
        {
            // Free run of the scene to endTime
            while (runTime.run())
            {
                ++runTime;
                world.step();
                output.progress();
                if (runTime.writeTime())
                {
                    output.writeLog();
                    output.writeFields();
                }
            }
        }
        for (std::size_t k = 0; k < stages.size(); ++k)
        {
            #include "runStage.H"
        }
    }
    catch (const dem::Error& e)
    {
        // Results written so far stay valid; say what went wrong.
        FatalErrorInFunction
            << "DEM step " << label(world.stepCount()) << " at t = " << world.time()
            << " s: " << e.what() << exit(FatalError);
    }

    if (stages.empty()) output.progress(true);
    if (triaxial)
    {
        triaxial->writeSummary
        (
            label(world.particles.size()),
            scene.generated ? scene.generation.packedVoidRatio : -1,
            voidRatioInitial,
            coupling->type(),
            wallClockConsolidation,
            wallClockShear
        );
        Info<< "Summary written to postProcessing/triaxial/summary" << nl;
    }
    Info<< nl << "End" << nl << endl;
    return 0;
}
