#include "porePressure/StrainRateFit.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace porePressure
{
StrainRateFit StrainRateAccumulator::fit(double rankTolerance) const
{
    StrainRateFit f;
    f.elements = n_;
    if (n_ < 2) return f;

    // Central sums (eq 2) from the raw ones: sum x~ x~^T = sum x x^T - n xm xm^T
    const double inv = 1.0/n_;
    const dem::Vec3 sx(s_[0], s_[1], s_[2]), sv(s_[3], s_[4], s_[5]);
    const dem::Vec3 xm = sx*inv, vm = sv*inv;
    Eigen::Matrix3d S;
    S << s_[6], s_[7], s_[8],
         s_[7], s_[9], s_[10],
         s_[8], s_[10], s_[11];
    const Eigen::Map<const Eigen::Matrix3d> svx(s_ + 12);  // column-major
    Eigen::Matrix3d M = S - n_*xm*xm.transpose();
    const Eigen::Matrix3d C = svx - n_*vm*xm.transpose();
    M = 0.5*(M + M.transpose());  // exact symmetry for the eigen-solver

    // Well conditioned (the usual sphere): lambda_min/lambda_max >= det/tr^3
    // (lambda_max <= tr, lambda_min >= det/lambda_max^2), so det/tr^3 above
    // the tolerance means full rank and the pseudo-inverse is the inverse:
    // the adjugate, without an eigen-decomposition (a third of the coupling's
    // time). Equal to the eigen path to round-off.
    const double tr = M.trace();
    const double det = M.determinant();
    if (tr > 0.0 && det > rankTolerance*tr*tr*tr)
    {
        Eigen::Matrix3d adj;
        adj(0, 0) = M(1, 1)*M(2, 2) - M(1, 2)*M(2, 1);
        adj(0, 1) = M(0, 2)*M(2, 1) - M(0, 1)*M(2, 2);
        adj(0, 2) = M(0, 1)*M(1, 2) - M(0, 2)*M(1, 1);
        adj(1, 1) = M(0, 0)*M(2, 2) - M(0, 2)*M(2, 0);
        adj(1, 2) = M(0, 2)*M(1, 0) - M(0, 0)*M(1, 2);
        adj(2, 2) = M(0, 0)*M(1, 1) - M(0, 1)*M(1, 0);
        adj(1, 0) = adj(0, 1);
        adj(2, 0) = adj(0, 2);
        adj(2, 1) = adj(1, 2);
        f.rank = 3;
        f.gradient = C*(adj/det);
        return f;
    }

    // Pseudo-inverse of the symmetric M (see header): exact inverse at full rank
    // Closed form for 3x3 (no iterations); the QR iteration only as a
    // fallback should it ever return a non-finite result.
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(M);
    if (!eig.eigenvalues().allFinite() || !eig.eigenvectors().allFinite()) eig.compute(M);
    const Eigen::Vector3d lambda = eig.eigenvalues();
    const double lmax = std::max(lambda.cwiseAbs().maxCoeff(), 0.0);
    if (!(lmax > 0.0)) return f;  // all elements at one point
    Eigen::Vector3d invLambda = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
        if (lambda[k] > rankTolerance*lmax)
        {
            invLambda[k] = 1.0/lambda[k];
            ++f.rank;
        }
    }
    const Eigen::Matrix3d& Q = eig.eigenvectors();
    f.gradient = C*(Q*invLambda.asDiagonal()*Q.transpose());
    return f;
}
}
