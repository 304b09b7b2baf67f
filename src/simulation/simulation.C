#include "simulation.H"
#include "stepTiming.H"

#include "fvMesh.H"
#include "demGuard.H"
#include "demDecomposition.H"
#include "pstreamTransport.H"

namespace Foam
{
namespace poroDem
{

// ------------------------------------------------------------- the step

void simulation::step()
{
    // (the table row of the state reached, at its interval, and the time
    // of this step: as a continued run expects them, before the step)
    writeTableRow();
    ++runTime_;
    bool done = true;                       // a finished stage takes no step
    if (!(stage_ && stage_->finished()))
    {
        // 1. stage pre-step: load ramps, servo targets
        if (stage_) stage_->beginStep();
        // 2. neighbour update (MPI: particles migrate to their owner, ghosts rebuilt)
        { const auto t = timers_.time(tMigrate_); communicator_->migrate(world_); }
        { const auto t = timers_.time(tNeighbours_); world_.updateNeighbours(); }
        // 3. ghost positions (serial: no-op)
        { const auto t = timers_.time(tCommunication_); communicator_->exchangeGhostPositions(world_); }
        // 4. DEM forces: body force, particle and wall contacts
        { const auto t = timers_.time(tContacts_); world_.resetForces(); world_.contactForces(); }
        // 5. the coupling: its own update when it is due (a fluid step on the
        //    positions of this step), then its forces; other contributors
        { const auto t = timers_.time(tCouplingUpdate_); coupling_->update(world_); }
        limitTimeStep();                            //    the coupling's limit, if it changed
        { const auto t = timers_.time(tCouplingForces_); coupling_->addForces(world_); world_.externalForces(); }
        {
            const auto t = timers_.time(tCommunication_);
            // 6. ghost forces back to their owners (serial: no-op)
            communicator_->returnGhostForces(world_);
            // 7. reduction point: wall forces, contacts, global quantities (serial: no-op)
            communicator_->sumWallForces(world_);
        }
        // 8. wall controllers and servos
        { const auto t = timers_.time(tWalls_); world_.controlWalls(); }
        // 9. integration of particles and walls, time
        { const auto t = timers_.time(tIntegration_); world_.integrate(); world_.advanceTime(); }
        // 10. stage post-step: its checks, finished?
        done = stage_ && stage_->endStep();
    }
    // 11. output: progress line, fields and restart state at write times
    const auto t = timers_.time(tOutput_);
    writeOutput(done);
}


void simulation::limitTimeStep()
{
    const scalar dt = world_.timeStep();
    const scalar limit = coupling_->maxTimeStep(world_);
    if (!(limit < dt)) return;
    Info<< "Pore-pressure coupling " << coupling_->type() << ": its stability limit sets the DEM step: deltaT "
        << dt << " s -> " << limit << " s" << nl;
    world_.setTimeStep(limit, true);
    runTime_.setDeltaT(limit, false);
}


void simulation::writeTableRow()
{
    // (not before the first step of a restarted run: no forces known yet)
    if (shear_ && world_.stepCount() > 0 && world_.time() >= progress_.nextOutput - 0.5*world_.timeStep())
    {
        // A parallel continuation reads no neighbour list (it is rebuilt by
        // ids at the first step): build it here, as that step would, so that
        // a row written before the first step counts the contacts.
        if (world_.maxOverRanks(world_.neighbours().built() ? 0.0 : 1.0) > 0.0)
        {
            communicator_->migrate(world_);
            world_.updateNeighbours();
        }
        // (a parallel run: the ghosts at the state reached, for the contacts
        // counted: coordination, contact stress; serial: no-op)
        communicator_->exchangeGhostPositions(world_);
        triaxial_->write(shear_->state());
        progress_.nextOutput += outputInterval_;
    }
    if (cyclic_ && world_.stepCount() > 0) triaxial_->writeCycles(*cyclic_);
}


void simulation::writeOutput(const bool done)
{
    if (stage_)
    {
        progress_.done = done;
        ++stageSteps_;
        if (stageSteps_ % progressInterval_ == 0 || done)
        {
            const scalar f = stage_->progress();
            const scalar elapsed = stageClock_.elapsedTime();
            Info<< "  " << stage_->type() << " step " << label(world_.stepCount())
                << "  t = " << world_.time() << " s  " << label(100*f) << "%  ETA "
                << label(f > 0 ? elapsed*(1 - f)/f + 0.5 : 0) << " s  "
                << stage_->status().c_str() << nl;
        }
    }
    else
    {
        output_->progress();
    }
    if (runTime_.writeTime())
    {
        // (a parallel run: the ghosts at the state written, for the contacts counted)
        communicator_->exchangeGhostPositions(world_);
        output_->writeLog();
        output_->writeFields();
    }
}


// ------------------------------------------------------------- the run

bool simulation::nextStage()
{
    if (stoppedAtEndTime_) return false;
    if (stages_.empty())
    {
        // The free run of the scene to endTime
        if (freeRunStarted_) return false;
        freeRunStarted_ = true;
        limitTimeStep();
        return true;
    }
    // A continued run starts at the stage it was in.
    const std::size_t k = std::size_t(progress_.stage);
    if (k >= stages_.size()) return false;
    stage_ = stages_[k].get();
    shear_ = dynamic_cast<lab::LoadingStage*>(stage_);
    cyclic_ = dynamic_cast<lab::CyclicTriaxialStage*>(stage_);
    stageClock_ = clockTime();
    stageSteps_ = 0;
    stageRolling_->apply
    (
        stage_->rolling,
        stage_->rollingLimit,
        "stage " + std::to_string(k + 1) + " (" + stage_->type() + ", constant/loadingProperties)"
    );
    if (resumeStage_)
    {
        // A continued run: the stage as it was at the restart time.
        Info<< nl << "Stage " << label(k + 1) << "/" << label(stages_.size())
            << ": " << stage_->type() << " continues at t = " << world_.time() << " s" << nl;
        try
        {
            stage_->resume(progress_.stageState);
        }
        catch (const dem::Error& e)
        {
            // The stage's state is in the restart file: name it.
            FatalErrorInFunction
                << "Cannot resume stage " << label(k + 1) << " (" << stage_->type() << ") from "
                << runTime_.timePath()/"uniform"/"poroDemStages" << ": " << e.what() << exit(FatalError);
        }
        resumeStage_ = false;
    }
    else
    {
        Info<< nl << "Stage " << label(k + 1) << "/" << label(stages_.size())
            << ": " << stage_->type() << " from t = " << world_.time() << " s" << nl;
        stage_->start();
        progress_.stage = label(k);
        progress_.started = true;
        progress_.done = false;
        progress_.nextOutput = world_.time();
    }
    limitTimeStep();
    return true;
}


bool simulation::running()
{
    if (runTime_.run()) return true;
    // endTime before the stage finished: stop here, with the state
    // written, so that the run can continue (startFrom latestTime).
    stoppedAtEndTime_ = stage_ != nullptr;
    return false;
}


void simulation::endStage()
{
    if (!stage_) return;   // the free run: at endTime
    auto* consolidation = dynamic_cast<lab::ConsolidationStage*>(stage_);
    if (stoppedAtEndTime_)
    {
        progress_.wallClockConsolidation += consolidation ? stageClock_.elapsedTime() : 0;
        if (shear_) progress_.wallClockShear += stageClock_.elapsedTime();
        output_->writeLog();
        output_->writeFields();
        WarningInFunction
            << "endTime " << runTime_.endTime().value() << " s reached before stage "
            << progress_.stage + 1 << " (" << stage_->type() << ") finished: "
            << stage_->status().c_str() << nl
            << "    The state at t = " << world_.time() << " s is written to " << runTime_.timeName()
            << "/uniform; to continue, increase endTime in system/controlDict and run again"
            << " with startFrom latestTime" << endl;
        return;
    }
    if (shear_) triaxial_->write(shear_->state());
    if (cyclic_) triaxial_->writeCycles(*cyclic_, true);
    if (!stage_->endMessage().empty()) Info<< "  " << stage_->endMessage().c_str() << nl;

    const scalar wallClock = stageClock_.elapsedTime();
    if (consolidation)
    {
        progress_.voidRatioInitial = consolidation->voidRatio();
        progress_.wallClockConsolidation += wallClock;
    }
    if (shear_) progress_.wallClockShear += wallClock;
    // Written from here on: the next stage, not started yet.
    progress_.stage = progress_.stage + 1;
    progress_.started = false;
    progress_.done = false;

    // The state at the end of every stage is kept (packed, consolidated, sheared).
    output_->writeLog();
    output_->writeFields();

    if (consolidation)
    {
        triaxial_->writeConsolidation(progress_.stage, *consolidation, *scene_.cell);
        Info<< "  consolidated: e0 = " << progress_.voidRatioInitial << nl;
    }
    Info<< "  stage finished at t = " << world_.time() << " s after " << wallClock
        << " s wall-clock" << nl;
}


void simulation::end()
{
    if (stages_.empty()) output_->progress(true);
    if (timers_.enabled()) writeStepTiming(runTime_, timers_, coupling_->timers());
    if (const auto* comm = dynamic_cast<const dem::DomainCommunicator*>(communicator_.get()))
    {
        Info<< "Parallel run: " << label(comm->sum(scalar(comm->migrated()))) << " particle migrations" << nl;
    }
    if (triaxial_)
    {
        triaxial_->writeSummary
        (
            label(world_.globalParticleCount()),
            progress_.voidRatioPacked,
            progress_.voidRatioInitial,
            coupling_->type(),
            progress_.wallClockConsolidation,
            progress_.wallClockShear
        );
        Info<< "Summary written to postProcessing/triaxial/summary" << nl;
    }
}


// ------------------------------------------------------------- construction
// Every dictionary is read and checked (scene, coupling, stages, their
// derived limits, a continued run's stage state) before any output file is
// opened or a time directory written: a refused input leaves the results of
// earlier runs untouched.

simulation::simulation(demIO::poroDemTime& runTime)
:
    runTime_(runTime),
    demProperties_
    (
        IOobject("demProperties", runTime.constant(), runTime, IOobject::MUST_READ, IOobject::NO_WRITE)
    ),
    communicator_(new dem::SerialCommunicator)
{
    readScene();
    // meshDarcy moves the mesh onto the walls when it is built: the points
    // of the mesh as read are kept for the cloud of the start time.
    const fvMesh* fvm = dynamic_cast<const fvMesh*>(mesh_.get());
    const pointField meshPointsAsRead(fvm ? fvm->points() : pointField());
    readCoupling();
    readStages();
    readStageProgress();
    // ---- Everything is read and checked: output from here on ----
    openOutput(meshPointsAsRead);
}


simulation::~simulation()
{}


void simulation::readScene()
{
    // A start time > 0 continues from a complete restart state or stops here,
    // before the mesh is read and anything is written.
    demIO::checkContinuation(runTime_, demProperties_);

    // constant/couplingProperties, read once (an unreadable file is refused,
    // not taken as absent); its model decides how the mesh is read.
    couplingDict_ = demIO::optionalDictionary(runTime_, "couplingProperties");
    couplingModel_ = &selectCouplingModel(couplingDict_.get());
    const couplingModel& model = *couplingModel_;

    // A mesh is optional: with one, particles are also written as a cloud.
    // A coupling that solves on it (meshDarcy) needs it as an fvMesh.
    if (isDir(runTime_.path()/runTime_.constant()/polyMesh::meshSubDir))
    {
        const IOobject io(polyMesh::defaultRegion, runTime_.timeName(), runTime_, IOobject::MUST_READ);
        if (model.needsFvMesh) mesh_.reset(new fvMesh(io));
        else mesh_.reset(new polyMesh(io));
    }
    else
    {
        Info<< "No mesh in constant/polyMesh: particles are written as text only" << nl;
    }

    // A specimen may be generated over the ranks (specimenCoeffs distributed
    // yes): the transport exists before the scene, the generation's boxes
    // split the balls as inserted.
    lab::GenerationRanks generationRanks;
    if (Pstream::parRun() && model.parallel)
    {
        transport_.reset(new pstreamTransport);
        generationRanks = [this](const dem::World& w) {
            return std::make_unique<dem::DomainCommunicator>(*transport_, readDemDecomposition(runTime_, w));
        };
    }
    scene_ = demIO::buildWorld(demProperties_, runTime_, world_, generationRanks);
    demIO::setTimeStep(demProperties_, runTime_, world_, scene_.restartTimeStep);
    // A restart keeps the time it wrote (17 digits), not the directory name's.
    if (!scene_.restarted) world_.setTime(runTime_.value());
    Info<< "DEM scene: " << label(world_.particles.size()) << " particles, "
        << label(world_.walls.size()) << " walls" << nl << endl;
    demIO::checkMotion(demProperties_, runTime_, world_);
    if (Pstream::parRun()) distributeScene();
}


void simulation::distributeScene()
{
    const couplingModel& model = *couplingModel_;
    if (!model.parallel)
    {
        FatalErrorInFunction
            << "couplingModel " << model.name << " (constant/couplingProperties) runs serial only in this"
            << " version: run poroDemFoam without -parallel (in parallel: couplingModel none)"
            << exit(FatalError);
    }
    if (!transport_) transport_.reset(new pstreamTransport);
    auto comm = std::make_unique<dem::DomainCommunicator>(*transport_, readDemDecomposition(runTime_, world_));
    demIO::guarded(demProperties_, [&] { comm->distribute(world_); });
    world_.setCommunicator(comm.get());
    labelList counts(Pstream::nProcs(), 0);
    counts[Pstream::myProcNo()] = label(world_.particles.size());
    Pstream::gatherList(counts);
    const auto& n = comm->decomposition().divisions();
    Info<< "Parallel run: the particles in " << n[0] << " x " << n[1] << " x " << n[2]
        << " boxes of their bounding box (system/decomposeParDict); particles per rank " << counts << nl << endl;
    communicator_ = std::move(comm);
}


void simulation::readCoupling()
{
    const couplingModel& model = *couplingModel_;
    if (couplingDict_)
    {
        Info<< "Pore-pressure coupling: " << model.name << nl;
    }
    else
    {
        Info<< "No constant/couplingProperties: couplingModel none (dry/drained)" << nl;
    }
    const dictionary none;
    const couplingInput in
    {
        couplingDict_ ? static_cast<const dictionary&>(*couplingDict_) : none,
        runTime_,
        dynamic_cast<fvMesh*>(mesh_.get()),
        world_,
        scene_.cell.get()
    };
    coupling_ = model.create(in);
    // The case's contact laws, for stages that change the rolling model
    stageRolling_.reset(new lab::StageRolling(world_));
}


void simulation::readStages()
{
    // Loading stages (triaxial test) if constant/loadingProperties exists;
    // an unreadable file is refused, not taken as absent (no stages).
    const autoPtr<IOdictionary> loadingPtr = demIO::optionalDictionary(runTime_, "loadingProperties");
    if (!loadingPtr) return;
    const IOdictionary& loading = *loadingPtr;
    demIO::checkEntries(loading, {"FoamFile", "stages", "outputInterval"});
    if (!scene_.cell)
    {
        FatalIOErrorInFunction(loading)
            << "Loading stages need a wall of type triaxialCell in demProperties"
            << exit(FatalIOError);
    }
    stages_ = demIO::readStages(loading, *scene_.cell, *coupling_, undrainedLoadingCouplings());
    for (const auto& s : stages_)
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
    outputInterval_ = loading.getOrDefault<scalar>("outputInterval", 1e-3);
    // 0 or negative wrote a row every step
    if (!(outputInterval_ > 0) || !std::isfinite(outputInterval_))
    {
        FatalIOErrorInFunction(loading)
            << "outputInterval " << outputInterval_ << " in " << loading.name()
            << " must be positive (the time between rows of postProcessing/triaxial/0/triaxial.dat, s)"
            << exit(FatalIOError);
    }
}


void simulation::readStageProgress()
{
    // Where the stages are; written with the world's restart files at every
    // write time (<time>/uniform/poroDemStages), read back when the run
    // continues from such a time (startFrom latestTime, or startTime).
    progress_.voidRatioPacked = scene_.generated ? scene_.generation.packedVoidRatio : -1;
    if (!scene_.continued || stages_.empty()) return;
    const fileName dir = runTime_.timePath()/"uniform";
    if (!demIO::readStageProgress(dir, progress_))
    {
        FatalErrorInFunction
            << "Continuing from " << dir << ", which has no poroDemStages file: the state of the loading"
            << " stages is unknown" << exit(FatalError);
    }
    if (progress_.stage > label(stages_.size())
     || (progress_.started && progress_.stage == label(stages_.size())))
    {
        FatalErrorInFunction
            << dir/"poroDemStages" << " is at stage " << progress_.stage + 1 << " but constant/loadingProperties"
            << " has " << label(stages_.size()) << " stages" << exit(FatalError);
    }
    if (progress_.started && progress_.stageType != stages_[progress_.stage]->type())
    {
        FatalErrorInFunction
            << dir/"poroDemStages" << " is in stage " << progress_.stage + 1 << " of type "
            << progress_.stageType << " but stage " << progress_.stage + 1 << " of constant/loadingProperties"
            << " is " << stages_[progress_.stage]->type() << exit(FatalError);
    }
    resumeStage_ = progress_.started;
}


void simulation::openOutput(const pointField& meshPointsAsRead)
{
    progressInterval_ = demIO::readCountOrDefault(demProperties_, "progressInterval", 1000, 1);
    // timing yes: the parts of every step timed (benchmarks/coupledStep, the studies)
    timers_.enable(demProperties_.getOrDefault<bool>("timing", false));
    if (dem::PhaseTimers* c = coupling_->timers()) c->enable(timers_.enabled());
    output_.reset(new demIO::demOutput(runTime_, world_, mesh_.get(), progressInterval_));
    // (a restart's files at the start time are those just read)
    if (!scene_.restarted)
    {
        // The start time's cloud on the mesh as read: meshDarcy has moved the
        // mesh onto the walls, so the cloud goes on a fresh copy of it (the
        // tet decomposition that the cloud's coordinates refer to is that of
        // the mesh as read)
        const fvMesh* fvm = dynamic_cast<const fvMesh*>(mesh_.get());
        if (fvm && fvm->points() != meshPointsAsRead)
        {
            const polyMesh meshAsRead
            (
                IOobject(polyMesh::defaultRegion, runTime_.timeName(), runTime_, IOobject::MUST_READ,
                         IOobject::NO_WRITE, false)
            );
            output_->writeFields(&meshAsRead);
        }
        else
        {
            output_->writeFields();
        }
    }

    // The coupling's own output (meshDarcy: its fields and restart state)
    if (couplingModel_->connectOutput) couplingModel_->connectOutput(*coupling_, *output_, world_);

    if (!stages_.empty())
    {
        triaxial_.reset(new demIO::triaxialOutput(runTime_, scene_.continued ? progress_.tableRows : -1));
    }
    output_->setStateWriter
    (
        [this](const fileName& dir)
        {
            if (stages_.empty()) return wordList();
            progress_.stageState.clear();
            progress_.stageType = word::null;
            if (progress_.started && progress_.stage < label(stages_.size()))
            {
                progress_.stageType = stages_[progress_.stage]->type();
                stages_[progress_.stage]->saveState(progress_.stageState);
            }
            progress_.tableRows = triaxial_.valid() ? triaxial_->rows() : 0;
            demIO::writeStageProgress(dir, progress_);
            return wordList{"poroDemStages"};
        }
    );
}

} // End namespace poroDem
} // End namespace Foam
