// Wall controllers of the triaxial laboratory (Servo.hpp).
//
//   signs       one update() on a wall with a prescribed force and contact
//               count: c = -alpha (sigma - target) A/(n kn) is the compressive
//               displacement; a plate (inward +1) moves at +c/dt, the cylinder
//               (inward -1) at -c/dt; clamped at maxRate; with no contact and
//               sigma < target the wall approaches at 0.1 maxRate
//   plate       a plate servo-controlled onto n fixed spheres on a fixed plane
//               (an exact linear spring n kn): it approaches at 0.1 maxRate,
//               touches and reaches the target stress; the final overlap per
//               contact is sigma A/(n kn). Without wall damping the force is
//               exactly n kn delta, so the error falls by (1 - alpha) per step
//   integral    on spheres that recede at a constant speed the proportional
//               servo lags by v dt n k/(alpha A); integral action removes it
//   cylinder    a cylinder servo-controlled onto a ring of fixed spheres
//   volume      ConstantVolumeRadius keeps pi R^2 H constant to 1e-10 while the
//               plates move (constant and time-varying rates), no particles
#include "laboratory/Servo.hpp"
#include "dem/Error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace
{
using dem::Vec3;

constexpr double pi = 3.14159265358979323846;
constexpr double kn = 5.0e6;       // N/m, the paper's ball-wall stiffness
constexpr double r = 0.0075;       // m
constexpr double density = 2650.0;
constexpr double target = 20.0e3;  // Pa

dem::ContactModel wallModel()
{
    dem::ContactModel m;
    m.kn = kn;
    m.setDampingRatio(0.5);
    return m;
}

void report(const char* what, double measured, double expected)
{
    std::printf("  %-40s measured % .9e  expected % .9e  rel.err % .2e\n", what, measured, expected,
                expected != 0.0 ? (measured - expected)/expected : measured);
}

TEST(StressServo, SignsAndMagnitudes)
{
    const double area = 0.01, dt = 1.0e-5, alpha = 0.5, maxRate = 1.0;
    double stress = 0.0;
    dem::PlaneWall plate("plate", Vec3::Zero(), Vec3::UnitZ(), wallModel());
    dem::CylinderWall cyl("cyl", Vec3::Zero(), Vec3::UnitZ(), 0.05, dem::CylinderWall::Side::inside, wallModel());

    lab::StressServo plateServo([&] { return stress; }, [&] { return area; }, +1.0, target, alpha, maxRate);
    lab::StressServo cylServo([&] { return stress; }, [&] { return area; }, -1.0, target, alpha, maxRate);

    // Below target with 4 contacts: compress.
    stress = 10.0e3;
    plate.contacts = 4;
    cyl.contacts = 4;
    const double c = alpha*(target - stress)*area/(4.0*kn);  // 2.5e-6 m
    plateServo.update(plate, 0.0, dt);
    cylServo.update(cyl, 0.0, dt);
    report("plate rate, stress below target", plate.rate(), c/dt);
    report("cylinder rate, stress below target", cyl.rate(), -c/dt);
    EXPECT_NEAR(plate.rate(), c/dt, 1e-12);
    EXPECT_NEAR(cyl.rate(), -c/dt, 1e-12);
    EXPECT_GT(plate.rate(), 0.0);  // the plate moves along its normal, into the specimen
    EXPECT_LT(cyl.rate(), 0.0);    // the cylinder shrinks
    EXPECT_NEAR(plateServo.error(), -0.5, 1e-15);

    // Above target: release.
    stress = 30.0e3;
    plateServo.update(plate, 0.0, dt);
    cylServo.update(cyl, 0.0, dt);
    EXPECT_NEAR(plate.rate(), -c/dt, 1e-12);
    EXPECT_NEAR(cyl.rate(), c/dt, 1e-12);
    EXPECT_NEAR(cylServo.error(), 0.5, 1e-15);

    // Large errors are clamped at maxRate.
    stress = 0.0;
    plate.contacts = 1;
    plateServo.update(plate, 0.0, dt);
    EXPECT_DOUBLE_EQ(plate.rate(), maxRate);
    stress = 1.0e7;
    plateServo.update(plate, 0.0, dt);
    EXPECT_DOUBLE_EQ(plate.rate(), -maxRate);

    // Nothing touches: approach gently (0.1 maxRate by default).
    stress = 0.0;
    plate.contacts = 0;
    cyl.contacts = 0;
    plateServo.update(plate, 0.0, dt);
    cylServo.update(cyl, 0.0, dt);
    EXPECT_DOUBLE_EQ(plate.rate(), 0.1*maxRate);
    EXPECT_DOUBLE_EQ(cyl.rate(), -0.1*maxRate);
    plateServo.setApproachRate(0.3);
    plateServo.update(plate, 0.0, dt);
    EXPECT_DOUBLE_EQ(plate.rate(), 0.3);

    EXPECT_THROW(lab::StressServo([] { return 0.0; }, [] { return 1.0; }, 0.5, target), dem::Error);
    EXPECT_THROW(lab::StressServo([] { return 0.0; }, [] { return 1.0; }, 1.0, -1.0), dem::Error);
    EXPECT_THROW(lab::StressServo([] { return 0.0; }, [] { return 1.0; }, 1.0, target, 1.5), dem::Error);
}

// n x n fixed spheres on the plane z = 0, a plate coming down from above.
struct PlateOnSpheres
{
    dem::World world;
    dem::PlaneWall* top = nullptr;
    std::shared_ptr<lab::StressServo> servo;
    std::size_t n = 0;
    double area = 0.0;

    PlateOnSpheres(int side, double gap, double alpha, const dem::ContactModel& wall)
    {
        world.particleContact.kn = kn;
        world.addWall<dem::PlaneWall>("bottom", Vec3::Zero(), Vec3::UnitZ(), wall);
        top = &world.addWall<dem::PlaneWall>("top", Vec3(0, 0, 2.0*r + gap), -Vec3::UnitZ(), wall);
        for (int i = 0; i < side; ++i)
            for (int j = 0; j < side; ++j)
            {
                const std::size_t k = world.particles.add(Vec3(2.2*r*i, 2.2*r*j, r), r, density);
                world.particles.fixTranslation(k);
                world.particles.fixRotation(k);
            }
        n = world.particles.size();
        area = 4.0*r*r*static_cast<double>(n);  // one square of side 2r per sphere
        world.neighbours().setSkin(0.2*r);
        world.setTimeStep(0.2*world.criticalTimeStep());
        const dem::PlaneWall* t = top;
        const double a = area;
        servo = std::make_shared<lab::StressServo>([t, a] { return t->normalForce/a; }, [a] { return a; }, 1.0,
                                                   target, alpha, 0.05);
        servo->setContactMass(world.particles.mass[0]);
        top->setController(servo);
    }
    double stress() const { return top->normalForce/area; }
};

TEST(StressServo, PlateReachesTargetOnFixedSpheres)
{
    const double alpha = 0.5, gap = 1.0e-4;
    PlateOnSpheres s(3, gap, alpha, wallModel());
    const double dt = s.world.timeStep();

    // Approach at 0.1*maxRate = 5 mm/s: gap/(0.005 m/s) = 0.02 s.
    std::size_t steps = 0;
    while (s.top->contacts == 0 && steps < 100000)
    {
        s.world.step();
        ++steps;
    }
    const double approachTime = static_cast<double>(steps)*dt;
    report("approach time [s]", approachTime, gap/0.005);
    EXPECT_NEAR(approachTime, gap/0.005, 2.0*dt + 0.01*gap/0.005);

    // Touching: the force is n (kn delta + eta_n delta'), spheres fixed. The
    // gain counts the dashpot (k = kn + eta_n/dt), so the error decays
    // without oscillating out of control: e' = (1 - alpha) e + alpha b/k e_prev,
    // b = eta_n/dt (slowest root ~ 0.94 per step here).
    std::size_t toOnePercent = 0;
    while (std::abs(s.servo->error()) >= 0.01 && toOnePercent < 10000)
    {
        s.world.step();
        ++toOnePercent;
    }
    std::printf("  steps from contact to 1 %% error: %zu\n", toOnePercent);
    EXPECT_LT(toOnePercent, 200u);
    for (int k = 0; k < 1000; ++k) s.world.step();
    const double overlap = s.top->position() - gap;  // plate moved down by gap + overlap
    const double expectedOverlap = target*s.area/(static_cast<double>(s.n)*kn);
    report("plate stress [Pa]", s.stress(), target);
    report("overlap per contact [m]", overlap, expectedOverlap);
    EXPECT_EQ(s.top->contacts, s.n);
    EXPECT_NEAR(s.stress(), target, 1e-6*target);
    EXPECT_NEAR(overlap, expectedOverlap, 1e-6*expectedOverlap);
    EXPECT_LT(std::abs(s.servo->error()), 1e-6);
}

TEST(StressServo, ErrorDecaysGeometricallyOnALinearSpring)
{
    // No damping at the wall: the force is exactly n kn delta. Start touching
    // at 90 % of the target overlap: the servo is in its linear regime (small
    // error, no rate limit).
    const double alpha = 0.3;
    dem::ContactModel wall;
    wall.kn = kn;
    const double targetOverlap = target*4.0*r*r/kn;  // sigma A/(n kn), A = 4 r^2 n
    PlateOnSpheres s(2, -0.9*targetOverlap, alpha, wall);

    s.world.step();
    double e = s.servo->error();
    EXPECT_NEAR(e, -0.1, 1e-9);
    for (int k = 0; k < 20; ++k)
    {
        s.world.step();
        const double eNext = s.servo->error();
        EXPECT_NEAR(eNext/e, 1.0 - alpha, 1e-6) << "step " << k;
        e = eNext;
    }
    std::printf("  error after 21 steps %.3e (expected %.3e)\n", e, -0.1*std::pow(1.0 - alpha, 20));
}

TEST(StressServo, IntegralActionFollowsAMovingSpecimen)
{
    // The fixed spheres move down at v (invMass = 0 keeps their velocity):
    // to hold the stress the plate must move at v too. Proportional control
    // alone does so at the steady error v dt n k/(alpha A); with integral
    // action the error vanishes.
    const double v = 0.001, alpha = 0.5;
    for (const double integralSteps : {0.0, 50.0})
    {
        PlateOnSpheres s(3, 1.0e-6, alpha, wallModel());
        for (std::size_t i = 0; i < s.world.particles.size(); ++i) s.world.particles.v[i] = Vec3(0, 0, -v);
        s.servo->setIntegralSteps(integralSteps);
        s.world.run(20000);  // 0.12 s: the spheres move 0.12 mm
        const double dt = s.world.timeStep();
        const double k = s.servo->contactStiffness(*s.top, dt);
        const double expected = integralSteps > 0.0 ? 0.0
            : -v*dt*static_cast<double>(s.n)*k/(alpha*s.area)/target;
        std::printf("  integralSteps %4.0f: plate rate %.6e m/s, relative error %.4e (expected %.4e)\n", integralSteps,
                    s.top->rate(), s.servo->error(), expected);
        EXPECT_EQ(s.top->contacts, s.n);
        EXPECT_NEAR(s.top->rate(), v, 1e-6*v);
        EXPECT_NEAR(s.servo->error(), expected, 1e-6 + 1e-4*std::abs(expected));
    }
}

TEST(StressServo, CylinderReachesTargetOnARingOfSpheres)
{
    // 12 fixed spheres with centres at rho = 0.04 m; cylinder from R = 0.05 m.
    dem::World world;
    world.particleContact.kn = kn;
    const double rho = 0.04, height = 0.02, R0 = rho + r + 2.0e-4;
    const int n = 12;
    auto& cyl = world.addWall<dem::CylinderWall>("cyl", Vec3::Zero(), Vec3::UnitZ(), R0,
                                                 dem::CylinderWall::Side::inside, wallModel());
    for (int k = 0; k < n; ++k)
    {
        const double phi = 2.0*pi*k/n;
        const std::size_t i = world.particles.add(Vec3(rho*std::cos(phi), rho*std::sin(phi), 0.01), r, density);
        world.particles.fixTranslation(i);
        world.particles.fixRotation(i);
    }
    world.neighbours().setSkin(0.2*r);
    world.setTimeStep(0.2*world.criticalTimeStep());
    const dem::CylinderWall* c = &cyl;
    auto area = [c, height] { return 2.0*pi*c->radius()*height; };
    auto servo = std::make_shared<lab::StressServo>([c, area] { return c->normalForce/area(); }, area, -1.0, target,
                                                    0.5, 0.05);
    servo->setContactMass(lab::maxParticleMass(world));
    cyl.setController(servo);
    world.run(20000);  // approach 2e-4 m at 5 mm/s = 0.04 s ~ 6500 steps

    const double overlap = rho + r - cyl.radius();
    const double expected = target*2.0*pi*cyl.radius()*height/(n*kn);
    report("cylinder stress [Pa]", cyl.normalForce/area(), target);
    report("overlap per contact [m]", overlap, expected);
    EXPECT_EQ(cyl.contacts, static_cast<std::size_t>(n));
    EXPECT_NEAR(cyl.normalForce/area(), target, 1e-6*target);
    EXPECT_NEAR(overlap, expected, 1e-6*expected);
    EXPECT_LT(cyl.radius(), R0);
}

// The top plate's rate follows a sine: a controller that is not constant.
class SineRate : public dem::WallController
{
public:
    SineRate(double amplitude, double omega) : a_(amplitude), w_(omega) {}
    void update(dem::Wall& wall, double t, double) override { wall.setRate(a_*(0.6 + std::sin(w_*t))); }

private:
    double a_, w_;
};

TEST(ConstantVolumeRadius, KeepsVolumeUnderPrescribedPlateMotion)
{
    for (int variant = 0; variant < 2; ++variant)
    {
        dem::World world;
        dem::ContactModel wall;
        wall.kn = kn;
        lab::TriaxialCell cell(world, lab::CellGeometry{0.10, 0.20}, wall);
        world.setTimeStep(1.0e-5);
        // Shearing-like motion: bottom fixed or creeping up, top down.
        if (variant == 0)
        {
            cell.bottom().setController(std::make_shared<dem::ConstantRate>(0.0));
            cell.top().setController(std::make_shared<dem::ConstantRate>(0.01));
        }
        else
        {
            cell.bottom().setController(std::make_shared<dem::ConstantRate>(0.002));
            cell.top().setController(std::make_shared<SineRate>(0.02, 40.0));
        }
        const double v0 = cell.volume(), r0 = cell.radius(), h0 = cell.height();
        cell.cylinder().setController(std::make_shared<lab::ConstantVolumeRadius>(cell));

        double worst = 0.0;
        for (int k = 0; k < 20000; ++k)  // 0.2 s: 1 % (variant 0) to ~ 4 % axial strain
        {
            world.step();
            worst = std::max(worst, std::abs(cell.volume() - v0)/v0);
        }
        const double strain = (h0 - cell.height())/h0;
        std::printf("  variant %d: axial strain %.4f, R %.6f -> %.6f m, max |dV/V0| %.2e\n", variant, strain, r0,
                    cell.radius(), worst);
        EXPECT_GT(strain, 0.009);
        EXPECT_GT(cell.radius(), r0);
        EXPECT_NEAR(cell.radius(), r0*std::sqrt(h0/cell.height()), 1e-12);
        EXPECT_LT(worst, 1e-10);
    }
}
}
