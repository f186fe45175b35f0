// tankKinematics: sway, paper eq. (15).
//
// x(t) = -A cos(w t) about the mean position; relative to the position at
// t = 0 the displacement is
//
//     d(t) = A (1 - cos w t),  d' = A w sin w t,  d'' = A w^2 cos w t,
//
// so the tank starts at rest (d = d' = 0) with acceleration A w^2. A is a
// vector: direction and amplitude (m) of the sway. No rotation; the
// rotation centre is the origin of the tank frame.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_swayMotion_H
#define tankKinematics_swayMotion_H

#include "motionLaw.H"

#include <cmath>
#include <stdexcept>

namespace tankKinematics
{

class SwayMotion
:
    public MotionLaw
{
    Vector amplitude_;
    double omega_;

public:

    // amplitude (m), omega (rad/s, > 0; throws std::invalid_argument).
    SwayMotion(const Vector& amplitude, const double omega)
    :
        amplitude_(amplitude),
        omega_(omega)
    {
        if (!(omega > 0) || !std::isfinite(omega))
        {
            throw std::invalid_argument
            (
                "tankKinematics::SwayMotion: omega must be positive"
            );
        }
    }

    const Vector& amplitude() const { return amplitude_; }
    double omega() const { return omega_; }

    State state(const double t) const override
    {
        const double w = omega_;
        const double s = std::sin(w*t);
        const double c = std::cos(w*t);

        State st;
        st.translation = (1 - c)*amplitude_;
        st.velocity = (w*s)*amplitude_;
        st.acceleration = (w*w*c)*amplitude_;
        return st;
    }

    std::string type() const override
    {
        return "swayMotion";
    }

    std::unique_ptr<MotionLaw> clone() const override
    {
        return std::unique_ptr<MotionLaw>(new SwayMotion(*this));
    }
};

} // End namespace tankKinematics

#endif
