#pragma once
/// Damping of the lubricated contact from a transient run (section 4.2 of the paper):
///  * the self-consistent EHL spring of eq 10, Delta = Delta_inf(I M, L) I^(2/3), with Delta_inf(M') from
///    steady solves of the *same* discretization at loads I_k M (each on the reference case's physical
///    domain and grid, so the discrete problem is the reference one at force I_k exactly);
///  * the spring-damper model eq 8, 1/Omega^2 Delta'' + C Delta' + I(Delta) = 1, integrated by Newmark
///    average acceleration with Newton iteration on the same time levels as the transient run;
///  * the least-squares C (Gauss-Newton) for which the model is closest to the transient Delta(T);
///  * the numerical (discretization) part of C from runs at two grids and two time steps (Richardson,
///    second order assumed in both), flagged when it exceeds a fraction (20 %) of C.
/// MPI-free, no I/O.

#include "common/physics/contact_law.hpp"
#include "common/physics/ehl_spring.hpp"
#include "ehl_tables/transient/transient_solver.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ehl {

/// Delta_inf(M') of one solver near a reference M: least-squares polynomial (degree min(3, n - 1)) in
/// ln(M'/M) through the samples, and the spring I(Delta) of eq 10 built from it.
class SolverSpring {
public:
    /// Samples (M_k, Delta_inf_k), at least 2, M_k > 0 distinct; M = reference load parameter [-].
    SolverSpring(double M, std::vector<double> M_samples, std::vector<double> delta_samples);

    /// Delta_inf and d Delta_inf/d ln M at M' [-].
    common::DeltaInfSample delta_inf(double M_prime) const;
    /// Contact force I(Delta) of eq 10 and dI/dDelta (Newton in ln I, common::solve_ehl_spring) [-].
    common::DimensionlessSpring force(double Delta) const;
    /// Equilibrium approach, I(Delta) = 1: Delta_inf(M) of the polynomial [-].
    double equilibrium() const { return delta_inf(M_).value; }
    double M() const { return M_; }
    const std::vector<double>& M_samples() const { return Ms_; }
    const std::vector<double>& delta_samples() const { return Ds_; }
    /// Largest |polynomial - sample| (quality of the Delta_inf(M) representation) [-].
    double max_sample_misfit() const { return misfit_; }

private:
    double M_;
    std::vector<double> Ms_, Ds_;
    std::vector<double> coef_; ///< polynomial in x = ln(M'/M), lowest degree first
    double misfit_ = 0.0;
};

/// Result of building the spring from steady solves.
struct SpringBuild {
    std::optional<SolverSpring> spring; ///< empty if a steady solve failed
    std::string reason;                 ///< why it failed
    double wall_s = 0.0;                ///< [s]
};

/// Steady solves at loads I_k M (k = 0..points-1, Chebyshev-spaced in ln I over [I_lo, I_hi], plus I = 1)
/// on `domain` scaled by I_k^(-1/3) (same physical domain, same grid), tightened to the tolerances.
SpringBuild build_solver_spring(const SteadyProblem& reference, const Domain& domain, double I_lo,
                                double I_hi, int points, double tol_residual, double tol_force,
                                double tol_delta);

/// I(Delta), dI/dDelta of a spring.
using SpringFunction = std::function<common::DimensionlessSpring(double Delta)>;

/// Response of the spring-damper model eq 8 on T_n = n dT.
struct ModelResponse {
    std::vector<double> delta;    ///< Delta [-]
    std::vector<double> velocity; ///< dDelta/dT [-]
    std::vector<double> force;    ///< I(Delta) [-]
};

/// Integrates eq 8 from Delta(0) = delta0, Delta'(0) = v0 by Newmark average acceleration (beta = 1/4,
/// gamma = 1/2) with Newton on Delta^n at every step (`steps` steps of dT).
ModelResponse integrate_spring_damper(const SpringFunction& spring, double omega, double C, double delta0,
                                      double v0, double dt, int steps);

/// Least-squares damping fit of one transient history.
struct DampingFit {
    double C = 0.0;            ///< fitted dimensionless damping (eq 9) [-]
    double rms = 0.0;          ///< rms of Delta_model - Delta_transient over all time levels [-]
    double rms_relative = 0.0; ///< rms / max |Delta_transient - Delta_inf| [-]
    double C_energy = 0.0;     ///< energy estimate int (F - I(Delta)) V dT / int V^2 dT [-]
    double stiffness = 0.0;    ///< dI/dDelta at equilibrium [-]
    double zeta = 0.0;         ///< damping ratio of the linearised model: C Omega/(2 sqrt(stiffness)) [-]
    double zeta_log = 0.0;     ///< damping ratio from the logarithmic decrement of the transient's maxima [-]
                               ///< (0 if fewer than two maxima)
    double period = 0.0;       ///< period of the linearised undamped model 2 pi/(Omega sqrt(stiffness)) [-]
    int iterations = 0;        ///< Gauss-Newton iterations
    std::vector<double> model; ///< Delta of the fitted model on the transient's time levels [-]
};

