#include "dem/NeighbourList.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace dem
{

namespace
{
struct IdPairHash
{
    std::size_t operator()(const std::pair<ParticleId, ParticleId>& k) const
    {
        return std::hash<ParticleId>()(k.first*1000003 ^ k.second);
    }
};
}

NeighbourList::NeighbourList(double skin, int sortInterval)
    : skin_(0.0), sortInterval_(sortInterval)
{
    setSkin(skin);
}

void NeighbourList::setSkin(double skin)
{
    if (!(skin >= 0.0) || !std::isfinite(skin)) fail("neighbour list: skin must be >= 0, got ", skin);
    skin_ = skin;
    valid_ = false;
}

bool NeighbourList::update(Particles& p, const std::vector<std::unique_ptr<Wall>>& walls, bool force)
{
    if (!force && !needsBuild(p, walls)) return false;
    build(p, walls);
    return true;
}

bool NeighbourList::needsBuild(const Particles& p, const std::vector<std::unique_ptr<Wall>>& walls) const
{
    if (!valid_ || xRef_.size() != p.sizeWithGhosts() || wallPositionRef_.size() != walls.size()) return true;
    double maxDisp2 = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        const double d2 = (p.x[i] - xRef_[i]).squaredNorm();
        // written so that a NaN position triggers a build, which reports it
        if (!(d2 <= maxDisp2)) maxDisp2 = std::isnan(d2) ? std::numeric_limits<double>::infinity() : d2;
    }
    double maxWall = 0.0;
    for (std::size_t w = 0; w < walls.size(); ++w)
        maxWall = std::max(maxWall, std::abs(walls[w]->position() - wallPositionRef_[w]));
    const double maxDisp = std::sqrt(maxDisp2);
    // Builds come at least every skin/2 of motion, so a particle that moved a
    // whole radius further took a step no stable DEM step takes: stop with a
    // message before the runaway overflows into a floating-point trap.
    if (2.0*maxDisp >= skin_ && std::isfinite(maxDisp) && maxDisp > 0.5*skin_ + p.maxRadius())
        fail("the run has become unstable: a particle moved ", maxDisp, " m since the neighbour list was"
             " built (more than its radius beyond the skin); the time step is too large for the forces"
             " acting (contacts, coupling, walls)");
    // A pair not in the list was at least `skin` apart (surface to surface);
    // both moving towards each other close at most 2*maxDisp.
    return 2.0*maxDisp >= skin_ || maxDisp + maxWall >= skin_ || !std::isfinite(maxWall);
}

