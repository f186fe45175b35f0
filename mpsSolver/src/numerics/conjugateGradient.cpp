// sloshingMPS: the preconditioned conjugate gradient of the pressure solve.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "conjugateGradient.hpp"

#include "deflation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace mps
{

bool IncompleteCholesky0::factorise(const PressureMatrix& A, int first, int last,
                                    double modification, Block& b)
{
    const int n = last - first;
    b.first = first;
    b.start.assign(static_cast<std::size_t>(n) + 1, 0);
    b.column.clear();
    b.value.clear();
    b.diagonal.assign(static_cast<std::size_t>(n), 0.0);
    b.original.assign(modification > 0 ? static_cast<std::size_t>(n) : 0, 0.0);

    // U starts as the block's upper triangle of A; couplings to later
    // blocks are dropped (block Jacobi)
    for (int i = 0; i < n; ++i)
    {
        for (PressureMatrix::InnerIterator it(A, first + i); it; ++it)
        {
            const int j = static_cast<int>(it.col()) - first;
            if (j == i)
            {
                b.diagonal[static_cast<std::size_t>(i)] = it.value();
                if (modification > 0)
                {
                    b.original[static_cast<std::size_t>(i)] = it.value();
                }
            }
            else if (j > i && j < n)
            {
                b.column.push_back(j);
                b.value.push_back(it.value());
            }
        }
        b.start[static_cast<std::size_t>(i) + 1] = static_cast<int>(b.column.size());
    }

    // right-looking: row k of U is final once its pivot is taken; it then
    // updates the rows below it, u_ij -= u_ki u_kj where (i, j) is in the
    // pattern, and (MIC) the diagonals of i and j where it is not.
    //
    // Row k is scattered once into slot[] (column -> 1 + its place in row
    // k, 0 for any other column), so that each row i it updates is walked
    // once, without a search and without a branch: a column of row i that
    // row k lacks reads the zero kept in rowK[0]. The fill MIC drops is
    // what is left of row k's sums once the kept part is taken off:
    //   at i (row k's e-th entry): u_ki (sum over row k after e - kept),
    //   at j (row k's f-th entry): u_kj (sum over row k before f - kept).
    const auto at = [](int e) { return static_cast<std::size_t>(e); };
    const bool modified = modification > 0;
    std::vector<int>& slot = b.slot;
    slot.assign(static_cast<std::size_t>(n), 0);
    std::vector<double>& rowK = b.rowK;
    std::vector<double>& keptAtJ = b.keptAtJ;
    for (int k = 0; k < n; ++k)
    {
        const std::size_t kk = static_cast<std::size_t>(k);
        double d = b.diagonal[kk];
        if (modified && d < 0.25*b.original[kk])
        {
            d = b.original[kk];
        }
        if (!(d > 0))
        {
            return false;
        }
        const double ukk = std::sqrt(d);
        b.diagonal[kk] = ukk;
        const int rowBegin = b.start[kk], rowEnd = b.start[kk + 1];
        const int length = rowEnd - rowBegin;
        rowK.assign(static_cast<std::size_t>(length) + 1, 0.0);
        keptAtJ.assign(static_cast<std::size_t>(length) + 1, 0.0);
        double rowSum = 0;
        for (int e = rowBegin; e < rowEnd; ++e)
        {
            b.value[at(e)] /= ukk;
            rowK[at(e - rowBegin) + 1] = b.value[at(e)];
            slot[at(b.column[at(e)])] = e - rowBegin + 1;
            rowSum += b.value[at(e)];
        }
        double before = 0;  // sum of row k ahead of entry e1
        for (int e1 = rowBegin; e1 < rowEnd; ++e1)
        {
            const int i = b.column[at(e1)];
            const double uki = b.value[at(e1)];
            double kept = 0;
            for (int p = b.start[at(i)]; p < b.start[at(i) + 1]; ++p)
            {
                const int s = slot[at(b.column[at(p)])];
                const double ukj = rowK[at(s)];
                b.value[at(p)] -= uki*ukj;
                kept += ukj;
                keptAtJ[at(s)] += uki;
            }
            before += uki;
            double& di = b.diagonal[at(i)];
            di -= uki*uki;
            if (modified)
            {
                di -= modification*uki*(rowSum - before - kept);
            }
        }
        if (modified)
        {
            double ahead = 0;
            for (int e2 = rowBegin; e2 < rowEnd; ++e2)
            {
                const double ukj = b.value[at(e2)];
                b.diagonal[at(b.column[at(e2)])] -=
                    modification*ukj*(ahead - keptAtJ[at(e2 - rowBegin) + 1]);
                ahead += ukj;
            }
        }
        for (int e = rowBegin; e < rowEnd; ++e)
        {
            slot[at(b.column[at(e)])] = 0;
        }
    }
    // The triangular solves read the factor once per iteration and are
    // bound by memory: they read it in single precision (a third less to
    // read with the column indices) and multiply by the inverse pivots.
    // The preconditioner is then the exact inverse of a slightly different
    // L L^T, still symmetric positive definite: the iterations converge as
    // before, to the same tolerance.
    b.factor.assign(b.value.begin(), b.value.end());
    b.inversePivot.resize(b.diagonal.size());
    for (std::size_t i = 0; i < b.diagonal.size(); ++i)
    {
        b.inversePivot[i] = 1.0/b.diagonal[i];
    }
    return true;
}

bool IncompleteCholesky0::compute(const PressureMatrix& A, double modification, int blocks)
{
    const int n = static_cast<int>(A.rows());
    if (blocks <= 0)
    {
        blocks = omp_get_max_threads();
    }
    blocks = std::max(1, std::min(blocks, n));
    blocks_.resize(static_cast<std::size_t>(blocks));  // keeps the storage of the last solve
    int ok = 1;
    #pragma omp parallel for schedule(static, 1) reduction(min:ok)
    for (int k = 0; k < blocks; ++k)
    {
        const int first = static_cast<int>(static_cast<long>(n)*k/blocks);
        const int last = static_cast<int>(static_cast<long>(n)*(k + 1)/blocks);
        ok = std::min(ok, factorise(A, first, last, modification,
                                    blocks_[static_cast<std::size_t>(k)]) ? 1 : 0);
    }
    return ok == 1;
}

void IncompleteCholesky0::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    z = r;
    const int nBlocks = static_cast<int>(blocks_.size());
    #pragma omp parallel for schedule(static, 1)
    for (int k = 0; k < nBlocks; ++k)
    {
        const Block& b = blocks_[static_cast<std::size_t>(k)];
        const int n = static_cast<int>(b.diagonal.size());
        double* y = z.data() + b.first;
        const auto at = [](int e) { return static_cast<std::size_t>(e); };
        // U^T y = r, column by column of U^T (row by row of U)
        for (int i = 0; i < n; ++i)
        {
            y[i] *= b.inversePivot[static_cast<std::size_t>(i)];
            const double yi = y[i];
            for (int e = b.start[at(i)]; e < b.start[at(i) + 1]; ++e)
            {
                y[b.column[at(e)]] -= static_cast<double>(b.factor[at(e)])*yi;
            }
        }
        // U z = y, row by row backwards
        for (int i = n - 1; i >= 0; --i)
        {
            double s = y[i];
            for (int e = b.start[at(i)]; e < b.start[at(i) + 1]; ++e)
            {
                s -= static_cast<double>(b.factor[at(e)])*y[b.column[at(e)]];
            }
            y[i] = s*b.inversePivot[static_cast<std::size_t>(i)];
        }
    }
}

