#pragma once
/// Static equilibrium of the bearing model under its external loads: f_int(x) = f_ext, by Newton with a
/// backtracking line search on the residual norm and, when the direct start fails, a continuation in load
/// (from the dry rigid-ring start under the first load step; it stops at the first step that fails);
/// an outer loop refreshes the contact points and laws (BearingModel::set_reference) until consistent.

#include "bearing_sim/model/bearing_model.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace bearing {

struct StaticOptions {
    double force_tolerance = 1e-9;  ///< residual <= tol x (axial + radial load) [-]
    double step_tolerance = 1e-14;  ///< Newton step (inf-norm) considered converged [m]
    double angle_tolerance = 1e-10; ///< reference contact-angle change considered converged [rad]
    int max_newton = 60;            ///< Newton iterations per solve
    int max_reference_updates = 40; ///< outer refresh passes (converges linearly, ~0.2 per pass)
    int continuation_steps = 8;     ///< load steps of the continuation fallback (0: none)
};

/// Static equilibrium and what users ask about it.
struct StaticResult {
    Eigen::VectorXd x; ///< equilibrium state (ring coordinates, then v_s, w_s) [m]
    bool converged = false;
    std::string message;              ///< why not converged (empty if converged)
    int iterations = 0;               ///< total Newton iterations
    double residual = 0.0;            ///< final residual inf-norm [N]
    std::vector<BallEval> balls;      ///< per-ball contact states
    double axial_stiffness = 0.0;     ///< F_z over the mean axial raceway displacement, linearised [N/m]
    double axial_displacement = 0.0;  ///< mean axial raceway displacement of the outer ring [m]
    double radial_displacement = 0.0; ///< rigid-body x-translation component of the ring [m] (projected)
};

/// Solves the equilibrium at the model's current speed; `start` (optional) is a previous solution.
/// Never throws for non-convergence: converged = false with a message.
StaticResult solve_static(BearingModel& model, const Eigen::VectorXd* start = nullptr,
                          const StaticOptions& options = {});

} // namespace bearing
