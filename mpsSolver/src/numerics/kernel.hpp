// sloshingMPS: the improved MPS kernel, paper eq. (3).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace mps
{

// W(r) = re/(0.85 r + 0.15 re) - 1 for r < re, else 0. Finite at r = 0
// (W(0) = 1/0.15 - 1), which keeps close pairs from producing runaway
// weights.
inline double kernelWeight(double r, double re)
{
    return r < re ? re/(0.85*r + 0.15*re) - 1.0 : 0.0;
}

} // namespace mps
