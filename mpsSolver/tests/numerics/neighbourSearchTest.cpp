// Cell-linked list and CSR neighbour list against a brute-force search.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourSearch.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>

namespace mps
{
namespace
{

Particles randomParticles(int dimension, std::size_t n, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 0.1);
    Particles p;
    for (std::size_t i = 0; i < n; ++i)
    {
        p.add(ParticleType::fluid, u(rng), dimension == 3 ? u(rng) : 0.05, u(rng));
    }
    return p;
}

std::set<std::pair<int, int>> bruteForcePairs(const Particles& p, double radius)
{
    std::set<std::pair<int, int>> pairs;
    for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = 0; j < p.size(); ++j)
        {
            const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
            if (i != j && dx*dx + dy*dy + dz*dz < radius*radius)
            {
                pairs.insert({int(i), int(j)});
            }
        }
    return pairs;
}

TEST(NeighbourSearch, FindsExactlyThePairsWithinTheRadius)
{
    for (int D : {2, 3})
    {
        const Particles p = randomParticles(D, 1500, 7u + unsigned(D));
        const double radius = 0.011;
        const auto nb = test::neighbourhood(p, radius);
        std::set<std::pair<int, int>> found;
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (std::size_t k = nb.list.begin(i); k < nb.list.end(i); ++k)
            {
                found.insert({int(i), nb.list.neighbour(k)});
            }
        }
        EXPECT_EQ(found.size(), nb.list.pairs()) << "duplicate neighbours";
        EXPECT_EQ(found, bruteForcePairs(p, radius)) << D << "D";
    }
}

TEST(NeighbourSearch, EveryRowFollowsTheListsOrder)
{
    // the pressure equation numbers its unknowns in order() and relies on
    // each row's neighbours coming in that order (ascending columns, no
    // sort); order() is a permutation whose ranges are slabs along x
    for (int D : {2, 3})
    {
        const Particles p = randomParticles(D, 1500, 11u + unsigned(D));
        const auto nb = test::neighbourhood(p, 0.011);
        const std::vector<std::int32_t>& order = nb.list.order();
        ASSERT_EQ(order.size(), p.size());
        std::vector<long> position(p.size(), -1);
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            ASSERT_EQ(position[static_cast<std::size_t>(order[k])], -1) << "not a permutation";
            position[static_cast<std::size_t>(order[k])] = static_cast<long>(k);
        }
        for (std::size_t i = 0; i < p.size(); ++i)
        {
            for (std::size_t k = nb.list.begin(i) + 1; k < nb.list.end(i); ++k)
            {
                ASSERT_LT(position[static_cast<std::size_t>(nb.list.neighbour(k - 1))],
                          position[static_cast<std::size_t>(nb.list.neighbour(k))])
                    << D << "D, row " << i;
            }
        }
        // the first half of order() lies left of the second, to a cell
        const std::size_t half = order.size()/2;
        double leftMax = -1, rightMin = 1;
        for (std::size_t k = 0; k < order.size(); ++k)
        {
            const double x = p.x[static_cast<std::size_t>(order[k])];
            if (k < half)
            {
                leftMax = std::max(leftMax, x);
            }
            else
            {
                rightMin = std::min(rightMin, x);
            }
        }
        EXPECT_LT(leftMax - rightMin, nb.cells.cellSize()) << D << "D";
    }
}

TEST(NeighbourSearch, CellsSmallerThanTheRadiusGiveTheSameListOnAnyThreadCount)
{
    // the solver bins in cells of half the radius; a third must do as well,
    // and the rows must not depend on the number of threads filling them
    const auto rows = [](const NeighbourList& list, std::size_t i)
    {
        std::vector<int> row;
        for (std::size_t k = list.begin(i); k < list.end(i); ++k)
        {
            row.push_back(list.neighbour(k));
        }
        return row;
    };
    const int threadsBefore = omp_get_max_threads();
    for (int D : {2, 3})
    {
        const Particles p = randomParticles(D, 1500, 11u + unsigned(D));
        const double radius = 0.011;
        const auto whole = test::neighbourhood(p, radius);
        for (double fraction : {0.5, 0.34})
        {
            CellList cells;
            cells.build(p, fraction*radius);
            std::vector<NeighbourList> lists(3);
            for (int threads = 1; threads <= 3; ++threads)
            {
                omp_set_num_threads(threads);
                lists[std::size_t(threads - 1)].build(p, cells, radius);
            }
            omp_set_num_threads(threadsBefore);
            ASSERT_EQ(lists[0].pairs(), whole.list.pairs()) << D << "D, cells " << fraction;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                std::vector<int> mine = rows(lists[0], i), theirs = rows(whole.list, i);
                EXPECT_EQ(rows(lists[1], i), mine) << "2 threads, particle " << i;
                EXPECT_EQ(rows(lists[2], i), mine) << "3 threads, particle " << i;
                std::sort(mine.begin(), mine.end());
                std::sort(theirs.begin(), theirs.end());
                ASSERT_EQ(mine, theirs) << D << "D, cells " << fraction << ", particle " << i;
            }
        }
    }
}

