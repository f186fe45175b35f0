// Collision model: restitution of the normal relative velocity, momentum.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "collision.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

namespace mps
{
namespace
{

TEST(Collision, FluidPairReversesTheNormalVelocityWithRestitution)
{
    Particles p;
    p.add(ParticleType::fluid, 0.0, 0.0, 0.0);
    p.add(ParticleType::fluid, 0.001, 0.0, 0.0);  // 0.2 l0 apart, l0 = 5 mm
    p.u = {0.3, -0.1, };
    p.w = {0.05, -0.02};
    const CollisionModel model{0.5*0.005, 0.2};
    const auto nb = test::neighbourhood(p, 0.01);
    const double dt = 1e-3;
    EXPECT_EQ(collide(p, nb.list, model, dt), 2u);
    // normal (x) relative velocity 0.4 -> -0.2*0.4; tangential (z) kept
    EXPECT_NEAR(p.u[0] - p.u[1], -0.2*0.4, 1e-15);
    EXPECT_NEAR(p.u[0] + p.u[1], 0.2, 1e-15);
    EXPECT_DOUBLE_EQ(p.w[0], 0.05);
    EXPECT_DOUBLE_EQ(p.w[1], -0.02);
    EXPECT_NEAR(p.x[0], dt*(p.u[0] - 0.3), 1e-18);
}

TEST(Collision, SeparatingOrDistantPairsAreLeftAlone)
{
    Particles p;
    p.add(ParticleType::fluid, 0.0, 0.0, 0.0);
    p.add(ParticleType::fluid, 0.001, 0.0, 0.0);
    p.add(ParticleType::fluid, 0.02, 0.0, 0.0);
    p.add(ParticleType::fluid, 0.0235, 0.0, 0.0);  // 0.7 l0 from the third
    p.u = {-0.3, 0.1, 0.5, -0.5};
    const auto nb = test::neighbourhood(p, 0.01);
    EXPECT_EQ(collide(p, nb.list, CollisionModel{0.0025, 0.2}, 1e-3), 0u);
    EXPECT_EQ(p.u, (std::vector<double>{-0.3, 0.1, 0.5, -0.5}));
}

TEST(Collision, AWallTakesNoImpulse)
{
    Particles p;
    p.add(ParticleType::wall, 0.0, 0.0, 0.0);
    p.add(ParticleType::fluid, 0.0, 0.0, 0.002);
    p.w = {0.0, -1.0};
    const auto nb = test::neighbourhood(p, 0.01);
    EXPECT_EQ(collide(p, nb.list, CollisionModel{0.0025, 0.5}, 1e-3), 1u);
    EXPECT_DOUBLE_EQ(p.w[0], 0.0);
    EXPECT_NEAR(p.w[1], 0.5, 1e-15);
}

} // namespace
} // namespace mps
