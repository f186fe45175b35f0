// sloshingMPS: the collision model.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "collision.hpp"

#include "operators.hpp"
#include "parallelFor.hpp"

#include <cmath>

namespace mps
{

std::size_t collide(Particles& particles, const NeighbourList& neighbours,
                    const CollisionModel& model, double dt)
{
    const std::size_t n = particles.size();
    if (!(model.distance > 0))
    {
        return 0;
    }
    VectorField du;
    du.assign(n, 0.0);
    const double r2max = model.distance*model.distance;
    const double e = model.restitution;
    const std::size_t pairs = parallelSum<std::size_t>(n, [&](std::size_t i)
    {
        std::size_t count = 0;
        if (particles.type[i] != ParticleType::fluid)
        {
            return count;
        }
        double dx = 0, dy = 0, dz = 0;
        for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k)
        {
            const std::size_t j = static_cast<std::size_t>(neighbours.neighbour(k));
            const double rx = particles.x[j] - particles.x[i];
            const double ry = particles.y[j] - particles.y[i];
            const double rz = particles.z[j] - particles.z[i];
            const double r2 = rx*rx + ry*ry + rz*rz;
            if (r2 >= r2max || r2 == 0)
            {
                continue;
            }
            const double r = std::sqrt(r2);
            const double nx = rx/r, ny = ry/r, nz = rz/r;
            const double w = (particles.u[i] - particles.u[j])*nx
                + (particles.v[i] - particles.v[j])*ny
                + (particles.w[i] - particles.w[j])*nz;
            if (w <= 0)
            {
                continue;
            }
            const double share = particles.type[j] == ParticleType::fluid ? 0.5*(1 + e) : 1 + e;
            dx -= share*w*nx;
            dy -= share*w*ny;
            dz -= share*w*nz;
            ++count;
        }
        du.x[i] = dx;
        du.y[i] = dy;
        du.z[i] = dz;
        return count;
    });

    parallelFor(n, [&](std::size_t i)
    {
        particles.u[i] += du.x[i];
        particles.v[i] += du.y[i];
        particles.w[i] += du.z[i];
        particles.x[i] += dt*du.x[i];
        particles.y[i] += dt*du.y[i];
        particles.z[i] += dt*du.z[i];
    });
    return pairs;
}

} // namespace mps
