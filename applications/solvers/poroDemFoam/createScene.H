// The DEM scene, its output and (for a triaxial test) the coupling and the
// loading stages.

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
demIO::demScene scene = demIO::buildWorld(demProperties, runTime, world);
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

// The pore-pressure coupling adds its forces every step.
std::shared_ptr<lab::PorePressureCoupling> coupling(demIO::readCoupling(runTime, world));
world.addForceContributor(coupling);

// Loading stages (triaxial test) if constant/loadingProperties exists.
std::vector<std::unique_ptr<lab::Stage>> stages;
autoPtr<demIO::triaxialOutput> triaxial;
scalar outputInterval = 0;
{
    IOobject io("loadingProperties", runTime.constant(), runTime,
                IOobject::READ_IF_PRESENT, IOobject::NO_WRITE);
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        IOdictionary loading(io);
        demIO::checkEntries(loading, {"FoamFile", "stages", "outputInterval"});
        if (!scene.cell)
        {
            FatalIOErrorInFunction(loading)
                << "Loading stages need a wall of type triaxialCell in demProperties"
                << exit(FatalIOError);
        }
        stages = demIO::readStages(loading, *scene.cell, *coupling);
        outputInterval = loading.getOrDefault<scalar>("outputInterval", 1e-3);
        triaxial.reset(new demIO::triaxialOutput(runTime));
    }
}

scalar voidRatioInitial = -1;
scalar wallClockConsolidation = 0, wallClockShear = 0;
const label progressInterval = demProperties.getOrDefault<label>("progressInterval", 1000);
