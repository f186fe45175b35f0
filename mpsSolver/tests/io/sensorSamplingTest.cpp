// SPDX-License-Identifier: GPL-3.0-or-later
#include "sensorSampling.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mps;

namespace
{

constexpr double l0 = 0.01;
constexpr double rho = 1000;
constexpr double g = 9.81;
constexpr double depth = 0.3;

// n^3 (or n^2 in the plane y = 0.05) cell-centred fluid particles with
// hydrostatic pressure rho g (depth - z)
Particles hydrostaticLattice(int n, int dimension)
{
    Particles p;
    for (int k = 0; k < n; ++k)
    {
        for (int j = 0; j < (dimension == 3 ? n : 1); ++j)
        {
            for (int i = 0; i < n; ++i)
            {
                const double x = (i + 0.5)*l0;
                const double y = dimension == 3 ? (j + 0.5)*l0 : 0.05;
                const double z = (k + 0.5)*l0;
                p.add(ParticleType::fluid, x, y, z);
                p.p.back() = rho*g*(depth - z);
            }
        }
    }
    return p;
}

double hydrostatic(const vec3& point)
{
    return rho*g*(depth - point[2]);
}

} // namespace

TEST(sensorSampling, weightsAreThePapersKernel)
{
    // W(r) = re/(0.85 r + 0.15 re) - 1: two particles at r = 0 and r = re/2
    Particles p;
    p.add(ParticleType::fluid, 0, 0, 0);
    p.p.back() = 100;
    p.add(ParticleType::wall, 0.5, 0, 0);
    p.p.back() = 400;
    p.add(ParticleType::fluid, 1, 0, 0);   // at r = re: weight 0
    p.p.back() = 1e9;
    const double w0 = 1/0.15 - 1;
    const double w1 = 1/(0.85*0.5 + 0.15) - 1;
    EXPECT_NEAR(samplePressure(p, {0, 0, 0}, 1), (w0*100 + w1*400)/(w0 + w1), 1e-12);
}

TEST(sensorSampling, suctionReadsAsZero)
{
    // as in the pressure gradient, p < 0 does not act on the wall
    Particles p;
    p.add(ParticleType::fluid, 0, 0, 0);
    p.p.back() = 100;
    p.add(ParticleType::wall, 0.5, 0, 0);
    p.p.back() = -4e4;
    const double w0 = 1/0.15 - 1;
    const double w1 = 1/(0.85*0.5 + 0.15) - 1;
    EXPECT_NEAR(samplePressure(p, {0, 0, 0}, 1), w0*100/(w0 + w1), 1e-12);
}

TEST(sensorSampling, fullySupportedSensorReadsTheLinearPressure3D)
{
    const Particles p = hydrostaticLattice(30, 3);
    for (const vec3 point : {vec3{0.153, 0.147, 0.121}, vec3{0.1, 0.2, 0.08}, vec3{0.15, 0.15, 0.15}})
    {
        const double value = samplePressure(p, point, 2.1*l0);
        EXPECT_NEAR(value, hydrostatic(point), 0.01*hydrostatic(point))
            << point[0] << " " << point[1] << " " << point[2];
    }
    // on lattice symmetry the average is exact
    const vec3 centre{0.155, 0.155, 0.155};
    EXPECT_NEAR(samplePressure(p, centre, 2.1*l0), hydrostatic(centre), 1e-9*hydrostatic(centre));
}

TEST(sensorSampling, fullySupportedSensorReadsTheLinearPressure2D)
{
    const Particles p = hydrostaticLattice(30, 2);
    const vec3 point{0.153, 0.05, 0.121};
    EXPECT_NEAR(samplePressure(p, point, 2.1*l0), hydrostatic(point), 0.01*hydrostatic(point));
}

TEST(sensorSampling, dummiesAreIgnoredWallsCountAndDrySensorsReadZero)
{
    Particles p = hydrostaticLattice(10, 2);
    const vec3 point{0.05, 0.05, 0.05};
    const double fluidOnly = samplePressure(p, point, 2.1*l0);
    p.add(ParticleType::dummy, 0.05, 0.05, 0.05);
    p.p.back() = 1e9;
    EXPECT_EQ(samplePressure(p, point, 2.1*l0), fluidOnly);
    p.add(ParticleType::wall, 0.05, 0.05, 0.05);
    p.p.back() = 1e6;
    EXPECT_GT(samplePressure(p, point, 2.1*l0), 1e5);
    EXPECT_EQ(samplePressure(p, vec3{1, 1, 1}, 2.1*l0), 0);
}

TEST(sensorSampling, gaugeElevationOnAKnownBlock)
{
    // a block of fluid up to z = 0.15 (top centres at 0.145) over 0 <= x < 0.2
    // and a taller column of it further on; still level 0.12
    Particles p;
    for (int i = 0; i < 30; ++i)
    {
        const int layers = i < 20 ? 15 : 25;
        for (int k = 0; k < layers; ++k)
        {
            p.add(ParticleType::fluid, (i + 0.5)*l0, 0.05, (k + 0.5)*l0);
        }
    }
    p.add(ParticleType::wall, 0.105, 0.05, 0.5);   // not fluid: ignored
    const double still = 0.12;
    EXPECT_NEAR(sampleElevation(p, 0.1, 0.05, l0, still, 2), 0.03, 1e-12);
    EXPECT_NEAR(sampleElevation(p, 0.25, 0.3, l0, still, 2), 0.13, 1e-12);  // 2D: y plays no part
    EXPECT_NEAR(sampleElevation(p, 0.5, 0.05, l0, still, 2), -still, 1e-12);   // dry
    // in 3D the line must also be within a spacing in y
    EXPECT_NEAR(sampleElevation(p, 0.1, 0.3, l0, still, 3), -still, 1e-12);
    EXPECT_NEAR(sampleElevation(p, 0.1, 0.055, l0, still, 3), 0.03, 1e-12);
}

TEST(sensorSampling, placementMapsBothWaysAndGaugesWorkInTheTankFrame)
{
    const double a = 10*std::acos(-1.0)/180;   // pitch about y
    TankPlacement placement;
    placement.R = {{{std::cos(a), 0, std::sin(a)}, {0, 1, 0}, {-std::sin(a), 0, std::cos(a)}}};
    placement.centre = {0.1, 0.05, 0.1};
    placement.translation = {0.02, 0, -0.01};

    const vec3 q{0.3, 0.05, 0.02};
    const vec3 back = placement.toTank(placement.toLab(q));
    for (int k = 0; k < 3; ++k)
    {
        EXPECT_NEAR(back[k], q[k], 1e-15);
    }
    EXPECT_EQ(TankPlacement().toLab(q), q);   // at rest: exactly where built

    Particles tank;
    Particles lab;
    for (int i = 0; i < 20; ++i)
    {
        for (int k = 0; k < 15; ++k)
        {
            const vec3 p0{(i + 0.5)*l0, 0.05, (k + 0.5)*l0};
            tank.add(ParticleType::fluid, p0[0], p0[1], p0[2]);
            const vec3 x = placement.toLab(p0);
            lab.add(ParticleType::fluid, x[0], x[1], x[2]);
        }
    }
    EXPECT_NEAR(sampleElevation(lab, 0.1, 0.05, l0, 0.12, 2, placement),
                sampleElevation(tank, 0.1, 0.05, l0, 0.12, 2), 1e-12);
    EXPECT_NEAR(sampleElevation(lab, 0.1, 0.05, l0, 0.12, 2, placement), 0.03, 1e-12);
}
