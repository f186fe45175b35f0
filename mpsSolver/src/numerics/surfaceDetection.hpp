// sloshingMPS: free-surface detection, paper eqs. (9)-(10).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "latticeReference.hpp"
#include "neighbourSearch.hpp"
#include "operators.hpp"
#include "particles.hpp"

#include <vector>

namespace mps
{

struct SurfaceCriteria
{
    double n0 = 0;                 // reference number density (numberDensityRadius)
    double lowerThreshold = 0.80;  // beta1: n < beta1 n0 is surface
    double upperThreshold = 0.97;  // beta2: n > beta2 n0 is interior
    double vectorRatio = 0.9;      // in between: surface when |F| > ratio |F|0
    double flatSurfaceVector = 0;  // |F|0

    static SurfaceCriteria from(const LatticeReference& ref, const MpsNumerics& numerics)
    {
        return {ref.n0, numerics.surfaceThreshold, numerics.surfaceUpperThreshold,
                numerics.surfaceVectorRatio, ref.flatSurfaceVector};
    }
};

// Two-stage test on fluid and wall particles (dummies are never surface):
// a particle with few neighbours is surface; one with a nearly full
// neighbourhood is surface only if the neighbours are lopsided (|F| large).
// Wall particles take the same test so that a wall above the water, or a
// wall the water is leaving, is a Dirichlet boundary (p = 0) rather than a
// sealed one; under the water their neighbourhood (fluid, wall, dummies) is
// full and they stay in the pressure solve. n is the number density at the
// current positions (eq. 4, numberDensityRadius, all neighbour types).
void detectSurface(const Particles& particles, const NeighbourList& neighbours,
                   const LatticeReference& ref, const SurfaceCriteria& criteria,
                   const std::vector<double>& n, std::vector<std::uint8_t>& surface);

// Wall particles: wet (a fluid particle within `radius`, the number-density
// radius) walls carry a solved pressure, surface[i] = 0; dry ones are at
// p = 0, surface[i] = 1. The number-density and eq. (9) criteria are not
// applied to walls: at the waterline a wall particle lacks the neighbours
// above it and would be taken as free surface, p = 0, so that the wall stops
// pushing on the fluid particles next to it, which the interior pressure
// then drives into the wall (they bunch there).
void markWetWalls(const Particles& particles, const NeighbourList& neighbours, double radius,
                  std::vector<std::uint8_t>& surface);

// Step 5: n* (eq. 4), the free surface of the fluid (eqs. 9-10) and the wet
// and dry walls at the particles' present positions, into
// particles.numberDensity and particles.surface; `neighbours` the list of
// the number-density radius. Returns the number of surface particles
// (fluid and dry walls).
std::size_t updateSurface(Particles& particles, const NeighbourList& neighbours,
                          const LatticeReference& ref, const SurfaceCriteria& criteria);

// The pressure at the centre of fluid surface particle i, its Dirichlet
// value. A lattice particle stands for a cell of side l0 whose outer face is
// the free surface, so its centre lies l0/2 inside the water: p = 0 there
// puts the surface l0/2 too low and leaves every pressure below it
// rho |g| l0/2 short. The half cell weighs rho (a - g).n l0/2 along the
// outward normal n = F/|F| of eq. (9), a being the particle's acceleration:
// rho |g| l0/2 under a level surface at rest, rho (a - g).n l0/2 in a tank
// that accelerates the water, 0 in a falling jet (a = g), on a vertical face
// and under an overhang (clipped at 0: the surface carries no suction).
double surfacePressure(const Particles& particles, const NeighbourList& neighbours,
                       const GradientModel& model, std::size_t i, double rho,
                       double spacing, const vec3& gravity);

} // namespace mps
