// sloshingMPS: neighbour search.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourSearch.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mps
{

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
        double l = std::numeric_limits<double>::infinity();
        double h = -l;
        std::size_t nonFinite = 0;
        const std::vector<double>& c = *coords[a];
        #pragma omp parallel for reduction(min:l) reduction(max:h) reduction(+:nonFinite) schedule(static)
        for (std::size_t i = 0; i < n; ++i)
        {
            nonFinite += std::isfinite(c[i]) ? 0 : 1;
            l = std::min(l, c[i]);
            h = std::max(h, c[i]);
        }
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
    #pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
    {
        int c[3];
        for (int a = 0; a < 3; ++a)
        {
            const int k = static_cast<int>(((*coords[a])[i] - origin_[a])/size);
            c[a] = std::clamp(k, 0, dims_[a] - 1);
        }
        cellOfParticle_[i] = static_cast<std::int32_t>(cellIndex(c[0], c[1], c[2]));
    }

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
    if (!(radius > 0))
    {
        throw std::invalid_argument("NeighbourList: radius must be positive");
    }
    radius_ = radius;
    order_ = cells.sorted();
    const std::size_t n = particles.size();
    const double r2max = radius*radius;
    const double* x = particles.x.data();
    const double* y = particles.y.data();
    const double* z = particles.z.data();
    const std::vector<std::int32_t>& sorted = cells.sorted();
    // cells of about half the radius: 5 x 5 (x 5) of them hold fewer
    // candidates than 3 x 3 (x 3) cells of the radius, by 30 % (40 %)
    const int reach = static_cast<int>(std::ceil(radius/cells.cellSize()*(1 - 1e-12)));

    // Visits the candidates of i in a fixed order; f(j) for each neighbour.
    auto visit = [&](std::size_t i, auto&& f)
    {
        int cx, cy, cz;
        cells.cellOf(i, cx, cy, cz);
        // in ascending cell index (x-major): the row follows order()
        for (int kx = std::max(cx - reach, 0); kx <= std::min(cx + reach, cells.cellsX() - 1); ++kx)
            for (int ky = std::max(cy - reach, 0); ky <= std::min(cy + reach, cells.cellsY() - 1); ++ky)
                for (int kz = std::max(cz - reach, 0); kz <= std::min(cz + reach, cells.cellsZ() - 1); ++kz)
                {
                    const std::size_t c = cells.cellIndex(kx, ky, kz);
                    for (std::int32_t s = cells.cellBegin(c); s < cells.cellBegin(c + 1); ++s)
                    {
                        const std::int32_t j = sorted[s];
                        if (static_cast<std::size_t>(j) == i)
                        {
                            continue;
                        }
                        const double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
                        if (dx*dx + dy*dy + dz*dz < r2max)
                        {
                            f(j);
                        }
                    }
                }
    };

    // One pass: each thread fills its own contiguous range of rows into its
    // own buffer, and the buffers are then copied end to end (the search
    // itself costs far more than the copy). The first thread's buffer is
    // the list itself, so that only the other threads' rows are held twice.
    offsets_.assign(n + 1, 0);
    #pragma omp parallel
    {
        #pragma omp single
        threadIndices_.resize(static_cast<std::size_t>(omp_get_num_threads()));
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
        const std::size_t nt = threadIndices_.size();
        const std::size_t first = n*t/nt, last = n*(t + 1)/nt;
        std::vector<std::int32_t>& mine = t == 0 ? indices_ : threadIndices_[t];
        mine.clear();
        for (std::size_t i = first; i < last; ++i)
        {
            const std::size_t before = mine.size();
            visit(i, [&](std::int32_t j) { mine.push_back(j); });
            offsets_[i + 1] = mine.size() - before;
        }
        #pragma omp barrier
        #pragma omp single
        {
            for (std::size_t i = 0; i < n; ++i)
            {
                offsets_[i + 1] += offsets_[i];
            }
            indices_.resize(offsets_[n]);  // keeps the first thread's rows
        }
        if (t > 0)
        {
            std::copy(mine.begin(), mine.end(),
                      indices_.begin() + static_cast<std::ptrdiff_t>(offsets_[first]));
        }
    }
}

} // namespace mps
