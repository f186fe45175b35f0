// tankKinematics: interpolating cubic spline with not-a-knot end conditions.
//
// Not-a-knot (third derivative continuous at the second and the
// second-to-last knot) rather than natural: a natural spline forces zero
// second derivative at the ends, i.e. a wrong tank acceleration at t = 0
// whenever the recorded motion starts accelerating. Not-a-knot reproduces
// cubic polynomials exactly and converges as h^4, h^3, h^2 in value,
// first and second derivative. The spline is C2, so velocity and
// acceleration taken from it are continuous.
//
// Outside [x_0, x_n-1] the end cubic pieces are continued.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_cubicSpline_H
#define tankKinematics_cubicSpline_H

#include "motionSignal.H"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace tankKinematics
{

class CubicSpline
{
    std::vector<double> x_;
    std::vector<double> y_;
    std::vector<double> M_;     // second derivatives at the knots

public:

    static const std::size_t minPoints = 4;

    CubicSpline()
    {}

    // Knots x strictly increasing, at least minPoints of them.
    // Throws std::invalid_argument otherwise.
    CubicSpline(const std::vector<double>& x, const std::vector<double>& y)
    :
        x_(x),
        y_(y),
        M_(x.size(), 0.0)
    {
        const std::size_t n = x_.size();
        if (n < minPoints || y_.size() != n)
        {
            throw std::invalid_argument
            (
                "tankKinematics::CubicSpline: needs at least 4 points"
            );
        }
        for (std::size_t i = 1; i < n; ++i)
        {
            if (!(x_[i] > x_[i-1]))
            {
                throw std::invalid_argument
                (
                    "tankKinematics::CubicSpline: knots must increase strictly"
                );
            }
        }

        std::vector<double> h(n - 1);
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
            h[i] = x_[i+1] - x_[i];
        }

        // Interior continuity of the first derivative, for i = 1..n-2:
        //   h[i-1] M[i-1] + 2 (h[i-1] + h[i]) M[i] + h[i] M[i+1] = r[i].
        // Not-a-knot gives M[0] and M[n-1] in terms of their two
        // neighbours; substituting them leaves a tridiagonal system in
        // M[1..n-2] (size m = n - 2 >= 2).
        const std::size_t m = n - 2;
        std::vector<double> a(m), b(m), c(m), r(m);
        for (std::size_t k = 0; k < m; ++k)
        {
            const std::size_t i = k + 1;
            a[k] = h[i-1];
            b[k] = 2*(h[i-1] + h[i]);
            c[k] = h[i];
            r[k] =
                6*((y_[i+1] - y_[i])/h[i] - (y_[i] - y_[i-1])/h[i-1]);
        }

        // M[0] = ((h0 + h1) M[1] - h0 M[2])/h1
        {
            const double h0 = h[0];
            const double h1 = h[1];
            b[0] = (h0 + h1)*(h0 + 2*h1)/h1;
            c[0] = (h1*h1 - h0*h0)/h1;
            a[0] = 0;
        }
        // M[n-1] = ((hp + hq) M[n-2] - hq M[n-3])/hp, hp = h[n-3], hq = h[n-2]
        {
            const double hp = h[n-3];
            const double hq = h[n-2];
            a[m-1] = (hp*hp - hq*hq)/hp;
            b[m-1] = (hp + hq)*(2*hp + hq)/hp;
            c[m-1] = 0;
        }

        // Thomas algorithm; the system is diagonally dominant.
        for (std::size_t k = 1; k < m; ++k)
        {
            const double f = a[k]/b[k-1];
            b[k] -= f*c[k-1];
            r[k] -= f*r[k-1];
        }
        M_[m] = r[m-1]/b[m-1];
        for (std::size_t k = m - 1; k-- > 0;)
        {
            M_[k+1] = (r[k] - c[k]*M_[k+2])/b[k];
        }

        M_[0] = ((h[0] + h[1])*M_[1] - h[0]*M_[2])/h[1];
        M_[n-1] =
            ((h[n-3] + h[n-2])*M_[n-2] - h[n-2]*M_[n-3])/h[n-3];
    }

    std::size_t size() const { return x_.size(); }
    double xMin() const { return x_.front(); }
    double xMax() const { return x_.back(); }

    // Value, first and second derivative at t.
    Signal operator()(const double t) const
    {
        const std::size_t n = x_.size();
        // Interval i with x_i <= t < x_i+1, clamped to the end pieces.
        std::size_t i = static_cast<std::size_t>
        (
            std::upper_bound(x_.begin(), x_.end(), t) - x_.begin()
        );
        i = (i == 0) ? 0 : i - 1;
        if (i > n - 2) i = n - 2;

        const double h = x_[i+1] - x_[i];
        const double A = (x_[i+1] - t)/h;
        const double B = (t - x_[i])/h;
        const double Mi = M_[i];
        const double Mj = M_[i+1];

        return Signal
        (
            A*y_[i] + B*y_[i+1]
          + ((A*A*A - A)*Mi + (B*B*B - B)*Mj)*h*h/6,

            (y_[i+1] - y_[i])/h
          + (-(3*A*A - 1)*Mi + (3*B*B - 1)*Mj)*h/6,

            A*Mi + B*Mj
        );
    }
};

} // End namespace tankKinematics

#endif
