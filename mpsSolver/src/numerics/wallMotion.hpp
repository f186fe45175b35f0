// sloshingMPS: walls and dummies moved with the tank (step 3, after the
// predictor).
//
// A wall or dummy particle is at transform(p0) of the tank's state, with
// pointVelocity(p0): the motion law evaluated once for the time
// (tankState.hpp), the gate's plate lifted for the time (gate.hpp). Their
// velocities enter the viscous term, the divergence and the collisions.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "gate.hpp"
#include "particles.hpp"
#include "tankState.hpp"

namespace mps
{

class WallMotion
{
public:
    // The motion law of the case and its gate. Throws the CaseError of
    // Gate for a case that fails validate().
    explicit WallMotion(const CaseDescription& caseDescription);

    // Walls and dummies to the tank placed at `tank`, the gate lifted for t;
    // nothing to do in a tank at rest without a gate.
    void place(Particles& particles, double t, const tankKinematics::State& tank) const;

private:
    Gate gate_;
    bool moves_;
};

} // namespace mps