TEST(NeighbourSearch, TheInnerListIsTheOuterOneCutAtItsRadiusInTheSameOrder)
{
    // the 2D solver walks a list at 2.1 l0 for the gradient and one at
    // 4 l0 for the Laplacian, built in one pass; a sum over the inner list
    // must add the outer list's terms within the inner radius, in its
    // order, on any thread count, and the inner list must hold exactly the
    // pairs closer than its radius
    const int threadsBefore = omp_get_max_threads();
    for (int D : {2, 3})
    {
        const Particles p = randomParticles(D, 1500, 23u + unsigned(D));
        const double outerRadius = 0.02, innerRadius = 0.011;
        CellList cells;
        cells.build(p, 0.5*outerRadius);
        for (int threads = 1; threads <= 3; ++threads)
        {
            omp_set_num_threads(threads);
            NeighbourList outer, inner;
            outer.build(p, cells, outerRadius, inner, innerRadius);
            EXPECT_DOUBLE_EQ(inner.radius(), innerRadius);
            EXPECT_EQ(inner.order(), outer.order());
            std::set<std::pair<int, int>> found;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                std::vector<int> cut, row;
                for (std::size_t k = outer.begin(i); k < outer.end(i); ++k)
                {
                    const std::size_t j = std::size_t(outer.neighbour(k));
                    const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
                    if (dx*dx + dy*dy + dz*dz < innerRadius*innerRadius)
                    {
                        cut.push_back(int(j));
                    }
                }
                for (std::size_t k = inner.begin(i); k < inner.end(i); ++k)
                {
                    row.push_back(inner.neighbour(k));
                    found.insert({int(i), inner.neighbour(k)});
                }
                ASSERT_EQ(row, cut) << D << "D, " << threads << " threads, particle " << i;
            }
            EXPECT_EQ(found, bruteForcePairs(p, innerRadius)) << D << "D";
            EXPECT_EQ(outer.pairs(), bruteForcePairs(p, outerRadius).size()) << D << "D";
        }
        omp_set_num_threads(threadsBefore);
        NeighbourList outer, inner;
        EXPECT_THROW(outer.build(p, cells, outerRadius, inner, 1.5*outerRadius),
                     std::invalid_argument);
        EXPECT_THROW(outer.build(p, cells, outerRadius, outer, innerRadius),
                     std::invalid_argument);
    }
}

TEST(NeighbourSearch, CellsHoldAscendingIndicesAndTheStoreIsNotReordered)
{
    const Particles p = randomParticles(3, 500, 3u);
    const Particles copy = p;
    CellList cells;
    cells.build(p, 0.02);
    const std::size_t nCells = std::size_t(cells.cellsX())*cells.cellsY()*cells.cellsZ();
    std::size_t total = 0;
    for (std::size_t c = 0; c < nCells; ++c)
    {
        const auto b = cells.sorted().begin() + cells.cellBegin(c);
        const auto e = cells.sorted().begin() + cells.cellBegin(c + 1);
        EXPECT_TRUE(std::is_sorted(b, e));
        total += std::size_t(e - b);
    }
    EXPECT_EQ(total, p.size());
    EXPECT_EQ(p.x, copy.x);
}

TEST(NeighbourSearch, AStrayParticleDoesNotBlowUpTheGrid)
{
    Particles p = test::latticeBlock(2, 0.005, 20, 1, 20);
    p.add(ParticleType::fluid, 1e4, 0, 1e4);
    CellList cells;
    cells.build(p, 0.02);
    const double nCells = double(cells.cellsX())*cells.cellsY()*cells.cellsZ();
    EXPECT_LE(nCells, 2.0*double(p.size()) + 64);
    NeighbourList list;
    list.build(p, cells, 0.011);
    EXPECT_EQ(list.end(p.size() - 1) - list.begin(p.size() - 1), 0u);
}

TEST(NeighbourSearch, RejectsNonFinitePositions)
{
    Particles p = test::latticeBlock(2, 0.005, 4, 1, 4);
    p.x[3] = std::nan("");
    CellList cells;
    EXPECT_THROW(cells.build(p, 0.02), std::runtime_error);
}

} // namespace
} // namespace mps
