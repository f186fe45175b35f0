// sloshingMPS: the neighbour lists of a step (step 2).
//
// Built once at r^n with a skin, so that one build serves every operator
// of the step; built once more only if the predictor and the collisions
// moved a particle by more than half the skin since (twice a particle's
// move bounds the change of a pair's distance).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "latticeReference.hpp"
#include "neighbourSearch.hpp"
#include "particles.hpp"

#include <cstddef>
#include <vector>

namespace mps
{

// The skin of a step: 2.5 times the largest move it allows, (u + |g| dt) dt,
// kept between 0.2 and 1 l0. Twice that move bounds the relative motion of a
// pair; the rest is room for the viscous term and the collisions.
double neighbourSkin(double speed, double gravity, double deltaT, double spacing);

class StepNeighbours
{
public:
    explicit StepNeighbours(const LatticeReference& reference);

    // Every pair closer than the larger radius plus skin, at the particles'
    // present positions.
    void build(const Particles& particles, double skin);

    // Builds again if a particle has moved more than half the skin since
    // the last build; returns whether it did.
    bool rebuildIfOutrun(const Particles& particles);

    // The list of the Laplacian radius (the larger): pressure equation and
    // viscosity.
    const NeighbourList& all() const { return all_; }
    // The list of the number-density radius: number density, gradient,
    // divergence, surface detection, collisions.
    const NeighbourList& near() const { return separateNear() ? near_ : all_; }
    std::size_t pairs() const { return all_.pairs(); }

private:
    // Whether the number-density radius is the smaller one (2D), so that
    // near_ is built and used
    bool separateNear() const { return numberDensityRadius_ < laplacianRadius_; }
    double largestDisplacementSinceBuild(const Particles& particles) const;

    double numberDensityRadius_;
    double laplacianRadius_;
    double skin_ = 0;
    CellList cells_;
    NeighbourList all_;   // at the larger of the two radii, plus the skin
    NeighbourList near_;  // at the number-density radius, where it is the smaller
    std::vector<double> xBuilt_, yBuilt_, zBuilt_;
};

} // namespace mps
