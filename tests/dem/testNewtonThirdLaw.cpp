// Newton's third law for the full contact law (normal + damping + tangential
// Coulomb spring + rolling spring with limit): in a dense random cluster
// without gravity every contact force acts equally and oppositely on its two
// bodies, at the same contact point, and every rolling moment likewise, so the
// total force and the total moment about the origin vanish to round-off. With
// walls, the walls receive exactly what the particles lose.
#include "dem/World.hpp"
#include "testHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace dem;

namespace
{
constexpr double radius = 1e-3, density = 2600.0;

ContactModel fullModel()
{
    ContactModel m;
    m.normal = NormalType::linear;
    m.kn = 1e3;
    m.tangential = TangentialType::linearCoulomb;
    m.ks = 400.0;
    m.mu = 0.3;
    m.rolling = RollingType::linearSpring;
    m.kr = 1e-4;           // N m/rad
    m.etaR = 2e-9;         // N m s/rad
    m.rollingLimit = 0.05;
    m.setDampingRatio(0.3);
    return m;
}

// ~200 polydisperse spheres on a jittered 6x6x6 lattice of spacing 1.96 r,
// so neighbours overlap by up to ~10 % of r; random velocities and spins.
void addCluster(World& w, const Vec3& centre, std::size_t count)
{
    demTest::Random rng(7);
    const double a = 1.96*radius;
    for (int k = 0; k < 216 && w.particles.size() < count; ++k)
    {
        const Vec3 lattice(k % 6 - 2.5, k/6 % 6 - 2.5, k/36 - 2.5);
        const Vec3 jitter(rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02), rng.uniform(-0.02, 0.02));
        const Vec3 v(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
        const Vec3 omega(rng.uniform(-300.0, 300.0), rng.uniform(-300.0, 300.0), rng.uniform(-300.0, 300.0));
        w.particles.add(centre + a*lattice + radius*jitter, radius*rng.uniform(0.95, 1.05), density, v, omega);
    }
}

struct Balance
{
    double force;     // |sum f_i| / sum |f_i|
    double moment;    // |sum (t_i + x_i x f_i)| / sum (|t_i| + |x_i| |f_i|)
    double forceScale;
};

// One step; the sums use the positions at which the forces were computed.
Balance stepAndBalance(World& w)
{
    Particles& p = w.particles;
    const std::vector<Vec3> x = p.x;
    const std::vector<ParticleId> id = p.id;
    w.step();
    EXPECT_EQ(p.id, id) << "particles were reordered; the test assumes they are not";
    Vec3 f = Vec3::Zero(), m = Vec3::Zero();
    double fScale = 0.0, mScale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        f += p.force[i];
        m += p.torque[i] + x[i].cross(p.force[i]);
        fScale += p.force[i].norm();
        mScale += p.torque[i].norm() + x[i].norm()*p.force[i].norm();
    }
    return {f.norm()/fScale, m.norm()/mScale, fScale};
}

struct HistoryCount { int contacts = 0, shear = 0, rolling = 0; };
HistoryCount countHistory(const World& w)
{
    HistoryCount c;
    w.forEachContact([&](const ContactRecord& r) { if (!r.wall) ++c.contacts; });
    for (const auto& h : w.neighbours().history)
    {
        if (!h.shear.isZero(0.0)) ++c.shear;
        if (!h.rolling.isZero(0.0)) ++c.rolling;
    }
    return c;
}
}

// Total force and moment of all particle-particle interactions are zero. The
// sums cancel pair by pair; each term carries a relative rounding error of a
// few 1e-16, so relative to the sum of magnitudes the residual is ~1e-16
// sqrt(N): tolerance 1e-12. The cluster sits away from the origin (lever arms
// of ~20 r) so that a wrong contact point or lever arm would show.
TEST(NewtonThirdLaw, clusterForceAndMomentVanish)
{
    World w;
    w.particleContact = fullModel();
    addCluster(w, Vec3(0.02, -0.01, 0.015), 200);
    ASSERT_EQ(w.particles.size(), 200u);
    w.setTimeStep(0.1*w.criticalTimeStep());
    w.run(20);  // build up tangential and rolling history first

    const Balance b = stepAndBalance(w);
    EXPECT_LT(b.force, 1e-12);
    EXPECT_LT(b.moment, 1e-12);

    // the check is meaningful only with many loaded contacts of every kind
    const HistoryCount c = countHistory(w);
    EXPECT_GT(c.contacts, 300);
    EXPECT_GT(c.shear, 300);
    EXPECT_GT(c.rolling, 300);
}

// The same cluster in a cylinder with a floor and a lid, all with the full
// contact law: the walls receive exactly the opposite of what the particles
// get from them, so particle forces plus wall forces sum to zero (1e-12 as
// above).
TEST(NewtonThirdLaw, wallsReceiveTheReaction)
{
    World w;
    w.particleContact = fullModel();
    const ContactModel wallModel = fullModel();
    addCluster(w, Vec3::Zero(), 200);
    // the walls cut up to ~0.1 r into the outermost spheres: floor and lid
    // into the bottom and top layers, the cylinder into the four corner columns
    const double half = 2.5*1.96*radius;  // outermost centres
    w.addWall<PlaneWall>("floor", Vec3(0.0, 0.0, -half - 0.95*radius), Vec3::UnitZ(), wallModel);
    w.addWall<PlaneWall>("lid", Vec3(0.0, 0.0, half + 0.95*radius), -Vec3::UnitZ(), wallModel);
    w.addWall<CylinderWall>("cell", Vec3::Zero(), Vec3::UnitZ(), std::sqrt(2.0)*half + 0.95*radius,
                            CylinderWall::Side::inside, wallModel);
    w.setTimeStep(0.1*w.criticalTimeStep());
    w.run(20);

    Particles& p = w.particles;
    w.step();
    Vec3 total = Vec3::Zero();
    double scale = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) { total += p.force[i]; scale += p.force[i].norm(); }
    double wallLoad = 0.0;
    for (const auto& wall : w.walls) { total += wall->force; scale += wall->force.norm(); wallLoad += wall->normalForce; }
    EXPECT_LT(total.norm()/scale, 1e-12);
    // and the walls are loaded, or the test proves nothing
    EXPECT_GT(wallLoad, 0.0);
    int wallContacts = 0;
    w.forEachContact([&](const ContactRecord& r) { if (r.wall) ++wallContacts; });
    EXPECT_GT(wallContacts, 20);
}
