#include "dem/DomainCommunicator.hpp"
#include "dem/Error.hpp"
#include "dem/World.hpp"

#include <algorithm>
#include <unordered_map>

namespace dem
{
namespace
{
// Message layouts, all doubles (ids up to 2^53 are exact)
constexpr std::size_t migrantSize = 22;   // id, x, v, omega, force, torque, r, rho, m, 1/m, I, 1/I
constexpr std::size_t pairSize = 8;       // a, b, shear, rolling
constexpr std::size_t wallPairSize = 8;   // particle, wall, shear, rolling
constexpr std::size_t ghostSize = 14;     // id, x, v, omega, r, rho, m, I
constexpr std::size_t motionSize = 9;     // x, v, omega
constexpr std::size_t loadSize = 6;       // force, torque

void put(std::vector<double>& b, const Vec3& a) { b.insert(b.end(), {a.x(), a.y(), a.z()}); }
Vec3 vec(const double* q) { return Vec3(q[0], q[1], q[2]); }
ParticleId idOf(double x) { return static_cast<ParticleId>(x); }

void putHistory(std::vector<double>& b, const ContactHistory& h) { put(b, h.shear); put(b, h.rolling); }
ContactHistory history(const double* q) { return {vec(q), vec(q + 3)}; }
}

DomainCommunicator::DomainCommunicator(Transport& transport, const BoxDecomposition& decomposition)
    : transport_(transport), decomposition_(decomposition)
{
    if (decomposition.ranks() != transport.ranks())
        fail("decomposition into ", decomposition.ranks(), " boxes for a run on ", transport.ranks(), " ranks");
    const std::size_t n = static_cast<std::size_t>(transport.ranks());
    sentIds_.resize(n); receivedIds_.resize(n); sentIndex_.resize(n); receivedIndex_.resize(n);
    send_.resize(n); recv_.resize(n);
}

void DomainCommunicator::distribute(World& world) const
{
    Particles& p = world.particles;
    if (p.ghostCount() != 0) fail("DomainCommunicator::distribute: ghosts are present");
    // (a restart's histories stay with the particles kept)
    HistoryById h = world.neighbours().historyById(p);
    std::vector<bool> keep(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) keep[i] = decomposition_.owner(p.x[i]) == rank();
    p.keepOwned(keep);
    world.neighbours().carryHistory(std::move(h));
}

void DomainCommunicator::gather(std::vector<double>& values) const
{
    const std::size_t n = static_cast<std::size_t>(ranks());
    std::vector<std::vector<double>> send(n, values), recv;
    transport_.exchange(send, recv);
    values.clear();
    for (const auto& b : recv) values.insert(values.end(), b.begin(), b.end());
}

// ---------------------------------------------------------------- migration

void DomainCommunicator::migrate(World& world)
{
    Particles& p = world.particles;
    NeighbourList& nl = world.neighbours();
    // All ranks rebuild together, when any one's list has expired.
    const bool local = nl.needsBuild(p, world.walls);
    if (!(transport_.max(local ? 1.0 : 0.0) > 0.0)) return;

    HistoryById h = nl.historyById(p);
    p.removeGhosts();

    // Particles outside this rank's box, each with the histories of its row
    // and its wall contacts (the new owner computes those contacts).
    const int me = rank();
    const std::size_t nRanks = static_cast<std::size_t>(ranks());
    std::vector<bool> keep(p.size(), true);
    std::unordered_map<ParticleId, int> leavingTo;
    std::vector<std::vector<double>> particles(nRanks), pairs(nRanks), wallPairs(nRanks);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const int r = decomposition_.owner(p.x[i]);
        if (r == me) continue;
        keep[i] = false;
        leavingTo.emplace(p.id[i], r);
        auto& b = particles[static_cast<std::size_t>(r)];
        b.push_back(static_cast<double>(p.id[i]));
        put(b, p.x[i]); put(b, p.v[i]); put(b, p.omega[i]); put(b, p.force[i]); put(b, p.torque[i]);
        b.insert(b.end(), {p.radius[i], p.density[i], p.mass[i], p.invMass[i], p.inertia[i], p.invInertia[i]});
    }
    HistoryById kept;
    for (const auto& pr : h.pairs)
    {
        const auto it = leavingTo.find(pr.a);
        if (it == leavingTo.end()) { kept.pairs.push_back(pr); continue; }
        auto& b = pairs[static_cast<std::size_t>(it->second)];
        b.insert(b.end(), {static_cast<double>(pr.a), static_cast<double>(pr.b)});
        putHistory(b, pr.history);
    }
    for (const auto& wp : h.wallPairs)
    {
        const auto it = leavingTo.find(wp.particle);
        if (it == leavingTo.end()) { kept.wallPairs.push_back(wp); continue; }
        auto& b = wallPairs[static_cast<std::size_t>(it->second)];
        b.insert(b.end(), {static_cast<double>(wp.particle), static_cast<double>(wp.wall)});
        putHistory(b, wp.history);
    }
    for (std::size_t r = 0; r < nRanks; ++r)
    {
        auto& b = send_[r];
        b.clear();
        b.push_back(static_cast<double>(particles[r].size()/migrantSize));
        b.insert(b.end(), particles[r].begin(), particles[r].end());
        b.push_back(static_cast<double>(pairs[r].size()/pairSize));
        b.insert(b.end(), pairs[r].begin(), pairs[r].end());
        b.push_back(static_cast<double>(wallPairs[r].size()/wallPairSize));
        b.insert(b.end(), wallPairs[r].begin(), wallPairs[r].end());
    }
    transport_.exchange(send_, recv_);
    p.keepOwned(keep);

