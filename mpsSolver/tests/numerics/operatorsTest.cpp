// Laplacian (eq. 6), gradient (eq. 5), divergence and surface vector (eq. 9)
// on ideal lattices.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mps
{
namespace
{

struct Lattice
{
    int D;
    int n;
    double l0;
    Particles p;
    LatticeReference ref;
    test::Neighbourhood nb;

    Lattice(int dimension, int size, double spacing)
    :
        D(dimension), n(size), l0(spacing),
        p(test::latticeBlock(dimension, spacing, size, size, size)),
        ref(latticeReference(dimension, spacing, 2.1, 4.0)),
        nb(test::neighbourhood(p, ref.laplacianRadius))
    {}

    // fully supported by the block at the given radius
    bool interior(std::size_t i, double radius) const
    {
        const double lo = radius, hi = n*l0 - radius;
        const bool y = D == 2 || (p.y[i] > lo && p.y[i] < hi);
        return p.x[i] > lo && p.x[i] < hi && y && p.z[i] > lo && p.z[i] < hi;
    }
};

TEST(Operators, LaplacianOfAQuadraticIsExactInTheInterior)
{
    // On a symmetric lattice neighbourhood sum (phi_j - phi_i) W = sum r^2 W
    // for phi = |r|^2, so eq. (6) with lambda of eq. (7) returns 2D; the
    // required 2 % is met to round-off.
    for (int D : {2, 3})
    {
        const Lattice L(D, D == 2 ? 24 : 14, 0.004);
        std::vector<double> phi(L.p.size()), lap;
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            phi[i] = L.p.x[i]*L.p.x[i] + L.p.z[i]*L.p.z[i] + (D == 3 ? L.p.y[i]*L.p.y[i] : 0.0);
        }
        laplacian(L.p, L.nb.list, LaplacianModel::from(L.ref), phi, allTypes, allTypes, lap);
        int checked = 0;
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            if (L.interior(i, L.ref.laplacianRadius))
            {
                EXPECT_NEAR(lap[i], 2.0*D, 0.02*2.0*D) << D << "D particle " << i;
                EXPECT_NEAR(lap[i], 2.0*D, 1e-6) << D << "D particle " << i;
                ++checked;
            }
        }
        EXPECT_GT(checked, 20);
    }
}

TEST(Operators, GradientOfALinearFieldInTheInterior)
{
    // p - p_min form: on a symmetric neighbourhood sum e_ij W/r_ij = 0, so
    // the p_min shift drops out and the lattice's isotropy makes the
    // gradient of a linear field exact (5 % required). Its bias, the term
    // (p_i - p_min) D/n0 sum e_ij W/r_ij, appears only where the
    // neighbourhood is lopsided: see GradientOfAConstantIsZeroEverywhere
    // and GradientIsOneSidedAtTheSurface.
    const double gx = 1200.0, gy = -300.0, gz = -9810.0;
    for (int D : {2, 3})
    {
        const Lattice L(D, D == 2 ? 16 : 10, 0.004);
        std::vector<double> p(L.p.size());
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            p[i] = 5e3 + gx*L.p.x[i] + (D == 3 ? gy*L.p.y[i] : 0.0) + gz*L.p.z[i];
        }
        VectorField g;
        pressureGradient(L.p, L.nb.list, GradientModel::from(L.ref), p, allTypes, allTypes, g);
        const double norm = std::sqrt(gx*gx + (D == 3 ? gy*gy : 0.0) + gz*gz);
        int checked = 0;
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            if (!L.interior(i, L.ref.numberDensityRadius))
            {
                continue;
            }
            EXPECT_NEAR(g.x[i], gx, 0.05*norm);
            EXPECT_NEAR(g.z[i], gz, 0.05*norm);
            EXPECT_NEAR(g.z[i], gz, 1e-8*norm);
            if (D == 3)
            {
                EXPECT_NEAR(g.y[i], gy, 1e-8*norm);
            }
            ++checked;
        }
        EXPECT_GT(checked, 20);
    }
}

TEST(Operators, GradientOfAConstantIsZeroEverywhere)
{
    // including the block's faces and corners, where the (p_j + p_i) form
    // would give 2 p D/n0 sum e_ij W/|r_ij|, of order p/l0
    const Lattice L(2, 10, 0.004);
    const std::vector<double> p(L.p.size(), 12345.0);
    VectorField g;
    pressureGradient(L.p, L.nb.list, GradientModel::from(L.ref), p, allTypes, allTypes, g);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        EXPECT_EQ(g.x[i], 0.0);
        EXPECT_EQ(g.z[i], 0.0);
    }
}

