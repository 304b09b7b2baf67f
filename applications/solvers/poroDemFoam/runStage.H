// Run stage k of the loading to its end: one DEM step per time step, with
// progress lines, table rows (shearing) and field writes at write times.
{
    lab::Stage& stage = *stages[k];
    auto* shear = dynamic_cast<lab::ShearStage*>(&stage);
    Info<< nl << "Stage " << label(k + 1) << "/" << label(stages.size())
        << ": " << stage.type() << " from t = " << world.time() << " s" << nl;
    clockTime stageClock;
    stage.start();
    scalar nextOutput = world.time();

    bool done = false;
    label steps = 0;
    while (!done)
    {
        if (!runTime.run())
        {
            FatalErrorInFunction
                << "endTime " << runTime.endTime().value() << " s reached before stage "
                << stage.type() << " finished (" << stage.status().c_str() << ")"
                << nl << "Increase endTime in system/controlDict" << exit(FatalError);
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
    if (shear) triaxial->write(shear->state());

    // The state at the end of every stage is kept (packed, consolidated, sheared).
    output.writeLog();
    output.writeFields();

    const scalar wallClock = stageClock.elapsedTime();
    if (auto* consolidation = dynamic_cast<lab::ConsolidationStage*>(&stage))
    {
        voidRatioInitial = consolidation->voidRatio();
        wallClockConsolidation += wallClock;
        Info<< "  consolidated: e0 = " << voidRatioInitial << nl;
    }
    if (shear) wallClockShear += wallClock;
    Info<< "  stage finished at t = " << world.time() << " s after " << wallClock
        << " s wall-clock" << nl;
}
