// The pressure solve's conjugate gradient, its IC(0) preconditioner and
// the deflation.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "conjugateGradient.hpp"
#include "deflation.hpp"

#include <gtest/gtest.h>

#include <Eigen/SparseCholesky>

#include <cmath>
#include <iostream>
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

// The triangular solves read the factor in single precision
// (conjugateGradient.cpp): an exact factor is exact to about 1e-7 relative
// times the condition number (here up to 1e3), so "exact" below is 1e-6.
constexpr double singlePrecisionExact = 1e-6;

TEST(IncompleteCholesky0, IsTheExactCholeskyOfATridiagonalMatrix)
{
    // a tridiagonal matrix has no fill-in: IC(0) = Cholesky, M^-1 = A^-1
    const PressureMatrix A = laplacian2D(50, 1);
    IncompleteCholesky0 ic;
    ASSERT_TRUE(ic.compute(A, 0, 1));
    Eigen::VectorXd r = Eigen::VectorXd::LinSpaced(50, -1.0, 2.0);
    Eigen::VectorXd z;
    ic.apply(r, z);
    EXPECT_LT((A*z - r).norm(), singlePrecisionExact*r.norm());
}

TEST(IncompleteCholesky0, InTwoBlocksDropsOnlyTheCouplingBetweenThem)
{
    // two blocks of 25 rows: M = A without the (24, 25) couplings, so
    // A z - r is zero except in the two rows next to the cut
    const PressureMatrix A = laplacian2D(50, 1);
    IncompleteCholesky0 ic;
    ASSERT_TRUE(ic.compute(A, 0, 2));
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
            EXPECT_LT(std::abs(defect[i]), singlePrecisionExact*r.norm()) << i;
        }
    }
    EXPECT_NEAR(defect[24], -z[25], singlePrecisionExact*r.norm());  // the dropped -1 times z_25
}

TEST(IncompleteCholesky0, RefusesAMatrixThatIsNotPositiveDefinite)
{
    const PressureMatrix A = laplacian2D(4, 4, -5.0);  // diagonal -1
    IncompleteCholesky0 ic;
    EXPECT_FALSE(ic.compute(A));
}

TEST(IncompleteCholesky0, ModifiedKeepsTheRowSumsOfA)
{
    // with the whole dropped fill-in on the diagonal, L L^T e = A e
    // (Gustafsson's condition), so M^-1 A e = e; IC(0) does not have it
    const PressureMatrix A = laplacian2D(30, 20);
    const Eigen::VectorXd e = Eigen::VectorXd::Ones(A.rows());
    const Eigen::VectorXd Ae = A*e;
    IncompleteCholesky0 mic, ic;
    ASSERT_TRUE(mic.compute(A, 1.0, 1));
    ASSERT_TRUE(ic.compute(A, 0.0, 1));
    Eigen::VectorXd z;
    mic.apply(Ae, z);
    EXPECT_LT((z - e).lpNorm<Eigen::Infinity>(), singlePrecisionExact);
    ic.apply(Ae, z);
    EXPECT_GT((z - e).lpNorm<Eigen::Infinity>(), 0.1);
}

TEST(IncompleteCholesky0, ModifiedSurvivesANearlySingularMatrix)
{
    // Neumann on every side but a tiny shift: row sums ~ 0, where MIC(0)
    // pivots shrink towards zero; the relaxed one with its floor of a_ii/4
    // factorises and preconditions
    PressureMatrix A = laplacian2D(30, 30);
    for (Eigen::Index i = 0; i < A.rows(); ++i)
    {
        double offDiagonal = 0;
        for (PressureMatrix::InnerIterator it(A, i); it; ++it)
        {
            offDiagonal += it.col() != i ? it.value() : 0.0;
        }
        A.coeffRef(i, i) = -offDiagonal + 1e-6;
    }
    IncompleteCholesky0 mic;
    ASSERT_TRUE(mic.compute(A, IncompleteCholesky0::modifiedRelaxation, 1));
    Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(A.rows(), -1.0, 1.0);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const ConjugateGradientReport r = conjugateGradient(
        A, b, x, PressurePreconditioner::modifiedIncompleteCholesky, 1e-8, 2000, mic);
    EXPECT_TRUE(r.converged) << r.iterations;
    EXPECT_LT((A*x - b).norm(), 1.0001e-8*b.norm());
}

