#pragma once
/// Implicit Newmark time integration with modified Newton-Raphson iterations (paper section 5, "Newmark
/// time integration method in combination with a modified Newton Raphson iteration").
///
/// Equations of motion  M a + f_int(x, v; t) = f_ext(t),  M constant.  Newmark (default beta = 1/4,
/// gamma = 1/2: average acceleration, unconditionally stable, no numerical damping, energy-conserving for
/// linear undamped systems):
///   x1 = x0 + dt v0 + dt^2 ((1/2 - beta) a0 + beta a1),   v1 = v0 + dt ((1 - gamma) a0 + gamma a1).
/// Each step solves r(x1) = f_ext(t1) - M a1 - f_int(x1, v1) = 0 for x1 from the predictor a1 = a0, with the
/// effective matrix K_eff = K + gamma/(beta dt) C + 1/(beta dt^2) M (K = df_int/dx, C = df_int/dv).
/// The predictor extrapolates the acceleration from the previous steps (NewmarkOptions::predictor_order).
/// Modified Newton-Raphson: K_eff is factorised once and reused over steps; it is refreshed (tangent
/// re-evaluated at the current iterate and refactorised) only when an iteration reduces the residual by
/// less than `refresh_ratio`, or when a step needs more than `refresh_after` iterations.
///
/// Convergence of a step needs BOTH
///   - residual:  |r|_inf <= residual_tolerance * F_ref + residual_absolute + 256 eps F_ref, F_ref =
///     max(|f_ext|_inf, |f_int|_inf, |M a1|_inf) (the largest force term of the balance; the last term is
///     the rounding floor of a residual of such terms);
///   - increment: the next Newton correction |K_eff^-1 r|_inf <= increment_tolerance |x1 - x0|_inf +
///     64 eps |x1|_inf + increment_absolute (an estimate of the iterate's remaining error against the step's
///     displacement increment, with a floor at the rounding level of the coordinates; the bound
///     |K_eff^-1|_inf |r|_inf is used when it already passes, sparing the matrix-vector product).
/// A step that does not converge in max_iterations, or any non-finite residual or state, throws
/// common::Error naming the step index, the time and the residual: never a silent blow-up.
///
/// The factorised K_eff is kept as its explicit inverse (Cholesky when symmetric positive definite, LU
/// otherwise): one dense matrix-vector product per correction, which for the ~100-DOF bearing is several
/// times faster than triangular solves. M is applied block by block when it is block diagonal (the CMS
/// ring's harmonics, the balls; BlockDiagonal). No allocation per step.

#include "bearing_sim/model/block_diagonal.hpp"

#include <Eigen/Core>
#include <functional>
#include <string>

namespace bearing {

/// A second-order system for the integrator. Calls at time t are preceded by set_time(t).
class DynamicSystem {
public:
    virtual ~DynamicSystem() = default;
    /// Number of DOFs.
    virtual int size() const = 0;
    /// Constant mass matrix [kg].
    virtual const Eigen::MatrixXd& mass() const = 0;
    /// Moves the system to time t [s] (e.g. rotating ball positions).
    virtual void set_time(double t) = 0;
    /// Internal force f_int(x, v) at the current time [N] (f has size() entries on return).
    virtual void internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& f) = 0;
    /// External force f_ext(t) [N].
    virtual void external_force(double t, Eigen::VectorXd& f) = 0;
    /// Tangent stiffness K = df_int/dx [N/m] and damping C = df_int/dv [N s/m] at the current time.
    virtual void tangent(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::MatrixXd& K,
                         Eigen::MatrixXd& C) = 0;
};

/// A linear system M a + C v + K x = f(t) (tests, SDOF validation).
class LinearDynamicSystem final : public DynamicSystem {
public:
    /// force(t, f) fills f_ext(t) [N]; empty: no external force.
    LinearDynamicSystem(Eigen::MatrixXd M, Eigen::MatrixXd C, Eigen::MatrixXd K,
                        std::function<void(double, Eigen::VectorXd&)> force = {});
    int size() const override { return static_cast<int>(M_.rows()); }
    const Eigen::MatrixXd& mass() const override { return M_; }
    void set_time(double) override {}
    void internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& f) override;
    void external_force(double t, Eigen::VectorXd& f) override;
    void tangent(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd& K,
                 Eigen::MatrixXd& C) override;
    /// Mechanical energy v^T M v / 2 + x^T K x / 2 [J].
    double energy(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const;

private:
    Eigen::MatrixXd M_, C_, K_;
    std::function<void(double, Eigen::VectorXd&)> force_;
};

