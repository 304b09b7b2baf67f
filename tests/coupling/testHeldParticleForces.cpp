// meshDarcy's forces held between fluid steps (src/coupling/heldParticleForces):
//   same order   the held forces are added to particles.force as they are
//   reordered    particles swapped and one removed: each force follows its
//                particle's id, a new id gets none
//   restore      a restart's ids and forces act like held ones
#include "heldParticleForces.H"

#include <gtest/gtest.h>

namespace
{
using dem::Vec3;
using Foam::poroDem::heldParticleForces;

dem::Particles threeBalls()
{
    dem::Particles P;
    for (int i = 0; i < 3; ++i) P.add(Vec3(0.1*i, 0, 0), 0.01, 2650.0);
    for (Vec3& f : P.force) f.setZero();
    return P;
}
}

TEST(HeldParticleForces, SameOrderAdds)
{
    dem::Particles P = threeBalls();
    heldParticleForces held;
    std::vector<Vec3> F{Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 3)};
    held.hold(F, P.id);
    P.force[1] = Vec3(1, 1, 1);
    held.addTo(P);
    EXPECT_EQ(P.force[0], Vec3(1, 0, 0));
    EXPECT_EQ(P.force[1], Vec3(1, 3, 1));
    EXPECT_EQ(P.force[2], Vec3(0, 0, 3));
    held.addTo(P);  // held until the next hold
    EXPECT_EQ(P.force[2], Vec3(0, 0, 6));
}

TEST(HeldParticleForces, FollowsIdsWhenReordered)
{
    dem::Particles P = threeBalls();
    heldParticleForces held;
    std::vector<Vec3> F{Vec3(1, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 3)};
    held.hold(F, P.id);
    // The particles reordered (0 <-> 2) and one of them replaced by a new id
    std::vector<dem::ParticleId> ids{P.id[2], P.id[0], P.id[1] + 100};
    P.id = ids;
    held.addTo(P);
    EXPECT_EQ(P.force[0], Vec3(0, 0, 3));
    EXPECT_EQ(P.force[1], Vec3(1, 0, 0));
    EXPECT_EQ(P.force[2], Vec3(0, 0, 0));
    EXPECT_EQ(held.ids(), P.id);   // re-keyed to the particles' order
}

TEST(HeldParticleForces, RestoreActsLikeHold)
{
    dem::Particles P = threeBalls();
    heldParticleForces held;
    held.restore({P.id[1]}, {Vec3(0.5, 0, 0)});
    held.addTo(P);
    EXPECT_EQ(P.force[0], Vec3(0, 0, 0));
    EXPECT_EQ(P.force[1], Vec3(0.5, 0, 0));
    EXPECT_EQ(P.force[2], Vec3(0, 0, 0));
}