// A smooth right-hand side of the given frequency per row.
Eigen::VectorXd smoothSource(Eigen::Index size, double frequency)
{
    Eigen::VectorXd b(size);
    for (Eigen::Index i = 0; i < size; ++i)
    {
        b[i] = std::sin(frequency*static_cast<double>(i)) + 0.5;
    }
    return b;
}

struct Solved
{
    ConjugateGradientReport report;
    Eigen::VectorXd x;
};

// A x = b from x = 0.
Solved solveFromZero(const PressureMatrix& A, const Eigen::VectorXd& b,
                     PressurePreconditioner preconditioner, double tolerance)
{
    IncompleteCholesky0 workspace;
    Solved s{{}, Eigen::VectorXd::Zero(b.size())};
    s.report = conjugateGradient(A, b, s.x, preconditioner, tolerance, 2000, workspace);
    return s;
}

TEST(ConjugateGradient, ModifiedIcNeedsFewerIterationsOnALargePoissonProblem)
{
    // the iteration counts go as h^-1 (IC) and h^-1/2 (MIC): on 160 x 160
    // MIC needs well under two thirds of IC's (measured: see the output)
    const PressureMatrix A = laplacian2D(160, 160);
    const Eigen::VectorXd b = smoothSource(A.rows(), 0.01);
    const Solved ic = solveFromZero(A, b, PressurePreconditioner::incompleteCholesky, 1e-8);
    const Solved mic = solveFromZero(A, b, PressurePreconditioner::modifiedIncompleteCholesky, 1e-8);
    ASSERT_TRUE(ic.report.converged);
    ASSERT_TRUE(mic.report.converged);
    std::cout << "160 x 160 Poisson: IC(0) " << ic.report.iterations << ", MIC(0) "
              << mic.report.iterations << " iterations\n";
    EXPECT_LT(mic.report.iterations, ic.report.iterations*2/3);
    EXPECT_LT((mic.x - ic.x).norm(), 1e-5*ic.x.norm());
}

