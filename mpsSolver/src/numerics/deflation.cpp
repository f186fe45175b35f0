// sloshingMPS: subdomain deflation of the pressure solve.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "deflation.hpp"

#include "parallelFor.hpp"

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <utility>

namespace mps
{

namespace
{

std::size_t at(long i) { return static_cast<std::size_t>(i); }

} // namespace

bool Deflation::compute(const PressureMatrix& A, const std::vector<int>& aggregate, int count)
{
    count_ = 0;
    const long n = static_cast<long>(A.rows());
    if (count <= 0 || static_cast<long>(aggregate.size()) != n)
    {
        return false;
    }
    aggregate_ = aggregate;

    // A Z: a row's entries summed per aggregate of their columns (a row of
    // the Laplacian reaches a few aggregates, so a short list serves). Each
    // thread takes a contiguous range of rows into its own buffers, which
    // are then copied end to end.
    start_.resize(at(n) + 1);
    start_[0] = 0;
    std::vector<int> threadStart;
    #pragma omp parallel
    {
        const int nt = omp_get_num_threads();
        const int t = omp_get_thread_num();
        #pragma omp single
        {
            threadParts_.resize(static_cast<std::size_t>(nt));
            threadStart.assign(static_cast<std::size_t>(nt) + 1, 0);
        }
        ThreadPart& part = threadParts_[static_cast<std::size_t>(t)];
        part.column.clear();
        part.value.clear();
        const long first = n*t/nt, last = n*(t + 1)/nt;
        std::vector<std::pair<int, double>> row;
        for (long r = first; r < last; ++r)
        {
            row.clear();
            for (PressureMatrix::InnerIterator it(A, r); it; ++it)
            {
                const int g = aggregate_[at(it.col())];
                std::size_t k = 0;
                while (k < row.size() && row[k].first != g)
                {
                    ++k;
                }
                if (k == row.size())
                {
                    row.emplace_back(g, 0.0);
                }
                row[k].second += it.value();
            }
            for (const auto& [g, v] : row)
            {
                part.column.push_back(g);
                part.value.push_back(v);
            }
            start_[at(r) + 1] = static_cast<int>(part.column.size());  // made global below
        }
        threadStart[static_cast<std::size_t>(t) + 1] = static_cast<int>(part.column.size());
        #pragma omp barrier
        #pragma omp single
        {
            for (int k = 0; k < nt; ++k)
            {
                threadStart[static_cast<std::size_t>(k) + 1] += threadStart[static_cast<std::size_t>(k)];
            }
            column_.resize(static_cast<std::size_t>(threadStart[static_cast<std::size_t>(nt)]));
            value_.resize(column_.size());
        }
        const int base = threadStart[static_cast<std::size_t>(t)];
        for (long r = first; r < last; ++r)
        {
            start_[at(r) + 1] += base;
        }
        std::copy(part.column.begin(), part.column.end(), column_.begin() + base);
        std::copy(part.value.begin(), part.value.end(), value_.begin() + base);
    }

    // E = Z^T (A Z), a few entries per row: in row order, so that the
    // sums do not depend on the thread count
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(count, count);
    for (long r = 0; r < n; ++r)
    {
        const int gr = aggregate_[at(r)];
        for (int e = start_[at(r)]; e < start_[at(r) + 1]; ++e)
        {
            E(gr, column_[at(e)]) += value_[at(e)];
        }
    }
    coarseFactor_.compute(E);
    if (coarseFactor_.info() != Eigen::Success)
    {
        return false;
    }
    coarse_.resize(count);
    count_ = count;
    return true;
}

void Deflation::prolongSolved(Eigen::VectorXd& z) const
{
    coarseFactor_.solveInPlace(coarse_);
    parallelFor(static_cast<std::size_t>(z.size()), [&](std::size_t i)
    {
        z[static_cast<long>(i)] += coarse_[aggregate_[i]];
    });
}

void Deflation::correctStart(const PressureMatrix& A, const Eigen::VectorXd& b,
                             Eigen::VectorXd& x) const
{
    const Eigen::VectorXd r = b - A*x;
    coarse_.setZero();
    for (long i = 0; i < static_cast<long>(r.size()); ++i)
    {
        coarse_[aggregate_[at(i)]] += r[i];
    }
    prolongSolved(x);
}

void Deflation::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const
{
    // Z^T r - (A Z)^T z, each thread into its own copy of the coarse
    // vector, summed in thread order so that a run repeats to the bit
    const long n = static_cast<long>(r.size());
    #pragma omp parallel
    {
        #pragma omp single
        parts_.resize(static_cast<std::size_t>(omp_get_num_threads()));
        Eigen::VectorXd& part = parts_[static_cast<std::size_t>(omp_get_thread_num())];
        part.setZero(count_);
        #pragma omp for schedule(static)
        for (long i = 0; i < n; ++i)
        {
            part[aggregate_[at(i)]] += r[i];
            const double zi = z[i];
            for (int e = start_[at(i)]; e < start_[at(i) + 1]; ++e)
            {
                part[column_[at(e)]] -= value_[at(e)]*zi;
            }
        }
    }
    coarse_.setZero();
    for (const Eigen::VectorXd& part : parts_)
    {
        coarse_ += part;
    }
    prolongSolved(z);
}

} // namespace mps
