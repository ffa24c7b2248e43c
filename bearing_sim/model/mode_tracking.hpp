#pragma once
/// Tracking of mode families over a parameter sweep by shape correlation. The modes of one point are
/// compared with those of the next by the mass-weighted modal assurance criterion (MAC) and assigned one to
/// one so that the summed MAC is largest (Hungarian method); a family thus keeps its identity where two
/// modes of similar frequency cross or veer and their automatic labels or frequency ranks swap.
/// Exactly or nearly degenerate modes (the cos/sin pairs of the axisymmetric ring, n >= 1) span a subspace
/// in which the eigen-solver's basis is arbitrary: they are scored as a subspace (the tracked shape's
/// energy fraction in it) and their basis is rotated onto the tracked shapes (orthogonal Procrustes), so
/// that a pair keeps MAC ~ 1 from point to point. Pure functions of matrices.

#include <Eigen/Core>
#include <vector>

namespace bearing {

/// Mass-weighted MAC between the columns of a and b: |a_i^T M b_j|^2 / ((a_i^T M a_i)(b_j^T M b_j)) [-],
/// (a.cols() x b.cols()). Throws common::Error on mismatched sizes or a column of zero M-norm.
Eigen::MatrixXd mac_matrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& mass);

/// One-to-one assignment of rows to columns maximising the summed score (Hungarian method,
/// O(rows^2 cols)). Result[i]: the column of row i, or -1 when there are more rows than columns and row i
/// is left over.
std::vector<int> assign_max_score(const Eigen::MatrixXd& score);

/// Groups of near-degenerate modes: indices in ascending frequency, a group collecting the modes within
/// rel_tol [-] (relative) of its lowest one. f_hz [Hz] in any order.
std::vector<std::vector<int>> degenerate_groups(const std::vector<double>& f_hz, double rel_tol);

/// Result of one tracking step.
struct TrackStep {
    std::vector<int> index;  ///< per tracked mode: its continuation among the new modes (-1: none)
    std::vector<double> mac; ///< per tracked mode: MAC with its continuation (basis-aligned) [-]
    Eigen::MatrixXd shapes;  ///< continued shapes (columns; rotated within degenerate groups), M-normalised
};

/// Follows the tracked shapes (columns of `tracked`) to the modes of the next point (columns of `shapes`,
/// frequencies f_hz [Hz]), both in the same coordinates with mass matrix `mass`. Near-degenerate modes
/// (degenerate_tol [-], relative; 1e-4 also groups cos/sin pairs split slightly by the model) are treated as
/// one subspace. Throws common::Error on mismatched sizes.
TrackStep track_modes(const Eigen::MatrixXd& tracked, const Eigen::MatrixXd& shapes,
                      const std::vector<double>& f_hz, const Eigen::MatrixXd& mass,
                      double degenerate_tol = 1e-4);

} // namespace bearing
