// The incremental tangential spring (eqs 18-26): linear in the tangential
// displacement, frame-indifferent (a stuck pair that rotates rigidly, or spins
// about its normal, carries its stored shear force along unchanged in size),
// and capped by Coulomb's mu |Fn| while sliding.
//
// The spheres are driven kinematically: fixTranslation/fixRotation zero the
// inverse mass and inertia, so the contact forces do not move them, while
// World::step() still advances x by dt*v. For the rigid rotation x, v and omega
// are set exactly before every step.
#include "dem/World.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dem;

namespace
{
constexpr double radius = 1e-3, density = 2600.0;
constexpr double kn = 1e3, ks = 500.0;
constexpr double dt = 1e-6;       // well below 0.5 sqrt(m/(3.5 ks)) = 4e-5 s
constexpr double overlap = 1e-5;  // 1 % of the radius

ContactModel tangentialModel(double mu, double zeta)
{
    ContactModel m;
    m.normal = NormalType::linear;
    m.kn = kn;
    m.tangential = TangentialType::linearCoulomb;
    m.ks = ks;
    m.mu = mu;
    m.setDampingRatio(zeta);
    return m;
}

// Two fixed touching spheres along x with the given overlap.
void addFixedPair(World& w)
{
    w.particles.add(Vec3::Zero(), radius, density);
    w.particles.add(Vec3(2.0*radius - overlap, 0.0, 0.0), radius, density);
    for (std::size_t i = 0; i < 2; ++i)
    {
        w.particles.fixTranslation(i);
        w.particles.fixRotation(i);
    }
    w.setTimeStep(dt);
}

const ContactHistory& pairHistory(const World& w)
{
    EXPECT_EQ(w.neighbours().history.size(), 1u);
    return w.neighbours().history.at(0);
}

// Shear the stuck contact: sphere 1 slides by `steps` steps of velocity u,
// then stops; a last step at rest projects the stored force into the final
// tangent plane. Returns the stored shear force (on sphere 0).
Vec3 createShear(World& w, const Vec3& u, int steps)
{
    w.particles.v[1] = u;
    w.run(static_cast<std::uint64_t>(steps));
    w.particles.v[1].setZero();
    w.step();
    return pairHistory(w).shear;
}

double angleBetween(const Vec3& a, const Vec3& b)
{
    return std::atan2(a.cross(b).norm(), a.dot(b));
}
}

// The spring is linear: a tangential displacement s gives |F_t| = ks s, in
// the direction of the partner's relative motion, until mu |Fn| is reached.
// The normal turns by s/(2r) = 5e-6 rad while sphere 1 moves, a second-order
// (1e-11) change of |F_t| = ks s: tolerance 1e-9; F_t lies along the
// tangential part of u to round-off (1e-9). Splitting the reported force into
// normal and tangential parts loses Fn/Ft = 2000 times round-off: 1e-11.
TEST(TangentialSpring, linearInDisplacement)
{
    World w;
    w.particleContact = tangentialModel(1.0, 0.0);
    addFixedPair(w);
    const Vec3 u(0.0, 1e-3, 0.0);
    const int steps = 10;
    const Vec3 shear = createShear(w, u, steps);
    const double s = u.norm()*dt*steps;
    EXPECT_NEAR(shear.norm()/(ks*s), 1.0, 1e-9);
    const Vec3 n = (w.particles.x[1] - w.particles.x[0]).normalized();
    EXPECT_LT(angleBetween(shear, u - u.dot(n)*n), 1e-9);
    // the measurement interface reports the same force: F_t = shear (at rest)
    int contacts = 0;
    w.forEachContact([&](const ContactRecord& c) {
        ++contacts;
        const Vec3 ft = c.force - c.force.dot(c.normal)*c.normal;
        EXPECT_NEAR((ft - shear).norm()/shear.norm(), 0.0, 1e-11);
        EXPECT_NEAR(-c.force.dot(c.normal)/(kn*c.overlap), 1.0, 1e-12);
    });
    EXPECT_EQ(contacts, 1);
}

