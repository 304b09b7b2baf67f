// Least-squares velocity gradient of a cloud of elements (Okada & Ochiai
// 2007, eqs 1-4): with the mean velocity and centroid of the elements (eq 1)
// and the relative values v~ = v - mean(v), x~ = x - mean(x) (eq 2), find the
// tensor B (the paper's "strain rate tensor" beta_ij) with v~ ~ B x~ (eq 3)
// minimising sum |v~ - B x~|^2. The normal equations (eq 4; the extracted
// text garbles the right-hand side as v~ v~, the least-squares reading is
// v~ x~) are
//     B M = C,   M = sum x~ x~^T (3x3, symmetric),   C = sum v~ x~^T.
//
// Rank-deficient case (fewer than 4 non-coplanar elements: 1 element gives
// M = 0, 2 give a line, 3 a plane): B = C M^+ with the pseudo-inverse of M
// from its eigen-decomposition, eigenvalues below rankTolerance * lambda_max
// treated as zero. B then holds only the gradient along the directions the
// elements span (along a line of two elements: their relative stretching
// rate), and is zero for a single element. It never produces NaN or Inf.
#pragma once

#include "dem/Vec3.hpp"

#include <Eigen/Core>

namespace porePressure
{
struct StrainRateFit
{
    Eigen::Matrix3d gradient = Eigen::Matrix3d::Zero();  // B, [1/s]
    int rank = 0;                                       // of M (0..3)
    int elements = 0;

    // trace(B) = div v [1/s]; negative when the elements converge.
    double volumetricRate() const { return gradient.trace(); }
};

// Accumulates elements (position, velocity) and fits B. Positions are taken
// relative to the first element added to keep the sums well conditioned.
class StrainRateAccumulator
{
public:
    void clear();
    void add(const dem::Vec3& x, const dem::Vec3& v)  // inline: the hot loop
    {
        if (n_ == 0) origin_ = x;
        const dem::Vec3 r = x - origin_;
        ++n_;
        sx_ += r;
        sv_ += v;
        sxx_.noalias() += r*r.transpose();
        svx_.noalias() += v*r.transpose();
    }
    int size() const { return n_; }
    StrainRateFit fit(double rankTolerance = 1e-6) const;

private:
    int n_ = 0;
    dem::Vec3 origin_ = dem::Vec3::Zero();
    dem::Vec3 sx_ = dem::Vec3::Zero(), sv_ = dem::Vec3::Zero();
    Eigen::Matrix3d sxx_ = Eigen::Matrix3d::Zero();  // sum x x^T
    Eigen::Matrix3d svx_ = Eigen::Matrix3d::Zero();  // sum v x^T
};
}
