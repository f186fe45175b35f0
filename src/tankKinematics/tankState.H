// tankKinematics: the rigid state of the tank at one instant.
//
// A point p0 of the tank as built at t = 0 (the tank frame: the mesh and the
// particles) is at
//
//     x(t) = centre + translation + R (p0 - centre)
//
// in the lab. centre is the rotation centre in the tank frame (constant);
// translation is the displacement of that centre, so the centre is at
// centre + translation. velocity and acceleration are those of the moving
// centre; omega and omegaDot are the angular velocity and acceleration in
// the lab frame (R' R^T = skew(omega)).
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_tankState_H
#define tankKinematics_tankState_H

#include "tankVector.H"

namespace tankKinematics
{

struct State
{
    Tensor R;
    Vector centre;
    Vector translation;
    Vector velocity;
    Vector acceleration;
    Vector omega;
    Vector omegaDot;

    // The identity map: the tank at rest where it was built.
    State()
    :
        R(Tensor::identity())
    {}

    // Lab position of the rotation centre.
    Vector currentCentre() const
    {
        return centre + translation;
    }

    // Lab position of the tank-frame point p0. Written as p0 plus the
    // displacement so that the identity map returns p0 bit for bit and
    // small motions keep the precision of the coordinates.
    Vector transform(const Vector& p0) const
    {
        const Vector r(p0 - centre);
        return p0 + translation + (R*r - r);
    }

    // Lab velocity of the tank-frame point p0.
    Vector pointVelocity(const Vector& p0) const
    {
        return velocity + cross(omega, R*(p0 - centre));
    }

    // Lab acceleration of the tank-frame point p0.
    Vector pointAcceleration(const Vector& p0) const
    {
        const Vector r(R*(p0 - centre));
        return acceleration + cross(omegaDot, r) + cross(omega, cross(omega, r));
    }

    // Tank-frame point now at the lab position x (inverse of transform).
    Vector toTankFrame(const Vector& x) const
    {
        const Vector y(x - translation);
        const Vector r(y - centre);
        return y + (transpose(R)*r - r);
    }

    // Lab-frame vector expressed in tank axes (e.g. gravity for the MPS).
    Vector rotateToTank(const Vector& v) const
    {
        return transpose(R)*v;
    }

    // Tank-axes vector expressed in the lab frame (e.g. a wall normal).
    Vector rotateToLab(const Vector& v) const
    {
        return R*v;
    }
};

} // End namespace tankKinematics

#endif
