// The DEM scene, its output and (for a triaxial test) the coupling and the
// loading stages.

IOdictionary demProperties
(
    IOobject("demProperties", runTime.constant(), runTime,
             IOobject::MUST_READ, IOobject::NO_WRITE)
);

// A mesh is optional: with one, particles are also written as a cloud.
// A coupling that solves on it (meshDarcy) needs it as an fvMesh.
autoPtr<polyMesh> meshPtr;
if (isDir(runTime.path()/runTime.constant()/polyMesh::meshSubDir))
{
    const IOobject io(polyMesh::defaultRegion, runTime.timeName(), runTime, IOobject::MUST_READ);
    if (poroDem::couplingNeedsFvMesh(runTime)) meshPtr.reset(new fvMesh(io));
    else meshPtr.reset(new polyMesh(io));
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
std::shared_ptr<lab::PorePressureCoupling> coupling
(
    poroDem::readCoupling(runTime, dynamic_cast<fvMesh*>(meshPtr.get()), world, scene.cell.get())
);
world.addForceContributor(coupling);
if (auto* md = dynamic_cast<poroDem::meshDarcyCoupling*>(coupling.get()))
{
    // p, porosity, epsilonDot, Us on the mesh and p at the particles
    output.setFieldWriter([md, &world] { md->writeFields(world.particles); });
    output.setParticlePressure
    (
        [md, &world](std::vector<double>& pp) { return md->particlePressure(world.particles, pp); }
    );
}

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
