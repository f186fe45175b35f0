// tankKinematics: small 3-vector and 3x3 tensor algebra.
//
// Only what the motion laws need, so that the library depends on the
// standard library alone and can be shared by the OpenFOAM and MPS solvers.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef tankKinematics_tankVector_H
#define tankKinematics_tankVector_H

#include <cmath>

namespace tankKinematics
{

const double pi = 3.14159265358979323846;

inline double degToRad(const double deg)
{
    return deg*(pi/180.0);
}


struct Vector
{
    double x;
    double y;
    double z;

    Vector()
    :
        x(0), y(0), z(0)
    {}

    Vector(const double vx, const double vy, const double vz)
    :
        x(vx), y(vy), z(vz)
    {}

    Vector& operator+=(const Vector& b)
    {
        x += b.x; y += b.y; z += b.z;
        return *this;
    }

    Vector& operator-=(const Vector& b)
    {
        x -= b.x; y -= b.y; z -= b.z;
        return *this;
    }

    Vector& operator*=(const double s)
    {
        x *= s; y *= s; z *= s;
        return *this;
    }
};


inline Vector operator+(const Vector& a, const Vector& b)
{
    return Vector(a.x + b.x, a.y + b.y, a.z + b.z);
}

inline Vector operator-(const Vector& a, const Vector& b)
{
    return Vector(a.x - b.x, a.y - b.y, a.z - b.z);
}

inline Vector operator-(const Vector& a)
{
    return Vector(-a.x, -a.y, -a.z);
}

inline Vector operator*(const double s, const Vector& a)
{
    return Vector(s*a.x, s*a.y, s*a.z);
}

inline Vector operator*(const Vector& a, const double s)
{
    return Vector(s*a.x, s*a.y, s*a.z);
}

inline Vector operator/(const Vector& a, const double s)
{
    return Vector(a.x/s, a.y/s, a.z/s);
}

inline double dot(const Vector& a, const Vector& b)
{
    return a.x*b.x + a.y*b.y + a.z*b.z;
}

inline Vector cross(const Vector& a, const Vector& b)
{
    return Vector
    (
        a.y*b.z - a.z*b.y,
        a.z*b.x - a.x*b.z,
        a.x*b.y - a.y*b.x
    );
}

inline double magSqr(const Vector& a)
{
    return dot(a, a);
}

inline double mag(const Vector& a)
{
    return std::sqrt(magSqr(a));
}

// Caller guarantees a non-zero vector (the factory rejects zero axes).
inline Vector normalised(const Vector& a)
{
    return a/mag(a);
}


// Row-major 3x3 tensor; component names follow OpenFOAM (xy = row x, col y).
struct Tensor
{
    double xx, xy, xz;
    double yx, yy, yz;
    double zx, zy, zz;

    // Identity, so that a default State is the identity map.
    Tensor()
    :
        xx(1), xy(0), xz(0),
        yx(0), yy(1), yz(0),
        zx(0), zy(0), zz(1)
    {}

    Tensor
    (
        const double txx, const double txy, const double txz,
        const double tyx, const double tyy, const double tyz,
        const double tzx, const double tzy, const double tzz
    )
    :
        xx(txx), xy(txy), xz(txz),
        yx(tyx), yy(tyy), yz(tyz),
        zx(tzx), zy(tzy), zz(tzz)
    {}

    static Tensor identity()
    {
        return Tensor();
    }

    static Tensor zero()
    {
        return Tensor(0, 0, 0, 0, 0, 0, 0, 0, 0);
    }

