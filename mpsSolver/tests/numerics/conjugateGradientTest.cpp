// The pressure solve's conjugate gradient and its IC(0) preconditioner.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "conjugateGradient.hpp"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <vector>

namespace mps
{
namespace
{

// The 5-point Laplacian (sign reversed, SPD) on an nx x ny grid with
// Dirichlet boundaries, plus shift on the diagonal.
PressureMatrix laplacian2D(int nx, int ny, double shift = 0)
{
    std::vector<Eigen::Triplet<double>> t;
    auto id = [nx](int i, int j) { return j*nx + i; };
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            t.emplace_back(id(i, j), id(i, j), 4.0 + shift);
            if (i > 0) t.emplace_back(id(i, j), id(i - 1, j), -1.0);
            if (i + 1 < nx) t.emplace_back(id(i, j), id(i + 1, j), -1.0);
            if (j > 0) t.emplace_back(id(i, j), id(i, j - 1), -1.0);
            if (j + 1 < ny) t.emplace_back(id(i, j), id(i, j + 1), -1.0);
        }
    }
    PressureMatrix A(nx*ny, nx*ny);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

TEST(IncompleteCholesky0, IsTheExactCholeskyOfATridiagonalMatrix)
{
    // a tridiagonal matrix has no fill-in: IC(0) = Cholesky, M^-1 = A^-1
    const PressureMatrix A = laplacian2D(50, 1);
    IncompleteCholesky0 ic;
    ASSERT_TRUE(ic.compute(A, 1));
    Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(50, -1.0, 2.0);
    Eigen::VectorXd z;
    ic.apply(r, z);
    EXPECT_LT((A*z - r).norm(), 1e-12*r.norm());
}

TEST(IncompleteCholesky0, InTwoBlocksDropsOnlyTheCouplingBetweenThem)
{
    // two blocks of 25 rows: M = A without the (24, 25) couplings, so
    // A z - r is zero except in the two rows next to the cut
    const PressureMatrix A = laplacian2D(50, 1);
    IncompleteCholesky0 ic;
    ASSERT_TRUE(ic.compute(A, 2));
    const Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(50, -1.0, 2.0);
    Eigen::VectorXd z;
    ic.apply(r, z);
    const Eigen::VectorXd defect = A*z - r;
    for (Eigen::Index i = 0; i < 50; ++i)
    {
        if (i == 24 || i == 25)
        {
            EXPECT_GT(std::abs(defect[i]), 1e-3) << i;
        }
        else
        {
            EXPECT_LT(std::abs(defect[i]), 1e-12) << i;
        }
    }
    EXPECT_NEAR(defect[24], -z[25], 1e-12);  // the dropped -1 times z_25
}

TEST(IncompleteCholesky0, RefusesAMatrixThatIsNotPositiveDefinite)
{
    const PressureMatrix A = laplacian2D(4, 4, -5.0);  // diagonal -1
    IncompleteCholesky0 ic;
    EXPECT_FALSE(ic.compute(A));
}

TEST(ConjugateGradient, MatchesADirectSolveAndIcNeedsFewerIterations)
{
    const PressureMatrix A = laplacian2D(40, 30);
    Eigen::VectorXd b(A.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i)
    {
        b[i] = std::sin(0.1*static_cast<double>(i)) + 0.5;
    }
    const Eigen::SparseMatrix<double> columnMajor = A;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(columnMajor);
    const Eigen::VectorXd exact = direct.solve(b);

    IncompleteCholesky0 workspace;
    Eigen::VectorXd xIc = Eigen::VectorXd::Zero(b.size());
    Eigen::VectorXd xDiag = Eigen::VectorXd::Zero(b.size());
    const ConjugateGradientReport ic = conjugateGradient(
        A, b, xIc, PressurePreconditioner::incompleteCholesky, 1e-10, 1000, workspace);
    const ConjugateGradientReport diag = conjugateGradient(
        A, b, xDiag, PressurePreconditioner::diagonal, 1e-10, 1000, workspace);
    ASSERT_TRUE(ic.converged);
    ASSERT_TRUE(diag.converged);
    EXPECT_LT((A*xIc - b).norm(), 1e-10*b.norm()*1.0001);
    // error <= cond(A) x residual; cond of this Laplacian is about 500
    EXPECT_LT((xIc - exact).norm(), 1e-6*exact.norm());
    EXPECT_LT((xDiag - exact).norm(), 1e-6*exact.norm());
    EXPECT_LT(ic.iterations, diag.iterations*2/3);
}

TEST(ConjugateGradient, StartsFromTheGuessAndStopsAtOnceOnTheSolution)
{
    const PressureMatrix A = laplacian2D(10, 10);
    const Eigen::VectorXd exact = Eigen::VectorXd::Constant(100, 2.0);
    const Eigen::VectorXd b = A*exact;
    IncompleteCholesky0 workspace;
    Eigen::VectorXd x = exact;
    const ConjugateGradientReport r = conjugateGradient(
        A, b, x, PressurePreconditioner::incompleteCholesky, 1e-8, 100, workspace);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(r.converged);
    Eigen::VectorXd zero = Eigen::VectorXd::Zero(100);
    const ConjugateGradientReport none = conjugateGradient(
        A, b, zero, PressurePreconditioner::incompleteCholesky, 1e-8, 3, workspace);
    EXPECT_FALSE(none.converged);
    EXPECT_EQ(none.iterations, 3);
}

} // namespace
} // namespace mps
