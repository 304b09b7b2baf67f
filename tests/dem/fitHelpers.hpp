// Shared helpers of the DEM unit tests that check a motion against its
// analytic law: one report line per checked quantity, and the least-squares
// fits of an acceleration and a slope from a sampled history.
#pragma once

#include <Eigen/Dense>

#include <cstdio>
#include <vector>

namespace demTest
{
// One line per checked quantity, so the log shows how close each result is.
inline void report(const char* what, double measured, double analytic)
{
    std::printf("  %-34s measured % .9e  analytic % .9e  rel.err % .2e\n", what, measured, analytic,
                analytic != 0.0 ? (measured - analytic)/analytic : measured);
}

// Least-squares fits on time-centred abscissae (well conditioned).
inline double fitQuadraticAcceleration(const std::vector<double>& t, const std::vector<double>& s)
{
    const Eigen::Index n = static_cast<Eigen::Index>(t.size());
    double tMean = 0.0;
    for (double ti : t) tMean += ti;
    tMean /= static_cast<double>(n);
    Eigen::MatrixXd A(n, 3);
    Eigen::VectorXd b(n);
    for (Eigen::Index k = 0; k < n; ++k)
    {
        const double tc = t[static_cast<std::size_t>(k)] - tMean;
        A(k, 0) = 1.0; A(k, 1) = tc; A(k, 2) = 0.5*tc*tc;
        b(k) = s[static_cast<std::size_t>(k)];
    }
    return A.colPivHouseholderQr().solve(b)(2);
}

inline double fitLinearSlope(const std::vector<double>& t, const std::vector<double>& y)
{
    const std::size_t n = t.size();
    double tm = 0.0, ym = 0.0;
    for (std::size_t k = 0; k < n; ++k) { tm += t[k]; ym += y[k]; }
    tm /= static_cast<double>(n); ym /= static_cast<double>(n);
    double stt = 0.0, sty = 0.0;
    for (std::size_t k = 0; k < n; ++k) { stt += (t[k] - tm)*(t[k] - tm); sty += (t[k] - tm)*(y[k] - ym); }
    return sty/stt;
}

} // namespace demTest
