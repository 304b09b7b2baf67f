// Terzaghi 1D consolidation with the measurement-sphere Darcy exchange
// (Okada & Ochiai 2007, eqs 8-9): a fixed column of balls (zero velocities,
// so no strain contribution) starts at a uniform excess pore pressure P0; the
// top sphere(s) are held at P = 0 after every step (drained top, emulated
// through setPressure), the bottom has no exchange partner (undrained; a
// bottom wall is undrained too and must change nothing).
//
// Lattice: balls of r = 7.5 mm at spacing L = 1.9 r, spheres R = 2r. Two
// spheres exchange when |x_A - x_B| < 2R = 4r = 2.105 L.
//
// Effective diffusion coefficient of the discrete exchange. For sphere i,
//     dP_i/dt = sum_j (Ew c_ij / V) (P_j - P_i),   c = k pi r^2 / (rho_w g l).
// A Taylor expansion of P_j about z_i, summed over the pair of links +-l_z
// (first-order terms cancel), gives dP/dt = D d2P/dz2 with
//     D = sum over links on ONE side (l_z > 0) of Ew c_link l_z^2 / V.
// Line 1x1xN: links at l = L and l = 2L (2L = 3.8 r < 4r; 3L does not
// overlap), both along z:
//     D = Ew/V [k pi r^2/(rho g L) L^2 + k pi r^2/(rho g 2L) (2L)^2]
//       = 3 Ew k pi r^2 L / (rho g V),   V = 32/3 pi r^3,
//       = 9 Ew k L / (32 rho_w g r).
// Column 3x3xN: the layer-average pressure obeys the same law with
//     D = sum over inter-layer pairs (dz > 0) of Ew c l_z^2 / (9 V),
// summed over the pairs the library actually forms (computed below from the
// geometry, lateral offsets 0, L, sqrt2 L and dz = L, 2L when l < 4r).
//
// Geometry of the Terzaghi layer: depth z from the centre of the drained
// top sphere (z = 0); the no-flux plane sits half a spacing below the
// bottom sphere centre (the standard cell-centred reading of an end sphere
// with no partner below), so H = (N - 1/2) L. Sphere j (depth jL, j >= 1)
// represents the cell [(j - 1/2)L, (j + 1/2)L]; the average degree of
// consolidation is U = 1 - sum_{j >= 1} P_j / (P0 (N - 1/2)).
//
// Tolerances and why it is not exact: the placement of the boundaries is
// only defined to O(L) (H is uncertain by ~L/2, i.e. ~1.3 % in H and ~2.6 %
// in time for N = 40), the end spheres miss their 2L links (a boundary layer
// of width 2L), the initial state has the drained sphere's half cell
// already at 0 (U(0) = 0.5/(N - 1/2) = 1.3 %), the lattice operator has an
// O(L^2) truncation error (it under-damps the high modes) and explicit
// Euler an O(dt) error. Asserted: time for U = 50 % within 15 % of
// Tv = 0.1967, pressure profile at the analytical t50 within 0.15 P0 (both
// far looser than what is measured; see the printed values).
//
// Measured (paper values Ew = 2.1e6 Pa, k = 1e-3 m/s, dt = stableTimeStep/4):
//   1x1x40  t50 +5.7 % (Tv50 = 0.208), max |u - u_T| = 0.023 P0 at t50
//   3x3x30  t50 +2.7 % (Tv50 = 0.202), max |u - u_T| = 0.010 P0
// The line's t50 error is first order in L/H (1x1xN, N = 20/40/80/160:
// +11.3/+5.7/+2.9/+1.5 %, profile 0.047/0.023/0.012/0.006 P0), i.e. a
// boundary effect: the drainage length behaves as ~(N + 0.6) L instead of
// (N - 0.5) L because the end spheres miss their 2L links (the 2L links carry
// 2/3 of D on the line, less in the square column, hence its smaller error).
#include "porePressure/MeasurementSpheres.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double r = 0.0075;
constexpr double L = 1.9*r;
constexpr double density = 2650.0;
constexpr double P0 = 1.0e4;
constexpr double Tv50 = 0.1967;  // Terzaghi: U(Tv50) = 0.5

using Walls = std::vector<std::unique_ptr<dem::Wall>>;

