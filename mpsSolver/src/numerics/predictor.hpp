// sloshingMPS: the explicit predictor (step 3).
//
//   u* = u + dt nu <lap u>,   r* = r + dt u*
//
// for the fluid particles, the Laplacian of eq. (6) over every particle
// type (walls and dummies carry the tank's velocity). Gravity is not
// here: it enters the correction together with the hydrostatic pressure
// that balances it (solver.hpp). In 2D v stays 0.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "neighbourSearch.hpp"
#include "operators.hpp"
#include "particles.hpp"

namespace mps
{

class Predictor
{
public:
    Predictor(const LaplacianModel& model, double nu, bool planar);

    // u and r of the fluid particles to u* and r*; `neighbours` the list of
    // the Laplacian radius
    void predict(Particles& particles, const NeighbourList& neighbours, double deltaT);

private:
    LaplacianModel model_;
    double nu_;
    bool planar_;
    VectorField laplacianU_;  // <lap u>, kept between steps for its storage
};

} // namespace mps
