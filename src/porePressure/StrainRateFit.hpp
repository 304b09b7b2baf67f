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
// The sums are one flat array (one vectorisable add per element): sum x,
// sum v, the upper triangle of sum x x^T (symmetric bit for bit, as
// r_i r_j = r_j r_i) and sum v x^T (column-major).
class StrainRateAccumulator
{
public:
    void clear()
    {
        n_ = 0;
        origin_.setZero();
        for (double& s : s_) s = 0.0;
    }
    void add(const dem::Vec3& x, const dem::Vec3& v)  // inline: the hot loop
    {
        if (n_ == 0) origin_ = x;
        addOffset(x - origin_, v);
    }
    // clear() and add(x, v), bit for bit (the sums start at +0 + term):
    // x becomes the origin
    void start(const dem::Vec3& x, const dem::Vec3& v)
    {
        origin_ = x;
        n_ = 1;
        const dem::Vec3 r = x - origin_;
        accumulate<set>(s_, r[0], r[1], r[2], v[0], v[1], v[2]);
    }
    // add(x, v) for a caller that has r = x - origin (after the first add)
    void addOffset(const dem::Vec3& r, const dem::Vec3& v)
    {
        ++n_;
        accumulate<plus>(s_, r[0], r[1], r[2], v[0], v[1], v[2]);
    }
    // A pair of spheres a, b, each an element of the other, d = x_b - x_a
    // with x_a, x_b the origins of A and B: A.addOffset(d, vb) and
    // B.addOffset(-d, va), bit for bit: -(x_b - x_a) = x_a - x_b,
    // (-p)(-q) = pq and s + (-p) = s - p. A and B distinct.
    static void addPair(StrainRateAccumulator& A, StrainRateAccumulator& B, const dem::Vec3& d,
                        const dem::Vec3& vb, const dem::Vec3& va)
    {
        ++A.n_;
        ++B.n_;
        const double d0 = d[0], d1 = d[1], d2 = d[2];
        accumulate<plus>(A.s_, d0, d1, d2, vb[0], vb[1], vb[2]);
        accumulate<minus>(B.s_, d0, d1, d2, va[0], va[1], va[2]);
    }
    int size() const { return n_; }
    StrainRateFit fit(double rankTolerance = 1e-6) const;
    // fit(rankTolerance).volumetricRate() and its rank, to round-off (not bit
    // for bit: the well-conditioned case forms only the trace,
    // tr(C M^-1) = sum_ij C_ij adj(M)_ij / det M for the symmetric M, with
    // C = sum v x^T - sum v xm^T and M = sum x x^T - sum x xm^T; otherwise fit())
    double volumetricRate(double rankTolerance, int& rank) const;

private:
    static constexpr int size_ = 21;
    // The sums of an element at offset r (minus: at -r), velocity v, in
    // registers (an array of terms would be stored as scalars and not
    // forward to the packed loads of the sums); set: the sums start at
    // +0 + term, as after clear().
    enum Mode { set, plus, minus };
    template<Mode mode>
    static void accumulate(double* __restrict s, double r0, double r1, double r2, double v0, double v1, double v2)
    {
        // terms even in r: v and r r^T
        const auto even = [s](int k, double t) { s[k] = (mode == set ? 0.0 : s[k]) + t; };
        // terms odd in r: r and v r^T
        const auto odd = [s](int k, double t) { s[k] = mode == minus ? s[k] - t : (mode == set ? 0.0 : s[k]) + t; };
        odd(0, r0);
        odd(1, r1);
        odd(2, r2);
        even(3, v0);
        even(4, v1);
        even(5, v2);
        even(6, r0*r0);
        even(7, r0*r1);
        even(8, r0*r2);
        even(9, r1*r1);
        even(10, r1*r2);
        even(11, r2*r2);
        odd(12, v0*r0);
        odd(13, v1*r0);
        odd(14, v2*r0);
        odd(15, v0*r1);
        odd(16, v1*r1);
        odd(17, v2*r1);
        odd(18, v0*r2);
        odd(19, v1*r2);
        odd(20, v2*r2);
    }
    int n_ = 0;
    dem::Vec3 origin_ = dem::Vec3::Zero();
    // sum x (0-2), sum v (3-5), sum x x^T: xx xy xz yy yz zz (6-11),
    // sum v x^T column-major (12-20)
    alignas(16) double s_[size_] = {};
};
}
