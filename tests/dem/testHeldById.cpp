// dem::IdOrder and dem::HeldById (dem/HeldById.hpp): per-particle values
// follow their particles by id across reordering, additions and removals;
// new particles get the fresh value; several vectors share one IdOrder;
// blocks of width > 1 move as a whole. Also dem/SphereGeometry.hpp.
#include "dem/HeldById.hpp"
#include "dem/SphereGeometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using Ids = std::vector<dem::ParticleId>;
}

TEST(HeldById, UnchangedIdsKeepTheValues)
{
    dem::HeldById<double> h(-1.0);
    EXPECT_TRUE(h.sync(Ids{3, 5, 7}));
    EXPECT_EQ(h.values(), (std::vector<double>{-1.0, -1.0, -1.0}));
    h[0] = 30; h[1] = 50; h[2] = 70;
    EXPECT_FALSE(h.sync(Ids{3, 5, 7}));
    EXPECT_EQ(h.values(), (std::vector<double>{30, 50, 70}));
}

TEST(HeldById, ValuesFollowTheirIdsAcrossReorderAddAndRemove)
{
    dem::HeldById<int> h(0);
    h.sync(Ids{1, 2, 3, 4});
    for (int i = 0; i < 4; ++i) h[i] = 10*(i + 1);
    EXPECT_TRUE(h.sync(Ids{4, 9, 2, 1}));  // 3 removed, 9 added, reordered
    EXPECT_EQ(h.values(), (std::vector<int>{40, 0, 20, 10}));
    EXPECT_EQ(h.ids(), (Ids{4, 9, 2, 1}));
    EXPECT_TRUE(h.sync(Ids{}));
    EXPECT_TRUE(h.values().empty());
}

TEST(HeldById, BlocksOfWidthMoveTogether)
{
    dem::HeldById<long> h(-1, 3);
    h.sync(Ids{7, 8});
    ASSERT_EQ(h.values().size(), 6u);
    for (long k = 0; k < 6; ++k) h[k] = k;
    h.sync(Ids{8, 6, 7});
    EXPECT_EQ(h.values(), (std::vector<long>{3, 4, 5, -1, -1, -1, 0, 1, 2}));
    EXPECT_EQ(h.block(2)[1], 1);
    h.reset();
    EXPECT_EQ(h.values(), std::vector<long>(9, -1));
}

TEST(IdOrder, SeveralVectorsShareOneOrder)
{
    dem::IdOrder order;
    EXPECT_TRUE(order.sync(Ids{1, 2, 3}));
    std::vector<double> P{1.5, 2.5, 3.5};
    std::vector<dem::Vec3> x{dem::Vec3(1, 0, 0), dem::Vec3(2, 0, 0), dem::Vec3(3, 0, 0)};
    std::vector<int> shortOne{11};  // shorter than the order: the rest fresh
    EXPECT_FALSE(order.sync(Ids{1, 2, 3}));
    EXPECT_TRUE(order.sync(Ids{3, 1, 4}));
    EXPECT_EQ(order.from(0), 2u);
    EXPECT_EQ(order.from(1), 0u);
    EXPECT_EQ(order.from(2), dem::IdOrder::none);
    order.remap(P, 0.0);
    order.remap(x, dem::Vec3(dem::Vec3::Zero()));
    order.remap(shortOne, -7);
    EXPECT_EQ(P, (std::vector<double>{3.5, 1.5, 0.0}));
    EXPECT_EQ(x[0], dem::Vec3(3, 0, 0));
    EXPECT_EQ(x[1], dem::Vec3(1, 0, 0));
    EXPECT_EQ(x[2], dem::Vec3(0, 0, 0));
    EXPECT_EQ(shortOne, (std::vector<int>{-7, 11, -7}));
}

TEST(SphereGeometry, PiAndSphereVolume)
{
    EXPECT_EQ(dem::pi, std::acos(-1.0));
    EXPECT_DOUBLE_EQ(dem::sphereVolume(1.0), 4.0*std::acos(-1.0)/3.0);
    EXPECT_EQ(dem::sphereVolume(0.5), 4.0/3.0*dem::pi*0.5*0.5*0.5);
}
