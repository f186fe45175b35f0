// The OpenMP loop over particles, its reductions, and the step's
// neighbour lists kept valid for the step.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "latticeReference.hpp"
#include "parallelFor.hpp"
#include "stepNeighbours.hpp"
#include "testSupport.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mps
{
namespace
{

// Runs f on 1 to 4 threads, restoring the thread count after
template<class F>
void onThreadCounts(F&& f)
{
    const int before = omp_get_max_threads();
    for (int threads = 1; threads <= 4; ++threads)
    {
        omp_set_num_threads(threads);
        f(threads);
    }
    omp_set_num_threads(before);
}

TEST(ParallelFor, VisitsEveryIndexOnce)
{
    onThreadCounts([](int threads)
    {
        for (std::size_t n : {std::size_t(0), std::size_t(1), std::size_t(3), std::size_t(1001)})
        {
            std::vector<int> visits(n, 0);
            parallelFor(n, [&](std::size_t i) { ++visits[i]; });
            EXPECT_EQ(std::count(visits.begin(), visits.end(), 1), std::ptrdiff_t(n))
                << n << " indices, " << threads << " threads";
            std::vector<int> dynamicVisits(n, 0);
            parallelForDynamic(n, 64, [&](std::size_t i) { ++dynamicVisits[i]; });
            EXPECT_EQ(dynamicVisits, visits) << n << " indices, " << threads << " threads";
        }
    });
}

TEST(ParallelFor, SumsAndMaximaAreTheSerialOnes)
{
    // integers and exactly representable halves: the sums are exact in any
    // order, so they must equal the serial ones on every thread count
    const std::size_t n = 2000;
    std::vector<double> a(n);
    for (std::size_t i = 0; i < n; ++i)
    {
        a[i] = 0.5*double((i*7919) % 1013);
    }
    double serialSum = 0, serialMax = -1;
    std::size_t serialCount = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        serialSum += a[i];
        serialMax = std::max(serialMax, a[i]);
        serialCount += a[i] > 200 ? 1 : 0;
    }
    onThreadCounts([&](int threads)
    {
        EXPECT_EQ(parallelSum<double>(n, [&](std::size_t i) { return a[i]; }), serialSum)
            << threads << " threads";
        EXPECT_EQ(parallelSum<std::size_t>(n, [&](std::size_t i) -> std::size_t
                                           { return a[i] > 200 ? 1 : 0; }),
                  serialCount) << threads << " threads";
        EXPECT_EQ(parallelMax(n, -1.0, [&](std::size_t i) { return a[i]; }), serialMax)
            << threads << " threads";
        EXPECT_EQ(parallelMax(0, -1.0, [&](std::size_t i) { return a[i]; }), -1.0);
    });
}

TEST(ParallelFor, ReduceFoldsThePartialsInThreadOrder)
{
    // the first and last index of each thread's block: folded in thread
    // order, the blocks join up into the whole range, whatever the count
    struct Range
    {
        std::int64_t first, last;
        bool joined;
    };
    const std::size_t n = 1003;
    onThreadCounts([&](int threads)
    {
        const Range r = parallelReduce(n, Range{-1, -1, true},
            [](std::size_t i, Range& partial)
            {
                if (partial.first < 0)
                {
                    partial.first = std::int64_t(i);
                }
                partial.joined = partial.joined && (partial.last < 0
                                                    || partial.last + 1 == std::int64_t(i));
                partial.last = std::int64_t(i);
            },
            [](const Range& a, const Range& b)
            {
                if (b.first < 0)
                {
                    return a;
                }
                if (a.first < 0)
                {
                    return b;
                }
                return Range{a.first, b.last, a.joined && b.joined && a.last + 1 == b.first};
            });
        EXPECT_EQ(r.first, 0) << threads << " threads";
        EXPECT_EQ(r.last, std::int64_t(n) - 1) << threads << " threads";
        EXPECT_TRUE(r.joined) << threads << " threads";
    });
}

TEST(StepNeighbours, BuiltAgainOnlyWhenAParticleOutranHalfTheSkin)
{
    const double l0 = 0.01;
    for (int D : {2, 3})
    {
        Particles p = test::latticeBlock(D, l0, 8, 8, 8);
        const LatticeReference ref = latticeReference(D, l0, 2.1, D == 2 ? 4.0 : 2.1);
        StepNeighbours lists(ref);
        const double skin = 0.4*l0;
        lists.build(p, skin);
        const std::size_t pairs = lists.pairs();
        EXPECT_FALSE(lists.rebuildIfOutrun(p)) << D << "D: nothing moved";
        // within half the skin: the list still holds every pair it must
        p.x[0] += 0.49*skin;
        EXPECT_FALSE(lists.rebuildIfOutrun(p)) << D << "D";
        EXPECT_EQ(lists.pairs(), pairs) << D << "D";
        p.x[0] += 0.02*skin;
        EXPECT_TRUE(lists.rebuildIfOutrun(p)) << D << "D: moved beyond half the skin";
        EXPECT_FALSE(lists.rebuildIfOutrun(p)) << D << "D: built at the new positions";
        // the near list is the number-density radius's: a separate, shorter
        // one where that radius is the smaller (2D)
        if (D == 2)
        {
            EXPECT_LT(lists.near().pairs(), lists.all().pairs());
        }
        else
        {
            EXPECT_EQ(&lists.near(), &lists.all());
        }
    }
}

TEST(StepNeighbours, TheSkinIsTwoAndAHalfMovesBetweenAFifthAndOneSpacing)
{
    const double l0 = 0.005, g = 9.81;
    EXPECT_DOUBLE_EQ(neighbourSkin(0.5, g, 1e-3, l0), 2.5*(0.5 + g*1e-3)*1e-3);
    EXPECT_EQ(neighbourSkin(0.0, g, 1e-5, l0), 0.2*l0);
    EXPECT_EQ(neighbourSkin(20.0, g, 1e-3, l0), l0);
}

} // namespace
} // namespace mps
