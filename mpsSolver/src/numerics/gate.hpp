// sloshingMPS: the gate that holds a dam-break column.
//
// In a dam-break experiment the column is held by a gate that is pulled up
// when the run starts; it takes a finite time to clear the water, which
// delays the surge front against the instantaneous release of the model
// (tutorials/damBreak/README.md). With tankDict's gateSpeed the column is
// held by a plate of lattice particles standing on the floor at
// columnLength and reaching the roof: its first column is a wall layer
// (pressure solved) and the rest dummies, as thick as the tank's own walls.
// From t = 0 the plate rises at gateSpeed through a slot left in the roof,
// and stops once it is clear of the roof's outermost layer. The lift is in
// the tank frame: in a moving tank the gate rides with it. sloshingFoam has
// no gate: it releases the column at once.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"


namespace mps
{

class Gate
{
public:
    // No gate: the column is released at once (gateSpeed absent or 0).
    Gate() = default;

    // The gate of a case, as thick as the walls (boundaryLayers); none when
    // tank.gateSpeed is 0. A gate needs columnLength, a rectangular tank and
    // room for the plate (boundaryLayers columns from columnLength) with one
    // lattice column clear before the far wall: validate() checks that, and
    // this throws its CaseError (caseValidation.hpp) for a case that fails.
    explicit Gate(const CaseDescription& caseDescription);

    bool active() const { return speed_ > 0; }

    // True for a wall or dummy lattice point of the plate, by its built
    // (tank-frame) position: a lattice column in the slab
    // columnLength <= x < columnLength + layers l0, above the floor and,
    // in 3D, between the side walls.
    bool contains(double x0, double y0, double z0) const;

    // True for a built point of the plate's first column (the wall layer).
    bool wallLayer(double x0) const;

    // True for a lattice point of the roof slot the plate rises through:
    // above the tank, in the slab and, in 3D, between the side walls. The
    // generator leaves these out.
    bool inSlot(double x0, double y0, double z0) const;

    // The lift at time t >= 0: speed t up to the travel, then the travel.
    // The plate slides along itself, so the fluid sees it as a slip wall:
    // its particles carry the tank's velocity, not the lift's (wallMotion.cpp).
    double lift(double t) const;

    double travel() const { return travel_; }

private:
    double speed_ = 0;
    double xBegin_ = 0, xEnd_ = 0;  // the slab, with a tolerance of 1e-6 l0
    double wallEnd_ = 0;            // end of the first column
    double breadth_ = 0;
    double height_ = 0;
    double eps_ = 0;
    bool threeD_ = false;
    double travel_ = 0;
};

} // namespace mps
