// sloshingMPS: the preconditioned conjugate gradient of the pressure solve.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "conjugateGradient.hpp"

#include <cmath>

namespace mps
{

bool IncompleteCholesky0::compute(const PressureMatrix& A)
{
    const int n = static_cast<int>(A.rows());
    start_.assign(static_cast<std::size_t>(n) + 1, 0);
    column_.clear();
    value_.clear();
    diagonal_.assign(static_cast<std::size_t>(n), 0.0);
    column_.reserve(static_cast<std::size_t>(A.nonZeros()/2 + n));
    value_.reserve(static_cast<std::size_t>(A.nonZeros()/2 + n));

    // row i of L scattered into a dense row while it is built: the sum over
    // the columns row i shares with row k is then one pass over row k
    std::vector<double> row(static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n; ++i)
    {
        double aii = 0;
        const int first = static_cast<int>(column_.size());
        for (PressureMatrix::InnerIterator it(A, i); it; ++it)
        {
            const int k = static_cast<int>(it.col());
            if (k > i)
            {
                break;
            }
            if (k == i)
            {
                aii = it.value();
                break;
            }
            double s = it.value();
            for (int e = start_[static_cast<std::size_t>(k)]; e < start_[static_cast<std::size_t>(k) + 1]; ++e)
            {
                s -= value_[static_cast<std::size_t>(e)]*row[static_cast<std::size_t>(column_[static_cast<std::size_t>(e)])];
            }
            const double lik = s/diagonal_[static_cast<std::size_t>(k)];
            row[static_cast<std::size_t>(k)] = lik;
            column_.push_back(k);
            value_.push_back(lik);
        }
        double d = aii;
        for (std::size_t e = static_cast<std::size_t>(first); e < column_.size(); ++e)
        {
            d -= value_[e]*value_[e];
            row[static_cast<std::size_t>(column_[e])] = 0.0;
        }
        if (!(d > 0))
        {
            return false;
        }
        diagonal_[static_cast<std::size_t>(i)] = std::sqrt(d);
        start_[static_cast<std::size_t>(i) + 1] = static_cast<int>(column_.size());
    }
    return true;
}

void IncompleteCholesky0::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    const int n = static_cast<int>(diagonal_.size());
    z.resize(n);
    // L y = r
    for (int i = 0; i < n; ++i)
    {
        double s = r[i];
        for (int e = start_[static_cast<std::size_t>(i)]; e < start_[static_cast<std::size_t>(i) + 1]; ++e)
        {
            s -= value_[static_cast<std::size_t>(e)]*z[column_[static_cast<std::size_t>(e)]];
        }
        z[i] = s/diagonal_[static_cast<std::size_t>(i)];
    }
    // L^T z = y, column by column of L^T (row by row of L, backwards)
    for (int i = n - 1; i >= 0; --i)
    {
        z[i] /= diagonal_[static_cast<std::size_t>(i)];
        const double zi = z[i];
        for (int e = start_[static_cast<std::size_t>(i)]; e < start_[static_cast<std::size_t>(i) + 1]; ++e)
        {
            z[column_[static_cast<std::size_t>(e)]] -= value_[static_cast<std::size_t>(e)]*zi;
        }
    }
}

ConjugateGradientReport conjugateGradient(const PressureMatrix& A, const Eigen::VectorXd& b,
                                          Eigen::VectorXd& x, PressurePreconditioner preconditioner,
                                          double tolerance, int maxIterations)
{
    ConjugateGradientReport report;
    const double bNorm = b.norm();
    if (!(bNorm > 0))
    {
        x.setZero(b.size());
        report.converged = true;
        return report;
    }
    IncompleteCholesky0 ic;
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