    Vector row(const int i) const
    {
        return
            i == 0 ? Vector(xx, xy, xz)
          : i == 1 ? Vector(yx, yy, yz)
          :          Vector(zx, zy, zz);
    }
};


inline Vector operator*(const Tensor& T, const Vector& v)
{
    return Vector
    (
        T.xx*v.x + T.xy*v.y + T.xz*v.z,
        T.yx*v.x + T.yy*v.y + T.yz*v.z,
        T.zx*v.x + T.zy*v.y + T.zz*v.z
    );
}

inline Tensor operator*(const Tensor& A, const Tensor& B)
{
    return Tensor
    (
        A.xx*B.xx + A.xy*B.yx + A.xz*B.zx,
        A.xx*B.xy + A.xy*B.yy + A.xz*B.zy,
        A.xx*B.xz + A.xy*B.yz + A.xz*B.zz,

        A.yx*B.xx + A.yy*B.yx + A.yz*B.zx,
        A.yx*B.xy + A.yy*B.yy + A.yz*B.zy,
        A.yx*B.xz + A.yy*B.yz + A.yz*B.zz,

        A.zx*B.xx + A.zy*B.yx + A.zz*B.zx,
        A.zx*B.xy + A.zy*B.yy + A.zz*B.zy,
        A.zx*B.xz + A.zy*B.yz + A.zz*B.zz
    );
}

inline Tensor operator+(const Tensor& A, const Tensor& B)
{
    return Tensor
    (
        A.xx + B.xx, A.xy + B.xy, A.xz + B.xz,
        A.yx + B.yx, A.yy + B.yy, A.yz + B.yz,
        A.zx + B.zx, A.zy + B.zy, A.zz + B.zz
    );
}

inline Tensor operator-(const Tensor& A, const Tensor& B)
{
    return Tensor
    (
        A.xx - B.xx, A.xy - B.xy, A.xz - B.xz,
        A.yx - B.yx, A.yy - B.yy, A.yz - B.yz,
        A.zx - B.zx, A.zy - B.zy, A.zz - B.zz
    );
}

inline Tensor operator*(const double s, const Tensor& A)
{
    return Tensor
    (
        s*A.xx, s*A.xy, s*A.xz,
        s*A.yx, s*A.yy, s*A.yz,
        s*A.zx, s*A.zy, s*A.zz
    );
}

inline Tensor transpose(const Tensor& A)
{
    return Tensor
    (
        A.xx, A.yx, A.zx,
        A.xy, A.yy, A.zy,
        A.xz, A.yz, A.zz
    );
}

inline double det(const Tensor& A)
{
    return
        A.xx*(A.yy*A.zz - A.yz*A.zy)
      - A.xy*(A.yx*A.zz - A.yz*A.zx)
      + A.xz*(A.yx*A.zy - A.yy*A.zx);
}

// Largest absolute component, for comparisons in tests and checks.
inline double maxAbs(const Tensor& A)
{
    const double c[9] =
        {A.xx, A.xy, A.xz, A.yx, A.yy, A.yz, A.zx, A.zy, A.zz};
    double m = 0;
    for (int i = 0; i < 9; ++i)
    {
        m = std::fmax(m, std::fabs(c[i]));
    }
    return m;
}

// Cross-product matrix: skew(a)*v == cross(a, v).
inline Tensor skew(const Vector& a)
{
    return Tensor
    (
        0,   -a.z,  a.y,
        a.z,  0,   -a.x,
       -a.y,  a.x,  0
    );
}

// Axial vector of the skew part of A (inverse of skew for skew tensors).
inline Vector vee(const Tensor& A)
{
    return 0.5*Vector(A.zy - A.yz, A.xz - A.zx, A.yx - A.xy);
}

inline Tensor outer(const Vector& a, const Vector& b)
{
    return Tensor
    (
        a.x*b.x, a.x*b.y, a.x*b.z,
        a.y*b.x, a.y*b.y, a.y*b.z,
        a.z*b.x, a.z*b.y, a.z*b.z
    );
}

// Rodrigues: rotation by angle (radians, right-hand rule) about the unit
// vector axis. An angle of exactly zero returns exactly the identity, which
// keeps every law's t = 0 state exact.
inline Tensor rotation(const Vector& unitAxis, const double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return c*Tensor::identity() + s*skew(unitAxis)
      + (1 - c)*outer(unitAxis, unitAxis);
}

} // End namespace tankKinematics

#endif