void NeighbourList::build(Particles& p, const std::vector<std::unique_ptr<Wall>>& walls)
{
    const std::size_t n = p.sizeWithGhosts();
    const std::size_t nOwned = p.size();
    if (n >= std::numeric_limits<Index>::max() - 1) fail("neighbour list: too many particles for 32-bit indices");

    // Bounding box; a non-finite position is a blown-up run: stop and say who.
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
    Vec3 hi = -lo;
    for (std::size_t i = 0; i < n; ++i)
    {
        if (!p.x[i].allFinite() || !p.v[i].allFinite() || !p.omega[i].allFinite())
            fail("particle ", p.id[i], " has a non-finite position or velocity (the run became unstable;"
                 " check the time step against the critical time step)");
        lo = lo.cwiseMin(p.x[i]);
        hi = hi.cwiseMax(p.x[i]);
    }
    if (n == 0) lo = hi = Vec3::Zero();

    // Cells at least as large as the largest cut-off; coarser if the particles
    // are so spread out that the grid would be much larger than N.
    // (ghosts included: a pair of an owned particle and a ghost has its cut-off too)
    const double rMax = n == 0 ? 0.0 : *std::max_element(p.radius.begin(), p.radius.end());
    double h = std::max(2.0*rMax + skin_, 1e-12);
    // Finite but absurdly spread particles (a run blowing up) would overflow
    // the cell counts below: say so instead of trapping an FPE.
    for (int d = 0; d < 3; ++d)
        if (!((hi[d] - lo[d])/h < 1e12))
            fail("particles spread over ", hi[d] - lo[d], " m along axis ", d, " (", (hi[d] - lo[d])/h,
                 " contact ranges): the run became unstable; check the time step against the critical time step");
    const double maxCells = 4.0*static_cast<double>(n) + 64.0;
    auto cellsAlong = [&](int d) { return static_cast<long>(std::floor((hi[d] - lo[d])/h)) + 1; };
    while (static_cast<double>(cellsAlong(0))*cellsAlong(1)*cellsAlong(2) > maxCells) h *= 1.25;
    gridOrigin_ = lo;
    cellSize_ = h;
    nx_ = cellsAlong(0); ny_ = cellsAlong(1); nz_ = cellsAlong(2);
    const std::size_t nCells = static_cast<std::size_t>(nx_*ny_*nz_);

    auto cellIndexOf = [&](const Vec3& x) {
        const long ix = std::min(nx_ - 1, static_cast<long>((x.x() - lo.x())/h));
        const long iy = std::min(ny_ - 1, static_cast<long>((x.y() - lo.y())/h));
        const long iz = std::min(nz_ - 1, static_cast<long>((x.z() - lo.z())/h));
        return static_cast<std::size_t>(ix + nx_*(iy + ny_*iz));
    };

    // Counting sort of particles into cells.
    std::vector<std::size_t> cellOf(n);
    std::vector<Index> cellStart(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i) { cellOf[i] = cellIndexOf(p.x[i]); ++cellStart[cellOf[i] + 1]; }
    for (std::size_t c = 0; c < nCells; ++c) cellStart[c + 1] += cellStart[c];
    std::vector<Index> cellParticles(n);
    {
        std::vector<Index> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t i = 0; i < n; ++i) cellParticles[fill[cellOf[i]]++] = static_cast<Index>(i);
    }

    // Keep the previous list for the history carry-over. Particles may have
    // been appended since (then they have no old row); any other change of the
    // particle set drops the history.
    const std::size_t oldN = oldId_.size();
    const bool carry = !carryById_ && n >= oldN && rowStart.size() == oldN + 1;
    oldRowStart_.swap(rowStart);
    oldPartner_.swap(partner);
    oldHistory_.swap(history);
    oldId_ = p.id;

    // Spatial sort: new index k holds old particle order[k].
    std::vector<std::size_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = k;
    if (sortInterval_ > 0 && builds_ % static_cast<std::size_t>(sortInterval_) == 0)
    {
        // Particles in cell order, the axis with the fewest cells varying
        // fastest and the one with the most slowest (a flat bed: z fastest).
        // A particle's neighbours in the next layer along the slowest axis
        // are then (product of the two smaller extents) cells away in memory
        // rather than possibly the product of the two larger ones, so more of
        // them are still in cache when they are needed (1.6x faster at 520k
        // particles in a 3 m x 2.8 m x 0.18 m bed).
        const long extent[3] = {nx_, ny_, nz_};
        int axis[3] = {0, 1, 2};  // fastest first
        std::stable_sort(axis, axis + 3, [&](int a, int b) { return extent[a] < extent[b]; });
        order.clear();
        long c3[3];
        for (c3[axis[2]] = 0; c3[axis[2]] < extent[axis[2]]; ++c3[axis[2]])
            for (c3[axis[1]] = 0; c3[axis[1]] < extent[axis[1]]; ++c3[axis[1]])
                for (c3[axis[0]] = 0; c3[axis[0]] < extent[axis[0]]; ++c3[axis[0]])
                {
                    const std::size_t c = static_cast<std::size_t>(c3[0] + nx_*(c3[1] + ny_*c3[2]));
                    order.insert(order.end(), cellParticles.begin() + cellStart[c], cellParticles.begin() + cellStart[c + 1]);
                }
        // owned particles first, each range in cell order
        if (nOwned < n)
            std::stable_partition(order.begin(), order.end(), [nOwned](std::size_t i) { return i < nOwned; });
        p.reorder(order);
        std::vector<std::size_t> sortedCellOf(n);
        for (std::size_t k = 0; k < n; ++k) sortedCellOf[k] = cellOf[order[k]];
        cellOf.swap(sortedCellOf);
        std::vector<Index> fill(cellStart.begin(), cellStart.end() - 1);
        for (std::size_t k = 0; k < n; ++k) cellParticles[fill[cellOf[k]]++] = static_cast<Index>(k);
    }

    buildPairs(p, cellOf, cellStart, cellParticles, carry ? &order : nullptr);
    buildWallContacts(p, walls, carry && wallPositionRef_.size() == walls.size());
    carryById_ = false;
    pendingHistory_ = HistoryById{};

    xRef_ = p.x;
    wallPositionRef_.resize(walls.size());
    for (std::size_t w = 0; w < walls.size(); ++w) wallPositionRef_[w] = walls[w]->position();
    valid_ = true;
    ++builds_;
}

}

