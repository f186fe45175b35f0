// Kernel (eq. 3), reference number density (eq. 4), lambda (eq. 7) and the
// flat-surface |F|0 (eq. 9).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "kernel.hpp"
#include "latticeReference.hpp"
#include "operators.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mps
{
namespace
{

TEST(Kernel, Values)
{
    const double re = 0.021;
    EXPECT_DOUBLE_EQ(kernelWeight(0.0, re), 1.0/0.15 - 1.0);
    EXPECT_DOUBLE_EQ(kernelWeight(0.5*re, re), 1.0/0.575 - 1.0);
    EXPECT_NEAR(kernelWeight(re*(1 - 1e-12), re), 0.0, 1e-11);
    EXPECT_EQ(kernelWeight(re, re), 0.0);
    EXPECT_EQ(kernelWeight(2*re, re), 0.0);
    // l0 = 1, re = 2.1: the three neighbour shells of the square lattice
    EXPECT_NEAR(kernelWeight(1.0, 2.1), 2.1/1.165 - 1, 1e-15);
    for (double r = 0; r < re; r += re/100)
    {
        EXPECT_GT(kernelWeight(r, re), kernelWeight(r + re/100, re));
    }
}

// Direct sums over lattice offsets, written out independently.
struct DirectSums
{
    double n = 0, lambda = 0;
};

DirectSums directSums(int dimension, double l0, double reUnits)
{
    const double re = reUnits*l0;
    double n = 0, nr2 = 0;
    const int m = 6;
    for (int k = -m; k <= m; ++k)
        for (int j = (dimension == 3 ? -m : 0); j <= (dimension == 3 ? m : 0); ++j)
            for (int i = -m; i <= m; ++i)
            {
                const double r = l0*std::sqrt(double(i*i + j*j + k*k));
                if (r > 0)
                {
                    n += kernelWeight(r, re);
                    nr2 += kernelWeight(r, re)*r*r;
                }
            }
    return {n, nr2/n};
}

TEST(LatticeReference, NumberDensityAndLambdaAreTheLatticeSums)
{
    const double l0 = 0.004;
    for (int D : {2, 3})
    {
        const LatticeReference ref = latticeReference(D, l0, 2.1, 4.0);
        const DirectSums small = directSums(D, l0, 2.1);
        const DirectSums large = directSums(D, l0, 4.0);
        EXPECT_NEAR(ref.n0, small.n, 1e-12*small.n) << D << "D";
        EXPECT_NEAR(ref.n0Laplacian, large.n, 1e-12*large.n) << D << "D";
        EXPECT_NEAR(ref.lambda, large.lambda, 1e-12*large.lambda) << D << "D";
    }
    // 2D, re = 2.1 l0: four neighbours each at l0, sqrt(2) l0 and 2 l0
    const LatticeReference ref = latticeReference(2, 1.0, 2.1, 4.0);
    const double expected = 4*(kernelWeight(1, 2.1) + kernelWeight(std::sqrt(2.0), 2.1)
                               + kernelWeight(2, 2.1));
    EXPECT_NEAR(ref.n0, expected, 1e-13);
}

TEST(LatticeReference, NumberDensityOperatorMatchesAtAFullySupportedParticle)
{
    const double l0 = 0.005;
    for (int D : {2, 3})
    {
        const int n = D == 2 ? 13 : 11;
        const Particles p = test::latticeBlock(D, l0, n, n, n);
        const LatticeReference ref = latticeReference(D, l0, 2.1, 4.0);
        const auto nb = test::neighbourhood(p, ref.laplacianRadius);
        std::vector<double> small, large;
        numberDensity(p, nb.list, ref.numberDensityRadius, small);
        numberDensity(p, nb.list, ref.laplacianRadius, large);
        const std::size_t centre = test::blockIndex(D, n, n, n/2, n/2, n/2);
        EXPECT_NEAR(small[centre], ref.n0, 1e-12*ref.n0);
        EXPECT_NEAR(large[centre], ref.n0Laplacian, 1e-12*ref.n0Laplacian);
    }
}

TEST(LatticeReference, FlatSurfaceVectorIsThatOfTheTopOfABlock)
{
    const double l0 = 0.005;
    for (int D : {2, 3})
    {
        const int n = D == 2 ? 13 : 9;
        const Particles p = test::latticeBlock(D, l0, n, n, n);
        const LatticeReference ref = latticeReference(D, l0, 2.1, 4.0);
        const auto nb = test::neighbourhood(p, ref.numberDensityRadius);
        const std::size_t top = test::blockIndex(D, n, n, n/2, n/2, n - 1);
        const auto F = surfaceVector(p, nb.list, GradientModel::from(ref), top);
        EXPECT_NEAR(F[0], 0.0, 1e-12);
        EXPECT_NEAR(F[1], 0.0, 1e-12);
        EXPECT_NEAR(F[2], ref.flatSurfaceVector, 1e-12*ref.flatSurfaceVector);
        EXPECT_GT(ref.flatSurfaceVector, 0.0);
    }
}

TEST(LatticeReference, RejectsARadiusBelowOneSpacing)
{
    EXPECT_THROW(latticeReference(2, 0.005, 0.9, 4.0), std::invalid_argument);
    EXPECT_THROW(latticeReference(4, 0.005, 2.1, 4.0), std::invalid_argument);
}

} // namespace
} // namespace mps