    for (std::size_t r = 0; r < nRanks; ++r)
    {
        if (static_cast<int>(r) == me) continue;
        const double* q = recv_[r].data();
        const std::size_t nParticles = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < nParticles; ++k, q += migrantSize)
        {
            const std::size_t i = p.addWithId(idOf(q[0]), vec(q + 1), q[16], q[17], vec(q + 4), vec(q + 7));
            p.force[i] = vec(q + 10);
            p.torque[i] = vec(q + 13);
            // exactly the owner's values (a fixed particle stays fixed)
            p.mass[i] = q[18]; p.invMass[i] = q[19]; p.inertia[i] = q[20]; p.invInertia[i] = q[21];
        }
        migrated_ += nParticles;
        const std::size_t nPairs = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < nPairs; ++k, q += pairSize)
            kept.pairs.push_back({idOf(q[0]), idOf(q[1]), history(q + 2)});
        const std::size_t nWallPairs = static_cast<std::size_t>(*q++);
        for (std::size_t k = 0; k < nWallPairs; ++k, q += wallPairSize)
            kept.wallPairs.push_back({idOf(q[0]), static_cast<Index>(q[1]), history(q + 2)});
    }

    // A particle reaches a ghost layer only within one cut-off of a box:
    // the largest radius of all ranks sets it.
    const double rMax = transport_.max(p.maxRadius());
    buildGhosts(world, 2.0*rMax + nl.skin());
    nl.carryHistory(std::move(kept));
}

void DomainCommunicator::buildGhosts(World& world, double width)
{
    Particles& p = world.particles;
    const int me = rank();
    const std::size_t nRanks = static_cast<std::size_t>(ranks());
    for (std::size_t r = 0; r < nRanks; ++r) { send_[r].clear(); sentIds_[r].clear(); }
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t r = 0; r < nRanks; ++r)
        {
            if (static_cast<int>(r) == me || !(decomposition_.distance(static_cast<int>(r), p.x[i]) < width)) continue;
            auto& b = send_[r];
            b.push_back(static_cast<double>(p.id[i]));
            put(b, p.x[i]); put(b, p.v[i]); put(b, p.omega[i]);
            b.insert(b.end(), {p.radius[i], p.density[i], p.mass[i], p.inertia[i]});
            sentIds_[r].push_back(p.id[i]);
        }
    transport_.exchange(send_, recv_);
    for (std::size_t r = 0; r < nRanks; ++r)
    {
        receivedIds_[r].clear();
        if (static_cast<int>(r) == me) continue;
        const std::vector<double>& b = recv_[r];
        for (std::size_t k = 0; k + ghostSize <= b.size(); k += ghostSize)
        {
            const double* q = b.data() + k;
            p.addGhost(idOf(q[0]), vec(q + 1), vec(q + 4), vec(q + 7), q[10], q[11], q[12], q[13]);
            receivedIds_[r].push_back(idOf(q[0]));
        }
    }
    indexedAtBuild_ = static_cast<std::size_t>(-1);
}

void DomainCommunicator::indexGhostLists(const Particles& p)
{
    // The list's build may have reordered owned particles and ghosts
    std::unordered_map<ParticleId, std::size_t> indexOf;
    indexOf.reserve(p.sizeWithGhosts());
    for (std::size_t i = 0; i < p.sizeWithGhosts(); ++i) indexOf.emplace(p.id[i], i);
    auto index = [&](const std::vector<ParticleId>& ids, std::vector<std::size_t>& out) {
        out.resize(ids.size());
        for (std::size_t k = 0; k < ids.size(); ++k)
        {
            const auto it = indexOf.find(ids[k]);
            if (it == indexOf.end()) fail("DomainCommunicator: particle ", ids[k], " of a ghost list is not here");
            out[k] = it->second;
        }
    };
    for (std::size_t r = 0; r < sentIds_.size(); ++r)
    {
        index(sentIds_[r], sentIndex_[r]);
        index(receivedIds_[r], receivedIndex_[r]);
    }
}

// ---------------------------------------------------------------- every step

