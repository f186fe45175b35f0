// sloshingMPS: the OpenMP loop over particles (or any index range).
//
// body(i) is called once for every i in [0, n), the range split between the
// threads in equal contiguous blocks (schedule(static)): the same split for
// the same n and thread count, so that a run repeats to the bit. The
// reductions keep their pragma here: parallelSum and parallelMax are the
// reduction(+) and reduction(max) loops they replace; parallelReduce, for
// several results of one pass, combines the threads' partial results in
// thread order.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mps
{

template<class Body>
inline void parallelFor(std::size_t n, Body&& body)
{
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        body(static_cast<std::size_t>(ii));
    }
}

// For bodies of very uneven cost: chunks of `chunk` indices handed out as
// threads come free. Only for bodies whose results do not depend on which
// thread runs them.
template<class Body>
inline void parallelForDynamic(std::size_t n, int chunk, Body&& body)
{
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
    #pragma omp parallel for schedule(dynamic, chunk)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        body(static_cast<std::size_t>(ii));
    }
}

// The sum over i of body(i), which returns a T (a count or a double).
template<class T, class Body>
inline T parallelSum(std::size_t n, Body&& body)
{
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
    T sum = 0;
    #pragma omp parallel for schedule(static) reduction(+:sum)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        sum += body(static_cast<std::size_t>(ii));
    }
    return sum;
}

// The largest of `lowest` and body(i) over i.
template<class Body>
inline double parallelMax(std::size_t n, double lowest, Body&& body)
{
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
    double largest = lowest;
    #pragma omp parallel for schedule(static) reduction(max:largest)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        largest = std::max(largest, body(static_cast<std::size_t>(ii)));
    }
    return largest;
}

// A reduction of any type T: each thread starts from `identity` and calls
// body(i, partial) over its block; the partials are then folded with
// combine(a, b) in thread order, so the result does not depend on which
// thread finishes first.
template<class T, class Body, class Combine>
inline T parallelReduce(std::size_t n, const T& identity, Body&& body, Combine&& combine)
{
    const std::ptrdiff_t size = static_cast<std::ptrdiff_t>(n);
    std::vector<T> partials;
    #pragma omp parallel
    {
        #pragma omp single
        partials.assign(static_cast<std::size_t>(omp_get_num_threads()), identity);
        T partial = identity;
        #pragma omp for schedule(static)
        for (std::ptrdiff_t ii = 0; ii < size; ++ii)
        {
            body(static_cast<std::size_t>(ii), partial);
        }
        partials[static_cast<std::size_t>(omp_get_thread_num())] = partial;
    }
    T result = identity;
    for (const T& partial : partials)
    {
        result = combine(result, partial);
    }
    return result;
}

} // namespace mps
