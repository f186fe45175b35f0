// SPDX-License-Identifier: GPL-3.0-or-later
#include "sensorSampling.hpp"

#include <cmath>
#include <limits>

namespace mps
{

double sensorKernel(double r, double re)
{
    return r < re ? re/(0.85*r + 0.15*re) - 1 : 0;
}

double samplePressure(const Particles& particles, const vec3& point, double radius)
{
    const double radius2 = radius*radius;
    double weighted = 0;
    double weights = 0;
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] == ParticleType::dummy)
        {
            continue;
        }
        const double dx = particles.x[i] - point[0];
        const double dy = particles.y[i] - point[1];
        const double dz = particles.z[i] - point[2];
        const double r2 = dx*dx + dy*dy + dz*dz;
        if (r2 >= radius2)
        {
            continue;
        }
        const double w = sensorKernel(std::sqrt(r2), radius);
        weighted += w*particles.p[i];
        weights += w;
    }
    return weights > 0 ? weighted/weights : 0;
}

double sampleElevation
(
    const Particles& particles,
    double x,
    double y,
    double halfWidth,
    double stillLevel,
    int dimension
)
{
    double top = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        if (particles.type[i] != ParticleType::fluid)
        {
            continue;
        }
        if (std::fabs(particles.x[i] - x) > halfWidth)
        {
            continue;
        }
        if (dimension == 3 && std::fabs(particles.y[i] - y) > halfWidth)
        {
            continue;
        }
        top = std::fmax(top, particles.z[i]);
    }
    return std::isfinite(top) ? top - stillLevel : -stillLevel;
}

} // namespace mps
