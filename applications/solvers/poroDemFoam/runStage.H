// Run stage k of the loading to its end: one DEM step per time step, with
// progress lines, table rows (shearing) and field writes at write times.
{
    lab::Stage& stage = *stages[k];
    auto* shear = dynamic_cast<lab::ShearStage*>(&stage);
    clockTime stageClock;
    stageRolling.apply
    (
        stage.rolling,
        stage.rollingLimit,
        "stage " + std::to_string(k + 1) + " (" + stage.type() + ", constant/loadingProperties)"
    );
    if (resumeStage)
    {
        // A continued run: the stage as it was at the restart time.
        Info<< nl << "Stage " << label(k + 1) << "/" << label(stages.size())
            << ": " << stage.type() << " continues at t = " << world.time() << " s" << nl;
        try
        {
            stage.resume(progress.stageState);
        }
        catch (const dem::Error& e)
        {
            // The stage's state is in the restart file: name it.
            FatalErrorInFunction
                << "Cannot resume stage " << label(k + 1) << " (" << stage.type() << ") from "
                << runTime.timePath()/"uniform"/"poroDemStages" << ": " << e.what() << exit(FatalError);
        }
        resumeStage = false;
    }
    else
    {
        Info<< nl << "Stage " << label(k + 1) << "/" << label(stages.size())
            << ": " << stage.type() << " from t = " << world.time() << " s" << nl;
        stage.start();
        progress.stage = label(k);
        progress.started = true;
        progress.done = false;
        progress.nextOutput = world.time();
    }
    scalar& nextOutput = progress.nextOutput;
    bool& done = progress.done;

    label steps = 0;
    while (!done)
    {
        if (!runTime.run())
        {
            // endTime before the stage finished: stop here, with the state
            // written, so that the run can continue (startFrom latestTime).
            stoppedAtEndTime = true;
            break;
        }
        // (not before the first step of a restarted run: no forces known yet)
        if (shear && world.stepCount() > 0 && world.time() >= nextOutput - 0.5*world.timeStep())
        {
            triaxial->write(shear->state());
            nextOutput += outputInterval;
        }
        ++runTime;
        done = stage.step();
        ++steps;
        if (steps % progressInterval == 0 || done)
        {
            const scalar f = stage.progress();
            const scalar elapsed = stageClock.elapsedTime();
            Info<< "  " << stage.type() << " step " << label(world.stepCount())
                << "  t = " << world.time() << " s  " << label(100*f) << "%  ETA "
                << label(f > 0 ? elapsed*(1 - f)/f + 0.5 : 0) << " s  "
                << stage.status().c_str() << nl;
        }
        if (runTime.writeTime())
        {
            output.writeLog();
            output.writeFields();
        }
    }
    if (stoppedAtEndTime)
    {
        progress.wallClockConsolidation +=
            dynamic_cast<lab::ConsolidationStage*>(&stage) ? stageClock.elapsedTime() : 0;
        if (shear) progress.wallClockShear += stageClock.elapsedTime();
        break;
    }
    if (shear) triaxial->write(shear->state());

    const scalar wallClock = stageClock.elapsedTime();
    auto* consolidation = dynamic_cast<lab::ConsolidationStage*>(&stage);
    if (consolidation)
    {
        progress.voidRatioInitial = consolidation->voidRatio();
        progress.wallClockConsolidation += wallClock;
    }
    if (shear) progress.wallClockShear += wallClock;
    // Written from here on: the next stage, not started yet.
    progress.stage = label(k + 1);
    progress.started = false;
    progress.done = false;

    // The state at the end of every stage is kept (packed, consolidated, sheared).
    output.writeLog();
    output.writeFields();

    if (consolidation)
    {
        triaxial->writeConsolidation(label(k + 1), *consolidation, *scene.cell);
        Info<< "  consolidated: e0 = " << progress.voidRatioInitial << nl;
    }
    Info<< "  stage finished at t = " << world.time() << " s after " << wallClock
        << " s wall-clock" << nl;
}