// Terzaghi: u(z, Tv) / P0, z from the drained face, H the drainage length.
double terzaghi(double z, double H, double Tv)
{
    double u = 0.0;
    for (int m = 0; m < 200; ++m)
    {
        const double M = pi*(2*m + 1)/2.0;
        u += 2.0/M*std::sin(M*z/H)*std::exp(-M*M*Tv);
    }
    return u;
}

double terzaghiU(double Tv)
{
    double s = 0.0;
    for (int m = 0; m < 200; ++m)
    {
        const double M = pi*(2*m + 1)/2.0;
        s += 2.0/(M*M)*std::exp(-M*M*Tv);
    }
    return 1.0 - s;
}

struct Column
{
    int n = 1;                  // n x n balls per layer
    int N = 40;                 // layers
    dem::Particles p;
    std::vector<int> layer;     // 0 = bottom, N-1 = drained top
};

Column makeColumn(int n, int N)
{
    Column c;
    c.n = n;
    c.N = N;
    for (int k = 0; k < N; ++k)
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j)
            {
                c.p.add(dem::Vec3(L*i, L*j, L*(k + 0.5)), r, density);  // bottom centre at z = L/2
                c.layer.push_back(k);
            }
    return c;
}

// D of the exchange law for the layer average: sum over inter-layer pairs
// (dz > 0) that overlap (l < 2R) of Ew c l_z^2, divided by the layer volume.
double latticeDiffusion(const porePressure::MeasurementSphereParameters& prm, int n)
{
    const double R = prm.radiusRatio*r;
    const double V = 4.0/3.0*pi*R*R*R;
    double sum = 0.0;
    for (int i1 = 0; i1 < n; ++i1)
    for (int j1 = 0; j1 < n; ++j1)
    for (int i2 = 0; i2 < n; ++i2)
    for (int j2 = 0; j2 < n; ++j2)
    for (int dk = 1; dk <= 4; ++dk)
    {
        const double dx = L*(i2 - i1), dy = L*(j2 - j1), dz = L*dk;
        const double l = std::sqrt(dx*dx + dy*dy + dz*dz);
        if (!(l < 2.0*R)) continue;
        const double c = prm.conductivity*pi*r*r/(prm.waterDensity*prm.gravity*l);
        sum += prm.waterModulus*c*dz*dz;
    }
    return sum/(n*n*V);
}

struct Result
{
    double D, H, t50sim, t50theory, profileError, uAtTheory;
    std::vector<double> pressures;  // layer means at the analytical t50
};

Result consolidate(int n, int N, bool bottomWall, int couplingInterval = 1)
{
    porePressure::MeasurementSphereParameters prm;  // paper values: Ew = 2.1e6 Pa, k = 1e-3 m/s
    prm.couplingInterval = couplingInterval;
    porePressure::MeasurementSpheres ms(prm);
    Column col = makeColumn(n, N);
    Walls walls;
    if (bottomWall)
    {
        dem::ContactModel contact;
        contact.kn = 5.0e6;
        walls.push_back(std::make_unique<dem::PlaneWall>("bottom", dem::Vec3::Zero(), dem::Vec3::UnitZ(), contact));
    }

    Result res;
    res.D = latticeDiffusion(prm, n);
    res.H = (N - 0.5)*L;
    res.t50theory = Tv50*res.H*res.H/res.D;

    ms.findElements(col.p, walls);
    ms.setUniformPressure(P0);
    auto drain = [&]() {
        // Pressures are in the particles' local order (no reordering here).
        for (std::size_t i = 0; i < col.p.size(); ++i)
            if (col.layer[i] == N - 1) ms.setPressure(i, 0.0);
    };
    drain();

    auto layerMeans = [&]() {
        std::vector<double> m(N, 0.0);
        for (std::size_t i = 0; i < col.p.size(); ++i) m[col.layer[i]] += ms.pressure()[i];
        for (double& x : m) x /= n*n;
        return m;
    };
    auto degree = [&]() {
        const std::vector<double> m = layerMeans();
        double s = 0.0;
        for (int k = 0; k < N - 1; ++k) s += m[k];
        return 1.0 - s/(P0*(N - 0.5));
    };

    const double dt = 0.25*ms.stableTimeStep();
    const int steps = static_cast<int>(std::ceil(res.t50theory/dt));
    const double dtRun = res.t50theory/steps;  // land exactly on the analytical t50
    res.t50sim = -1.0;
    double t = 0.0, Uold = degree();
    for (int s = 0; s < steps || res.t50sim < 0.0; ++s)
    {
        for (auto& w : walls) w->resetForces();
        for (auto& f : col.p.force) f.setZero();
        ms.update(col.p, walls, dtRun);
        drain();
        t += dtRun;
        const double U = degree();
        if (res.t50sim < 0.0 && U >= 0.5) res.t50sim = t - dtRun*(U - 0.5)/(U - Uold);
        Uold = U;
        if (s == steps - 1)
        {
            res.uAtTheory = U;
            res.pressures = layerMeans();
            res.profileError = 0.0;
            for (int k = 0; k < N; ++k)
            {
                const double z = (N - 1 - k)*L;
                res.profileError = std::max(res.profileError,
                                            std::abs(res.pressures[k]/P0 - terzaghi(z, res.H, Tv50)));
            }
        }
        if (s > 100*steps) break;  // never reached U = 50 %
    }
    return res;
}

