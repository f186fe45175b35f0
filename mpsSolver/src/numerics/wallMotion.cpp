// sloshingMPS: walls and dummies moved with the tank.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "wallMotion.hpp"

#include "parallelFor.hpp"

namespace mps
{

WallMotion::WallMotion(const CaseDescription& caseDescription)
:
    gate_(caseDescription),
    moves_(caseDescription.motion || gate_.active())
{}

void WallMotion::place(Particles& particles, double t, const tankKinematics::State& tank) const
{
    if (!moves_)
    {
        return;
    }
    Particles& p = particles;
    // The gate rises along the tank's z axis. Its particles carry the
    // tank's velocity only: the lift is tangential to the plate, and given
    // to its particles it would drag the water along over the whole kernel
    // (re = 4 l0) instead of a thin boundary layer; at 5-8 m/s that drag
    // threw a jet ahead of the instantaneous release (README).
    const double lift = gate_.lift(t);
    parallelFor(p.size(), [&](std::size_t i)
    {
        if (p.type[i] == ParticleType::fluid)
        {
            return;
        }
        const bool onGate = gate_.contains(p.x0[i], p.y0[i], p.z0[i]);
        const tankKinematics::Vector built(p.x0[i], p.y0[i], p.z0[i] + (onGate ? lift : 0.0));
        const tankKinematics::Vector x = tank.transform(built);
        const tankKinematics::Vector u = tank.pointVelocity(built);
        p.x[i] = x.x;
        p.y[i] = x.y;
        p.z[i] = x.z;
        p.u[i] = u.x;
        p.v[i] = u.y;
        p.w[i] = u.z;
    });
}

} // namespace mps
