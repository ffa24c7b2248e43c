#pragma once
/// Lowest eigenpairs of a sparse generalised symmetric problem K x = lambda M x (K >= 0, M > 0) by
/// shift-invert subspace iteration with Rayleigh-Ritz (Bathe's method). Used for the free and the
/// fixed-interface modes of the ring harmonics, whose 2-D matrices are too large for a dense solver.
///
/// A known null space of K (rigid-body modes) can be deflated exactly: the iteration then runs in the
/// M-orthogonal complement of the given vectors, so a singular K needs only a tiny shift.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace bearing {

/// Eigenpairs in ascending order; shapes are M-orthonormal (x_i^T M x_j = delta_ij).
struct ModeSet {
    Eigen::VectorXd eigenvalues; ///< lambda = omega^2 [rad^2/s^2]
    Eigen::MatrixXd shapes;      ///< one column per mode
    int iterations = 0;          ///< subspace iterations used

    /// Natural frequencies f = sqrt(max(lambda, 0)) / (2 pi) [Hz].
    Eigen::VectorXd frequencies_hz() const;
};

/// Options of the subspace iteration.
struct SubspaceOptions {
    double shift = 0.0; ///< factorise K + shift M [rad^2/s^2], >= 0 (a small positive value for singular K)
    double tolerance = 1e-9;  ///< relative change of each wanted eigenvalue between iterations (rounding
                              ///< limits it to ~1e-10 for slender rings)
    int max_iterations = 400; ///< throws common::Error when not converged by then
    int extra_vectors = 8; ///< subspace size = max(2 count, count + extra_vectors), capped by the free size
};

/// The `count` lowest eigenpairs of K x = lambda M x in the M-orthogonal complement of the columns of
/// `deflation` (may have zero columns; the columns need not be normalised but must be independent).
/// Throws common::Error if the factorisation fails (K + shift M not positive definite) or the iteration does
/// not converge.
ModeSet lowest_modes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M, int count,
                     const Eigen::MatrixXd& deflation, const SubspaceOptions& options = {});

} // namespace bearing
