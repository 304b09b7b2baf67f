// meshDarcy's wall control with the pore water (src/coupling/waterStiffenedServo,
// undrainedWalls + undrainedWallServo), against analytic closed cells:
//   NoWaterIsTheInnerServo   kappa = 0: the StressServo's rate, bit for bit
//   WaterOnlyCylinder        a cylinder of water alone (no contacts, Kf 2.1e9,
//                            n 0.44) under a plate at 0.01 m/s to 2 % strain:
//                            the total stress stays at 20 kPa within 1e-4
//                            (exactly: u = Kf (Vw0/Vw - 1), the volume kept)
//   DilatingSkeleton         the same water with a skeleton on the cylinder
//                            whose stiffness is 3x the servo's estimate and
//                            whose stress rises with the axial strain: within
//                            0.5 % at every step
//   IsotropicStep            three servos on one closed water (Kf 2.1e9), a
//                            load step 20 -> 22 kPa on linear skeleton
//                            springs: within 1e-4 in a few steps, du/dsigma
//                            as the linear model predicts; the servos alone
//                            (the old control) are still off after as many
//   LocalWaterFewContacts    the same step with a top plate of 2 contacts
//                            whose own motion also compresses local water
//                            (a spring 5x its contacts' on top of the
//                            common u, the water that cannot equalise
//                            within the step): the former control
//                            (the whole water only) oscillates and never
//                            converges; with setLocalKappa it converges
//   StateIsTheInnerServos    the restart state is the inner servo's
#include "waterStiffenedServo.H"
#include "laboratory/TriaxialCell.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace
{
constexpr double pi = 3.14159265358979323846;
constexpr double target = 20.0e3;
constexpr double Kf = 2.1e9;
constexpr double porosity = 0.44;
constexpr double dt = 1.6e-6;

using Foam::poroDem::undrainedWalls;
using Foam::poroDem::undrainedWallServo;

// A triaxial cell (D 0.07 m, H 0.14 m) filled with water and a solid volume
// (1 - n) V0 that stays in it: u = Kf (Vw0/Vw - 1), Vw = V - Vs
struct WaterCell
{
    dem::World world;
    std::unique_ptr<lab::TriaxialCell> cell;
    double Vs, Vw0;
    WaterCell()
    {
        dem::ContactModel wall;
        wall.kn = 1.0e5;
        cell = std::make_unique<lab::TriaxialCell>(world, lab::CellGeometry{0.07, 0.14}, wall);
        world.setTimeStep(dt);
        Vs = (1 - porosity)*cell->volume();
        Vw0 = cell->volume() - Vs;
    }
    double voidVolume() const { return cell->volume() - Vs; }
    double u() const { return Kf*(Vw0/voidVolume() - 1); }
    double kappa() const { return Kf/voidVolume(); }
    double cylinderArea() const { return 2*pi*cell->radius()*cell->height(); }
    double plateArea() const { return pi*cell->radius()*cell->radius(); }
    void step()
    {
        world.controlWalls();
        world.integrate();
        world.advanceTime();
    }
};

// The cylinder's servo (CylinderServoGains) on a measured stress
std::shared_ptr<lab::StressServo> cylinderServo(const WaterCell& s, std::function<double()> stress)
{
    const lab::TriaxialCell* c = s.cell.get();
    auto area = [c] { return 2.0*pi*c->radius()*c->height(); };
    auto servo = std::make_shared<lab::StressServo>(std::move(stress), area, -1.0, target, 0.8, 0.05);
    servo->setIntegralSteps(50);
    return servo;
}

// The shear's controller of the cylinder: plates at their rates, the water
std::shared_ptr<undrainedWallServo> shearController(WaterCell& s, std::shared_ptr<lab::StressServo> servo)
{
    const WaterCell* w = &s;
    auto walls = std::make_shared<undrainedWalls>([w] { return w->kappa(); });
    walls->addMovingWall(s.cell->bottom(), 1, [w] { return w->plateArea(); });
    walls->addMovingWall(s.cell->top(), 1, [w] { return w->plateArea(); });
    return std::make_shared<undrainedWallServo>(walls, std::move(servo), s.cell->cylinder());
}

// The plates of a shear: bottom fixed, top down at 0.01 m/s
void shearPlates(WaterCell& s)
{
    s.cell->bottom().setController(std::make_shared<dem::ConstantRate>(0.0));
    s.cell->top().setController(std::make_shared<dem::ConstantRate>(0.01));
}
}