TEST(ConjugateGradient, MatchesADirectSolveAndIcNeedsFewerIterations)
{
    const PressureMatrix A = laplacian2D(40, 30);
    const Eigen::VectorXd b = smoothSource(A.rows(), 0.1);
    const Eigen::SparseMatrix<double> columnMajor = A;
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(columnMajor);
    const Eigen::VectorXd exact = direct.solve(b);

    const Solved ic = solveFromZero(A, b, PressurePreconditioner::incompleteCholesky, 1e-10);
    const Solved diag = solveFromZero(A, b, PressurePreconditioner::diagonal, 1e-10);
    ASSERT_TRUE(ic.report.converged);
    ASSERT_TRUE(diag.report.converged);
    EXPECT_LT((A*ic.x - b).norm(), 1e-10*b.norm()*1.0001);
    // error <= cond(A) x residual; cond of this Laplacian is about 500
    EXPECT_LT((ic.x - exact).norm(), 1e-6*exact.norm());
    EXPECT_LT((diag.x - exact).norm(), 1e-6*exact.norm());
    EXPECT_LT(ic.report.iterations, diag.report.iterations*2/3);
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

// Aggregates of side x side grid points on an nx x ny grid (row-major, as
// laplacian2D numbers it); count is set to their number.
std::vector<int> squareAggregates(int nx, int ny, int side, int& count)
{
    const int ax = (nx + side - 1)/side;
    std::vector<int> a(static_cast<std::size_t>(nx*ny));
    for (int j = 0; j < ny; ++j)
    {
        for (int i = 0; i < nx; ++i)
        {
            a[static_cast<std::size_t>(j*nx + i)] = (j/side)*ax + i/side;
        }
    }
    count = ax*((ny + side - 1)/side);
    return a;
}

TEST(Deflation, StartLeavesNoResidualOnTheCoarseSpace)
{
    // x + Z E^-1 Z^T (b - A x): Z^T (b - A x) = 0 after it, to rounding
    const int nx = 40, ny = 30;
    const PressureMatrix A = laplacian2D(nx, ny);
    int count = 0;
    const std::vector<int> aggregate = squareAggregates(nx, ny, 5, count);
    Deflation deflation;
    ASSERT_TRUE(deflation.compute(A, aggregate, count));
    EXPECT_EQ(deflation.aggregates(), 48);
    const Eigen::VectorXd b = smoothSource(A.rows(), 0.1);
    Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(A.rows(), -3.0, 1.0);
    deflation.correctStart(A, b, x);
    const Eigen::VectorXd r = b - A*x;
    std::vector<double> sum(static_cast<std::size_t>(count), 0.0);
    for (Eigen::Index i = 0; i < r.size(); ++i)
    {
        sum[static_cast<std::size_t>(aggregate[static_cast<std::size_t>(i)])] += r[i];
    }
    for (const double s : sum)
    {
        EXPECT_LT(std::abs(s), 1e-12*b.norm());
    }
}

TEST(Deflation, WithEveryUnknownItsOwnAggregateTheStartIsTheSolution)
{
    // Z = I: E = A and the coarse solve is the exact one
    const PressureMatrix A = laplacian2D(12, 9);
    std::vector<int> aggregate(static_cast<std::size_t>(A.rows()));
    for (std::size_t i = 0; i < aggregate.size(); ++i)
    {
        aggregate[i] = static_cast<int>(i);
    }
    Deflation deflation;
    ASSERT_TRUE(deflation.compute(A, aggregate, static_cast<int>(A.rows())));
    const Eigen::VectorXd b = smoothSource(A.rows(), 0.3);
    IncompleteCholesky0 workspace;
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const ConjugateGradientReport r = conjugateGradient(
        A, b, x, PressurePreconditioner::modifiedIncompleteCholesky, 1e-10, 100, workspace,
        &deflation);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_LT((A*x - b).norm(), 1e-12*b.norm());
}

TEST(Deflation, CutsTheIterationsOfModifiedIcOnALargePoissonProblem)
{
    // 160 x 160 with aggregates of 8 x 8 (400): the coarse solve takes out
    // the smooth error MIC leaves, and the more of it the more threads cut
    // the factor (measured: 65 -> 37 iterations on one thread, 91 -> 44 on
    // two); the solution is the same to the tolerance
    const int n = 160;
    const PressureMatrix A = laplacian2D(n, n);
    const Eigen::VectorXd b = smoothSource(A.rows(), 0.01);
    int count = 0;
    const std::vector<int> aggregate = squareAggregates(n, n, 8, count);
    Deflation deflation;
    ASSERT_TRUE(deflation.compute(A, aggregate, count));
    const Solved mic = solveFromZero(A, b, PressurePreconditioner::modifiedIncompleteCholesky, 1e-8);
    IncompleteCholesky0 workspace;
    Solved deflated{{}, Eigen::VectorXd::Zero(b.size())};
    deflated.report = conjugateGradient(A, b, deflated.x,
                                        PressurePreconditioner::modifiedIncompleteCholesky, 1e-8,
                                        2000, workspace, &deflation);
    ASSERT_TRUE(mic.report.converged);
    ASSERT_TRUE(deflated.report.converged);
    std::cout << "160 x 160 Poisson: MIC(0) " << mic.report.iterations << ", deflated MIC(0) "
              << deflated.report.iterations << " iterations\n";
    EXPECT_LT(deflated.report.iterations, 0.6*mic.report.iterations);
    EXPECT_LT((A*deflated.x - b).norm(), 1e-8*b.norm()*1.0001);  // the true residual
    EXPECT_LT((deflated.x - mic.x).norm(), 1e-5*mic.x.norm());
}

} // namespace
} // namespace mps
