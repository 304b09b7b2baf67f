// The DEM scene and its time step. One step is the explicit sequence in
// World::step(), readable top to bottom:
//
//   find neighbours -> reset forces, gravity -> particle contacts ->
//   wall contacts -> external forces (fluid coupling) -> wall controllers ->
//   leapfrog integration of particles and walls -> advance time
//
// Each arrow is a public phase, so that a caller can put its own work
// between them (poroDem::simulation::step(): a coupling's update and the
// communication points of dem/Communicator.hpp); step() is those phases
// in that order.
//
// The World owns particles, walls and contact history; it knows nothing of
// OpenFOAM. Coupling layers add forces through ForceContributor.
#pragma once

#include "dem/Communicator.hpp"
#include "dem/ContactKernel.hpp"
#include "dem/NeighbourList.hpp"
#include "dem/Particles.hpp"
#include "dem/Walls.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace dem
{
class World;

// Adds forces to particles and walls each step (pore pressure, drag, ...).
class ForceContributor
{
public:
    virtual ~ForceContributor() = default;
    virtual void addForces(World& world) = 0;
};

struct Energies
{
    double translational = 0.0;  // from half-step velocities
    double rotational = 0.0;
    double elastic = 0.0;        // stored in normal, tangential and rolling springs
    double gravitational = 0.0;  // -m g.x, zero at the origin
    double total() const { return translational + rotational + elastic + gravitational; }
};

// One touching contact, for measurements (stress, coordination, tests).
struct ContactRecord
{
    std::size_t a;        // particle index
    std::size_t b;        // particle index, or wall index if `wall`
    bool wall;
    Vec3 contactPoint;
    Vec3 normal;          // from a towards b
    Vec3 force;           // on a
    double overlap;
};

class World
{
public:
    // Safety factor on sqrt(m_min/k_max): a requested time step above
    // maxTimeStepFactor*criticalTimeStep() is refused unless forced.
    static constexpr double maxTimeStepFactor = 0.5;

    World();

    Particles particles;
    std::vector<std::unique_ptr<Wall>> walls;
    ContactModel particleContact;
    Vec3 gravity = Vec3::Zero();

    template<class W, class... Args>
    W& addWall(Args&&... args)
    {
        walls.push_back(std::make_unique<W>(std::forward<Args>(args)...));
        neighbours_.invalidate();
        return static_cast<W&>(*walls.back());
    }
    void addForceContributor(std::shared_ptr<ForceContributor> c) { contributors_.push_back(std::move(c)); }

    // sqrt(m/k) over the smallest mass and the stiffest spring of any axis
    // (normal, tangential with the rotational coupling, rolling), times
    // sqrt(1 + zeta^2) - zeta for the largest normal damping ratio zeta.
    // In a distributed run over all ranks (setCommunicator).
    double criticalTimeStep() const;
    void setTimeStep(double dt, bool force = false);
    double timeStep() const { return dt_; }

    // The ranks of a distributed run, for the global quantities the World
    // computes itself (the critical time step); null: serial. Not owned.
    void setCommunicator(const Communicator* c) { communicator_ = c; }
    const Communicator* communicator() const { return communicator_; }
    // Sums and maxima of per-rank values (the owned particles' share) over
    // all ranks; the value itself in serial. Collective: every rank calls.
    double sumOverRanks(double x) const { return communicator_ ? communicator_->sum(x) : x; }
    void sumOverRanks(std::vector<double>& x) const { if (communicator_) communicator_->sumEach(x); }
    double maxOverRanks(double x) const { return communicator_ ? communicator_->max(x) : x; }
    // The number of owned particles over all ranks
    std::size_t globalParticleCount() const;

    NeighbourList& neighbours() { return neighbours_; }
    const NeighbourList& neighbours() const { return neighbours_; }

    void step();
    void run(std::uint64_t steps) { for (std::uint64_t k = 0; k < steps; ++k) step(); }
    // step() with the communication points of a distributed run between its
    // phases (Communicator.hpp; poroDem::simulation::step() adds the coupling).
    void step(Communicator& c);
    // The two halves of step(c): the migration and the list's update, then
    // the rest (a caller that acts on a fresh build in between calls both)
    void migrateAndUpdateNeighbours(Communicator& c);
    void stepAfterNeighbours(Communicator& c);

    // The phases of step(), in its order:
    // 1. the neighbour list (may reorder particles; history follows the ids);
    //    fails if the time step has not been set
    void updateNeighbours();
    // 2. forces and torques reset, the body force; wall accumulators reset
    void resetForces();
    // 3-4. particle-particle and particle-wall contacts (walls record the reaction)
    void contactForces();
    // 5. the registered ForceContributors (external forces)
    void externalForces();
    // 6. wall controllers set the walls' rates from the forces they received
    void controlWalls();
    // 7. leapfrog (eqs 31-34) for particles, first-order motion for walls
    void integrate();
    // 8. time and step count
    void advanceTime();

    // The normal damping ratio zeta of a contact law at effective mass mEff
    // (the one criticalTimeStep() takes), and the largest one of the
    // particle law at half the smallest mass (0 without particles or contacts).
    static double dampingRatio(const ContactModel& m, double mEff);
    double particleDampingRatio() const;

    double time() const { return time_; }
    std::uint64_t stepCount() const { return steps_; }
    void setTime(double t) { time_ = t; }
    void setStepCount(std::uint64_t n) { steps_ = n; }  // restarts

    // Read-only measurements at the current state (positions at t, velocities
    // at t - dt/2). They do not change the contact history.
    Energies energies() const;
    void forEachContact(const std::function<void(const ContactRecord&)>& visit) const;
    // Number of touching contacts of each particle (particles and walls),
    // the contacts forEachContact visits, without their forces. Sized with
    // the ghosts: a ghost's entry counts this rank's pairs with it only.
    std::vector<int> contactCounts() const;

    // Stop with a clear message if particles overlap each other or a wall by
    // more than `relativeTolerance` of the smaller radius, or lie on the wrong
    // side of a wall.
    void checkInitialState(double relativeTolerance = 0.01) const;

private:
    template<bool Tangential, bool Rolling> void particleContacts();
    template<bool Tangential, bool Rolling> void wallContacts(std::size_t w, std::size_t& k);
    void allWallContacts();
    void integrateParticles();

    double globalMinimum(double x) const;

    NeighbourList neighbours_;
    const Communicator* communicator_ = nullptr;
    std::vector<std::shared_ptr<ForceContributor>> contributors_;
    double dt_ = 0.0;
    double time_ = 0.0;
    std::uint64_t steps_ = 0;

    // Scratch of particleContacts(), kept between steps to avoid reallocation ...
    struct TouchingPair
    {
        Index i, k;  // row and list entry
    };
    std::vector<TouchingPair> touching_;
    std::vector<Index> apart_;
    // ... and of wallContacts()
    struct WallTouch
    {
        Index entry;  // in the wall-contact list
        double overlap;
        Vec3 normal, velocity;  // of the wall point
    };
    std::vector<WallTouch> wallTouching_;
};
}
