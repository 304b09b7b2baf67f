// The candidate pairs of overlapping measurement spheres: a Verlet-style
// list of the pairs (a, b), a < b, closer than R_a + R_b + skin at its last
// build, found on a flat linked-cell grid over the particles' bounding box
// (cells >= 2 R_max + skin wide, at most ~2n cells, counting sort).
//
// Beside dem::NeighbourList, which lists contacts (reach r_a + r_b): the
// spheres reach R = radiusRatio r, further than any contact, and their list
// is rebuilt on its own criterion. skin = r_max / 4; the list is stale when
// some ball moved more than skin/2 since the build, when a radius changed
// or the particles changed (invalidate()). Sorted, so the order of the pairs
// does not depend on the grid.
#pragma once

#include "dem/Particles.hpp"

#include <cstddef>
#include <utility>
#include <vector>

namespace porePressure
{
class SpherePairCandidates
{
public:
    using Pair = std::pair<std::size_t, std::size_t>;

    // true when a rebuild is needed for the particles' current positions
    bool stale(const dem::Particles& particles) const;
    // Candidates for the sphere radii R (one per particle, current order)
    void build(const dem::Particles& particles, const std::vector<double>& R);
    // The particles were reordered, added or removed: rebuild at next use
    void invalidate() { valid_ = false; }

    const std::vector<Pair>& pairs() const { return candidates_; }
    double skin() const { return skin_; }

private:
    std::vector<Pair> candidates_;
    std::vector<dem::Vec3> xRef_;  // positions at the last build
    std::vector<double> rRef_;     // ball radii at the last build
    double skin_ = 0.0;
    bool valid_ = false;
    // flat-grid scratch of build (counting sort)
    std::vector<std::size_t> cellStart_, cellItems_, cellOf_;
};
}
