#pragma once
/// Undamped eigen-analysis of the bearing linearised at a static equilibrium, with automatic mode labels
/// from the mode shapes: ball-dominated (kinetic energy mostly in the balls) or, for the outer ring, by the
/// dominant circumferential harmonic n and whether the motion is axial (u_z) or in-plane (u_r, u_theta):
/// n = 0 axial; n = 1 tilting (axial) or radial (in-plane); n >= 2 flexural out-of-plane / in-plane.

#include "bearing_sim/model/bearing_model.hpp"

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace bearing {

struct BearingMode {
    double f_hz = 0.0; ///< natural frequency [Hz]
    std::string label; ///< tilting | axial | radial | flexural out-of-plane | flexural in-plane | ball | ...
    int harmonic = 0;  ///< dominant circumferential harmonic of the ring motion
    double ball_fraction = 0.0;  ///< share of the kinetic energy in the balls [-]
    double axial_fraction = 0.0; ///< share of the ring's kinetic energy in u_z [-]
    Eigen::VectorXd shape;       ///< mass-normalised mode shape (x^T M x = 1)
    // dynamic contact stiffness only
    int dynamic_iterations = 0;  ///< fixed-point iterations on the mode's frequency (0: static stiffness)
    double static_f_hz = 0.0;    ///< frequency of the mode with the static contact stiffness [Hz]
    double stiffness_f_hz = 0.0; ///< frequency at which its contact stiffness was taken: its own, or the mean
                                 ///< of its cluster of nearly equal modes (dynamic_cluster_gap) [Hz]
    unsigned dynamic_flags = 0;  ///< common::ContactFlag bits of the contacts' frequency responses
    // modal damping (modal_damping())
    double zeta = std::numeric_limits<double>::quiet_NaN(); ///< damping ratio phi^T C phi / (2 omega) [-]
    unsigned damping_flags = 0; ///< common::ContactFlag bits of the contacts' C(w) (dynamic damping)
};

/// Relative frequency gap below which neighbouring modes form one cluster of the dynamic-stiffness solve [-].
inline constexpr double dynamic_cluster_gap = 0.01;

/// Modes below f_max_hz [Hz] (at most max_modes), ascending. x: the static equilibrium. With
/// dynamic_stiffness, every mode is solved at its own frequency: starting from the static-stiffness modes,
/// the stiffness is assembled with the contacts' dynamic stiffness at f (EvalRequest::dynamic_frequency_hz),
/// the generalized eigenproblem solved, the mode of largest mass-weighted MAC with the previous shape taken
/// and f updated until it changes by less than 1e-8 relative (at most 30 iterations; throws common::Error
/// if it does not settle). Modes closer than dynamic_cluster_gap (degenerate pairs, nearly equal ball modes)
/// are solved together at their mean frequency, taking the eigenvectors that project most onto their span.
std::vector<BearingMode> solve_modes(const BearingModel& model, const Eigen::VectorXd& x, double f_max_hz,
                                     int max_modes = 1000, bool dynamic_stiffness = false);

/// Modal damping ratio of every mode, zeta = phi^T C phi / (2 omega phi^T M phi), C the contacts' viscous
/// damping matrix at the equilibrium x (the first-order estimate for light, non-proportional damping; the
/// transient analysis compares it with the complex eigenvalues). dynamic = false: C of contact.damping;
/// dynamic = true: each contact's damping c(w) from its law's C(w) at the mode's own frequency (eq 9 at
/// w = 2 pi f 2a/u_s; EvalRequest::dynamic_damping), contacts without C(w) keeping contact.damping
/// (flagged in damping_flags). Modes at f = 0 get zeta = NaN.
void modal_damping(const BearingModel& model, const Eigen::VectorXd& x, std::vector<BearingMode>& modes,
                   bool dynamic);

/// Label of a mode shape.
BearingMode label_mode(const BearingModel& model, const Eigen::VectorXd& shape, double f_hz);

} // namespace bearing
