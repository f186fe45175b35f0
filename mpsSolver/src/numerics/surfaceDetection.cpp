// sloshingMPS: free-surface detection.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "surfaceDetection.hpp"

#include "operators.hpp"
#include "parallelFor.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace mps
{

void detectSurface(const Particles& particles, const NeighbourList& neighbours,
                   const LatticeReference& ref, const SurfaceCriteria& criteria,
                   const std::vector<double>& n, std::vector<std::uint8_t>& surface)
{
    surface.resize(particles.size());
    const GradientModel model = GradientModel::from(ref);
    const double lower = criteria.lowerThreshold*criteria.n0;
    const double upper = criteria.upperThreshold*criteria.n0;
    const double alpha = criteria.vectorRatio*criteria.flatSurfaceVector;
    parallelFor(particles.size(), [&](std::size_t i)
    {
        if (particles.type[i] == ParticleType::dummy)
        {
            surface[i] = 0;
            return;
        }
        bool isSurface = false;
        if (n[i] < lower)
        {
            isSurface = true;
        }
        else if (n[i] <= upper)
        {
            const auto F = surfaceVector(particles, neighbours, model, i);
            isSurface = std::sqrt(F[0]*F[0] + F[1]*F[1] + F[2]*F[2]) > alpha;
        }
        surface[i] = isSurface ? 1 : 0;
    });
}

void markWetWalls(const Particles& particles, const NeighbourList& neighbours, double radius,
                  std::vector<std::uint8_t>& surface)
{
    const Particles& p = particles;
    const double r2max = radius*radius;
    parallelFor(p.size(), [&](std::size_t i)
    {
        if (p.type[i] != ParticleType::wall)
        {
            return;
        }
        bool wet = false;
        for (std::size_t k = neighbours.begin(i); k < neighbours.end(i) && !wet; ++k)
        {
            const std::size_t j = static_cast<std::size_t>(neighbours.neighbour(k));
            if (p.type[j] != ParticleType::fluid)
            {
                continue;
            }
            const double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i], dz = p.z[j] - p.z[i];
            wet = dx*dx + dy*dy + dz*dz < r2max;
        }
        surface[i] = wet ? 0 : 1;
    });
}

std::size_t updateSurface(Particles& particles, const NeighbourList& neighbours,
                          const LatticeReference& ref, const SurfaceCriteria& criteria)
{
    numberDensity(particles, neighbours, ref.numberDensityRadius, particles.numberDensity);
    detectSurface(particles, neighbours, ref, criteria, particles.numberDensity,
                  particles.surface);
    markWetWalls(particles, neighbours, ref.numberDensityRadius, particles.surface);
    const std::vector<std::uint8_t>& surface = particles.surface;
    return parallelSum<std::size_t>(particles.size(), [&](std::size_t i)
    {
        return surface[i];
    });
}

double surfacePressure(const Particles& particles, const NeighbourList& neighbours,
                       const GradientModel& model, std::size_t i, double rho,
                       double spacing, const vec3& gravity)
{
    const auto F = surfaceVector(particles, neighbours, model, i);
    const double length = std::sqrt(F[0]*F[0] + F[1]*F[1] + F[2]*F[2]);
    if (!(length > 1e-12))
    {
        return 0;  // alone: no side is the surface
    }
    const double apparent = (particles.ax[i] - gravity[0])*F[0]
        + (particles.ay[i] - gravity[1])*F[1] + (particles.az[i] - gravity[2])*F[2];
    return std::max(0.0, 0.5*rho*spacing*apparent/length);
}

} // namespace mps
