// sloshingMPS: the explicit predictor.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "predictor.hpp"

#include "parallelFor.hpp"

namespace mps
{

Predictor::Predictor(const LaplacianModel& model, double nu, bool planar)
:
    model_(model),
    nu_(nu),
    planar_(planar)
{}

void Predictor::predict(Particles& particles, const NeighbourList& neighbours, double deltaT)
{
    Particles& p = particles;
    const double dt = deltaT;
    const double nu = nu_;
    const bool planar = planar_;
    velocityLaplacian(p, neighbours, model_, fluidOnly, allTypes, laplacianU_);
    const VectorField& lap = laplacianU_;
    parallelFor(p.size(), [&](std::size_t i)
    {
        if (p.type[i] != ParticleType::fluid)
        {
            return;
        }
        p.u[i] += dt*nu*lap.x[i];
        p.v[i] = planar ? 0.0 : p.v[i] + dt*nu*lap.y[i];
        p.w[i] += dt*nu*lap.z[i];
        p.x[i] += dt*p.u[i];
        p.y[i] += dt*p.v[i];
        p.z[i] += dt*p.w[i];
    });
}

} // namespace mps
