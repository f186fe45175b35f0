// sloshingMPS: the initial particle arrangement.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#include "particleGeneration.hpp"

#include "caseValidation.hpp"
#include "gate.hpp"
#include "parallelFor.hpp"
#include "tankShape.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mps
{

namespace
{

// Lattice cells along a length that need not be a multiple of l0.
int cellsAlong(double length, double l0)
{
    return std::max(1, static_cast<int>(std::lround(length/l0)));
}

} // namespace

Particles generateParticles(const CaseDescription& caseDescription)
{
    validate(caseDescription);
    const TankGeometry& tank = caseDescription.tank;
    const TankShape shape(tank);
    const Gate gate(caseDescription);
    const double l0 = tank.particleSpacing;
    const bool threeD = tank.dimension == 3;
    const double eps = 1e-6*l0;

    const int layers = boundaryLayers(caseDescription.numerics);
    const bool coverBySupport = caseDescription.numerics.dummyLayers < 0;
    const double radius = largestRadius(caseDescription.numerics);
    const int reach = static_cast<int>(std::ceil(radius));
    const int pad = std::max(layers, reach) + 1;

    const int nx = cellsAlong(tank.length, l0);
    const int ny = threeD ? cellsAlong(tank.breadth, l0) : 1;
    const int nz = static_cast<int>(std::ceil(tank.height/l0));
    const double ox = 0.5*(tank.length - nx*l0);
    const double oy = 0.5*(tank.breadth - ny*l0);

    const int nI = nx + 2*pad;
    const int nJ = threeD ? ny + 2*pad : 1;
    const int nK = nz + 2*pad;
    const int jPad = threeD ? pad : 0;

    auto xAt = [&](int i) { return ox + (i - pad + 0.5)*l0; };
    auto yAt = [&](int j) { return threeD ? oy + (j - jPad + 0.5)*l0 : 0.5*tank.breadth; };
    auto zAt = [&](int k) { return (k - pad + 0.5)*l0; };
    auto flat = [&](int i, int j, int k)
    {
        return static_cast<std::size_t>(i) + static_cast<std::size_t>(nI)
            *(static_cast<std::size_t>(j) + static_cast<std::size_t>(nJ)*static_cast<std::size_t>(k));
    };

    const std::size_t nPoints = static_cast<std::size_t>(nI)*nJ*nK;
    std::vector<double> distance(nPoints);
    parallelFor(static_cast<std::size_t>(nK), [&](std::size_t layer)
    {
        const int k = static_cast<int>(layer);
        for (int j = 0; j < nJ; ++j)
        {
            for (int i = 0; i < nI; ++i)
            {
                distance[flat(i, j, k)] = shape.layerDistance(xAt(i), yAt(j), zAt(k));
            }
        }
    });

    // Points within the largest support of some inside lattice point.
    std::vector<std::uint8_t> covered;
    if (coverBySupport)
    {
        covered.assign(nPoints, 0);
        struct Offset { int di, dj, dk; };
        std::vector<Offset> stencil;
        const int rj = threeD ? reach : 0;
        for (int dk = -reach; dk <= reach; ++dk)
            for (int dj = -rj; dj <= rj; ++dj)
                for (int di = -reach; di <= reach; ++di)
                {
                    const double r2 = di*di + dj*dj + dk*dk;
                    if (r2 < radius*radius - 1e-9)
                    {
                        stencil.push_back({di, dj, dk});
                    }
                }
        // Serial: marking is idempotent but a shared byte array is written.
        for (int k = 0; k < nK; ++k)
            for (int j = 0; j < nJ; ++j)
                for (int i = 0; i < nI; ++i)
                {
                    if (distance[flat(i, j, k)] >= -eps)
                    {
                        continue;
                    }
                    // a support ball clear of every face plane is inside
                    if (shape.faceDistance(xAt(i), yAt(j), zAt(k)) < -radius*l0)
                    {
                        continue;
                    }
                    for (const Offset& o : stencil)
                    {
                        const int ii = i + o.di, jj = j + o.dj, kk = k + o.dk;
                        if (ii >= 0 && ii < nI && jj >= 0 && jj < nJ && kk >= 0 && kk < nK)
                        {
                            covered[flat(ii, jj, kk)] = 1;
                        }
                    }
                }
    }

    Particles particles;
    for (int k = 0; k < nK; ++k)
    {
        for (int j = 0; j < nJ; ++j)
        {
            for (int i = 0; i < nI; ++i)
            {
                const std::size_t at = flat(i, j, k);
                const double d = distance[at];
                const double x = xAt(i), y = yAt(j), z = zAt(k);
                if (gate.inSlot(x, y, z))
                {
                    continue;
                }
                if (d < -eps)
                {
                    const bool inColumn = tank.columnLength <= 0 || x < tank.columnLength;
                    if (gate.contains(x, y, z))
                    {
                        particles.add(gate.wallLayer(x) ? ParticleType::wall : ParticleType::dummy,
                                      x, y, z);
                    }
                    else if (z > tank.columnBase && z < tank.columnBase + tank.fillDepth
                             && inColumn)
                    {
                        particles.add(ParticleType::fluid, x, y, z);
                    }
                }
                else if (shape.wallDistance(x, y, z) < l0 - eps)
                {
                    particles.add(ParticleType::wall, x, y, z);
                }
                else if (d < layers*l0 - eps || (coverBySupport && covered[at]))
                {
                    particles.add(ParticleType::dummy, x, y, z);
                }
            }
        }
    }
    return particles;
}

Particles initialParticles(const CaseDescription& caseDescription)
{
    const InitialSurface& surface = caseDescription.initialSurface;
    if (!surface.wavy)
    {
        return generateParticles(caseDescription);
    }
    // fill to the crest, then keep the fluid below the surface
    CaseDescription filled = caseDescription;
    filled.tank.fillDepth =
        std::min(caseDescription.tank.height, surface.originZ + std::abs(surface.amplitude));
    const Particles all = generateParticles(filled);
    Particles kept;
    for (std::size_t i = 0; i < all.size(); ++i)
    {
        if (all.type[i] != ParticleType::fluid || all.z[i] < surface.level(all.x[i]))
        {
            kept.add(all.type[i], all.x[i], all.y[i], all.z[i]);
        }
    }
    return kept;
}

} // namespace mps
