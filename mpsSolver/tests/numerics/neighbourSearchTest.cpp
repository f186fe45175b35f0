// Cell-linked list and CSR neighbour list against a brute-force search.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "neighbourSearch.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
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
