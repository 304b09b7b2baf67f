/*---------------------------------------------------------------------------*\
Class
    Foam::poroDem::simulation

Description
    One poroDEM run: the DEM scene (dem::World), the pore-pressure coupling
    (the table of couplingModels.H), the loading stages of a triaxial test
    (or a free run of the scene to endTime), the communication points of a
    parallel run (dem::Communicator; serial: no-ops) and the output. The
    solver (poroDemFoam) is a loop over it:

        simulation sim(runTime);
        while (sim.nextStage())
        {
            while (!sim.stageDone() && sim.running()) sim.step();
            sim.endStage();
        }
        sim.end();

    The constructor reads and checks every input (scene, coupling, stages,
    their derived limits, a continued run's stage state) before any output
    file is opened or a time directory written: a refused input leaves the
    results of earlier runs untouched.

    step() is the whole coupled step, in order (simulation.C):
        stage pre-step (ramps, targets) -> neighbour update (MPI: migrate
        particles, rebuild ghosts) -> ghost positions -> DEM forces ->
        the coupling's update when due -> coupling forces -> ghost forces
        back to their owners -> reduction point (wall forces, global
        quantities) -> wall controllers and servos -> integration ->
        stage post-step -> output

    The solver, not the coupling, sets the DEM step from the coupling's
    stability limit (PorePressureCoupling::maxTimeStep, limitTimeStep(), at the start of every stage and of a
    free run).

SourceFiles
    simulation.C

\*---------------------------------------------------------------------------*/

#ifndef poroDem_simulation_H
#define poroDem_simulation_H

#include "IOdictionary.H"
#include "autoPtr.H"
#include "clockTime.H"
#include "polyMesh.H"

#include "demDictionaries.H"
#include "demOutput.H"
#include "restartState.H"
#include "triaxialIO.H"
#include "couplingModels.H"

#include "dem/Communicator.hpp"
#include "dem/DomainCommunicator.hpp"
#include "dem/PhaseTimers.hpp"
#include "dem/World.hpp"
#include "laboratory/Coupling.hpp"
#include "laboratory/StageRolling.hpp"
#include "laboratory/TriaxialTest.hpp"

#include <memory>
#include <vector>

namespace Foam
{
namespace poroDem
{

class simulation
{
    demIO::poroDemTime& runTime_;
    IOdictionary demProperties_;
    //- constant/couplingProperties (null: none), read once
    autoPtr<IOdictionary> couplingDict_;
    //- Its row of the table of couplings
    const couplingModel* couplingModel_ = nullptr;
    //- The mesh (null: none): an fvMesh when the coupling solves on it
    autoPtr<polyMesh> mesh_;
    dem::World world_;
    demIO::demScene scene_;
    //- A parallel run's MPI layer (null: serial), before the communicator
    //  that uses it
    std::unique_ptr<dem::Transport> transport_;
    std::unique_ptr<dem::Communicator> communicator_;
    std::shared_ptr<lab::PorePressureCoupling> coupling_;
    std::vector<std::unique_ptr<lab::Stage>> stages_;
    std::unique_ptr<lab::StageRolling> stageRolling_;
    scalar outputInterval_ = 0;
    demIO::stageProgress progress_;
    bool resumeStage_ = false;
    std::unique_ptr<demIO::demOutput> output_;
    autoPtr<demIO::triaxialOutput> triaxial_;
    label progressInterval_ = 1000;

    //- The parts of a step (demProperties `timing yes`; off: one branch each)
    dem::PhaseTimers timers_;
    const std::size_t tMigrate_ = timers_.add("step.migrate");
    const std::size_t tNeighbours_ = timers_.add("step.neighbours");
    const std::size_t tCommunication_ = timers_.add("step.communication");
    const std::size_t tContacts_ = timers_.add("step.contacts");
    const std::size_t tCouplingUpdate_ = timers_.add("step.couplingUpdate");
    const std::size_t tCouplingForces_ = timers_.add("step.couplingForces");
    const std::size_t tWalls_ = timers_.add("step.walls");
    const std::size_t tIntegration_ = timers_.add("step.integration");
    const std::size_t tOutput_ = timers_.add("step.output");

    //- The run: the stage being run (null: the free run), its clock and steps
    lab::Stage* stage_ = nullptr;
    lab::LoadingStage* shear_ = nullptr;     // a measured loading stage (triaxial.dat rows)
    lab::CyclicTriaxialStage* cyclic_ = nullptr;
    clockTime stageClock_;
    label stageSteps_ = 0;
    bool freeRunStarted_ = false;
    bool stoppedAtEndTime_ = false;

    //- Construction, in order: the scene, the coupling, the stages and a
    //  continued run's stage state (all checked), then the output
    void readScene();
    //- A parallel run: the DEM decomposed by space (system/decomposeParDict),
    //  each rank keeping its part of the whole set built by readScene()
    void distributeScene();
    void readCoupling();
    void readStages();
    void readStageProgress();
    void openOutput(const pointField& meshPointsAsRead);

    //- The DEM step from the coupling's stability limits
    void limitTimeStep();
    //- The row of postProcessing/triaxial/0/triaxial.dat at its interval
    void writeTableRow();
    //- Progress line and fields at write times, after a step
    void writeOutput(bool done);

public:

    //- Every input read and checked, then the output opened
    explicit simulation(demIO::poroDemTime& runTime);

    ~simulation();

    //- Start (or resume) the next stage, or the free run; false when
    //  there is none left (or the run stopped at endTime)
    bool nextStage();

    //- The stage has finished (the free run never does)
    bool stageDone() const { return progress_.done; }

    //- Time::run(): false at endTime (then endStage() stops the run with
    //  its state written, to be continued)
    bool running();

    //- One coupled step (see Description)
    void step();

    //- The end of a stage (or the stop at endTime)
    void endStage();

    //- The last output (progress line, summary)
    void end();

    const dem::World& world() const { return world_; }
};

} // End namespace poroDem
} // End namespace Foam

#endif
