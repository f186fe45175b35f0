// tankKinematics: pitch, paper eq. (16).
//
// theta(t) = theta0 sin(w t) about the unit axis through origin, positive
// by the right-hand rule about axis; omega = theta' axis,
// omegaDot = theta'' axis. The rotation centre (origin) does not move.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_pitchMotion_H
#define tankKinematics_pitchMotion_H

#include "motionLaw.H"

#include <cmath>
#include <stdexcept>

namespace tankKinematics
{

class PitchMotion
:
    public MotionLaw
{
    Vector origin_;
    Vector axis_;           // unit
    double theta0_;         // radians
    double omega_;

public:

    // origin (tank frame), axis (normalised here; throws
    // std::invalid_argument if zero), amplitude theta0 in degrees,
    // omega (rad/s, > 0).
    PitchMotion
    (
        const Vector& origin,
        const Vector& axis,
        const double amplitudeDegrees,
        const double omega
    )
    :
        origin_(origin),
        axis_(),
        theta0_(degToRad(amplitudeDegrees)),
        omega_(omega)
    {
        if (!(mag(axis) > 0) || !std::isfinite(mag(axis)))
        {
            throw std::invalid_argument
            (
                "tankKinematics::PitchMotion: zero or invalid axis"
            );
        }
        if (!(omega > 0) || !std::isfinite(omega))
        {
            throw std::invalid_argument
            (
                "tankKinematics::PitchMotion: omega must be positive"
            );
        }
        axis_ = normalised(axis);
    }

    const Vector& origin() const { return origin_; }
    const Vector& axis() const { return axis_; }
    double amplitude() const { return theta0_; }
    double omega() const { return omega_; }

    State state(const double t) const override
    {
        const double w = omega_;
        const double s = std::sin(w*t);
        const double c = std::cos(w*t);

        State st;
        st.centre = origin_;
        st.R = rotation(axis_, theta0_*s);
        st.omega = (theta0_*w*c)*axis_;
        st.omegaDot = (-theta0_*w*w*s)*axis_;
        return st;
    }

    std::string type() const override
    {
        return "pitchMotion";
    }

    std::unique_ptr<MotionLaw> clone() const override
    {
        return std::unique_ptr<MotionLaw>(new PitchMotion(*this));
    }
};

} // End namespace tankKinematics

#endif
