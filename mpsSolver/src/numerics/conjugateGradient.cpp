// sloshingMPS: the preconditioned conjugate gradient of the pressure solve.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "conjugateGradient.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace mps
{

bool IncompleteCholesky0::factorise(const PressureMatrix& A, int first, int last, Block& b)
{
    const int n = last - first;
    b.first = first;
    b.start.assign(static_cast<std::size_t>(n) + 1, 0);
    b.column.clear();
    b.value.clear();
    b.diagonal.assign(static_cast<std::size_t>(n), 0.0);

    // row i of L scattered into a dense row while it is built: the sum over
    // the columns row i shares with row k is then one pass over row k
    std::vector<double>& row = b.row;
    row.assign(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
    {
        double aii = 0;
        const std::size_t rowStart = b.column.size();
        for (PressureMatrix::InnerIterator it(A, first + i); it; ++it)
        {
            const int k = static_cast<int>(it.col()) - first;
            if (k < 0)
            {
                continue;  // a coupling to an earlier block: dropped
            }
            if (k >= i)
            {
                aii = k == i ? it.value() : aii;
                break;
            }
            double s = it.value();
            const std::size_t kk = static_cast<std::size_t>(k);
            for (int e = b.start[kk]; e < b.start[kk + 1]; ++e)
            {
                const std::size_t ee = static_cast<std::size_t>(e);
                s -= b.value[ee]*row[static_cast<std::size_t>(b.column[ee])];
            }
            const double lik = s/b.diagonal[kk];
            row[kk] = lik;
            b.column.push_back(k);
            b.value.push_back(lik);
        }
        double d = aii;
        for (std::size_t e = rowStart; e < b.column.size(); ++e)
        {
            d -= b.value[e]*b.value[e];
            row[static_cast<std::size_t>(b.column[e])] = 0.0;
        }
        if (!(d > 0))
        {
            return false;
        }
        b.diagonal[static_cast<std::size_t>(i)] = std::sqrt(d);
        b.start[static_cast<std::size_t>(i) + 1] = static_cast<int>(b.column.size());
    }
    return true;
}

bool IncompleteCholesky0::compute(const PressureMatrix& A, int blocks)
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
        ok = std::min(ok, factorise(A, first, last, blocks_[static_cast<std::size_t>(k)]) ? 1 : 0);
    }
    return ok == 1;
}

void IncompleteCholesky0::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    z.resize(r.size());
    const int nBlocks = static_cast<int>(blocks_.size());
    #pragma omp parallel for schedule(static, 1)
    for (int k = 0; k < nBlocks; ++k)
    {
        const Block& b = blocks_[static_cast<std::size_t>(k)];
        const int n = static_cast<int>(b.diagonal.size());
        double* y = z.data() + b.first;
        const double* rb = r.data() + b.first;
        // L y = r
        for (int i = 0; i < n; ++i)
        {
            double s = rb[i];
            for (int e = b.start[static_cast<std::size_t>(i)]; e < b.start[static_cast<std::size_t>(i) + 1]; ++e)
            {
                s -= b.value[static_cast<std::size_t>(e)]*y[b.column[static_cast<std::size_t>(e)]];
            }
            y[i] = s/b.diagonal[static_cast<std::size_t>(i)];
        }
        // L^T z = y, column by column of L^T (row by row of L, backwards)
        for (int i = n - 1; i >= 0; --i)
        {
            y[i] /= b.diagonal[static_cast<std::size_t>(i)];
            const double yi = y[i];
            for (int e = b.start[static_cast<std::size_t>(i)]; e < b.start[static_cast<std::size_t>(i) + 1]; ++e)
            {
                y[b.column[static_cast<std::size_t>(e)]] -= b.value[static_cast<std::size_t>(e)]*yi;
            }
        }
    }
}

ConjugateGradientReport conjugateGradient(const PressureMatrix& A, const Eigen::VectorXd& b,
                                          Eigen::VectorXd& x, PressurePreconditioner preconditioner,
                                          double tolerance, int maxIterations,
                                          IncompleteCholesky0& ic)
{
    ConjugateGradientReport report;
    const double bNorm = b.norm();
    if (!(bNorm > 0))
    {
        x.setZero(b.size());
        report.converged = true;
        return report;
    }
    const bool useIc = preconditioner == PressurePreconditioner::incompleteCholesky && ic.compute(A);
    const Eigen::VectorXd inverseDiagonal = useIc ? Eigen::VectorXd() : Eigen::VectorXd(A.diagonal().cwiseInverse());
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
    };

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
