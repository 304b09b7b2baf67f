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

double StrainRateAccumulator::volumetricRate(double rankTolerance, int& rank) const
{
    rank = 0;
    if (n_ < 2) return 0.0;
    // Central sums (eq 2): M = S - sx xm^T (symmetric: sx_i xm_j and sx_j xm_i
    // differ by round-off only, the upper triangle is used), C = svx - sv xm^T
    const double inv = 1.0/n_;
    const double xm0 = s_[0]*inv, xm1 = s_[1]*inv, xm2 = s_[2]*inv;
    const double m00 = s_[6] - s_[0]*xm0, m01 = s_[7] - s_[0]*xm1, m02 = s_[8] - s_[0]*xm2;
    const double m11 = s_[9] - s_[1]*xm1, m12 = s_[10] - s_[1]*xm2, m22 = s_[11] - s_[2]*xm2;
    const double a00 = m11*m22 - m12*m12, a01 = m02*m12 - m01*m22, a02 = m01*m12 - m02*m11;
    const double a11 = m00*m22 - m02*m02, a12 = m02*m01 - m00*m12, a22 = m00*m11 - m01*m01;
    const double tr = m00 + m11 + m22;
    const double det = m00*a00 + m01*a01 + m02*a02;
    if (!(tr > 0.0 && det > rankTolerance*tr*tr*tr))
    {
        const StrainRateFit f = fit(rankTolerance);
        rank = f.rank;
        return f.volumetricRate();
    }
    // C column-major in s_[12..20]: C_ij = s_[12 + 3 j + i] - sv_i xm_j
    const double* c = s_ + 12;
    const double sv0 = s_[3], sv1 = s_[4], sv2 = s_[5];
    const double c00 = c[0] - sv0*xm0, c10 = c[1] - sv1*xm0, c20 = c[2] - sv2*xm0;
    const double c01 = c[3] - sv0*xm1, c11 = c[4] - sv1*xm1, c21 = c[5] - sv2*xm1;
    const double c02 = c[6] - sv0*xm2, c12 = c[7] - sv1*xm2, c22 = c[8] - sv2*xm2;
    const double t = c00*a00 + c11*a11 + c22*a22 + (c01 + c10)*a01 + (c02 + c20)*a02 + (c12 + c21)*a12;
    rank = 3;
    return t/det;
}
}
