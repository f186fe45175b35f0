// Two-stage free-surface detection, eqs. (9)-(10), on a block of fluid in
// empty space.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators.hpp"
#include "surfaceDetection.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

namespace mps
{
namespace
{

void expectOuterLayerOnly(int D, int n, const MpsNumerics& numerics)
{
    const double l0 = 0.005;
    const Particles p = test::latticeBlock(D, l0, n, n, n);
    const LatticeReference ref = latticeReference(D, l0, numerics.numberDensityRadius,
                                                  numerics.laplacianRadius);
    const auto nb = test::neighbourhood(p, ref.numberDensityRadius);
    std::vector<double> density;
    numberDensity(p, nb.list, ref.numberDensityRadius, density);
    std::vector<std::uint8_t> surface;
    detectSurface(p, nb.list, ref, SurfaceCriteria::from(ref, numerics), density, surface);

    const int nj = D == 3 ? n : 1;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < nj; ++j)
            for (int i = 0; i < n; ++i)
            {
                const bool outer = i == 0 || i == n - 1 || k == 0 || k == n - 1
                    || (D == 3 && (j == 0 || j == n - 1));
                EXPECT_EQ(surface[test::blockIndex(D, n, n, i, j, k)], outer ? 1 : 0)
                    << D << "D (" << i << ", " << j << ", " << k << ")";
            }
}

TEST(SurfaceDetection, ExactlyTheOuterLayerOfABlock2D)
{
    expectOuterLayerOnly(2, 14, MpsNumerics{});
}

TEST(SurfaceDetection, ExactlyTheOuterLayerOfABlock3D)
{
    expectOuterLayerOnly(3, 9, MpsNumerics{});
}

TEST(SurfaceDetection, TheSurfaceVectorStageAloneFindsTheSameLayer)
{
    // With the number-density stage switched off (beta1 = 0) the outer
    // layer, n ~ 0.6-0.75 n0, is found by |F| > 0.9 |F|0 alone, and the
    // second layer (n > 0.97 n0) is still interior.
    MpsNumerics numerics;
    numerics.surfaceThreshold = 0.0;
    expectOuterLayerOnly(2, 12, numerics);
    expectOuterLayerOnly(3, 8, numerics);
}

TEST(SurfaceDetection, DummiesAreNeverSurfaceWallsAre)
{
    const double l0 = 0.005;
    Particles p = test::latticeBlock(2, l0, 10, 1, 10);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.x[i] < l0)
        {
            p.type[i] = ParticleType::dummy;
        }
        else if (p.x[i] > 9*l0)
        {
            p.type[i] = ParticleType::wall;
        }
    }
    const LatticeReference ref = latticeReference(2, l0, 2.1, 4.0);
    const auto nb = test::neighbourhood(p, ref.numberDensityRadius);
    std::vector<double> density;
    numberDensity(p, nb.list, ref.numberDensityRadius, density);
    std::vector<std::uint8_t> surface;
    detectSurface(p, nb.list, ref, SurfaceCriteria::from(ref, MpsNumerics{}), density, surface);
    for (std::size_t i = 0; i < p.size(); ++i)
    {
        if (p.type[i] == ParticleType::dummy)
        {
            EXPECT_EQ(surface[i], 0);
        }
        if (p.type[i] == ParticleType::wall)
        {
            EXPECT_EQ(surface[i], 1);  // the block's right face
        }
    }
}

} // namespace
} // namespace mps
