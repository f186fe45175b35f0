// sloshingMPS: the MPS particle-interaction models.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "operators.hpp"

#include "kernel.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{

namespace
{

// Calls f(j, dx, dy, dz, r2) for the neighbours j of i closer than radius
// whose type is in sources; (dx, dy, dz) = r_j - r_i.
template<class F>
inline void forNeighbours(const Particles& particles, const NeighbourList& neighbours,
                          std::size_t i, double radius, TypeMask sources, F&& f)
{
    const double r2max = radius*radius;
    const double xi = particles.x[i], yi = particles.y[i], zi = particles.z[i];
    for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k)
    {
        const std::size_t j = static_cast<std::size_t>(neighbours.neighbour(k));
        if (!inMask(sources, particles.type[j]))
        {
            continue;
        }
        const double dx = particles.x[j] - xi;
        const double dy = particles.y[j] - yi;
        const double dz = particles.z[j] - zi;
        const double r2 = dx*dx + dy*dy + dz*dz;
        if (r2 < r2max && r2 > 0)
        {
            f(j, dx, dy, dz, r2);
        }
    }
}

inline std::ptrdiff_t signedSize(const Particles& particles)
{
    return static_cast<std::ptrdiff_t>(particles.size());
}

} // namespace

void numberDensity(const Particles& particles, const NeighbourList& neighbours,
                   double radius, std::vector<double>& n)
{
    n.resize(particles.size());
    const std::ptrdiff_t size = signedSize(particles);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        const std::size_t i = static_cast<std::size_t>(ii);
        double sum = 0;
        // Coincident particles (r = 0) still count: W(0) is finite.
        const double r2max = radius*radius;
        for (std::size_t k = neighbours.begin(i); k < neighbours.end(i); ++k)
        {
            const std::size_t j = static_cast<std::size_t>(neighbours.neighbour(k));
            const double dx = particles.x[j] - particles.x[i];
            const double dy = particles.y[j] - particles.y[i];
            const double dz = particles.z[j] - particles.z[i];
            const double r2 = dx*dx + dy*dy + dz*dz;
            if (r2 < r2max)
            {
                sum += kernelWeight(std::sqrt(r2), radius);
            }
        }
        n[i] = sum;
    }
}

void laplacian(const Particles& particles, const NeighbourList& neighbours,
               const LaplacianModel& model, const std::vector<double>& phi,
               TypeMask targets, TypeMask sources, std::vector<double>& out)
{
    out.resize(particles.size());
    const std::ptrdiff_t size = signedSize(particles);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!inMask(targets, particles.type[i]))
        {
            continue;
        }
        double sum = 0;
        forNeighbours(particles, neighbours, i, model.radius, sources,
            [&](std::size_t j, double, double, double, double r2)
            {
                sum += (phi[j] - phi[i])*kernelWeight(std::sqrt(r2), model.radius);
            });
        out[i] = model.coefficient*sum;
    }
}

void velocityLaplacian(const Particles& particles, const NeighbourList& neighbours,
                       const LaplacianModel& model, TypeMask targets, TypeMask sources,
                       VectorField& out)
{
    const std::size_t n = particles.size();
    out.x.resize(n);
    out.y.resize(n);
    out.z.resize(n);
    const std::ptrdiff_t size = signedSize(particles);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!inMask(targets, particles.type[i]))
        {
            continue;
        }
        double sx = 0, sy = 0, sz = 0;
        forNeighbours(particles, neighbours, i, model.radius, sources,
            [&](std::size_t j, double, double, double, double r2)
            {
                const double w = kernelWeight(std::sqrt(r2), model.radius);
                sx += (particles.u[j] - particles.u[i])*w;
                sy += (particles.v[j] - particles.v[i])*w;
                sz += (particles.w[j] - particles.w[i])*w;
            });
        out.x[i] = model.coefficient*sx;
        out.y[i] = model.coefficient*sy;
        out.z[i] = model.coefficient*sz;
    }
}

void pressureGradient(const Particles& particles, const NeighbourList& neighbours,
                      const GradientModel& model, const std::vector<double>& p,
                      TypeMask targets, const std::vector<std::uint8_t>& sources,
                      const std::vector<std::uint8_t>* relative, VectorField& out)
{
    const std::size_t n = particles.size();
    out.x.resize(n);
    out.y.resize(n);
    out.z.resize(n);
    const std::ptrdiff_t size = signedSize(particles);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!inMask(targets, particles.type[i]))
        {
            continue;
        }
        double pRef = p[i];
        if (!relative || !(*relative)[i])
        {
            forNeighbours(particles, neighbours, i, model.radius, allTypes,
                [&](std::size_t j, double, double, double, double)
                {
                    if (sources[j])
                    {
                        pRef = std::min(pRef, p[j]);
                    }
                });
        }
        double gx = 0, gy = 0, gz = 0;
        forNeighbours(particles, neighbours, i, model.radius, allTypes,
            [&](std::size_t j, double dx, double dy, double dz, double r2)
            {
                if (!sources[j])
                {
                    return;
                }
                const double s = (p[j] - pRef)/r2*kernelWeight(std::sqrt(r2), model.radius);
                gx += s*dx;
                gy += s*dy;
                gz += s*dz;
            });
        out.x[i] = model.coefficient*gx;
        out.y[i] = model.coefficient*gy;
        out.z[i] = model.coefficient*gz;
    }
}

void pressureGradient(const Particles& particles, const NeighbourList& neighbours,
                      const GradientModel& model, const std::vector<double>& p,
                      TypeMask targets, TypeMask sources, VectorField& out)
{
    std::vector<std::uint8_t> flags(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i)
    {
        flags[i] = inMask(sources, particles.type[i]) ? 1 : 0;
    }
    pressureGradient(particles, neighbours, model, p, targets, flags, nullptr, out);
}

void velocityDivergence(const Particles& particles, const NeighbourList& neighbours,
                        const GradientModel& model, TypeMask targets, TypeMask sources,
                        std::vector<double>& out)
{
    out.resize(particles.size());
    const std::ptrdiff_t size = signedSize(particles);
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < size; ++ii)
    {
        const std::size_t i = static_cast<std::size_t>(ii);
        if (!inMask(targets, particles.type[i]))
        {
            continue;
        }
        double sum = 0;
        forNeighbours(particles, neighbours, i, model.radius, sources,
            [&](std::size_t j, double dx, double dy, double dz, double r2)
            {
                const double du = particles.u[j] - particles.u[i];
                const double dv = particles.v[j] - particles.v[i];
                const double dw = particles.w[j] - particles.w[i];
                sum += (du*dx + dv*dy + dw*dz)/r2*kernelWeight(std::sqrt(r2), model.radius);
            });
        out[i] = model.coefficient*sum;
    }
}

std::array<double, 3> surfaceVector(const Particles& particles, const NeighbourList& neighbours,
                                    const GradientModel& model, std::size_t i)
{
    double fx = 0, fy = 0, fz = 0;
    forNeighbours(particles, neighbours, i, model.radius, allTypes,
        [&](std::size_t, double dx, double dy, double dz, double r2)
        {
            const double r = std::sqrt(r2);
            const double s = kernelWeight(r, model.radius)/r;
            fx -= s*dx;
            fy -= s*dy;
            fz -= s*dz;
        });
    return {model.coefficient*fx, model.coefficient*fy, model.coefficient*fz};
}

} // namespace mps
