// tankKinematics: a time-dependent rotation with its angular velocity and
// angular acceleration, and their exact composition.
//
// Angular velocity and acceleration are in the lab frame:
// R' R^T = skew(omega), omegaDot = d omega/dt.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_angularMotion_H
#define tankKinematics_angularMotion_H

#include "tankVector.H"
#include "motionSignal.H"

namespace tankKinematics
{

struct AngularMotion
{
    Tensor R;
    Vector omega;
    Vector omegaDot;

    // No rotation.
    AngularMotion()
    :
        R(Tensor::identity())
    {}

    AngularMotion(const Tensor& rot, const Vector& w, const Vector& wDot)
    :
        R(rot), omega(w), omegaDot(wDot)
    {}

    // Rotation by angle.value (radians) about a fixed unit axis.
    static AngularMotion about(const Vector& unitAxis, const Signal& angle)
    {
        return AngularMotion
        (
            rotation(unitAxis, angle.value),
            angle.rate*unitAxis,
            angle.accel*unitAxis
        );
    }
};


// The rotation 'first' followed by 'then': R = then.R first.R.
// From R' R^T = skew(w_then) + then.R skew(w_first) then.R^T:
//     omega    = w_then + then.R w_first
//     omegaDot = wDot_then + w_then x (then.R w_first) + then.R wDot_first
inline AngularMotion compose
(
    const AngularMotion& then,
    const AngularMotion& first
)
{
    const Vector w(then.R*first.omega);
    return AngularMotion
    (
        then.R*first.R,
        then.omega + w,
        then.omegaDot + cross(then.omega, w) + then.R*first.omegaDot
    );
}

} // End namespace tankKinematics

#endif
