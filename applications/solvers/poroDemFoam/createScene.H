// The DEM scene, its output and (for a triaxial test) the coupling and the
// loading stages. Every dictionary is read and checked (scene, coupling,
// stages, their derived limits, a continued run's stage state) before any
// output file is opened or a time directory written: a refused input
// leaves the results of earlier runs untouched.

IOdictionary demProperties
(
    IOobject("demProperties", runTime.constant(), runTime,
             IOobject::MUST_READ, IOobject::NO_WRITE)
);
// A start time > 0 continues from a complete restart state or stops here,
// before the mesh is read and anything is written.
demIO::checkContinuation(runTime, demProperties);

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
demIO::setTimeStep(demProperties, runTime, world, scene.restartTimeStep);
// A restart keeps the time it wrote (17 digits), not the directory name's.
if (!scene.restarted) world.setTime(runTime.value());
Info<< "DEM scene: " << label(world.particles.size()) << " particles, "
    << label(world.walls.size()) << " walls" << nl << endl;
demIO::checkMotion(demProperties, runTime, world);

// The pore-pressure coupling (it adds its forces every step, registered
// below). meshDarcy moves the mesh onto the walls when it is built: the
// points of the mesh as read are kept for the cloud of the start time.
fvMesh* fvMeshPtr = dynamic_cast<fvMesh*>(meshPtr.get());
const pointField meshPointsAsRead(fvMeshPtr ? fvMeshPtr->points() : pointField());
std::shared_ptr<lab::PorePressureCoupling> coupling
(
    poroDem::readCoupling(runTime, fvMeshPtr, world, scene.cell.get())
);

// Loading stages (triaxial test) if constant/loadingProperties exists.
std::vector<std::unique_ptr<lab::Stage>> stages;
// The case's contact laws, for stages that change the rolling model
lab::StageRolling stageRolling(world);
autoPtr<demIO::triaxialOutput> triaxial;
scalar outputInterval = 0;
{
    // An unreadable file is refused, not taken as absent (no stages)
    const autoPtr<IOdictionary> loadingPtr = demIO::optionalDictionary(runTime, "loadingProperties");
    if (loadingPtr)
    {
        const IOdictionary& loading = *loadingPtr;
        demIO::checkEntries(loading, {"FoamFile", "stages", "outputInterval"});
        if (!scene.cell)
        {
            FatalIOErrorInFunction(loading)
                << "Loading stages need a wall of type triaxialCell in demProperties"
                << exit(FatalIOError);
        }
        stages = demIO::readStages(loading, *scene.cell, *coupling);
        for (const auto& s : stages)
        {
            if (s->rolling)
            {
                Info<< "Stage " << s->type() << ": rolling "
                    << dem::nameOf(*s->rolling).c_str() << " (loadingProperties)" << nl;
            }
            if (s->rollingLimit)
            {
                Info<< "Stage " << s->type() << ": rollingLimit "
                    << *s->rollingLimit << " (loadingProperties)" << nl;
            }
        }
        outputInterval = loading.getOrDefault<scalar>("outputInterval", 1e-3);
        // 0 or negative wrote a row every step
        if (!(outputInterval > 0) || !std::isfinite(outputInterval))
        {
            FatalIOErrorInFunction(loading)
                << "outputInterval " << outputInterval << " in " << loading.name()
                << " must be positive (the time between rows of postProcessing/triaxial/0/triaxial.dat, s)"
                << exit(FatalIOError);
        }
    }
}

// Where the stages are; written with the world's restart files at every
// write time (<time>/uniform/poroDemStages), read back when the run
// continues from such a time (startFrom latestTime, or startTime).
demIO::stageProgress progress;
progress.voidRatioPacked = scene.generated ? scene.generation.packedVoidRatio : -1;
bool resumeStage = false;
if (scene.continued && !stages.empty())
{
    const fileName dir = runTime.timePath()/"uniform";
    if (!demIO::readStageProgress(dir, progress))
    {
        FatalErrorInFunction
            << "Continuing from " << dir << ", which has no poroDemStages file: the state of the loading"
            << " stages is unknown" << exit(FatalError);
    }
    if (progress.stage > label(stages.size())
     || (progress.started && progress.stage == label(stages.size())))
    {
        FatalErrorInFunction
            << dir/"poroDemStages" << " is at stage " << progress.stage + 1 << " but constant/loadingProperties"
            << " has " << label(stages.size()) << " stages" << exit(FatalError);
    }
    if (progress.started && progress.stageType != stages[progress.stage]->type())
    {
        FatalErrorInFunction
            << dir/"poroDemStages" << " is in stage " << progress.stage + 1 << " of type "
            << progress.stageType << " but stage " << progress.stage + 1 << " of constant/loadingProperties"
            << " is " << stages[progress.stage]->type() << exit(FatalError);
    }
    resumeStage = progress.started;
}
// ---- Everything is read and checked: output from here on ----

demIO::demOutput output
(
    runTime, world, meshPtr.get(),
    demIO::readCountOrDefault(demProperties, "progressInterval", 1000, 1)
);
// (a restart's files at the start time are those just read)
if (!scene.restarted)
{
    // The start time's cloud on the mesh as read: meshDarcy has moved the
    // mesh onto the walls, so the cloud goes on a fresh copy of it (as
    // before the coupling was read first; the tet decomposition that the
    // cloud's coordinates refer to is that of the mesh as read)
    if (fvMeshPtr && fvMeshPtr->points() != meshPointsAsRead)
    {
        const polyMesh meshAsRead
        (
            IOobject(polyMesh::defaultRegion, runTime.timeName(), runTime, IOobject::MUST_READ,
                     IOobject::NO_WRITE, false)
        );
        output.writeFields(&meshAsRead);
    }
    else
    {
        output.writeFields();
    }
}

world.addForceContributor(coupling);
if (auto* md = dynamic_cast<poroDem::meshDarcyCoupling*>(coupling.get()))
{
    // A continued run reads the fluid state of <time>/uniform/meshDarcyState
    // back (triaxial stages: resumeShearing / resumeUndrainedLoading; a
    // static scene: at its first step).
    // p, porosity, epsilonDot, Us on the mesh and p at the particles
    output.setFieldWriter
    (
        [md, &world] { return md->writeFields(world.particles) ? wordList{"meshDarcyState"} : wordList(); }
    );
    output.setParticlePressure
    (
        [md, &world](std::vector<double>& pp) { return md->particlePressure(world.particles, pp); }
    );
}

if (!stages.empty())
{
    triaxial.reset(new demIO::triaxialOutput(runTime, scene.continued ? progress.tableRows : -1));
}
output.setStateWriter
(
    [&stages, &progress, &triaxial](const fileName& dir)
    {
        if (stages.empty()) return wordList();
        progress.stageState.clear();
        progress.stageType = word::null;
        if (progress.started && progress.stage < label(stages.size()))
        {
            progress.stageType = stages[progress.stage]->type();
            stages[progress.stage]->saveState(progress.stageState);
        }
        progress.tableRows = triaxial.valid() ? triaxial->rows() : 0;
        demIO::writeStageProgress(dir, progress);
        return wordList{"poroDemStages"};
    }
);
bool stoppedAtEndTime = false;
const label progressInterval = demIO::readCountOrDefault(demProperties, "progressInterval", 1000, 1);