void report(const char* name, const Result& r)
{
    std::printf("%s: D = %.6g m^2/s, H = %.4g m, t50 theory = %.5g s, simulated = %.5g s "
                "(Tv50 = %.4f, error %+.2f %%), U(t50 theory) = %.4f, max |u - u_T|/P0 = %.4f\n",
                name, r.D, r.H, r.t50theory, r.t50sim, r.D*r.t50sim/(r.H*r.H),
                100.0*(r.t50sim/r.t50theory - 1.0), r.uAtTheory, r.profileError);
}
}

TEST(Terzaghi, AnalyticalHelpers)
{
    EXPECT_NEAR(terzaghiU(Tv50), 0.5, 1e-3);
    EXPECT_NEAR(terzaghi(1.0, 1.0, 1e-9), 1.0, 1e-2);  // far from the drain: P0 (sum converges slowly at z = H)
    EXPECT_NEAR(terzaghi(0.0, 1.0, 0.2), 0.0, 1e-12);
}

TEST(Terzaghi, LineMatchesLatticeDiffusion)
{
    porePressure::MeasurementSphereParameters prm;
    // Line: D = 9 Ew k L / (32 rho_w g r), links at L and 2L.
    EXPECT_NEAR(latticeDiffusion(prm, 1),
                9.0*prm.waterModulus*prm.conductivity*L/(32.0*prm.waterDensity*prm.gravity*r),
                1e-12*latticeDiffusion(prm, 1));
}

TEST(Terzaghi, LineColumnConsolidates)
{
    const Result res = consolidate(1, 40, false);
    report("1x1x40", res);
    ASSERT_GT(res.t50sim, 0.0);
    EXPECT_NEAR(res.t50sim/res.t50theory, 1.0, 0.15);
    EXPECT_LT(res.profileError, 0.15);
}

TEST(Terzaghi, BottomWallIsUndrained)
{
    const Result a = consolidate(1, 40, false);
    const Result b = consolidate(1, 40, true);
    ASSERT_EQ(a.pressures.size(), b.pressures.size());
    for (std::size_t k = 0; k < a.pressures.size(); ++k)
        EXPECT_NEAR(a.pressures[k], b.pressures[k], 1e-9*P0);
}

TEST(Terzaghi, SquareColumnConsolidates)
{
    const Result res = consolidate(3, 30, false);
    report("3x3x30", res);
    ASSERT_GT(res.t50sim, 0.0);
    EXPECT_NEAR(res.t50sim/res.t50theory, 1.0, 0.15);
    EXPECT_LT(res.profileError, 0.15);
}

// couplingInterval 4 at dt = limit/4: one exchange of the full limit every
// 4 steps (the first call only takes the reference). Same law, same bounds;
// and within 2 % of the every-step run's t50.
TEST(Terzaghi, LineColumnConsolidatesWithCouplingInterval)
{
    const Result every = consolidate(1, 40, false);
    const Result res = consolidate(1, 40, false, 4);
    report("1x1x40, couplingInterval 4", res);
    ASSERT_GT(res.t50sim, 0.0);
    EXPECT_NEAR(res.t50sim/res.t50theory, 1.0, 0.15);
    EXPECT_LT(res.profileError, 0.15);
    EXPECT_NEAR(res.t50sim/every.t50sim, 1.0, 0.02);
}