TEST(WaterStiffenedServo, NoWaterIsTheInnerServo)
{
    WaterCell s;
    dem::Wall& cyl = s.cell->cylinder();
    auto stress = [] { return 10.0e3; };
    auto inner = cylinderServo(s, stress);
    cyl.setRate(0);
    inner->update(cyl, 0.0, dt);
    const double expected = cyl.rate();
    ASSERT_NE(expected, 0.0);
    auto walls = std::make_shared<undrainedWalls>([] { return 0.0; });
    undrainedWallServo water(walls, cylinderServo(s, stress), cyl);
    cyl.setRate(0);
    water.update(cyl, 0.0, dt);
    EXPECT_EQ(cyl.rate(), expected);
}

TEST(WaterStiffenedServo, WaterOnlyCylinder)
{
    WaterCell s;
    const WaterCell* w = &s;
    shearPlates(s);
    s.cell->cylinder().setController(shearController(s, cylinderServo(s, [w] { return target + w->u(); })));
    const double h0 = s.cell->height();
    double maxErr = 0, sumErr = 0;
    long n = 0;
    while (s.cell->height() > 0.98*h0)
    {
        s.step();
        const double err = std::abs(target + s.u() - target)/target;
        ASSERT_TRUE(std::isfinite(err));
        maxErr = std::max(maxErr, err);
        sumErr += err;
        ++n;
    }
    std::printf("water only, 2 %% strain in %ld steps: mean |sigma3 - 20 kPa| %.3g, max %.3g (relative)\n",
                n, sumErr/n, maxErr);
    EXPECT_LT(maxErr, 1e-4);
    EXPECT_NEAR(s.voidVolume()/s.Vw0, 1.0, 1e-8);
}

TEST(WaterStiffenedServo, DilatingSkeleton)
{
    // sigma' on the cylinder: 20 kPa at the start, stiffness 3x the servo's
    // estimate (50 contacts of kn) against the radius of constant volume
    // R0 (1 + eps_a/2), +200 kPa per unit axial strain (the skeleton's
    // dilatancy pushes the wall); u then goes negative
    WaterCell s;
    const WaterCell* w = &s;
    const double R0 = s.cell->radius(), h0 = s.cell->height();
    const std::size_t contacts = 50;
    const double kc = 3.0*contacts*1.0e5/s.cylinderArea();
    auto sigmaEff = [w, R0, h0, kc]
    {
        const double ea = 1 - w->cell->height()/h0;
        return target + kc*(R0*(1 + 0.5*ea) - w->cell->radius()) + 2.0e5*ea;
    };
    shearPlates(s);
    s.cell->cylinder().setController(shearController(s, cylinderServo(s, [w, sigmaEff] { return sigmaEff() + w->u(); })));
    double maxErr = 0;
    while (s.cell->height() > 0.98*h0)
    {
        s.cell->cylinder().contacts = contacts;
        s.step();
        maxErr = std::max(maxErr, std::abs(sigmaEff() + s.u() - target)/target);
    }
    std::printf("dilating skeleton, 2 %% strain: max |sigma3 - 20 kPa|/20 kPa %.3g, u %.0f Pa\n", maxErr, s.u());
    EXPECT_LT(maxErr, 5e-3);
    EXPECT_LT(s.u(), -1.0e3);
}

namespace
{
// Three servos (isotropic loading) on a closed water: sigma_j = 20 kPa +
// c_j x_j + u, x_j the wall's compression; the number of steps until all
// three are within 1e-4 of 22 kPa (max steps if never) and u then
// topContacts, topLocal: the top plate's contacts and a local water spring
// on it [Pa/m] (its own compression only); localA [Pa/m]: if > 0, setLocalKappa
// with kappa + localA/A (every wall of area A)
int isotropicStep(bool water, double& u, int maxSteps, std::size_t topContacts = 40, double topLocal = 0,
                  double localA = 0)
{
    WaterCell s;
    const WaterCell* w = &s;
    const lab::TriaxialCell* c = s.cell.get();
    const double zb = c->bottomZ(), zt = c->topZ(), R0 = c->radius();
    const std::size_t contacts = 40;
    const double cPlate = 2.0*contacts*1.0e5/s.plateArea(), cCyl = 2.0*contacts*1.0e5/s.cylinderArea();
    auto sb = [=] { return target + cPlate*(c->bottomZ() - zb) + w->u(); };
    const double cTop = 2.0*topContacts*1.0e5/s.plateArea();
    auto st = [=] { return target + (cTop + topLocal)*(zt - c->topZ()) + w->u(); };
    auto sr = [=] { return target + cCyl*(R0 - c->radius()) + w->u(); };
    auto plateArea = [w] { return w->plateArea(); };
    auto cylArea = [w] { return w->cylinderArea(); };
    auto bottom = std::make_shared<lab::StressServo>(sb, plateArea, 1.0, 22.0e3, 0.5, 0.05);
    auto top = std::make_shared<lab::StressServo>(st, plateArea, 1.0, 22.0e3, 0.5, 0.05);
    auto radial = std::make_shared<lab::StressServo>(sr, cylArea, -1.0, 22.0e3, 0.5, 0.05);
    if (water)
    {
        auto walls = std::make_shared<undrainedWalls>([w] { return w->kappa(); });
        if (localA > 0) walls->setLocalKappa([localA](double A, double, double kappa) { return kappa + localA/A; });
        c->bottom().setController(std::make_shared<undrainedWallServo>(walls, bottom, c->bottom()));
        c->top().setController(std::make_shared<undrainedWallServo>(walls, top, c->top()));
        c->cylinder().setController(std::make_shared<undrainedWallServo>(walls, radial, c->cylinder()));
    }
    else
    {
        c->bottom().setController(bottom);
        c->top().setController(top);
        c->cylinder().setController(radial);
    }
    for (int k = 0; k < maxSteps; ++k)
    {
        for (dem::Wall* wall : {static_cast<dem::Wall*>(&c->bottom()), static_cast<dem::Wall*>(&c->top()),
                                static_cast<dem::Wall*>(&c->cylinder())})
            wall->contacts = contacts;
        c->top().contacts = topContacts;
        s.step();
        const double e = std::max({std::abs(sb() - 22e3), std::abs(st() - 22e3), std::abs(sr() - 22e3)})/22e3;
        if (!std::isfinite(e)) return -1;
        if (e < 1e-4)
        {
            u = s.u();
            return k + 1;
        }
    }
    u = s.u();
    return maxSteps;
}
}

