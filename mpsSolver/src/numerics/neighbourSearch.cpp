// sloshingMPS: neighbour search.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourSearch.hpp"

#include "parallelFor.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mps
{

namespace
{

// The range of one coordinate over the particles, and how many are not finite
struct Extent
{
    double lo;
    double hi;
    std::size_t nonFinite;
};

} // namespace

void CellList::build(const Particles& particles, double minimumCellSize)
{
    const std::size_t n = particles.size();
    if (!(minimumCellSize > 0))
    {
        throw std::invalid_argument("CellList: cell size must be positive");
    }
    const std::vector<double>* coords[3] = {&particles.x, &particles.y, &particles.z};

    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
        const std::vector<double>& c = *coords[a];
        const double infinity = std::numeric_limits<double>::infinity();
        const Extent e = parallelReduce(n, Extent{infinity, -infinity, 0},
            [&](std::size_t i, Extent& partial)
            {
                partial.nonFinite += std::isfinite(c[i]) ? 0 : 1;
                partial.lo = std::min(partial.lo, c[i]);
                partial.hi = std::max(partial.hi, c[i]);
            },
            [](const Extent& x, const Extent& y)
            {
                return Extent{std::min(x.lo, y.lo), std::max(x.hi, y.hi),
                              x.nonFinite + y.nonFinite};
            });
        double l = e.lo;
        double h = e.hi;
        const std::size_t nonFinite = e.nonFinite;
        if (n == 0)
        {
            l = h = 0;
        }
        if (nonFinite > 0 || !std::isfinite(l) || !std::isfinite(h))
        {
            throw std::runtime_error("neighbour search: a particle position is not finite");
        }
        lo[a] = l;
        hi[a] = h;
    }

    // Keep the grid to about two cells per particle.
    double size = minimumCellSize;
    const double maxCells = 2.0*static_cast<double>(n) + 64.0;
    for (;;)
    {
        double cells = 1;
        for (int a = 0; a < 3; ++a)
        {
            cells *= std::floor((hi[a] - lo[a])/size) + 1;
        }
        if (cells <= maxCells)
        {
            break;
        }
        size *= 1.25;
    }
    cellSize_ = size;
    for (int a = 0; a < 3; ++a)
    {
        origin_[a] = lo[a];
        dims_[a] = static_cast<int>(std::floor((hi[a] - lo[a])/size)) + 1;
    }

    const std::size_t nCells = static_cast<std::size_t>(dims_[0])*dims_[1]*dims_[2];
    cellOfParticle_.resize(n);
    parallelFor(n, [&](std::size_t i)
    {
        int c[3];
        for (int a = 0; a < 3; ++a)
        {
            const int k = static_cast<int>(((*coords[a])[i] - origin_[a])/size);
            c[a] = std::clamp(k, 0, dims_[a] - 1);
        }
        cellOfParticle_[i] = static_cast<std::int32_t>(cellIndex(c[0], c[1], c[2]));
    });

    // Counting sort; a stable scatter keeps ascending indices in each cell.
    cellStart_.assign(nCells + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        ++cellStart_[cellOfParticle_[i] + 1];
    }
    for (std::size_t c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }
    sorted_.resize(n);
    std::vector<std::int32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
    {
        sorted_[fill[cellOfParticle_[i]]++] = static_cast<std::int32_t>(i);
    }
}

void CellList::cellOf(std::size_t i, int& cx, int& cy, int& cz) const
{
    const std::int32_t c = cellOfParticle_[i];
    cz = c % dims_[2];
    cy = (c/dims_[2]) % dims_[1];
    cx = c/(dims_[2]*dims_[1]);
}

void NeighbourList::build(const Particles& particles, const CellList& cells, double radius)
{
    build(particles, cells, radius, nullptr, 0);
}

void NeighbourList::build(const Particles& particles, const CellList& cells, double radius,
                          NeighbourList& inner, double innerRadius)
{
    if (!(innerRadius > 0) || innerRadius > radius || &inner == this)
    {
        throw std::invalid_argument("NeighbourList: the inner radius must lie in (0, radius]");
    }
    build(particles, cells, radius, &inner, innerRadius);
}

