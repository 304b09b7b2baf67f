// MeasurementSphereCoupling::waterSpringLimit on the hand-computed star of
// tests/porePressure/testWaterSpring.cpp (omega_w = sqrt(0.9 Ew/(rho r^2))
// = 1.12602e5 1/s for Ew = 2.1e9 Pa):
//   no contact law (omega_c = 0): dt_max = 0.5/omega_w = 4.4404e-6 s;
//   kn = 5e6 N/m, no damping: omega_c = sqrt(kn/m) = 32676 1/s (m = 4.68294
//   g), dt_max = 0.5/sqrt(omega_c^2 + omega_w^2) = 4.2645e-6 s;
//   couplingInterval 10: N dt <= 0.5/omega_w, dt_max = 4.4404e-7 s;
//   the largest Ew for a step: omega_w^2 ~ Ew.
// And lab::checkVoidRatio: a cell smaller than its balls throws.
#include "laboratory/MeasurementSphereCoupling.hpp"
#include "laboratory/TriaxialTest.hpp"

#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double r = 0.0075, L = 2.5*r, rho = 2650.0, Ew = 2.1e9;

void addStar(dem::World& w)
{
    w.particles.add(dem::Vec3(0, 0, 0), r, rho);
    for (int d = 0; d < 3; ++d)
        for (double s : {-1.0, 1.0})
        {
            dem::Vec3 x = dem::Vec3::Zero();
            x[d] = s*L;
            w.particles.add(x, r, rho);
        }
}

lab::MeasurementSphereCoupling coupling(double ew, int interval = 1)
{
    porePressure::MeasurementSphereParameters p;
    p.waterModulus = ew;
    p.couplingInterval = interval;
    return lab::MeasurementSphereCoupling(p);
}
}

TEST(WaterSpringLimit, StarWithoutContacts)
{
    dem::World w;
    w.particleContact.normal = dem::NormalType::none;
    w.particleContact.tangential = dem::TangentialType::none;
    addStar(w);
    w.setTimeStep(6e-6, true);
    const auto l = coupling(Ew).waterSpringLimit(w);
    const double omega = std::sqrt(0.9*Ew/(rho*r*r));
    EXPECT_NEAR(l.omega, omega, 1e-12*omega);
    EXPECT_NEAR(l.timeStepLimit, 4.4404e-6, 1e-4*4.4404e-6);
    EXPECT_TRUE(l.exceeded);
    // Ew that makes 6e-6 s the limit: omega_w = 0.5/6e-6
    EXPECT_NEAR(l.maxWaterModulus, Ew*std::pow(0.5/6e-6/omega, 2), 1e-9*Ew);
    EXPECT_NEAR(l.stiffness, rho*4.0/3.0*pi*r*r*r*omega*omega, 1e-9*l.stiffness);
    // couplingInterval 10: the held force integrates the spring over 10 steps
    const auto l10 = coupling(Ew, 10).waterSpringLimit(w);
    EXPECT_NEAR(l10.timeStepLimit, 4.4404e-7, 1e-4*4.4404e-7);
    // the paper's Ew = 2.1e6 Pa: far below the limit
    const auto paper = coupling(2.1e6).waterSpringLimit(w);
    EXPECT_FALSE(paper.exceeded);
    EXPECT_NEAR(paper.timeStepLimit, 4.4404e-6*std::sqrt(1000.0), 1e-4*paper.timeStepLimit);
}

TEST(WaterSpringLimit, StarWithContactSpring)
{
    dem::World w;
    w.particleContact.kn = 5e6;
    w.particleContact.tangential = dem::TangentialType::none;
    w.particleContact.setNoDamping();
    addStar(w);
    w.setTimeStep(1e-6, false);
    const double m = rho*4.0/3.0*pi*r*r*r;
    EXPECT_NEAR(m, 4.68294e-3, 1e-5*m);
    EXPECT_NEAR(w.criticalTimeStep(), std::sqrt(m/5e6), 1e-12);
    const auto l = coupling(Ew).waterSpringLimit(w);
    EXPECT_NEAR(l.timeStepLimit, 4.2645e-6, 1e-4*4.2645e-6);
    EXPECT_FALSE(l.exceeded);
}

TEST(VoidRatio, CellSmallerThanItsBallsThrows)
{
    dem::World w;
    dem::ContactModel c;
    c.kn = 5e6;
    lab::TriaxialCell cell(w, lab::CellGeometry{0.1, 0.2}, c);
    const double V = pi*0.05*0.05*0.2;
    EXPECT_NO_THROW(lab::checkVoidRatio(cell, 0.5*V, "test"));
    EXPECT_THROW(lab::checkVoidRatio(cell, V, "test"), dem::Error);
    EXPECT_THROW(lab::checkVoidRatio(cell, 2*V, "test"), dem::Error);
}
