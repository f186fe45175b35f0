// tankKinematics: a scalar signal with its first two time derivatives.
//
// Every law is built from scalar signals (a displacement along a direction,
// an angle about an axis); carrying the derivatives along keeps velocity and
// acceleration analytic rather than differenced.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_motionSignal_H
#define tankKinematics_motionSignal_H

#include "tankVector.H"

namespace tankKinematics
{

struct Signal
{
    double value;
    double rate;        // d value/dt
    double accel;       // d^2 value/dt^2

    Signal()
    :
        value(0), rate(0), accel(0)
    {}

    Signal(const double v, const double r, const double a)
    :
        value(v), rate(r), accel(a)
    {}
};


inline Signal operator+(const Signal& a, const Signal& b)
{
    return Signal(a.value + b.value, a.rate + b.rate, a.accel + b.accel);
}

inline Signal operator*(const double s, const Signal& a)
{
    return Signal(s*a.value, s*a.rate, s*a.accel);
}

// Product rule, exact to second order.
inline Signal operator*(const Signal& a, const Signal& b)
{
    return Signal
    (
        a.value*b.value,
        a.rate*b.value + a.value*b.rate,
        a.accel*b.value + 2*a.rate*b.rate + a.value*b.accel
    );
}


// Smooth start r(t) = (1 - cos(pi t/T))/2 for t < T, 1 from T on.
// r(0) = r'(0) = 0 and r(T) = 1, r'(T) = 0, so a ramped signal starts
// with zero value and velocity and joins the unramped one with continuous
// velocity. r''(T-) = -pi^2/(2 T^2) while r'' = 0 after T: the ramped
// acceleration steps up at t = T by pi^2/(2 T^2) s(T) unless s(T) = 0.
// T <= 0 means no ramp. Intended for t >= 0.
inline Signal rampSignal(const double t, const double T)
{
    if (!(T > 0) || t >= T)
    {
        return Signal(1, 0, 0);
    }
    const double k = pi/T;
    return Signal
    (
        0.5*(1 - std::cos(k*t)),
        0.5*k*std::sin(k*t),
        0.5*k*k*std::cos(k*t)
    );
}

} // End namespace tankKinematics

#endif
