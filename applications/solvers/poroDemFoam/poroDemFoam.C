/*---------------------------------------------------------------------------*\
Application
    poroDemFoam

Description
    DEM solver for saturated granular soils. At this stage: the DEM scene of
    constant/demProperties (particles, contact law, walls, gravity) advanced
    with the controlDict's deltaT, written as lagrangian clouds and text
    states at write times, with a per-step log under postProcessing/dem.
    Pore-pressure couplings (constant/couplingProperties) plug in as
    dem::ForceContributor objects in later versions.

    One DEM step is World::step() in src/dem/World.cpp.

Usage
    poroDemFoam [-case dir]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "polyMesh.H"

#include "demDictionaries.H"
#include "demOutput.H"

#include "dem/Error.hpp"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote("DEM solver for saturated granular soils (poroDEM)");
    #include "setRootCase.H"
    #include "createTime.H"

    IOdictionary demProperties
    (
        IOobject("demProperties", runTime.constant(), runTime,
                 IOobject::MUST_READ, IOobject::NO_WRITE)
    );

    // A mesh is optional: with one, particles are also written as a cloud.
    autoPtr<polyMesh> meshPtr;
    if (isDir(runTime.path()/runTime.constant()/polyMesh::meshSubDir))
    {
        meshPtr.reset
        (
            new polyMesh(IOobject(polyMesh::defaultRegion, runTime.timeName(),
                                  runTime, IOobject::MUST_READ))
        );
    }
    else
    {
        Info<< "No mesh in constant/polyMesh: particles are written as text only" << nl;
    }

    dem::World world;
    demIO::buildWorld(demProperties, runTime, world);
    demIO::setTimeStep(demProperties, runTime, world);
    world.setTime(runTime.value());
    Info<< "DEM scene: " << label(world.particles.size()) << " particles, "
        << label(world.walls.size()) << " walls" << nl << endl;

    demIO::demOutput output
    (
        runTime, world, meshPtr.get(),
        demProperties.getOrDefault<label>("progressInterval", 1000)
    );
    output.writeFields();

    try
    {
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
    catch (const dem::Error& e)
    {
        // Results written so far stay valid; say what went wrong.
        FatalErrorInFunction
            << "DEM step " << label(world.stepCount()) << " at t = " << world.time()
            << " s: " << e.what() << exit(FatalError);
    }

    output.progress(true);
    Info<< nl << "End" << nl << endl;
    return 0;
}