/// Integrator settings.
struct NewmarkOptions {
    double dt = 0.0;                   ///< time step [s], > 0
    double beta = 0.25;                ///< Newmark beta [-] (1/4: average acceleration)
    double gamma = 0.5;                ///< Newmark gamma [-] (1/2: no numerical damping)
    double residual_tolerance = 1e-6;  ///< relative to F_ref [-]
    double residual_absolute = 0.0;    ///< absolute floor [N]
    double increment_tolerance = 1e-6; ///< relative to the step's displacement increment [-]
    double increment_absolute = 0.0;   ///< absolute floor [m]
    int max_iterations = 30;           ///< Newton iterations per step before failing [-]
    double refresh_ratio = 0.25;       ///< refresh the tangent when |r_k|/|r_k-1| exceeds this [-]
    int refresh_after = 8;             ///< ... or when a step needs more iterations than this [-]
    int max_refreshes_per_step = 3;    ///< tangent refreshes allowed within one step [-]
    /// Predictor: a1 extrapolated from the last accepted accelerations with this polynomial order
    /// (0: a1 = a0; 1: 2 a0 - a_-1; 2: 3 a0 - 3 a_-1 + a_-2). Only changes the iteration count [-].
    int predictor_order = 2;

    /// Throws common::Error naming the option and value when out of range.
    void validate() const;
};

/// Counters of a run.
struct NewmarkStats {
    long long steps = 0;                ///< completed steps
    long long iterations = 0;           ///< Newton corrections applied
    long long residual_evaluations = 0; ///< f_int evaluations
    long long tangent_updates = 0;      ///< tangent evaluations + factorisations (including the first)
    long long solves = 0;               ///< products K_eff^-1 r
    int max_step_iterations = 0;        ///< most corrections in one step
    double max_contraction = 0.0;       ///< largest |r_k|/|r_k-1| met in an accepted step [-]
};

/// State of the integrator.
struct NewmarkState {
    double t = 0.0;    ///< time [s]
    Eigen::VectorXd x; ///< displacements [m]
    Eigen::VectorXd v; ///< velocities [m/s]
    Eigen::VectorXd a; ///< accelerations [m/s^2]
};

class NewmarkIntegrator {
public:
    /// The system must outlive the integrator.
    NewmarkIntegrator(DynamicSystem& system, const NewmarkOptions& options);

    /// Starts at (t0, x0, v0); a0 from the equations of motion M a0 = f_ext(t0) - f_int(x0, v0); evaluates
    /// and factorises the tangent.
    void initialize(double t0, const Eigen::VectorXd& x0, const Eigen::VectorXd& v0);
    /// Advances one step of options().dt; throws common::Error if the step fails (state unchanged then).
    void step();
    /// Advances n steps.
    void advance(long long n);

    const NewmarkState& state() const { return state_; }
    const NewmarkStats& stats() const { return stats_; }
    const NewmarkOptions& options() const { return opt_; }

private:
    DynamicSystem& sys_;
    NewmarkOptions opt_;
    int n_ = 0;
    NewmarkState state_;
    NewmarkStats stats_;
    bool initialized_ = false;
    // mass operator
    BlockDiagonal mass_blocks_; ///< M as dense diagonal blocks when it is block diagonal (CMS ring, balls)
    // effective matrix and work vectors (no allocation per step)
    Eigen::MatrixXd K_, C_, keff_inv_;
    double inv_norm_ = 0.0; ///< |K_eff^-1|_inf
    Eigen::VectorXd x1_, v1_, a1_, fint_, fext_, ma_, r_, d_;
    Eigen::VectorXd a_prev_, a_prev2_; ///< accelerations of the two previous accepted steps
    int history_ = 0;                  ///< previous accelerations available (0..2)

    void apply_mass(const Eigen::VectorXd& a, Eigen::VectorXd& out) const;
    /// Tangent at (x, v) at the current system time, K_eff and its inverse.
    void refresh(const Eigen::VectorXd& x, const Eigen::VectorXd& v);
    /// r = f_ext - M a1 - f_int(x1, v1); returns F_ref.
    double residual();
    /// Predictor of the step: a1 extrapolated from the last accepted accelerations (order limited by the
    /// history), x1 and v1 from the Newmark relations.
    void predict();
    /// Makes (t1, x1, v1, a1) the state and shifts the acceleration history.
    void accept(double t1);
};

} // namespace bearing