void DomainCommunicator::exchangeGhostPositions(World& world)
{
    Particles& p = world.particles;
    if (indexedAtBuild_ != world.neighbours().builds())
    {
        indexGhostLists(p);
        indexedAtBuild_ = world.neighbours().builds();
    }
    for (std::size_t r = 0; r < send_.size(); ++r)
    {
        auto& b = send_[r];
        b.clear();
        for (const std::size_t i : sentIndex_[r]) { put(b, p.x[i]); put(b, p.v[i]); put(b, p.omega[i]); }
    }
    transport_.exchange(send_, recv_);
    for (std::size_t r = 0; r < recv_.size(); ++r)
    {
        if (static_cast<int>(r) == rank()) continue;
        if (recv_[r].size() != receivedIndex_[r].size()*motionSize)
            fail("DomainCommunicator: rank ", r, " sent ", recv_[r].size()/motionSize, " ghost positions for ",
                 receivedIndex_[r].size(), " ghosts");
        const double* q = recv_[r].data();
        for (const std::size_t i : receivedIndex_[r])
        {
            p.x[i] = vec(q); p.v[i] = vec(q + 3); p.omega[i] = vec(q + 6);
            q += motionSize;
        }
    }
}

void DomainCommunicator::returnGhostForces(World& world)
{
    Particles& p = world.particles;
    for (std::size_t r = 0; r < send_.size(); ++r)
    {
        auto& b = send_[r];
        b.clear();
        for (const std::size_t i : receivedIndex_[r]) { put(b, p.force[i]); put(b, p.torque[i]); }
    }
    transport_.exchange(send_, recv_);
    // added in rank order: the same order at every step
    for (std::size_t r = 0; r < recv_.size(); ++r)
    {
        if (static_cast<int>(r) == rank()) continue;
        if (recv_[r].size() != sentIndex_[r].size()*loadSize)
            fail("DomainCommunicator: rank ", r, " returned ", recv_[r].size()/loadSize, " ghost forces for ",
                 sentIndex_[r].size(), " particles sent");
        const double* q = recv_[r].data();
        for (const std::size_t i : sentIndex_[r])
        {
            p.force[i] += vec(q);
            p.torque[i] += vec(q + 3);
            q += loadSize;
        }
    }
}

void DomainCommunicator::sumWallForces(World& world)
{
    std::vector<double>& b = scratch_;
    b.clear();
    for (const auto& w : world.walls)
    {
        put(b, w->force);
        b.push_back(w->normalForce);
        b.push_back(w->externalNormalForce);
        b.push_back(static_cast<double>(w->contacts));
    }
    transport_.sum(b);
    const double* q = b.data();
    for (auto& w : world.walls)
    {
        w->force = vec(q);
        w->normalForce = q[3];
        w->externalNormalForce = q[4];
        w->contacts = static_cast<std::size_t>(q[5]);
        q += 6;
    }
}

void DomainCommunicator::ownersToGhosts(const World& world, std::size_t width, const std::vector<double>& owned,
                                        std::vector<double>& ghosts) const
{
    const Particles& p = world.particles;
    if (owned.size() != p.size()*width) fail("DomainCommunicator::ownersToGhosts: ", owned.size(), " values for ",
                                             p.size(), " particles of width ", width);
    std::unordered_map<ParticleId, std::size_t> indexOf;
    indexOf.reserve(p.sizeWithGhosts());
    for (std::size_t i = 0; i < p.sizeWithGhosts(); ++i) indexOf.emplace(p.id[i], i);
    auto index = [&](ParticleId id) {
        const auto it = indexOf.find(id);
        if (it == indexOf.end()) fail("DomainCommunicator: particle ", id, " of a ghost list is not here");
        return it->second;
    };
    const std::size_t nRanks = static_cast<std::size_t>(ranks());
    std::vector<std::vector<double>> send(nRanks), recv;
    for (std::size_t r = 0; r < nRanks; ++r)
        for (const ParticleId id : sentIds_[r])
        {
            const std::size_t i = index(id);
            send[r].insert(send[r].end(), owned.begin() + i*width, owned.begin() + (i + 1)*width);
        }
    transport_.exchange(send, recv);
    ghosts.assign(p.ghostCount()*width, 0.0);
    for (std::size_t r = 0; r < nRanks; ++r)
    {
        if (static_cast<int>(r) == rank()) continue;
        if (recv[r].size() != receivedIds_[r].size()*width)
            fail("DomainCommunicator: rank ", r, " sent ", recv[r].size(), " values for ", receivedIds_[r].size(),
                 " ghosts of width ", width);
        const double* q = recv[r].data();
        for (const ParticleId id : receivedIds_[r])
        {
            const std::size_t g = index(id) - p.size();
            std::copy(q, q + width, ghosts.begin() + g*width);
            q += width;
        }
    }
}

double DomainCommunicator::sum(double x) const
{
    scratch_.assign(1, x);
    transport_.sum(scratch_);
    return scratch_[0];
}

void DomainCommunicator::sumEach(std::vector<double>& values) const
{
    transport_.sum(values);
}

double DomainCommunicator::max(double x) const
{
    return transport_.max(x);
}
}
