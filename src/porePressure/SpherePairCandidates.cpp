#include "porePressure/SpherePairCandidates.hpp"

#include <algorithm>
#include <cmath>

namespace porePressure
{
bool SpherePairCandidates::stale(const dem::Particles& particles) const
{
    const std::size_t n = particles.size();
    if (!valid_ || xRef_.size() != n || rRef_.size() != n) return true;
    for (std::size_t i = 0; i < n; ++i)
        if (particles.radius[i] != rRef_[i]) return true;
    // Every pair now closer than R_a + R_b was closer than R_a + R_b + skin at
    // the build as long as no ball moved more than skin/2.
    const double lim2 = 0.25*skin_*skin_;
    for (std::size_t i = 0; i < n; ++i)
    {
        const dem::Vec3 d = particles.x[i] - xRef_[i];
        if (!(d.squaredNorm() <= lim2)) return true;  // also catches NaN
    }
    return false;
}

void SpherePairCandidates::build(const dem::Particles& particles, const std::vector<double>& R)
{
    const std::size_t n = particles.size();
    xRef_.assign(particles.x.begin(), particles.x.end());
    rRef_.assign(particles.radius.begin(), particles.radius.end());
    candidates_.clear();
    valid_ = true;

    double Rmax = 0.0, rmax = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        Rmax = std::max(Rmax, R[i]);
        rmax = std::max(rmax, particles.radius[i]);
    }
    skin_ = 0.25*rmax;
    if (n < 2 || !(Rmax > 0.0)) return;

    // Flat grid over the bounding box, cells >= 2 Rmax + skin wide, so all
    // candidates lie in the 27 cells around a ball; at most ~2n cells.
    dem::Vec3 lo = particles.x[0], hi = particles.x[0];
    for (std::size_t i = 1; i < n; ++i)
    {
        lo = lo.cwiseMin(particles.x[i]);
        hi = hi.cwiseMax(particles.x[i]);
    }
    double h = 2.0*Rmax + skin_;
    const dem::Vec3 ext = hi - lo;
    const double cap = 2.0*static_cast<double>(n) + 8.0;
    const bool finite = ext.allFinite();  // else one cell: all pairs tested
    for (; finite;)
    {
        double cells = 1.0;
        for (int d = 0; d < 3; ++d) cells *= std::floor(ext[d]/h) + 1.0;
        if (cells <= cap) break;
        h *= 1.25;
    }
    std::size_t dim[3];
    for (int d = 0; d < 3; ++d) dim[d] = finite ? static_cast<std::size_t>(std::floor(ext[d]/h)) + 1 : 1;
    const std::size_t nCells = dim[0]*dim[1]*dim[2];
    auto cellCoord = [&](const dem::Vec3& x, int d)
    {
        const double f = std::floor((x[d] - lo[d])/h);
        if (!(f > 0.0)) return std::size_t(0);  // also NaN
        return std::min(static_cast<std::size_t>(std::min(f, 1e15)), dim[d] - 1);
    };

    cellOf_.resize(n);
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const std::size_t c = (cellCoord(particles.x[i], 0)*dim[1] + cellCoord(particles.x[i], 1))*dim[2]
                            + cellCoord(particles.x[i], 2);
        cellOf_[i] = c;
        ++cellStart_[c + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c) cellStart_[c + 1] += cellStart_[c];
    cellItems_.resize(n);
    {
        std::vector<std::size_t>& cursor = cellStart_;  // advanced then restored
        for (std::size_t i = 0; i < n; ++i) cellItems_[cursor[cellOf_[i]]++] = i;
        for (std::size_t c = nCells; c > 0; --c) cursor[c] = cursor[c - 1];
        cursor[0] = 0;
    }

    for (std::size_t a = 0; a < n; ++a)
    {
        const std::size_t run = candidates_.size();  // a's pairs start here
        const std::size_t c = cellOf_[a];
        const std::size_t ci = c/(dim[1]*dim[2]), cj = (c/dim[2])%dim[1], ck = c%dim[2];
        for (std::size_t i = (ci > 0 ? ci - 1 : 0); i <= std::min(ci + 1, dim[0] - 1); ++i)
        for (std::size_t j = (cj > 0 ? cj - 1 : 0); j <= std::min(cj + 1, dim[1] - 1); ++j)
        for (std::size_t k = (ck > 0 ? ck - 1 : 0); k <= std::min(ck + 1, dim[2] - 1); ++k)
        {
            const std::size_t cc = (i*dim[1] + j)*dim[2] + k;
            for (std::size_t s = cellStart_[cc]; s < cellStart_[cc + 1]; ++s)
            {
                const std::size_t b = cellItems_[s];
                if (b <= a) continue;
                const double reach = R[a] + R[b] + skin_;
                if ((particles.x[b] - particles.x[a]).squaredNorm() < reach*reach)
                    candidates_.emplace_back(a, b);
            }
        }
        // Grid-independent order: sorted by (a, b), and the runs of a come
        // in the order of a already, so only a's run needs sorting
        std::sort(candidates_.begin() + static_cast<std::ptrdiff_t>(run), candidates_.end());
    }
}
}
