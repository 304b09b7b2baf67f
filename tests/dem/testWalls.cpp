// Plane and cylinder walls: resting contact and the force reported by the
// wall, elastic and damped impacts on still and moving walls.
//
//   resting:  overlap = m g/kn; wall.force = m g_vec (what the particle exerts on
//             the wall), wall.normalForce = m g
//   impacts:  in the wall's frame a linear spring-dashpot without tension
//             returns the sphere with e = exp(-beta t_end), beta = zeta omega0,
//             omega t_end = pi - 2 atan(beta/omega), omega = omega0 sqrt(1 - zeta^2)
//             (Schwager & Poeschel 2007: the contact ends when the force, not the
//             overlap, reaches zero). e = 1 without damping. A wall moving at V
//             onto a sphere at rest launches it at (1 + e) V.
#include "dem/World.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace
{
using dem::Vec3;

constexpr double g = 9.81;
constexpr double radius = 0.01;     // m
constexpr double density = 2500.0;  // kg/m^3
constexpr double kn = 1.0e5;        // N/m
constexpr double ks = 1.0e5;        // N/m
constexpr double R = 0.05;          // cylinder radius, m

void report(const char* what, double measured, double analytic)
{
    std::printf("  %-34s measured % .9e  analytic % .9e  rel.err % .2e\n", what, measured, analytic,
                analytic != 0.0 ? (measured - analytic)/analytic : measured);
}

dem::ContactModel wallModel(double zeta, double mu)
{
    dem::ContactModel m;
    m.kn = kn;
    if (mu > 0.0)
    {
        m.tangential = dem::TangentialType::linearCoulomb;
        m.ks = ks;
        m.mu = mu;
    }
    if (zeta > 0.0) m.setDampingRatio(zeta);
    return m;
}

// Restitution of the linear spring-dashpot without tension (see the top).
double restitution(double zeta)
{
    const double beta = zeta, omega = std::sqrt(1.0 - zeta*zeta);  // in units of omega0
    return std::exp(-beta*(3.14159265358979323846 - 2.0*std::atan(beta/omega))/omega);
}

struct Scene
{
    dem::World world;
    double mass = 0.0;

    Scene(const Vec3& x, const Vec3& v = Vec3::Zero())
    {
        world.particles.add(x, radius, density, v);
        mass = world.particles.mass[0];
        world.neighbours().setSkin(0.1*radius);
    }
    // Time step 1/50 of sqrt(m/kn) (the contact lasts pi sqrt(m/kn) = 157 steps).
    void setTimeStep() { world.setTimeStep(std::sqrt(mass/kn)/50.0); }
    double tc() const { return std::sqrt(mass/kn); }
    std::uint64_t stepsFor(double seconds) const
    {
        return static_cast<std::uint64_t>(std::ceil(seconds/world.timeStep()));
    }
};

TEST(Walls, SphereInsideCylinderRestsOnIt)
{
    // Axis z through the origin; gravity -x pulls the sphere onto the wall at x = -R.
    Scene s(Vec3(-(R - radius), 0.0, 0.3));
    auto& cyl = s.world.addWall<dem::CylinderWall>("cell", Vec3::Zero(), Vec3::UnitZ(), R,
                                                   dem::CylinderWall::Side::inside, wallModel(0.5, 0.5));
    s.world.gravity = Vec3(-g, 0.0, 0.0);
    s.setTimeStep();
    s.world.run(s.stepsFor(300.0*s.tc()));  // zeta = 0.5: transient ~ e^-150

    const double overlap = s.mass*g/kn;
    const Vec3 x = s.world.particles.x[0];
    const double fromAxis = std::hypot(x.x(), x.y());
    report("distance from axis [m]", fromAxis, R - radius + overlap);
    report("normalForce [N]", cyl.normalForce, s.mass*g);
    // 1e-3 of the overlap (~1e-9 m): static equilibrium after 300 periods.
    EXPECT_NEAR(fromAxis, R - radius + overlap, 1.0e-3*overlap);
    EXPECT_LT(x.x(), 0.0);
    // 1e-9 relative (tighter than the 1e-6 asked): the transient's residue is
    // ~e^-150 and round-off ~1e-16, so anything above is a wrong force.
    EXPECT_NEAR(cyl.normalForce, s.mass*g, 1.0e-9*s.mass*g);
    // The sphere pushes the wall along gravity: force = m g_vec = (-m g, 0, 0).
    EXPECT_NEAR((cyl.force - s.mass*s.world.gravity).norm(), 0.0, 1.0e-9*s.mass*g);
    EXPECT_NEAR(cyl.force.x(), -s.mass*g, 1.0e-9*s.mass*g);
}

TEST(Walls, SphereOutsideCylinderRestsOnIt)
{
    // On top of the cylinder (at +x), gravity -x pulls it onto the axis.
    Scene s(Vec3(R + radius, 0.0, -0.2));
    auto& cyl = s.world.addWall<dem::CylinderWall>("pipe", Vec3::Zero(), Vec3::UnitZ(), R,
                                                   dem::CylinderWall::Side::outside, wallModel(0.5, 0.5));
    s.world.gravity = Vec3(-g, 0.0, 0.0);
    s.setTimeStep();
    s.world.run(s.stepsFor(300.0*s.tc()));

    const double overlap = s.mass*g/kn;
    const Vec3 x = s.world.particles.x[0];
    const double fromAxis = std::hypot(x.x(), x.y());
    report("distance from axis [m]", fromAxis, R + radius - overlap);
    report("normalForce [N]", cyl.normalForce, s.mass*g);
    EXPECT_NEAR(fromAxis, R + radius - overlap, 1.0e-3*overlap);  // as above
    EXPECT_GT(x.x(), 0.0);
    EXPECT_NEAR(cyl.normalForce, s.mass*g, 1.0e-9*s.mass*g);  // 1e-9 as above
    EXPECT_NEAR((cyl.force - s.mass*s.world.gravity).norm(), 0.0, 1.0e-9*s.mass*g);
}

TEST(Walls, SphereRestingOnPlaneLoadsItWithItsWeight)
{
    const Vec3 n = Vec3(0.0, 0.0, 1.0);
    Scene s(Vec3(0.3, -0.1, radius));
    auto& floor = s.world.addWall<dem::PlaneWall>("floor", Vec3(0.0, 0.0, 0.0), n, wallModel(0.5, 0.5));
    s.world.gravity = Vec3(0.0, 0.0, -g);
    s.setTimeStep();
    s.world.run(s.stepsFor(300.0*s.tc()));

    report("normalForce [N]", floor.normalForce, s.mass*g);
    report("force.z [N]", floor.force.z(), -s.mass*g);
    // 1e-9 relative after damping (transient ~ e^-150; the brief's 1e-6 is loose).
    EXPECT_NEAR(floor.normalForce, s.mass*g, 1.0e-9*s.mass*g);
    EXPECT_NEAR(floor.force.z(), -s.mass*g, 1.0e-9*s.mass*g);
    EXPECT_NEAR(floor.force.x(), 0.0, 1.0e-9*s.mass*g);
    EXPECT_NEAR(floor.force.y(), 0.0, 1.0e-9*s.mass*g);
    EXPECT_NEAR(s.world.particles.x[0].z(), radius - s.mass*g/kn, 1.0e-3*s.mass*g/kn);
}

TEST(Walls, ElasticRadialBounceInsideCylinder)
{
    const double v0 = 1.0;  // m/s; peak overlap v0 sqrt(m/kn) = 3% of r
    Scene s(Vec3::Zero(), Vec3(v0, 0.0, 0.0));
    s.world.addWall<dem::CylinderWall>("cell", Vec3(0.0, 0.0, 1.0), Vec3(0.0, 0.0, -2.0), R,
                                       dem::CylinderWall::Side::inside, wallModel(0.0, 0.0));
    s.setTimeStep();
    // Out to the wall and back through the axis: 2 (R - r)/v0 = 0.08 s.
    std::uint64_t k = 0;
    while (s.world.particles.x[0].x() >= 0.0 && k < s.stepsFor(0.2)) { s.world.step(); ++k; }
    const Vec3 v = s.world.particles.v[0];
    report("restitution", -v.x()/v0, 1.0);
    // 1e-3: leapfrog conserves the spring's energy up to errors from the contact
    // starting and ending between steps (measured 2e-6 at dt = sqrt(m/kn)/50).
    EXPECT_NEAR(-v.x()/v0, 1.0, 1.0e-3);
    EXPECT_NEAR(v.y(), 0.0, 1.0e-12);
    EXPECT_NEAR(v.z(), 0.0, 1.0e-12);
}

// A plane at z = 0 moving up at V onto a sphere at rest 2 mm (two skins) above
// it: only the wall's own motion can trigger the list rebuild that finds the contact.
double launchSpeed(double zeta)
{
    const double V = 0.2;  // m/s
    Scene s(Vec3(0.0, 0.0, radius + 2.0e-3));
    auto& plane = s.world.addWall<dem::PlaneWall>("piston", Vec3::Zero(), Vec3::UnitZ(), wallModel(zeta, 0.3));
    plane.setRate(V);
    s.setTimeStep();
    // Contact after 10 ms, lasts ~1 ms; then the sphere outruns the plane.
    s.world.run(s.stepsFor(0.02));
    EXPECT_GT(s.world.particles.x[0].z() - radius, plane.position());  // apart again
    EXPECT_NEAR(plane.position(), V*s.world.time(), 1.0e-12);          // the plane kept its rate
    return s.world.particles.v[0].z()/V;
}

TEST(Walls, MovingPlaneLaunchesRestingSphereAtTwiceItsSpeed)
{
    const double ratio = launchSpeed(0.0);
    report("launch speed / V (undamped)", ratio, 2.0);
    EXPECT_NEAR(ratio, 2.0, 0.01*2.0);  // 1%: elastic in the wall's frame
}

TEST(Walls, DampedMovingPlaneLaunchesAtOnePlusE)
{
    const double zeta = 0.1;
    const double e = restitution(zeta);  // 0.7440 (exp(-pi zeta/sqrt(1 - zeta^2)) = 0.7292 with tension)
    const double ratio = launchSpeed(zeta);
    report("launch speed / V (zeta = 0.1)", ratio, 1.0 + e);
    EXPECT_NEAR(ratio, 1.0 + e, 0.01*(1.0 + e));  // 1%, as asked
    // The tension formula gives a ratio 0.85% lower, inside 1%: also require the
    // ratio to be nearer to the no-tension result than to it.
    EXPECT_GT(ratio, 1.0 + 0.5*(e + std::exp(-3.14159265358979323846*zeta/std::sqrt(1.0 - zeta*zeta))));
}

TEST(Walls, ShrinkingCylinderPushesSphereInwardAtTwiceItsRate)
{
    const double V = 0.5;  // m/s, dR/dt = -V
    Scene s(Vec3(R - radius - 1.0e-3, 0.0, 0.0));
    auto& cyl = s.world.addWall<dem::CylinderWall>("cell", Vec3::Zero(), Vec3::UnitZ(), R,
                                                   dem::CylinderWall::Side::inside, wallModel(0.0, 0.3));
    cyl.setController(std::make_shared<dem::ConstantRate>(-V));
    s.setTimeStep();
    // Contact after 2 ms; the sphere then crosses the axis at 2V before the far
    // side of the wall (at -R(t)) reaches it.
    std::uint64_t k = 0;
    while (s.world.particles.x[0].x() >= 0.0 && k < s.stepsFor(0.1)) { s.world.step(); ++k; }
    const double speed = -s.world.particles.v[0].x();
    report("speed / |dR/dt|", speed/V, 2.0);
    EXPECT_NEAR(speed, 2.0*V, 0.01*2.0*V);  // 1%: elastic in the wall's frame
    EXPECT_NEAR(cyl.radius(), R - V*s.world.time(), 1.0e-12);
    EXPECT_GT(cyl.radius() - radius, 0.0);  // the far side has not been reached
}
}
