// sloshingMPS: the neighbour lists of a step.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "stepNeighbours.hpp"

#include "parallelFor.hpp"

#include <algorithm>
#include <cmath>

namespace mps
{

double neighbourSkin(double speed, double gravity, double deltaT, double spacing)
{
    return std::clamp(2.5*(speed + gravity*deltaT)*deltaT, 0.2*spacing, spacing);
}

StepNeighbours::StepNeighbours(const LatticeReference& reference)
:
    numberDensityRadius_(reference.numberDensityRadius),
    laplacianRadius_(reference.laplacianRadius)
{}

void StepNeighbours::build(const Particles& particles, double skin)
{
    skin_ = skin;
    const double radius = std::max(numberDensityRadius_, laplacianRadius_) + skin_;
    cells_.build(particles, 0.5*radius);  // see NeighbourList::build
    if (separateNear())
    {
        all_.build(particles, cells_, radius, near_, numberDensityRadius_ + skin_);
    }
    else
    {
        all_.build(particles, cells_, radius);
    }
    xBuilt_ = particles.x;
    yBuilt_ = particles.y;
    zBuilt_ = particles.z;
}

bool StepNeighbours::rebuildIfOutrun(const Particles& particles)
{
    if (!(2.0*largestDisplacementSinceBuild(particles) > skin_))
    {
        return false;
    }
    build(particles, skin_);
    return true;
}

double StepNeighbours::largestDisplacementSinceBuild(const Particles& particles) const
{
    const double d2 = parallelMax(particles.size(), 0.0, [&](std::size_t i)
    {
        const double dx = particles.x[i] - xBuilt_[i];
        const double dy = particles.y[i] - yBuilt_[i];
        const double dz = particles.z[i] - zBuilt_[i];
        return dx*dx + dy*dy + dz*dz;
    });
    return std::sqrt(d2);
}

} // namespace mps
