// The spatial decomposition of a distributed DEM run: a box split into
// n[0] x n[1] x n[2] equal boxes (OpenFOAM's `simple` layout), box
// (ix, iy, iz) owned by rank ix + n[0]*(iy + n[1]*iz). The outer boxes reach
// to infinity, so every point has an owner: a particle that leaves the box
// (an open top) stays in the run, with the rank at that side.
#pragma once

#include "dem/Vec3.hpp"

#include <array>
#include <vector>

namespace dem
{
class BoxDecomposition
{
public:
    BoxDecomposition(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& n);

    int ranks() const { return n_[0]*n_[1]*n_[2]; }
    const std::array<int, 3>& divisions() const { return n_; }

    // The rank whose box holds x (points on a cut belong to the upper box).
    int owner(const Vec3& x) const;
    // The distance from x to the box of `rank` (0 inside it).
    double distance(int rank, const Vec3& x) const;

private:
    std::array<int, 3> n_;
    // Interior cut positions along each axis, n[d] - 1 of them, ascending
    std::array<std::vector<double>, 3> cuts_;
};
}
