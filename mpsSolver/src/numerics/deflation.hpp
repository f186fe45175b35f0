// sloshingMPS: subdomain deflation of the pressure solve.
//
// A local preconditioner (the diagonal, or the incomplete factor of
// conjugateGradient.hpp, which with several threads does not even couple
// its row blocks) leaves the smooth error, spread over the whole tank, and
// that is what the conjugate gradient spends its iterations on (the 3D
// membrane tank at 7.5 mm: about 80 per step with MIC(0), and more with
// the diagonal). Deflation takes that part out exactly on a coarse
// space. Z has one column per aggregate (a block of particles, a cube of
// side pressureDeflation l0), 1 on the aggregate's unknowns and 0
// elsewhere; E = Z^T A Z is the coarse matrix, Q = Z E^-1 Z^T the coarse
// solve and P = I - A Q. The preconditioner is the two-level one called
// A-DEF2 by Tang, Nabben, Vuik and Erlangga (J. Sci. Comput. 39, 2009),
//   z = P^T M^-1 r + Q r = y + Z E^-1 (Z^T r - (A Z)^T y),  y = M^-1 r,
// which needs one coarse solve per iteration and no product with A beyond
// the conjugate gradient's own, as A Z is kept. Started from
// x0 = x + Q (b - A x), which puts the first residual orthogonal to the
// coarse space, the conjugate gradient runs on A itself: its residual is
// the true one, and a poor coarse space costs iterations, never accuracy.
//
// E is dense (a few hundred aggregates, at most
// PressurePoisson::maxAggregates) and factorised by Cholesky once per solve.
//
// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "conjugateGradient.hpp"

#include <Eigen/Dense>

#include <vector>

namespace mps
{

class Deflation
{
public:
    // aggregate[r] in [0, count) for each row r of A, every aggregate
    // non-empty. False when E is not positive definite (then unused).
    bool compute(const PressureMatrix& A, const std::vector<int>& aggregate, int count);

    bool active() const { return count_ > 0; }
    int aggregates() const { return count_; }
    Eigen::Index rows() const { return static_cast<Eigen::Index>(aggregate_.size()); }

    // x <- x + Z E^-1 Z^T (b - A x): the start that makes Z^T r = 0
    void correctStart(const PressureMatrix& A, const Eigen::VectorXd& b,
                      Eigen::VectorXd& x) const;

    // z <- z + Z E^-1 (Z^T r - (A Z)^T z), z = M^-1 r on entry
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const;

private:
    // coarse <- E^-1 coarse; z += Z coarse
    void prolongSolved(Eigen::VectorXd& z) const;

    int count_ = 0;
    std::vector<int> aggregate_;
    // A Z by rows: row r's nonzeros per aggregate (few per row)
    std::vector<int> start_, column_;
    std::vector<double> value_;
    // compute()'s per thread: its rows of A Z
    struct ThreadPart
    {
        std::vector<int> column;
        std::vector<double> value;
    };
    std::vector<ThreadPart> threadParts_;
    Eigen::LLT<Eigen::MatrixXd> coarseFactor_;
    mutable Eigen::VectorXd coarse_;
    mutable std::vector<Eigen::VectorXd> parts_;  // apply()'s, one per thread
};

} // namespace mps
