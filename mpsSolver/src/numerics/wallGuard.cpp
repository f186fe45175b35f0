// sloshingMPS: fluid particles stay inside the tank.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "wallGuard.hpp"

#include "parallelFor.hpp"

namespace mps
{

namespace
{

double dot(const vec3& a, const vec3& b)
{
    return a[0]*b[0] + a[1]*b[1] + a[2]*b[2];
}

} // namespace

std::size_t keepInsideTank(Particles& p, const TankShape& shape,
                           const tankKinematics::State& tank, double margin)
{
    return parallelSum<std::size_t>(p.size(), [&](std::size_t i) -> std::size_t
    {
        if (p.type[i] != ParticleType::fluid)
        {
            return 0;
        }
        const vec3 q0 = toVec3(tank.toTankFrame(tankKinematics::Vector(p.x[i], p.y[i], p.z[i])));
        vec3 q = q0;
        bool moved = false;
        // onto the plane it lies farthest beyond, then again if beyond
        // another: at an edge of the tank (normals 45 or 90 deg apart) the
        // second move keeps the first one's gain
        for (std::size_t pass = 0; pass < shape.planes().size(); ++pass)
        {
            const TankShape::Plane* worst = nullptr;
            double beyond = 0;
            for (const TankShape::Plane& f : shape.planes())
            {
                const double b = dot(f.normal, q) - f.offset - margin;
                if (b > beyond)
                {
                    beyond = b;
                    worst = &f;
                }
            }
            if (!worst)
            {
                break;
            }
            for (std::size_t k = 0; k < 3; ++k)
            {
                q[k] -= beyond*worst->normal[k];
            }
            moved = true;
        }
        if (!moved)
        {
            return 0;
        }
        // moved by the change of q turned into the lab: a 2D particle keeps
        // its plane exactly (the moves have no y component there)
        const vec3 dx =
            toVec3(tank.rotateToLab(tankKinematics::Vector(q[0] - q0[0], q[1] - q0[1], q[2] - q0[2])));
        p.x[i] += dx[0];
        p.y[i] += dx[1];
        p.z[i] += dx[2];

        const vec3 uWall = toVec3(tank.pointVelocity(toVector(q)));
        vec3 u{p.u[i] - uWall[0], p.v[i] - uWall[1], p.w[i] - uWall[2]};
        for (const TankShape::Plane& f : shape.planes())
        {
            if (dot(f.normal, q) - f.offset - margin < -1e-12*margin)
            {
                continue;   // not on this face's limit
            }
            const vec3 n = toVec3(tank.rotateToLab(toVector(f.normal)));
            const double un = dot(u, n);
            if (un > 0)
            {
                for (std::size_t k = 0; k < 3; ++k)
                {
                    u[k] -= un*n[k];
                }
            }
        }
        p.u[i] = u[0] + uWall[0];
        p.v[i] = u[1] + uWall[1];
        p.w[i] = u[2] + uWall[2];
        return 1;
    });
}

} // namespace mps