/// Fits C: minimises sum_n (Delta_model(T_n; C) - delta[n])^2 with the model started at (delta[0],
/// velocity[0]) on the same time levels (dT). `force` is the transient's contact force (energy estimate).
DampingFit fit_damping(const SpringFunction& spring, double omega, double dt,
                       const std::vector<double>& delta, const std::vector<double>& velocity,
                       const std::vector<double>& force);

/// Summary of one transient run with its spring and fit.
struct DampingRun {
    int grid = 0;                  ///< points per side [-]
    double dt = 0.0;               ///< time step [-]
    double C = 0.0;                ///< fitted damping [-]
    double fit_rms = 0.0;          ///< [-]
    double fit_rms_relative = 0.0; ///< [-]
    double C_energy = 0.0;         ///< [-]
    double zeta = 0.0;             ///< [-]
    double zeta_log = 0.0;         ///< [-]
    double stiffness = 0.0;        ///< [-]
    double delta_inf = 0.0;        ///< [-]
    double spring_misfit = 0.0;    ///< |I_spring(Delta_0) - F_0|: self-consistency of spring and run [-]
    bool ok = false;               ///< transient converged and the fit succeeded
    std::string reason;            ///< why not
    int steps = 0;                 ///< [-]
    long cycles = 0;               ///< FAS cycles of the time steps [-]
    double wall_s = 0.0;           ///< transient + spring + fit [s]
    double cpu_s = 0.0;            ///< CPU time of the calling thread for transient + spring + fit [s]
};

/// One damping run: the transient, the self-consistent spring over the run's force range, the fit.
struct DampingRunResult {
    EhlTransientResult transient;
    std::optional<SolverSpring> spring;
    DampingFit fit;
    DampingRun summary;
};

/// Runs `problem` and fits C (spring from `spring_points` steady solves).
DampingRunResult run_damping(const TransientProblem& problem, int spring_points = 5);

/// Settings of a damping value with its numerical-error estimate.
struct DampingSettings {
    TransientProblem run;                 ///< base run: contact, grid, Omega, lift, T_end, dt (0 = dX)
    bool estimate_error = true;           ///< also run the finer time step and the coarser grid
    int coarse_grid = 0;                  ///< grid of the spatial estimate; 0 = (grid + 1)/2 [-]
    bool refine_on_coarse_failure = true; ///< if the coarse-grid run fails (it cannot resolve the film at
                                          ///< high M), estimate the spatial error on the grid 2 grid - 1
    double dt_ratio = 0.5;                ///< time step of the temporal estimate = dt_ratio * dt [-]
    double flag_fraction = 0.2;           ///< flag when |numerical part| > flag_fraction * C [-]
    int spring_points = 5;                ///< steady solves for the spring of each grid [-]
};

/// A damping value with its estimated numerical part.
struct DampingEstimate {
    DampingRun base;         ///< grid, dt
    DampingRun fine_time;    ///< grid, dt_ratio * dt (estimate_error only)
    DampingRun space_run;    ///< coarse grid (or refined, see DampingSettings), dt (estimate_error only)
    double C = 0.0;          ///< C of the base run [-]
    double time_part = 0.0;  ///< estimated temporal error of C: (C_base - C_fine)/(1 - dt_ratio^2) [-]
    double space_part = 0.0; ///< estimated spatial error of C: (C_s - C_base)/(rho^2 - 1), rho = h_s/h, from
                             ///< space_run (rho = 2 on the coarse grid, 1/2 on the refined one) [-]
    double numerical_error = 0.0; ///< time_part + space_part: estimated numerical part of C [-]
    double C_extrapolated = 0.0;  ///< C - numerical_error [-]
    double fit_rms = 0.0;         ///< rms misfit of the base fit [-]
    std::int32_t status = -1;     ///< common::table::CaseStatus: converged, flagged, or a failure
    std::string reason;           ///< why flagged or failed
    double wall_s = 0.0;          ///< [s]
    double cpu_s = 0.0;           ///< CPU time of the calling thread, all runs [s]
};

/// Computes C with its numerical-error estimate (three runs unless estimate_error is false). The full base
/// run (histories, spring, fit) is moved into *base_run when given.
DampingEstimate estimate_damping(const DampingSettings& settings, DampingRunResult* base_run = nullptr);

} // namespace ehl