namespace dem
{

void NeighbourList::buildPairs(const Particles& p, const std::vector<std::size_t>& cellOf,
                               const std::vector<Index>& cellStart, const std::vector<Index>& cellParticles,
                               const std::vector<std::size_t>* oldIndexOf)
{
    const std::size_t n = p.sizeWithGhosts();
    const std::size_t nOwned = p.size();
    rowStart.assign(n + 1, 0);
    partner.clear();
    partner.reserve(oldPartner_.size() + n);
    history.clear();
    history.reserve(oldPartner_.size() + n);
    const std::size_t oldN = oldRowStart_.empty() ? 0 : oldRowStart_.size() - 1;
    // (migration: the histories handed over, by ids)
    std::unordered_map<std::pair<ParticleId, ParticleId>, ContactHistory, IdPairHash> byId;
    if (carryById_)
        for (const auto& pr : pendingHistory_.pairs) byId.emplace(std::make_pair(pr.a, pr.b), pr.history);

    // ghosts (i >= nOwned) have no rows
    for (std::size_t i = 0; i < nOwned; ++i)
    {
        const long c = static_cast<long>(cellOf[i]);
        const long ix = c % nx_, iy = (c/nx_) % ny_, iz = c/(nx_*ny_);
        const Vec3& xi = p.x[i];
        const double ri = p.radius[i] + skin_;
        const ParticleId idi = p.id[i];
        for (long z = std::max(0L, iz - 1); z <= std::min(nz_ - 1, iz + 1); ++z)
            for (long y = std::max(0L, iy - 1); y <= std::min(ny_ - 1, iy + 1); ++y)
                for (long x = std::max(0L, ix - 1); x <= std::min(nx_ - 1, ix + 1); ++x)
                {
                    const std::size_t nc = static_cast<std::size_t>(x + nx_*(y + ny_*z));
                    for (Index k = cellStart[nc]; k < cellStart[nc + 1]; ++k)
                    {
                        const Index j = cellParticles[k];
                        if (p.id[j] <= idi) continue;
                        const double cut = ri + p.radius[j];
                        const double d2 = (p.x[j] - xi).squaredNorm();
                        if (d2 < cut*cut)
                        {
                            // Coincident centres have no contact normal (1/0 in the
                            // contact loop): found here, where pairs are made, not
                            // checked in the contact loop every step
                            if (d2 == 0.0)
                                fail("particles ", idi, " and ", p.id[j], " are at the same position (",
                                     xi.transpose(), "): their contact has no normal");
                            partner.push_back(j);
                            history.emplace_back();
                        }
                    }
                }
        rowStart[i + 1] = static_cast<Index>(partner.size());

        if (!byId.empty())
            for (Index kn = rowStart[i]; kn < rowStart[i + 1]; ++kn)
            {
                const auto it = byId.find(std::make_pair(idi, p.id[partner[kn]]));
                if (it != byId.end()) history[kn] = it->second;
            }

        // Carry over the history of pairs that were touching at the last build.
        if (!oldIndexOf) continue;
        const std::size_t oi = (*oldIndexOf)[i];
        if (oi >= oldN) continue;
        for (Index ko = oldRowStart_[oi]; ko < oldRowStart_[oi + 1]; ++ko)
        {
            if (oldHistory_[ko].isZero()) continue;
            const ParticleId idj = oldId_[oldPartner_[ko]];
            for (Index kn = rowStart[i]; kn < rowStart[i + 1]; ++kn)
                if (p.id[partner[kn]] == idj) { history[kn] = oldHistory_[ko]; break; }
        }
    }
    for (std::size_t i = nOwned; i < n; ++i) rowStart[i + 1] = static_cast<Index>(partner.size());
}

void NeighbourList::buildWallContacts(const Particles& p, const std::vector<std::unique_ptr<Wall>>& walls,
                                      bool carry)
{
    // History of touching particle-wall pairs, keyed by (particle id, wall).
    const std::size_t nWalls = walls.size();
    std::unordered_map<ParticleId, ContactHistory> old;
    if (carryById_)
        for (const auto& wp : pendingHistory_.wallPairs)
            old.emplace(wp.particle*static_cast<ParticleId>(nWalls) + wp.wall, wp.history);
    else if (carry)
        for (const auto& wc : wallContacts)
            if (!wc.history.isZero()) old.emplace(oldId_[wc.particle]*static_cast<ParticleId>(nWalls) + wc.wall, wc.history);

    wallContacts.clear();
    for (std::size_t w = 0; w < nWalls; ++w)
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            if (walls[w]->closestPoint(p.x[i]).distance - p.radius[i] >= skin_) continue;
            WallContact wc{static_cast<Index>(i), static_cast<Index>(w), {}};
            if (!old.empty())
            {
                const auto it = old.find(p.id[i]*static_cast<ParticleId>(nWalls) + static_cast<ParticleId>(w));
                if (it != old.end()) wc.history = it->second;
            }
            wallContacts.push_back(wc);
        }
}

}