// Rigid rotation of the stuck pair by 90 degrees about an axis through the
// centre of mass, perpendicular to the normal: the relative velocity at the
// contact is zero, so the stored shear force must turn with the pair (R
// shear0), stay in the tangent plane and keep its magnitude (eqs 19-20; the
// rescaling keeps |shear| to round-off, which accumulates over 2000 steps to
// ~2e-12: tolerance 1e-10). The shear has components in
// and out of the rotation plane; the projection turns the in-plane one by cos
// dtheta per step only, a direction error of about theta^2/(4 N) = 3e-4 rad for
// N = 2000 steps (measured 3.08e-4; tolerance 1e-3 rad). n.shear is
// projected out every step: round-off, 1e-9.
TEST(TangentialSpring, shearTurnsWithRigidlyRotatingPair)
{
    World w;
    w.particleContact = tangentialModel(1.0, 0.0);  // mu large: stays stuck
    addFixedPair(w);
    const Vec3 shear0 = createShear(w, Vec3(0.0, 1e-3, 1e-3), 10);
    Particles& p = w.particles;
    const Vec3 x0[2] = {p.x[0], p.x[1]};
    const Vec3 c = 0.5*(x0[0] + x0[1]);
    const Vec3 n0 = (x0[1] - x0[0]).normalized();
    const Vec3 axis = n0.cross(Vec3::UnitY()).normalized();  // perpendicular to n
    const int N = 2000;
    const double theta = 0.5*demTest::pi, omega = theta/(N*dt);

    for (int k = 1; k <= N; ++k)
    {
        const Eigen::Matrix3d R = Eigen::AngleAxisd(k*theta/N, axis).toRotationMatrix();
        for (int i = 0; i < 2; ++i)
        {
            p.x[i] = c + R*(x0[i] - c);
            p.v[i] = (omega*axis).cross(p.x[i] - c);
            p.omega[i] = omega*axis;
        }
        w.step();
    }
    const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, axis).toRotationMatrix();
    const Vec3 n = R*n0;  // the normal of the last force evaluation
    const Vec3 shear = pairHistory(w).shear;
    EXPECT_LT(std::abs(n.dot(shear))/shear.norm(), 1e-9);
    EXPECT_NEAR(shear.norm()/shear0.norm(), 1.0, 1e-10);
    EXPECT_LT(angleBetween(shear, R*shear0), 1e-3);
    // and it did turn: without the rotation into the tangent plane the angle
    // to R shear0 would be 60 degrees here
    EXPECT_GT(angleBetween(shear0, R*shear0), 1.0);
}

// Both spheres spin together about the normal at rate w (a rigid twist of the
// pair): the stored shear turns about n by w t (eqs 23-24). The first-order
// update turns by atan(w dt) per step: error N (w dt)^3/3 = 5e-7 rad after
// 90 degrees at w dt = 1e-3; tolerance 1e-5 rad. Magnitude to round-off.
TEST(TangentialSpring, shearTurnsWithPairSpinningAboutNormal)
{
    World w;
    w.particleContact = tangentialModel(1.0, 0.0);
    addFixedPair(w);
    const Vec3 shear0 = createShear(w, Vec3(0.0, 1e-3, 0.0), 10);
    Particles& p = w.particles;
    const Vec3 n = (p.x[1] - p.x[0]).normalized();
    const double spin = 1e-3/dt;
    p.omega[0] = p.omega[1] = spin*n;
    const int N = 1571;  // w t = 1.571 rad
    w.run(N);
    const double turn = spin*N*dt;
    const Vec3 expected = Eigen::AngleAxisd(turn, n)*shear0;
    const Vec3 shear = pairHistory(w).shear;
    EXPECT_LT(angleBetween(shear, expected), 1e-5);
    EXPECT_NEAR(shear.norm()/shear0.norm(), 1.0, 1e-12);
    EXPECT_LT(std::abs(n.dot(shear))/shear.norm(), 1e-12);
}

// Only one sphere spins about the normal: the contact frame turns with the
// mean spin (eq 24), half the rate. Same tolerance as above.
TEST(TangentialSpring, shearTurnsWithMeanSpin)
{
    World w;
    w.particleContact = tangentialModel(1.0, 0.0);
    addFixedPair(w);
    const Vec3 shear0 = createShear(w, Vec3(0.0, 0.0, 1e-3), 10);
    Particles& p = w.particles;
    const Vec3 n = (p.x[1] - p.x[0]).normalized();
    const double spin = 2e-3/dt;
    p.omega[0] = spin*n;  // sphere 1 does not spin
    const int N = 1571;
    w.run(N);
    const Vec3 expected = Eigen::AngleAxisd(0.5*spin*N*dt, n)*shear0;
    EXPECT_LT(angleBetween(pairHistory(w).shear, expected), 1e-5);
}