ConjugateGradientReport conjugateGradient(const PressureMatrix& A, const Eigen::VectorXd& b,
                                          Eigen::VectorXd& x, PressurePreconditioner preconditioner,
                                          double tolerance, int maxIterations,
                                          IncompleteCholesky0& ic, const Deflation* deflation)
{
    ConjugateGradientReport report;
    const double bNorm = b.norm();
    if (!(bNorm > 0))
    {
        x.setZero(b.size());
        report.converged = true;
        return report;
    }
    const double modification =
        preconditioner == PressurePreconditioner::modifiedIncompleteCholesky
      ? IncompleteCholesky0::modifiedRelaxation : 0.0;
    const bool useIc = preconditioner != PressurePreconditioner::diagonal && ic.compute(A, modification);
    const Eigen::VectorXd inverseDiagonal = useIc ? Eigen::VectorXd() : Eigen::VectorXd(A.diagonal().cwiseInverse());
    const bool deflated = deflation && deflation->active() && deflation->rows() == A.rows();
    auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z)
    {
        if (useIc)
        {
            ic.apply(r, z);
        }
        else
        {
            z = inverseDiagonal.cwiseProduct(r);
        }
        if (deflated)
        {
            deflation->apply(r, z);
        }
    };

    if (deflated)
    {
        deflation->correctStart(A, b, x);
    }
    Eigen::VectorXd r = b - A*x;
    const double target = tolerance*bNorm;
    double rNorm = r.norm();
    report.initialResidual = rNorm/bNorm;
    if (rNorm <= target)
    {
        report.residual = rNorm/bNorm;
        report.converged = true;
        return report;
    }
    Eigen::VectorXd z, q;
    precondition(r, z);
    Eigen::VectorXd d = z;
    double rz = r.dot(z);
    for (int it = 1; it <= maxIterations; ++it)
    {
        q.noalias() = A*d;
        const double alpha = rz/d.dot(q);
        x += alpha*d;
        r -= alpha*q;
        rNorm = r.norm();
        report.iterations = it;
        if (rNorm <= target)
        {
            break;
        }
        precondition(r, z);
        const double rzNew = r.dot(z);
        d = z + (rzNew/rz)*d;
        rz = rzNew;
    }
    report.residual = rNorm/bNorm;
    report.converged = rNorm <= target;
    return report;
}

} // namespace mps
