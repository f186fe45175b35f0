// sloshingMPS: neighbour search.
//
// A cell-linked list bins the particles (a counting sort of indices; the
// particle store itself is never reordered), and a neighbour list in
// compressed rows (CSR) holds, for each particle, every other particle
// closer than the search radius. The list is built once per time step and
// shared by every operator of that step (in 2D with a second one at the
// smaller number-density radius, from the same pass); operators recompute
// distances from the current positions, so a list built with a skin stays
// valid while no particle has moved more than half the skin.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "particles.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mps
{

class CellList
{
public:
    // Cells are cubes of side >= minimumCellSize over the particles'
    // bounding box; the side grows if needed to keep the number of cells
    // within a few per particle, so one stray particle cannot blow up the
    // grid. Throws std::runtime_error on a non-finite position.
    void build(const Particles& particles, double minimumCellSize);

    double cellSize() const { return cellSize_; }
    int cellsX() const { return dims_[0]; }
    int cellsY() const { return dims_[1]; }
    int cellsZ() const { return dims_[2]; }

    // Cell coordinates of particle i.
    void cellOf(std::size_t i, int& cx, int& cy, int& cz) const;

    // Particles of cell (cx, cy, cz), ascending index:
    // sorted()[cellBegin(c)] ... sorted()[cellBegin(c + 1) - 1]. Cells are
    // numbered x-major (z fastest), so that a range of sorted() is a slab
    // along x.
    std::size_t cellIndex(int cx, int cy, int cz) const
    {
        return static_cast<std::size_t>(cz)
            + static_cast<std::size_t>(dims_[2])
                *(static_cast<std::size_t>(cy) + static_cast<std::size_t>(dims_[1])*static_cast<std::size_t>(cx));
    }
    std::int32_t cellBegin(std::size_t c) const { return cellStart_[c]; }
    const std::vector<std::int32_t>& sorted() const { return sorted_; }

private:
    double cellSize_ = 0;
    double origin_[3] = {0, 0, 0};
    int dims_[3] = {1, 1, 1};
    std::vector<std::int32_t> cellOfParticle_;
    std::vector<std::int32_t> cellStart_;  // size cells + 1
    std::vector<std::int32_t> sorted_;     // particle indices, by cell
};

class NeighbourList
{
public:
    // Every pair i != j with |r_ij| < radius, from the cells within
    // ceil(radius/cells.cellSize()) of each particle's. Within a row,
    // neighbours come in cell order, then ascending index, so the list (and
    // every sum over it) does not depend on the thread count.
    void build(const Particles& particles, const CellList& cells, double radius);

    // The same, and in the same pass `inner`: the pairs closer than
    // innerRadius (<= radius), in the same order, so that a sum over inner
    // adds the same terms in the same order as one over this list that
    // skips the pairs beyond innerRadius. Operators of the smaller radius
    // walk it instead: a quarter of the pairs in 2D (2.1 against 4 l0).
    void build(const Particles& particles, const CellList& cells, double radius,
               NeighbourList& inner, double innerRadius);

    // The particles by cell, then index (the cells' sorted() at the build):
    // every row lists its neighbours in this order, so unknowns numbered in
    // it come out of a row in ascending order.
    const std::vector<std::int32_t>& order() const { return order_; }

    double radius() const { return radius_; }
    std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
    std::size_t pairs() const { return offsets_.empty() ? 0 : offsets_.back(); }
    std::size_t begin(std::size_t i) const { return offsets_[i]; }
    std::size_t end(std::size_t i) const { return offsets_[i + 1]; }
    std::int32_t neighbour(std::size_t k) const { return indices_[k]; }

private:
    void build(const Particles& particles, const CellList& cells, double radius,
               NeighbourList* inner, double innerRadius);

    double radius_ = 0;
    std::vector<std::size_t> offsets_;
    std::vector<std::int32_t> indices_;  // may run past pairs(): kept between builds
    std::vector<std::int32_t> order_;
    std::vector<std::vector<std::int32_t>> threadIndices_;  // build()'s rows, per thread
    std::vector<std::size_t> threadPairs_;                  // and their counts
};

} // namespace mps