// Sliding pair: sphere 1 moves steadily along y, the spring saturates and the
// tangential force equals mu |Fn| (eq 26 with the Coulomb cap), with the
// dashpot on. Checked at every step of the sliding phase on the force of
// sphere 0, decomposed with the normal of the positions the force was computed
// at. Pure arithmetic after the cap: 1e-9 relative. The torque is the lever
// arm (r - overlap/2) times n x F_t: 1e-12.
TEST(TangentialSpring, coulombLimitWhileSliding)
{
    const double mu = 0.3;
    World w;
    w.particleContact = tangentialModel(mu, 0.2);
    addFixedPair(w);
    Particles& p = w.particles;
    p.v[1] = Vec3(0.0, 0.05, 0.0);
    // stuck phase: ks u t reaches mu kn overlap = 3e-3 N after 120 steps
    int sliding = 0;
    for (int k = 0; k < 400; ++k)
    {
        const Vec3 d = p.x[1] - p.x[0];
        const Vec3 n = d.normalized();
        const double ov = 2.0*radius - d.norm();
        w.step();
        const Vec3 f = p.force[0];
        const double fn = -f.dot(n);
        const Vec3 ft = f + fn*n;
        ASSERT_GT(fn, 0.0);
        if (k < 200) continue;
        ++sliding;
        EXPECT_NEAR(ft.norm()/(mu*fn), 1.0, 1e-9) << "step " << k;
        // along the partner's motion, i.e. dragging sphere 0 along +y
        EXPECT_GT(ft.normalized().dot(Vec3::UnitY()), 0.999);
        const Vec3 torque = (radius - 0.5*ov)*n.cross(ft);
        EXPECT_NEAR((p.torque[0] - torque).norm()/torque.norm(), 0.0, 1e-12);
        // Newton's third law for the pair
        EXPECT_NEAR((p.force[0] + p.force[1]).norm()/f.norm(), 0.0, 1e-15);
    }
    EXPECT_EQ(sliding, 200);
}

// Sliding on a plane wall at constant overlap: Fn = kn overlap exactly and the
// friction force is mu kn overlap against the motion; the wall receives the
// opposite force. 1e-9 relative (round-off).
TEST(TangentialSpring, coulombLimitOnAWall)
{
    const double mu = 0.4;
    const ContactModel model = tangentialModel(mu, 0.1);
    World w;
    w.particleContact = model;
    auto& floor = w.addWall<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), model);
    w.particles.add(Vec3(0.0, 0.0, radius - overlap), radius, density, Vec3(0.03, 0.04, 0.0));
    w.particles.fixTranslation(0);
    w.particles.fixRotation(0);
    w.setTimeStep(dt);
    w.run(300);  // saturates after ks u t = mu kn overlap: 160 steps
    const Vec3 f = w.particles.force[0];
    const double fn = kn*overlap;
    const Vec3 expected = Vec3(0.0, 0.0, fn) - mu*fn*Vec3(0.6, 0.8, 0.0);
    EXPECT_NEAR((f - expected).norm()/fn, 0.0, 1e-9);
    EXPECT_NEAR((floor.force + f).norm()/fn, 0.0, 1e-12);
    EXPECT_NEAR(floor.normalForce/fn, 1.0, 1e-12);
}

// With the tangential axis switched off there is no friction, even if mu, ks
// and a tangential dashpot are set: neither the step nor the measurement
// interface (forEachContact) may apply or report a tangential force. A sphere
// slides on a plane at constant overlap: the force is kn overlap along the
// wall normal, exactly (round-off 1e-12).
TEST(TangentialSpring, disabledAxisGivesNoFriction)
{
    ContactModel model = tangentialModel(0.5, 0.0);
    model.tangential = TangentialType::none;
    model.setDampingCoefficients(0.0, 1e-3);  // a tangential dashpot only
    World w;
    w.particleContact = model;
    w.addWall<PlaneWall>("floor", Vec3::Zero(), Vec3::UnitZ(), model);
    w.particles.add(Vec3(0.0, 0.0, radius - overlap), radius, density, Vec3(0.05, 0.0, 0.0));
    w.particles.fixTranslation(0);
    w.setTimeStep(dt);
    w.run(10);
    const Vec3 expected(0.0, 0.0, kn*overlap);
    EXPECT_NEAR((w.particles.force[0] - expected).norm()/expected.norm(), 0.0, 1e-12);
    int contacts = 0;
    w.forEachContact([&](const ContactRecord& c) {
        ++contacts;
        EXPECT_NEAR((c.force - expected).norm()/expected.norm(), 0.0, 1e-12);
    });
    EXPECT_EQ(contacts, 1);
}
