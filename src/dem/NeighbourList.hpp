// Verlet neighbour list built from linked cells, with a skin: O(N) per build,
// rebuilt only when some particle (or wall) has moved far enough that a pair
// outside the list could touch.
//
// Pairs are stored once, in the row of the particle with the smaller global
// id (compressed rows, partner = local index). Because a pair's orientation
// depends on ids only, its contact history survives rebuilds and particle
// reordering unchanged; at each build the history is carried over by matching
// (id, id) pairs and (id, wall) pairs. Every `sortInterval` builds the
// particles are reordered by cell for memory locality.
//
// With ghosts (Particles.hpp; a run distributed by space) only owned
// particles have rows: a pair of an owned particle and a ghost is listed on
// the rank that owns the smaller id, so each pair is computed once over all
// ranks (its force on the ghost goes back to the owner), and particle-wall
// contacts are those of owned particles. The list is built over owned
// particles and ghosts; the rebuild criterion looks at owned particles only
// (the ranks decide together, DomainCommunicator). After particles migrated
// the list carries the histories handed to it by ids (carryHistory).
#pragma once

#include "dem/ContactHistory.hpp"
#include "dem/Particles.hpp"
#include "dem/Walls.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace dem
{
using Index = std::uint32_t;

struct WallContact
{
    Index particle;
    Index wall;
    ContactHistory history;
};

// Everything a NeighbourList carries from one step to the next, keyed by
// particle ids (restart files, PackingIO.hpp). Restoring it into a list of
// the same particles in the same storage order gives back the same list,
// entry for entry, so a restarted run is bit-identical; in another order the
// rows follow the new order (same pairs and histories, different summation
// order: identical to round-off).
struct NeighbourListState
{
    bool valid = false;        // false: never built (the next step builds)
    std::size_t builds = 0;    // sets the phase of the spatial sort
    // Positions at the last build (rebuild criterion), by particle id.
    std::vector<ParticleId> referenceId;
    std::vector<Vec3> referencePosition;
    std::vector<double> wallPositionReference;  // per wall, in world order
    // Candidate pairs in list order; a < b, history acts on a.
    struct Pair
    {
        ParticleId a, b;
        ContactHistory history;
    };
    std::vector<Pair> pairs;
    // Candidate particle-wall contacts in list order (grouped by wall).
    struct WallPair
    {
        ParticleId particle;
        Index wall;
        ContactHistory history;
    };
    std::vector<WallPair> wallPairs;
};

// Contact histories by ids, for a particle set that changed (migration):
// the touching pairs of owned rows and the touching particle-wall contacts.
struct HistoryById
{
    std::vector<NeighbourListState::Pair> pairs;
    std::vector<NeighbourListState::WallPair> wallPairs;
};

class NeighbourList
{
public:
    explicit NeighbourList(double skin = 0.0, int sortInterval = 0);

    void setSkin(double skin);
    double skin() const { return skin_; }
    // Reorder particles by cell every n builds; 0 = never reorder.
    void setSortInterval(int n) { sortInterval_ = n; }

    // Rebuild if needed (or if `force`); returns true if it rebuilt. May
    // reorder `particles` (see setSortInterval): hold ids, not indices.
    bool update(Particles& particles, const std::vector<std::unique_ptr<Wall>>& walls, bool force = false);

    // Call after changing radii or teleporting particles or walls.
    void invalidate() { valid_ = false; }
    // Whether the list has been built (a parallel continuation starts without one).
    bool built() const { return valid_; }

    // Whether update() would rebuild: an owned particle or a wall moved too far.
    bool needsBuild(const Particles& p, const std::vector<std::unique_ptr<Wall>>& walls) const;

    // Migration: the non-zero histories by ids (then the particle set may
    // change), and the histories the next build carries over by ids instead
    // of by the previous list (invalidates the list).
    HistoryById historyById(const Particles& p) const;
    void carryHistory(HistoryById h);

    std::size_t builds() const { return builds_; }

    // Restart: the list's state by ids, and its restoration for `p` (the
    // same set of particles, any order) and `nWalls` walls. Throws dem::Error
    // if the state does not fit the particles.
    NeighbourListState state(const Particles& p) const;
    void restore(const NeighbourListState& s, const Particles& p, std::size_t nWalls);
    std::size_t pairCount() const { return partner.size(); }

    // Candidate pairs: row i spans [rowStart[i], rowStart[i+1]) of partner/history.
    std::vector<Index> rowStart;
    std::vector<Index> partner;
    std::vector<ContactHistory> history;
    // Candidate particle-wall contacts, grouped by wall.
    std::vector<WallContact> wallContacts;

private:
    void build(Particles& p, const std::vector<std::unique_ptr<Wall>>& walls);
    void buildPairs(const Particles& p, const std::vector<std::size_t>& cellOf,
                    const std::vector<Index>& cellStart, const std::vector<Index>& cellParticles,
                    const std::vector<std::size_t>* oldIndexOf);
    void buildWallContacts(const Particles& p, const std::vector<std::unique_ptr<Wall>>& walls, bool carry);

    double skin_;
    int sortInterval_;
    bool valid_ = false;
    std::size_t builds_ = 0;

    // State at the last build, for the rebuild criterion.
    std::vector<Vec3> xRef_;
    std::vector<double> wallPositionRef_;

    // Grid of the last build.
    Vec3 gridOrigin_ = Vec3::Zero();
    double cellSize_ = 0.0;
    long nx_ = 0, ny_ = 0, nz_ = 0;

    // Previous list, kept for carrying history over.
    std::vector<Index> oldRowStart_, oldPartner_;
    std::vector<ContactHistory> oldHistory_;
    std::vector<ParticleId> oldId_;
    // Histories handed over by carryHistory(), for the next build
    bool carryById_ = false;
    HistoryById pendingHistory_;
};
}
