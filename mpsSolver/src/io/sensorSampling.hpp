// sloshingMPS: what a pressure sensor and a wave gauge read from particles.
//
// Brute force over all particles: a few sensors per step cost far less than
// the pressure solve, and no neighbour structure is needed.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "particles.hpp"

namespace mps
{

// The paper's kernel W(r) = re/(0.85 r + 0.15 re) - 1 for r < re, else 0
double sensorKernel(double r, double re);

// Kernel-weighted mean pressure of the fluid and wall particles within
// radius of point (dummies carry no solved pressure); 0 when none is
// within the radius (a dry sensor).
double samplePressure(const Particles& particles, const vec3& point, double radius);

// Free-surface elevation above stillLevel at a vertical line through
// (x, y): the highest fluid particle within halfWidth of the line (in x
// only when the particles lie in one x-z plane, dimension 2), minus
// stillLevel; -stillLevel when no fluid particle is there.
double sampleElevation
(
    const Particles& particles,
    double x,
    double y,
    double halfWidth,
    double stillLevel,
    int dimension
);

} // namespace mps