void NeighbourList::build(const Particles& particles, const CellList& cells, double radius,
                          NeighbourList* inner, double innerRadius)
{
    if (!(radius > 0))
    {
        throw std::invalid_argument("NeighbourList: radius must be positive");
    }
    const std::size_t n = particles.size();
    NeighbourList* lists[2] = {this, inner};
    const int nLists = inner ? 2 : 1;
    const double r2max[2] = {radius*radius, innerRadius*innerRadius};
    for (int l = 0; l < nLists; ++l)
    {
        lists[l]->radius_ = l == 0 ? radius : innerRadius;
        lists[l]->order_ = cells.sorted();
        lists[l]->offsets_.resize(n + 1);
        lists[l]->offsets_[0] = 0;
    }
    const double* x = particles.x.data();
    const double* y = particles.y.data();
    const double* z = particles.z.data();
    const std::vector<std::int32_t>& sorted = cells.sorted();
    // cells of about half the radius: 5 x 5 (x 5) of them hold fewer
    // candidates than 3 x 3 (x 3) cells of the radius, by 30 % (40 %)
    const int reach = static_cast<int>(std::ceil(radius/cells.cellSize()*(1 - 1e-12)));

    // Each thread fills a contiguous range of rows into its own buffers,
    // which are then copied end to end. About half the candidates are kept,
    // so a branch on the distance would be mispredicted half the time:
    // every candidate is written, and the row's end advances past the kept
    // ones only.
    #pragma omp parallel
    {
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        #pragma omp single
        for (int l = 0; l < nLists; ++l)
        {
            lists[l]->threadIndices_.resize(nt);
            lists[l]->threadPairs_.assign(nt + 1, 0);
        }
        // the first thread's buffer is the list itself, so that only the
        // other threads' rows are held twice
        std::vector<std::int32_t>* mine[2] = {nullptr, nullptr};
        for (int l = 0; l < nLists; ++l)
        {
            mine[l] = t == 0 ? &lists[l]->indices_ : &lists[l]->threadIndices_[t];
        }
        std::size_t count[2] = {0, 0};
        const std::size_t first = n*t/nt, last = n*(t + 1)/nt;
        for (std::size_t i = first; i < last; ++i)
        {
            int cx, cy, cz;
            cells.cellOf(i, cx, cy, cz);
            const int kzLo = std::max(cz - reach, 0);
            const int kzHi = std::min(cz + reach, cells.cellsZ() - 1);
            // in ascending cell index (x-major): the row follows order();
            // the cells along z of one (kx, ky) are one range of sorted()
            for (int kx = std::max(cx - reach, 0); kx <= std::min(cx + reach, cells.cellsX() - 1); ++kx)
                for (int ky = std::max(cy - reach, 0); ky <= std::min(cy + reach, cells.cellsY() - 1); ++ky)
                {
                    const std::int32_t sBegin = cells.cellBegin(cells.cellIndex(kx, ky, kzLo));
                    const std::int32_t sEnd = cells.cellBegin(cells.cellIndex(kx, ky, kzHi) + 1);
                    const std::size_t candidates = static_cast<std::size_t>(sEnd - sBegin);
                    for (int l = 0; l < nLists; ++l)
                    {
                        std::vector<std::int32_t>& buffer = *mine[l];
                        if (buffer.size() < count[l] + candidates)
                        {
                            buffer.resize(count[l] + candidates);  // capacity grows geometrically
                        }
                    }
                    std::int32_t* out0 = mine[0]->data();
                    std::int32_t* out1 = inner ? mine[1]->data() : nullptr;
                    for (std::int32_t s = sBegin; s < sEnd; ++s)
                    {
                        const std::int32_t j = sorted[s];
                        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
                        const double r2 = dx*dx + dy*dy + dz*dz;
                        const bool other = static_cast<std::size_t>(j) != i;
                        out0[count[0]] = j;
                        count[0] += static_cast<std::size_t>(other & (r2 < r2max[0]));
                        if (out1)
                        {
                            out1[count[1]] = j;
                            count[1] += static_cast<std::size_t>(other & (r2 < r2max[1]));
                        }
                    }
                }
            // the thread's running counts; made global below
            offsets_[i + 1] = count[0];
            if (inner)
            {
                inner->offsets_[i + 1] = count[1];
            }
        }
        for (int l = 0; l < nLists; ++l)
        {
            lists[l]->threadPairs_[t + 1] = count[l];
        }
        #pragma omp barrier
        #pragma omp single
        for (int l = 0; l < nLists; ++l)
        {
            std::vector<std::size_t>& start = lists[l]->threadPairs_;
            for (std::size_t k = 0; k < nt; ++k)
            {
                start[k + 1] += start[k];
            }
            if (lists[l]->indices_.size() < start[nt])
            {
                lists[l]->indices_.resize(start[nt]);  // keeps the first thread's rows
            }
        }
        for (int l = 0; l < nLists; ++l)
        {
            NeighbourList& list = *lists[l];
            const std::size_t base = list.threadPairs_[t];
            for (std::size_t i = first; i < last; ++i)
            {
                list.offsets_[i + 1] += base;
            }
            if (t > 0)
            {
                std::copy(mine[l]->begin(), mine[l]->begin() + static_cast<std::ptrdiff_t>(count[l]),
                          list.indices_.begin() + static_cast<std::ptrdiff_t>(base));
            }
        }
    }
}

} // namespace mps