TEST(WaterStiffenedServo, IsotropicStep)
{
    double u = 0, uServo = 0;
    const int steps = isotropicStep(true, u, 1000);
    const int stepsServo = isotropicStep(false, uServo, 1000);
    // The linear model: c_j x_j + u = 2 kPa on each wall, u = Kf/Vw sum A x:
    // u = S (2 kPa - u), S = (Kf/Vw) sum_j A_j/c_j: B = S/(1 + S)
    WaterCell s;
    const double cPlate = 2.0*40*1.0e5/s.plateArea(), cCyl = 2.0*40*1.0e5/s.cylinderArea();
    const double S = s.kappa()*(2*s.plateArea()/cPlate + s.cylinderArea()/cCyl);
    const double B = S/(1 + S);
    std::printf("isotropic 20 -> 22 kPa: with the water %d steps, u %.1f Pa (B %.5f, linear model %.5f);"
                " the StressServos alone: %d steps\n", steps, u, u/2e3, B, stepsServo);
    EXPECT_GT(steps, 0);
    EXPECT_LE(steps, 20);
    EXPECT_NEAR(u/2e3, B, 5e-3*B);
    EXPECT_GT(stepsServo, 5*steps);
}

TEST(WaterStiffenedServo, LocalWaterFewContacts)
{
    // The top plate's contacts (2; as in isotropicStep the plant's contact
    // stiffness cTop is twice the servo's estimate c) and a local water
    // spring of 5 cTop: the former model's loop gain on the top's own error
    // is alpha 6 cTop/c = 6 > 2 (period-2 growth, as measured on skemptonB's
    // loose specimen); with localKappa's lambda = 6 cTop it is 0.46
    WaterCell s;
    const double cTop = 2.0*2*1.0e5/s.plateArea();
    double u = 0, uOld = 0;
    const int steps = isotropicStep(true, u, 1000, 2, 5*cTop, 6*cTop);
    const int stepsOld = isotropicStep(true, uOld, 1000, 2, 5*cTop, 0);
    std::printf("isotropic 20 -> 22 kPa, top plate of 2 contacts with local water 5x theirs: %d steps"
                " (u %.1f Pa); without setLocalKappa: %d steps (u %.3g Pa)\n", steps, u, stepsOld, uOld);
    EXPECT_GT(steps, 0);
    EXPECT_LE(steps, 60);
    EXPECT_TRUE(stepsOld < 0 || stepsOld == 1000);
}

TEST(WaterStiffenedServo, StateIsTheInnerServos)
{
    WaterCell s;
    dem::Wall& cyl = s.cell->cylinder();
    auto inner = cylinderServo(s, [] { return 10.0e3; });
    const WaterCell* w = &s;
    auto walls = std::make_shared<undrainedWalls>([w] { return w->kappa(); });
    undrainedWallServo water(walls, inner, cyl);
    water.update(cyl, 0.0, dt);
    EXPECT_EQ(water.state(), inner->state());
    std::vector<double> st = water.state();
    for (double& v : st) v += 1.0;
    water.setState(st);
    EXPECT_EQ(inner->state(), st);
}
