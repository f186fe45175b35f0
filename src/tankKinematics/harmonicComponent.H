// tankKinematics: one harmonic component of the general tankMotion law.
//
// A component is a translation along a direction (amplitude in m) or a
// rotation about an axis (amplitude in degrees), with signal
//
//     form sin:       s(t) = a sin(w t + phi)
//     form fromRest:  s(t) = a (cos(phi) - cos(w t + phi))    (s(0) = 0)
//
// phi is the phase in degrees. fromRest with phi = 0 is the paper's sway
// law (15) about its t = 0 position; sin with phi = 0 is its pitch law (16).
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_harmonicComponent_H
#define tankKinematics_harmonicComponent_H

#include "tankVector.H"
#include "motionSignal.H"

#include <cmath>
#include <stdexcept>
#include <string>

namespace tankKinematics
{

enum class ComponentKind { translation, rotation };

enum class ComponentForm { sin, fromRest };


// sin and cos of an angle in degrees, exact at multiples of 90 degrees so
// that phases such as 0, 90 or 180 give s(0) exactly 0 where it should be.
inline double sinDegrees(const double deg)
{
    double r = std::fmod(deg, 360.0);
    if (r < 0) r += 360.0;
    if (r == 0 || r == 180) return 0;
    if (r == 90) return 1;
    if (r == 270) return -1;
    return std::sin(degToRad(r));
}

inline double cosDegrees(const double deg)
{
    return sinDegrees(deg + 90.0);
}


class HarmonicComponent
{
    ComponentKind kind_;
    Vector direction_;      // unit direction (translation) or axis (rotation)
    double amplitude_;      // m, or radians for a rotation
    double omega_;          // rad/s
    double phaseDegrees_;
    double sinPhi_;
    double cosPhi_;
    ComponentForm form_;

public:

    // direction: translation direction or rotation axis, normalised here;
    // amplitude in m (translation) or degrees (rotation); omega in rad/s.
    // Throws std::invalid_argument on a zero direction or omega <= 0.
    HarmonicComponent
    (
        const ComponentKind kind,
        const Vector& direction,
        const double amplitude,
        const double omega,
        const double phaseDegrees,
        const ComponentForm form
    )
    :
        kind_(kind),
        direction_(),
        amplitude_(kind == ComponentKind::rotation ? degToRad(amplitude) : amplitude),
        omega_(omega),
        phaseDegrees_(phaseDegrees),
        sinPhi_(sinDegrees(phaseDegrees)),
        cosPhi_(cosDegrees(phaseDegrees)),
        form_(form)
    {
        if (!(mag(direction) > 0) || !std::isfinite(mag(direction)))
        {
            throw std::invalid_argument
            (
                "tankKinematics::HarmonicComponent: zero or invalid direction"
            );
        }
        if (!(omega > 0) || !std::isfinite(omega))
        {
            throw std::invalid_argument
            (
                "tankKinematics::HarmonicComponent: omega must be positive"
            );
        }
        if (!std::isfinite(amplitude) || !std::isfinite(phaseDegrees))
        {
            throw std::invalid_argument
            (
                "tankKinematics::HarmonicComponent: non-finite amplitude or phase"
            );
        }
        direction_ = normalised(direction);
    }

    ComponentKind kind() const { return kind_; }
    ComponentForm form() const { return form_; }
    const Vector& direction() const { return direction_; }
    double omega() const { return omega_; }
    double phaseDegrees() const { return phaseDegrees_; }

    // Amplitude in the internal unit: m, or radians for a rotation.
    double amplitude() const { return amplitude_; }

    // s(t) and its derivatives, in m or radians.
    Signal signal(const double t) const
    {
        const double wt = omega_*t;
        const double sw = std::sin(wt);
        const double cw = std::cos(wt);
        // sin and cos of (w t + phi) by the addition theorem, so that the
        // exact sin/cos of the phase carry through at t = 0.
        const double s = sw*cosPhi_ + cw*sinPhi_;
        const double c = cw*cosPhi_ - sw*sinPhi_;
        const double a = amplitude_;
        const double w = omega_;

        if (form_ == ComponentForm::sin)
        {
            return Signal(a*s, a*w*c, -a*w*w*s);
        }
        return Signal(a*(cosPhi_ - c), a*w*s, a*w*w*c);
    }
};

} // End namespace tankKinematics

#endif
