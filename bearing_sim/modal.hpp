#pragma once
/// Undamped eigen-analysis of the bearing linearised at a static equilibrium, with automatic mode labels
/// from the mode shapes: ball-dominated (kinetic energy mostly in the balls) or, for the outer ring, by the
/// dominant circumferential harmonic n and whether the motion is axial (u_z) or in-plane (u_r, u_theta):
/// n = 0 axial; n = 1 tilting (axial) or radial (in-plane); n >= 2 flexural out-of-plane / in-plane.

#include "bearing_sim/bearing_model.hpp"

#include <Eigen/Core>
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
};

/// Modes below f_max_hz [Hz] (at most max_modes), ascending. x: the static equilibrium.
std::vector<BearingMode> solve_modes(const BearingModel& model, const Eigen::VectorXd& x, double f_max_hz,
                                     int max_modes = 1000);

/// Label of a mode shape.
BearingMode label_mode(const BearingModel& model, const Eigen::VectorXd& shape, double f_hz);

} // namespace bearing
