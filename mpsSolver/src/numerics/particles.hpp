// sloshingMPS: the particle store.
//
// Structure of arrays: one contiguous array per field, indexed by particle.
// Vectors are stored as three component arrays so that hot loops stream
// through memory; in 2D the y components stay at the plane y = breadth/2.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mps
{

// fluid: moves, pressure solved; wall: moves with the tank, pressure solved;
// dummy: moves with the tank, pressure not solved (fills the wall kernel).
enum class ParticleType : std::uint8_t { fluid = 0, wall = 1, dummy = 2 };

struct Particles
{
    // position and velocity (lab frame)
    std::vector<double> x, y, z;
    std::vector<double> u, v, w;
    // fluid: the acceleration over the last step, (u^(n+1) - u^n)/dt, whose
    // apparent gravity a - g sets a surface particle's pressure
    std::vector<double> ax, ay, az;
    std::vector<double> p;               // pressure, gauge (0 at the free surface)
    std::vector<double> numberDensity;   // n_i, eq. (4)
    std::vector<ParticleType> type;
    std::vector<std::uint8_t> surface;   // 1: free-surface particle (Dirichlet)
    // position as built (tank frame): walls and dummies move as the motion
    // law's transformation of it, and sensors are attached in this frame
    std::vector<double> x0, y0, z0;

    std::size_t size() const { return x.size(); }

    void resize(std::size_t n)
    {
        for (auto* f : {&x, &y, &z, &u, &v, &w, &ax, &ay, &az, &p, &numberDensity, &x0, &y0, &z0})
        {
            f->resize(n, 0.0);
        }
        type.resize(n, ParticleType::fluid);
        surface.resize(n, 0);
    }

    void add(ParticleType t, double px, double py, double pz)
    {
        const std::size_t i = size();
        resize(i + 1);
        x[i] = x0[i] = px;
        y[i] = y0[i] = py;
        z[i] = z0[i] = pz;
        type[i] = t;
    }
};

} // namespace mps
