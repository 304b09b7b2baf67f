#include "dem/Decomposition.hpp"
#include "dem/Error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem
{

BoxDecomposition::BoxDecomposition(const Vec3& lo, const Vec3& hi, const std::array<int, 3>& n)
    : n_(n)
{
    for (int d = 0; d < 3; ++d)
    {
        if (n[d] < 1) fail("decomposition: ", n[d], " divisions along axis ", d, " (must be >= 1)");
        if (n[d] > 1 && !(hi[d] > lo[d]))
            fail("decomposition: ", n[d], " divisions along axis ", d, " of a box of extent ", hi[d] - lo[d],
                 " m (the particles do not spread along that axis)");
        for (int k = 1; k < n[d]; ++k) cuts_[d].push_back(lo[d] + (hi[d] - lo[d])*k/n[d]);
    }
}

int BoxDecomposition::owner(const Vec3& x) const
{
    int i[3];
    for (int d = 0; d < 3; ++d)
    {
        if (std::isnan(x[d])) fail("decomposition: a particle position is not a number (the run became unstable)");
        i[d] = static_cast<int>(std::upper_bound(cuts_[d].begin(), cuts_[d].end(), x[d]) - cuts_[d].begin());
    }
    return i[0] + n_[0]*(i[1] + n_[1]*i[2]);
}

double BoxDecomposition::distance(int rank, const Vec3& x) const
{
    const int i[3] = {rank % n_[0], (rank/n_[0]) % n_[1], rank/(n_[0]*n_[1])};
    constexpr double inf = std::numeric_limits<double>::infinity();
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d)
    {
        const double lo = i[d] == 0 ? -inf : cuts_[d][i[d] - 1];
        const double hi = i[d] == n_[d] - 1 ? inf : cuts_[d][i[d]];
        const double out = x[d] < lo ? lo - x[d] : (x[d] > hi ? x[d] - hi : 0.0);
        d2 += out*out;
    }
    return std::sqrt(d2);
}
}
