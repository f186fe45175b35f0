// sloshingMPS: the choice of the time step.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "particles.hpp"

namespace mps
{

struct TimeStepControl
{
    bool adjustTimeStep = true;
    double fixedDeltaT = 0;     // controlDict deltaT: the step when not adjusting,
                                // the first step when adjusting
    double maxCo = 0.2;
    double surfaceMaxCo = 0.2;   // never below maxCo
    double maxDeltaT = 1e300;
    double spacing = 0;         // l0
    double gravity = 9.81;      // |g|
    double viscousLimit = 1e300;
    double maxGrowth = 1.2;     // dt_new <= maxGrowth dt_old, as OpenFOAM's maxDeltaFactor

    // viscousLimit = lambda/(4 D nu): half the forward-Euler stability bound
    // of the explicit viscous step, whose discrete Laplacian has spectral
    // radius at most 4D/lambda.
    static TimeStepControl from(const CaseDescription& caseDescription, double lambda);
};

// Fixed: min(deltaT, maxStep). Adjustable: the largest dt <= maxDeltaT,
// maxStep, the viscous limit and maxGrowth times previousDeltaT (when > 0)
// such that a particle starting at uMax and accelerated by gravity over the
// step moves at most maxCo l0:  (uMax + |g| dt) dt <= maxCo l0, and a fluid
// free-surface particle starting at uSurface at most surfaceMaxCo l0. The
// gravity term bounds the first step of a fluid at rest.
// Largest squared speeds at the start of a step: of the fluid free-surface
// particles (at the last step's n*), which have their own Courant limit,
// and of all other particles
struct LargestSpeeds
{
    double u2 = 0;
    double u2Surface = 0;
};
LargestSpeeds largestSpeeds(const Particles& particles);

// Mean and largest speed of the fluid particles (0 without fluid): the
// Courant numbers of the log
struct FluidSpeeds
{
    double mean = 0;
    double max = 0;
};
FluidSpeeds fluidSpeeds(const Particles& particles);

double chooseDeltaT(const TimeStepControl& control, double uMax, double uSurface,
                    double previousDeltaT, double maxStep);

} // namespace mps