TEST(Operators, GradientIsOneSidedAtTheSurface)
{
    // p = rho g (H - z) on a block: the top layer has no neighbours above,
    // and eq. (5) truncated to the lower half-space returns exactly half of
    // the z gradient, whichever form is used; p_i is the local minimum
    // there, so the p_min term adds nothing.
    const Lattice L(2, 12, 0.004);
    const double rhoG = 9810.0, H = 12*0.004;
    std::vector<double> p(L.p.size());
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        p[i] = rhoG*(H - L.p.z[i]);
    }
    VectorField g;
    pressureGradient(L.p, L.nb.list, GradientModel::from(L.ref), p, allTypes, allTypes, g);
    const std::size_t top = test::blockIndex(2, 12, 12, 6, 0, 11);
    EXPECT_NEAR(g.z[top], -0.5*rhoG, 1e-9*rhoG);
    EXPECT_NEAR(g.x[top], 0.0, 1e-9*rhoG);
}

TEST(Operators, DivergenceOfALinearVelocityField)
{
    for (int D : {2, 3})
    {
        Lattice L(D, D == 2 ? 14 : 9, 0.004);
        const double a = 2.0, b = -0.5, c = 0.75;
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            L.p.u[i] = a*L.p.x[i] + 3.0*L.p.z[i];  // the shear part is divergence free
            L.p.v[i] = D == 3 ? b*L.p.y[i] : 0.0;
            L.p.w[i] = c*L.p.z[i];
        }
        std::vector<double> div;
        velocityDivergence(L.p, L.nb.list, GradientModel::from(L.ref), allTypes, allTypes, div);
        const double expected = a + c + (D == 3 ? b : 0.0);
        for (std::size_t i = 0; i < L.p.size(); ++i)
        {
            if (L.interior(i, L.ref.numberDensityRadius))
            {
                EXPECT_NEAR(div[i], expected, 1e-9);
            }
        }
    }
}

TEST(Operators, VelocityLaplacianOfAQuadraticProfile)
{
    // u = z^2 (a Poiseuille-like profile): lap u = 2
    Lattice L(2, 20, 0.004);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        L.p.u[i] = L.p.z[i]*L.p.z[i];
    }
    VectorField lap;
    velocityLaplacian(L.p, L.nb.list, LaplacianModel::from(L.ref), allTypes, allTypes, lap);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        if (L.interior(i, L.ref.laplacianRadius))
        {
            EXPECT_NEAR(lap.x[i], 2.0, 1e-6);
            EXPECT_NEAR(lap.z[i], 0.0, 1e-9);
        }
    }
}

TEST(Operators, SurfaceVectorVanishesInsideAndPointsOutAtFaces)
{
    const Lattice L(3, 9, 0.004);
    const GradientModel model = GradientModel::from(L.ref);
    const auto inner = surfaceVector(L.p, L.nb.list, model, test::blockIndex(3, 9, 9, 4, 4, 4));
    for (double c : inner)
    {
        EXPECT_NEAR(c, 0.0, 1e-12*L.ref.flatSurfaceVector);
    }
    const auto side = surfaceVector(L.p, L.nb.list, model, test::blockIndex(3, 9, 9, 0, 4, 4));
    EXPECT_NEAR(side[0], -L.ref.flatSurfaceVector, 1e-12*L.ref.flatSurfaceVector);
}

TEST(Operators, TargetsAndSourcesSelectParticleTypes)
{
    Lattice L(2, 8, 0.004);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        if (L.p.z[i] < 0.004)
        {
            L.p.type[i] = ParticleType::dummy;
        }
    }
    std::vector<double> phi(L.p.size(), 0.0), out(L.p.size(), -7.0);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        phi[i] = L.p.type[i] == ParticleType::dummy ? 1.0 : 0.0;
    }
    laplacian(L.p, L.nb.list, LaplacianModel::from(L.ref), phi, fluidOnly, fluidOnly, out);
    for (std::size_t i = 0; i < L.p.size(); ++i)
    {
        // dummies untouched; fluid does not see the dummies' phi
        EXPECT_EQ(out[i], L.p.type[i] == ParticleType::dummy ? -7.0 : 0.0);
    }
}

} // namespace
} // namespace mps
