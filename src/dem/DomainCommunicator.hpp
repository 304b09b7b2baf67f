// A DEM run distributed by space: each rank owns the particles in its box of
// a BoxDecomposition and holds ghosts, copies of the other ranks' particles
// within one contact range (2 r_max + skin) of its box. It implements the
// points of Communicator.hpp over a Transport, the only place where bytes
// cross ranks (MPI: OpenFOAM's Pstream in src/parallel; tests: threads):
//
//   migrate                 when any rank's neighbour list needs a rebuild
//                           (decided together): ghosts dropped, particles
//                           that left the box sent to their new owner with
//                           the contact histories of their rows and walls,
//                           ghosts rebuilt; the list then rebuilds, carrying
//                           the histories by (id, id)
//   exchangeGhostPositions  every step: positions and velocities of the
//                           owners to their ghosts
//   returnGhostForces       every step: the contact forces and torques put on
//                           ghosts added to their owners
//   sumWallForces           wall force, normal force, contacts over all ranks
//
// Each pair is computed once over all ranks, on the rank owning its smaller
// id (NeighbourList.hpp): the sums differ from a serial run's only in their
// order, so the forces agree to round-off.
#pragma once

#include "dem/Communicator.hpp"
#include "dem/Decomposition.hpp"
#include "dem/Particles.hpp"

#include <cstdint>
#include <vector>

namespace dem
{
// Moves numbers between the ranks. Every call is collective: all ranks call
// it, in the same order.
class Transport
{
public:
    virtual ~Transport() = default;
    virtual int rank() const = 0;
    virtual int ranks() const = 0;
    // send[r] goes to rank r; recv[r] is what rank r sent here (recv[rank()]
    // = send[rank()]).
    virtual void exchange(const std::vector<std::vector<double>>& send, std::vector<std::vector<double>>& recv) = 0;
    // Element-wise sums and the maximum over all ranks: the same bits on
    // every rank (the walls, moved by every rank, must stay identical).
    virtual void sum(std::vector<double>& values) = 0;
    virtual double max(double x) = 0;
};

class DomainCommunicator : public Communicator
{
public:
    // `transport` must outlive the communicator; decomposition.ranks() must
    // equal transport.ranks().
    DomainCommunicator(Transport& transport, const BoxDecomposition& decomposition);

    // At the start: keep the particles of this rank's box of a set that every
    // rank built whole (generated or read, the same on every rank).
    void distribute(World& world) const;

    void migrate(World& world) override;
    void exchangeGhostPositions(World& world) override;
    void returnGhostForces(World& world) override;
    void sumWallForces(World& world) override;
    double sum(double x) const override;
    void sumEach(std::vector<double>& values) const override;
    double max(double x) const override;
    void gather(std::vector<double>& values) const override;
    void ownersToGhosts(const World& world, std::size_t width, const std::vector<double>& owned,
                        std::vector<double>& ghosts) const override;
    int ranks() const override { return transport_.ranks(); }
    int rank() const override { return transport_.rank(); }

    const BoxDecomposition& decomposition() const { return decomposition_; }
    // Particles that arrived here by migration, since the start
    std::uint64_t migrated() const { return migrated_; }

private:
    void buildGhosts(World& world, double width);
    void indexGhostLists(const Particles& p);

    Transport& transport_;
    BoxDecomposition decomposition_;
    std::uint64_t migrated_ = 0;
    // By rank: ids of the owned particles sent there as ghosts, and of the
    // ghosts received from there, in message order ...
    std::vector<std::vector<ParticleId>> sentIds_, receivedIds_;
    // ... and their indices after the list's last build (it reorders)
    std::vector<std::vector<std::size_t>> sentIndex_, receivedIndex_;
    std::size_t indexedAtBuild_ = static_cast<std::size_t>(-1);
    mutable std::vector<double> scratch_;
    std::vector<std::vector<double>> send_, recv_;
};
}
