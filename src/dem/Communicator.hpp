// The points of a coupled step where a parallel run communicates, for a
// caller that runs World's phases itself (poroDem::simulation::step()).
// The DEM knows no parallel library: an MPI implementation (OpenFOAM's
// Pstream, above the DEM) derives from Communicator; SerialCommunicator,
// the default, does nothing, so a serial run is World::step() exactly.
//
//   migrate              before the neighbour update: particles that left
//                        this rank's domain go to their new owner, the
//                        ghost layer is rebuilt
//   exchangeGhostPositions  after it: the owners' positions, velocities
//                        (the contact law needs both) to the ghosts
//   returnGhostForces    after all forces: forces and torques that the
//                        contacts put on ghosts go back to their owners
//   sumWallForces        the reduction point, before the wall controllers:
//                        wall force, normal force and contact count summed
//                        over the ranks, so that every rank's controller
//                        sees the whole wall
//   sum, max, min        global quantities (energies, unbalanced force,
//                        a coupling's totals, the critical time step)
//
// DomainCommunicator (DomainCommunicator.hpp) is the implementation for a
// run distributed by space, over any Transport (MPI: src/parallel).
#pragma once

#include <vector>

namespace dem
{
class World;

class Communicator
{
public:
    virtual ~Communicator() = default;
    virtual void migrate(World&) {}
    virtual void exchangeGhostPositions(World&) {}
    virtual void returnGhostForces(World&) {}
    virtual void sumWallForces(World&) {}
    virtual double sum(double x) const { return x; }
    // Element-wise sums over all ranks, in place (one exchange for several)
    virtual void sumEach(std::vector<double>&) const {}
    virtual double max(double x) const { return x; }
    double min(double x) const { return -max(-x); }
    // Every rank's `values` one after the other in rank order, on every rank
    // (the whole state for output)
    virtual void gather(std::vector<double>&) const {}
    // Per owned particle values (width each, owned[i*width ..)) to the
    // ranks holding it as a ghost: ghosts[(g - size())*width ..) for ghost g
    // (a coupling's held loads, for a particle that migrates before they
    // are renewed)
    virtual void ownersToGhosts(const World&, std::size_t, const std::vector<double>&,
                                std::vector<double>& ghosts) const { ghosts.clear(); }
    // The number of processes (1: serial) and this one's rank.
    virtual int ranks() const { return 1; }
    virtual int rank() const { return 0; }
};

// One process: every point is a no-op.
class SerialCommunicator final : public Communicator
{
};
}
