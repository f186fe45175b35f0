// sloshingMPS: the collision model.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "neighbourSearch.hpp"
#include "particles.hpp"

#include <cstddef>

namespace mps
{

struct CollisionModel
{
    double distance = 0;     // absolute: pairs closer than this collide
    double restitution = 0;  // of the normal relative velocity
};

// Keeps particles from coming closer than `distance`, which the pressure
// alone does not guarantee. For every fluid particle i and every neighbour j
// closer than `distance` that approaches i (w = (u_i - u_j).n > 0, n the
// unit vector from i to j), the normal relative velocity is reversed with
// restitution e: a fluid pair of equal masses shares the impulse,
//   u_i -= (1 + e)/2 w n, (and j, by symmetry, gets the opposite),
// while a wall or dummy particle (moved by the tank, effectively of infinite
// mass) takes none of it: u_i -= (1 + e) w n. All impulses are evaluated
// from the velocities before any is applied, so the result does not depend
// on the order of pairs or the thread count and fluid-fluid momentum is
// conserved. The position moves with the velocity change, x_i += dt du_i.
// Returns the number of colliding (fluid, neighbour) pairs seen from the
// fluid side.
std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionModel& model, double dt);

} // namespace mps
