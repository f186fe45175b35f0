// sloshingMPS: the pressure Poisson equation, paper eq. (8).
//
//   <lap p>_i = (1 - gamma) rho/dt <div u*>_i - gamma rho/dt^2 (n*_i - n0)/n0
//
// with the Laplacian of eq. (6), for the fluid and wall particles that are
// not free-surface particles (the unknowns). Boundary treatment:
//   - surface particles (fluid or wall) are Dirichlet, p = 0: their term
//     -p_i W stays on the diagonal, p_j W moves to the right-hand side as 0;
//   - dummy particles are left out of the sum altogether, which is the same
//     as giving each the pressure of the particle whose row it appears in:
//     a zero-gradient (Neumann) condition behind the wall layer.
// With the sign reversed the matrix, 2D/(n0 lambda) (sum_j W_ij on the
// diagonal, -W_ij off it), is symmetric and weakly diagonally dominant; it
// is positive definite on every connected cluster of unknowns that touches
// a Dirichlet particle. A cluster that touches none (a closed pocket of
// water, a completely full tank) would leave the pressure undetermined up to
// a constant. Only there a weak compressibility is added, from
// (1/c^2) dp/dt = -rho div u with c the speed of sound: 1/(c dt)^2 on the
// diagonal and p_old/(c dt)^2 on the right-hand side, so the system stays
// positive definite and the pressure level of such a cluster follows its
// compression instead of drifting. It has no effect on clusters with a free
// surface.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "caseDescription.hpp"
#include "neighbourSearch.hpp"
#include "operators.hpp"
#include "particles.hpp"

#include <Eigen/Sparse>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace mps
{

struct PressureSolverSettings
{
    enum class Preconditioner { incompleteCholesky, diagonal };

    double tolerance = 1e-8;   // relative residual |b - A p|/|b|
    int maxIterations = 2000;
    Preconditioner preconditioner = Preconditioner::incompleteCholesky;
    double soundSpeed = 1500;  // m/s, of the closed-cluster compressibility
    // Negative pressures (suction) can be set to 0 after the solve. Off:
    // the p - p_min gradient is repulsive whatever the sign, so suction does
    // not cause the tensile clumping clamping is usually meant to avoid.
    bool clampNegative = false;

    // Throws std::invalid_argument on an unknown preconditioner name or a
    // non-positive tolerance or iteration limit.
    static PressureSolverSettings from(const MpsNumerics& numerics);
};

struct PressureSolveReport
{
    std::size_t unknowns = 0;
    std::size_t closedUnknowns = 0;  // unknowns in clusters without a free surface
    int iterations = 0;
    double initialResidual = 0;      // |b - A p_old|/|b|
    double finalResidual = 0;        // |b - A p|/|b|
    bool converged = true;
};

// The right-hand side of eq. (8) and what it needs.
struct PressureSource
{
    double rho = 1000;
    double deltaT = 0;
    double sourceBlending = 0.01;           // gamma
    double n0 = 0;                          // at numberDensityRadius
    // The density term acts only where n* >= this (the upper free-surface
    // threshold beta2 n0): below it the neighbourhood is incomplete near the
    // free surface, n* < n0 is not an expansion, and the term would put a
    // suction of order gamma rho/dt^2 (1 - n*/n0) l0^2 there (hundreds of
    // pascals for a 5 mm spacing at dt = 1e-4 s).
    double densityTermThreshold = 0;
    const std::vector<double>* divergence = nullptr;     // <div u*>_i
    const std::vector<double>* numberDensity = nullptr;  // n*_i
};

class PressurePoisson
{
public:
    explicit PressurePoisson(const PressureSolverSettings& settings);

    // Solves for the pressure of the unknowns, warm-started from p (the
    // previous step's pressure), and writes p: the solution for unknowns,
    // 0 for surface and dummy particles. particles.surface must be current.
    PressureSolveReport solve(const Particles& particles, const NeighbourList& neighbours,
                              const LaplacianModel& model, const PressureSource& source,
                              std::vector<double>& p);

private:
    using Matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

    void assemble(const Particles& particles, const NeighbourList& neighbours,
                  const LaplacianModel& model, const PressureSource& source,
                  const std::vector<double>& pOld);
    std::size_t closeIsolatedClusters(double deltaT, const std::vector<double>& pOld);

    PressureSolverSettings settings_;
    std::vector<std::int32_t> row_;       // particle -> unknown, -1 if none
    std::vector<std::int32_t> particle_;  // unknown -> particle
    std::vector<std::uint8_t> touchesDirichlet_;
    Matrix A_;
    Eigen::VectorXd b_, x_;
};

} // namespace mps