namespace dem
{

NeighbourListState NeighbourList::state(const Particles& p) const
{
    NeighbourListState s;
    s.valid = valid_ && rowStart.size() == p.sizeWithGhosts() + 1 && xRef_.size() == p.sizeWithGhosts();
    s.builds = builds_;
    if (!s.valid) return s;
    s.referenceId = p.id;
    s.referencePosition = xRef_;
    s.wallPositionReference = wallPositionRef_;
    s.pairs.reserve(partner.size());
    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = rowStart[i]; k < rowStart[i + 1]; ++k)
            s.pairs.push_back({p.id[i], p.id[partner[k]], history[k]});
    s.wallPairs.reserve(wallContacts.size());
    for (const auto& wc : wallContacts) s.wallPairs.push_back({p.id[wc.particle], wc.wall, wc.history});
    return s;
}

void NeighbourList::restore(const NeighbourListState& s, const Particles& p, std::size_t nWalls)
{
    builds_ = s.builds;
    oldRowStart_.clear();
    oldPartner_.clear();
    oldHistory_.clear();
    if (!s.valid)
    {
        valid_ = false;
        rowStart.clear(); partner.clear(); history.clear(); wallContacts.clear();
        xRef_.clear(); wallPositionRef_.clear(); oldId_.clear();
        return;
    }
    const std::size_t n = p.size();
    if (s.referenceId.size() != n || s.referencePosition.size() != n)
        fail("neighbour list state: ", s.referenceId.size(), " reference positions for ", n, " particles");
    if (s.wallPositionReference.size() != nWalls)
        fail("neighbour list state: ", s.wallPositionReference.size(), " wall references for ", nWalls, " walls");

    std::unordered_map<ParticleId, Index> indexOf;
    indexOf.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
        if (!indexOf.emplace(p.id[i], static_cast<Index>(i)).second) fail("particle id ", p.id[i], " is not unique");
    auto index = [&](ParticleId id) {
        const auto it = indexOf.find(id);
        if (it == indexOf.end()) fail("neighbour list state: no particle with id ", id);
        return it->second;
    };

    xRef_.assign(n, Vec3::Zero());
    std::vector<bool> seen(n, false);
    for (std::size_t k = 0; k < n; ++k)
    {
        const Index i = index(s.referenceId[k]);
        if (seen[i]) fail("neighbour list state: particle ", s.referenceId[k], " listed twice");
        seen[i] = true;
        xRef_[i] = s.referencePosition[k];
    }
    wallPositionRef_ = s.wallPositionReference;

    // Rows in the current particle order, each row's entries in the order of
    // the state (a stable counting sort by row).
    rowStart.assign(n + 1, 0);
    std::vector<Index> rowOf(s.pairs.size()), partnerOf(s.pairs.size());
    for (std::size_t q = 0; q < s.pairs.size(); ++q)
    {
        const auto& pr = s.pairs[q];
        if (!(pr.a < pr.b)) fail("neighbour list state: pair (", pr.a, ", ", pr.b, ") is not ordered by id");
        rowOf[q] = index(pr.a);
        partnerOf[q] = index(pr.b);
        ++rowStart[rowOf[q] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) rowStart[i + 1] += rowStart[i];
    partner.assign(s.pairs.size(), 0);
    history.assign(s.pairs.size(), ContactHistory{});
    {
        std::vector<Index> fill(rowStart.begin(), rowStart.end() - 1);
        for (std::size_t q = 0; q < s.pairs.size(); ++q)
        {
            const Index k = fill[rowOf[q]]++;
            partner[k] = partnerOf[q];
            history[k] = s.pairs[q].history;
        }
    }

    wallContacts.clear();
    wallContacts.reserve(s.wallPairs.size());
    for (const auto& wp : s.wallPairs)
    {
        if (wp.wall >= nWalls) fail("neighbour list state: wall index ", wp.wall, " for ", nWalls, " walls");
        if (!wallContacts.empty() && wp.wall < wallContacts.back().wall)
            fail("neighbour list state: particle-wall contacts are not grouped by wall");
        wallContacts.push_back({index(wp.particle), wp.wall, wp.history});
    }

    // As after a build: the next build carries the history over from here.
    oldId_ = p.id;
    valid_ = true;
}

}

namespace dem
{

HistoryById NeighbourList::historyById(const Particles& p) const
{
    HistoryById h;
    if (!carryById_ && rowStart.size() != p.sizeWithGhosts() + 1) return h;  // no list: no history
    if (carryById_) return pendingHistory_;  // not built since it was handed over
    for (std::size_t i = 0; i < p.size(); ++i)
        for (Index k = rowStart[i]; k < rowStart[i + 1]; ++k)
            if (!history[k].isZero()) h.pairs.push_back({p.id[i], p.id[partner[k]], history[k]});
    for (const auto& wc : wallContacts)
        if (!wc.history.isZero()) h.wallPairs.push_back({p.id[wc.particle], wc.wall, wc.history});
    return h;
}

void NeighbourList::carryHistory(HistoryById h)
{
    pendingHistory_ = std::move(h);
    carryById_ = true;
    valid_ = false;
}

}
