// sloshingMPS: the choice of the time step.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "timeStep.hpp"

#include "parallelFor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mps
{

TimeStepControl TimeStepControl::from(const CaseDescription& caseDescription, double lambda)
{
    const Control& c = caseDescription.control;
    TimeStepControl t;
    t.adjustTimeStep = c.adjustTimeStep;
    t.fixedDeltaT = c.deltaT;
    t.maxCo = c.adjustTimeStep ? std::min(c.maxCo, caseDescription.numerics.maxCo) : c.maxCo;
    t.surfaceMaxCo = c.adjustTimeStep
        ? std::max(t.maxCo, std::min(c.maxCo, caseDescription.numerics.surfaceMaxCo))
        : t.maxCo;
    t.maxDeltaT = c.maxDeltaT > 0 ? c.maxDeltaT : 1e300;
    t.spacing = caseDescription.tank.particleSpacing;
    const vec3& g = caseDescription.gravity;
    t.gravity = std::sqrt(g[0]*g[0] + g[1]*g[1] + g[2]*g[2]);
    const double nu = caseDescription.water.nu;
    t.viscousLimit = nu > 0 ? lambda/(4.0*caseDescription.tank.dimension*nu) : 1e300;
    return t;
}

namespace
{

// the positive root of |g| dt^2 + u dt - co l0 = 0, in a form that does not
// cancel
double courantStep(double u, double co, double spacing, double gravity)
{
    const double travel = co*spacing;
    const double denominator = u + std::sqrt(u*u + 4.0*gravity*travel);
    return denominator > 0 ? 2.0*travel/denominator : std::numeric_limits<double>::infinity();
}

} // namespace

double chooseDeltaT(const TimeStepControl& control, double uMax, double uSurface,
                    double previousDeltaT, double maxStep)
{
    if (!(maxStep > 0))
    {
        throw std::invalid_argument("chooseDeltaT: maxStep must be positive");
    }
    if (!control.adjustTimeStep)
    {
        return std::min(control.fixedDeltaT, maxStep);
    }
    double dt = std::min
    (
        courantStep(uMax, control.maxCo, control.spacing, control.gravity),
        courantStep(uSurface, control.surfaceMaxCo, control.spacing, control.gravity)
    );
    dt = std::min({dt, control.maxDeltaT, control.viscousLimit, maxStep});
    if (previousDeltaT > 0)
    {
        dt = std::min(dt, control.maxGrowth*previousDeltaT);
    }
    return dt;
}

LargestSpeeds largestSpeeds(const Particles& particles)
{
    const Particles& p = particles;
    return parallelReduce(p.size(), LargestSpeeds{},
        [&](std::size_t i, LargestSpeeds& s)
        {
            const double s2 = p.u[i]*p.u[i] + p.v[i]*p.v[i] + p.w[i]*p.w[i];
            if (p.type[i] == ParticleType::fluid && p.surface[i])
            {
                s.u2Surface = std::max(s.u2Surface, s2);
            }
            else
            {
                s.u2 = std::max(s.u2, s2);
            }
        },
        [](const LargestSpeeds& a, const LargestSpeeds& b)
        {
            return LargestSpeeds{std::max(a.u2, b.u2), std::max(a.u2Surface, b.u2Surface)};
        });
}

namespace
{

struct SpeedSum
{
    double sum = 0;
    double max = 0;
    std::size_t count = 0;
};

} // namespace

FluidSpeeds fluidSpeeds(const Particles& particles)
{
    const Particles& p = particles;
    const SpeedSum s = parallelReduce(p.size(), SpeedSum{},
        [&](std::size_t i, SpeedSum& partial)
        {
            if (p.type[i] == ParticleType::fluid)
            {
                const double speed = std::sqrt(p.u[i]*p.u[i] + p.v[i]*p.v[i] + p.w[i]*p.w[i]);
                partial.max = std::max(partial.max, speed);
                partial.sum += speed;
                ++partial.count;
            }
        },
        [](const SpeedSum& a, const SpeedSum& b)
        {
            return SpeedSum{a.sum + b.sum, std::max(a.max, b.max), a.count + b.count};
        });
    return FluidSpeeds{s.count > 0 ? s.sum/static_cast<double>(s.count) : 0.0, s.max};
}

} // namespace mps
