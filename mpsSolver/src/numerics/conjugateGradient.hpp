// sloshingMPS: the preconditioned conjugate gradient of the pressure solve.
//
// The preconditioners:
//   - zero fill-in incomplete Cholesky, IC(0): L has the pattern of the lower
//     triangle of A, L L^T = A on that pattern. For the MPS Laplacian (an
//     M-matrix: positive diagonal, non-positive off-diagonal, weakly
//     diagonally dominant) it exists; a pivot that is not positive (a
//     matrix outside that class) makes compute() return false, and the
//     caller falls back to the diagonal. Its set-up is one pass over the
//     pattern, with no allocation beyond L: Eigen's IncompleteCholesky
//     (with fill-in, kept in linked lists) cost as much to build as the
//     whole PCG at l0 = 4 mm.
//   - the diagonal (Jacobi).
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Sparse>

#include <vector>

namespace mps
{

using PressureMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;

class IncompleteCholesky0
{
public:
    // Factorises the symmetric A (both triangles stored, columns sorted in
    // each row, as Eigen keeps a compressed matrix). False on a pivot <= 0.
    bool compute(const PressureMatrix& A);

    // z = (L L^T)^-1 r
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

private:
    // L row by row, strictly lower entries then the diagonal last
    std::vector<int> start_, column_;
    std::vector<double> value_;
    std::vector<double> diagonal_;
};

struct ConjugateGradientReport
{
    int iterations = 0;
    double residual = 0;   // |b - A x|/|b| at the end
    bool converged = false;
};

enum class PressurePreconditioner { incompleteCholesky, diagonal };

// Solves A x = b from the guess in x, to |b - A x| <= tolerance |b| or
// maxIterations. incompleteCholesky falls back to diagonal when IC(0) does
// not exist.
ConjugateGradientReport conjugateGradient(const PressureMatrix& A, const Eigen::VectorXd& b,
                                          Eigen::VectorXd& x, PressurePreconditioner preconditioner,
                                          double tolerance, int maxIterations);

} // namespace mps
