// sloshingMPS: the acceleration of the fluid over a step.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "stepAcceleration.hpp"

#include "parallelFor.hpp"

namespace mps
{

void StepAcceleration::begin(const Particles& particles)
{
    uStart_.x = particles.u;
    uStart_.y = particles.v;
    uStart_.z = particles.w;
}

void StepAcceleration::end(Particles& particles, double deltaT) const
{
    Particles& p = particles;
    const double dt = deltaT;
    const VectorField& u0 = uStart_;
    parallelFor(p.size(), [&](std::size_t i)
    {
        if (p.type[i] == ParticleType::fluid)
        {
            p.ax[i] = (p.u[i] - u0.x[i])/dt;
            p.ay[i] = (p.v[i] - u0.y[i])/dt;
            p.az[i] = (p.w[i] - u0.z[i])/dt;
        }
    });
}

} // namespace mps
