// sloshingMPS: the acceleration of the fluid over a step,
// a = (u^(n+1) - u^n)/dt, into particles.ax, ay, az: the apparent gravity
// a - g that sets a free-surface particle's pressure in the next step
// (surfaceDetection.hpp, surfacePressure).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "operators.hpp"
#include "particles.hpp"

namespace mps
{

class StepAcceleration
{
public:
    // u^n, at the start of the step
    void begin(const Particles& particles);
    // a of the fluid particles from their velocity at the end of the step
    void end(Particles& particles, double deltaT) const;

private:
    VectorField uStart_;
};

} // namespace mps
