#pragma once
/// Transient EHL point/elliptical contact with the ball's equation of motion, in the paper's
/// Hertzian scaling (X = x/a, Y = y/b, P = p/p_h, H = h/c, Delta = delta/c, T = t u_s/(2a)):
///   Reynolds (eq 1) with the squeeze term d(rho H)/dT by BDF2 (second order; the first step after a
///   velocity release is implicit Euler), film eq 3, and the equation of motion (eq 4)
///     1/Omega^2 d2Delta/dT2 + (3/(2 pi)) int P = 1
///   by Newmark average acceleration (beta = 1/4, gamma = 1/2: second order, no numerical damping of the
///   ball), coupled implicitly: at every step Delta^n and P^n solve
///     delta_coef Delta^n + (3/(2 pi)) int P^n = 1 + delta_coef Delta_pred,  delta_coef = 4/(Omega^2 dT^2),
///   (the load-equation hook of FasSolver), iterated with the FAS cycles to the step tolerances.
/// Start: the converged steady solution (equilibrium Delta_inf). Release: a lift holds the ball at
/// Delta_0 = Delta_inf - lift until the film is steady (Reynolds solved at fixed Delta_0; the contact
/// force there is the EHL spring force I(Delta_0)) and lets it go at rest; a velocity release starts
/// from the equilibrium film with dDelta/dT = velocity. Both together: held at Delta_0, released with
/// the velocity. Forced oscillation: Delta(T) = Delta_inf + A sin(w T) is prescribed (no equation of
/// motion; Reynolds solved at the given Delta each step), the contact force is the response.
/// MPI-free, no I/O.

#include "ehl_tables/multigrid/grid.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <string>
#include <vector>

namespace ehl {

/// Omega = 2 pi/sqrt(1.5) = 5.13: dry undamped dimensionless period 1 (docs/physics_conventions.md,
/// Conventions).
inline constexpr double omega_unit_period = 5.130199320647456;

/// Input of one transient run.
struct TransientProblem {
    SteadyProblem steady;             ///< contact (M, L, kappa, lubricant, grid, domain) and the start solve
    double omega = omega_unit_period; ///< dimensionless frequency Omega (eq 5) [-]
    double lift = 0.05;               ///< Delta_0 = Delta_inf - lift (ball held there, then released) [-]
    double velocity = 0.0;            ///< dDelta/dT at release [-]
    double t_end = 10.0;              ///< end time T [-]
    double dt = 0.0;                  ///< time step dT [-]; 0 = mesh size dX of the finest grid
    double forced_amplitude = 0.0; ///< != 0: prescribed motion Delta(T) = Delta_inf + A sin(w T) in place of
                                   ///< the equation of motion (forced oscillation; lift and velocity 0) [-]
    double forced_w = 0.0;         ///< angular frequency w of the prescribed motion [1/unit T]
    bool squeeze = true;           ///< false: quasi-static check (no d(rho H)/dT: the force is then a
                                   ///< function of Delta only, so the run has no physical damping)
    int max_cycles_per_step = 40;  ///< FAS cycles per time step before the step counts as unconverged [-]
    double tol_residual = 1e-3;    ///< per step: mean |Reynolds residual| [-] (dominated by the free-boundary
                                   ///< nodes; C changes by < 0.1 % between 1e-2 and 1e-4 at M = 200, L = 10)
    double tol_force = 1e-5;       ///< per step: |load-equation residual| [-] (forced oscillation: |change of
                                   ///< the contact force| over the last cycle) (the FAS cycles stagnate at
    ///< 1e-6..6e-6 for M >= 100 on 65^2/129^2; 1e-5 is < 1 % of the damping force C
    ///< V of a lift-0.05 release for C >= 0.002)
    double tol_delta = 1e-6; ///< per step: |Delta change| of the last cycle times (4/(Omega^2 dT^2) + 1.5),
                             ///< the force it stands for: Newmark turns a Delta error e into an
                             ///< acceleration error 4 e/dT^2, so the tolerance on Delta scales with dT^2 [-]
    double tol_residual_steady = 5e-5; ///< steady start, held film and spring points: mean |residual| [-]
                                       ///< (the steady solver's own tolerance; force and Delta are tightened)
    double tol_force_steady = 1e-5;    ///< same: |1 - (3/(2 pi)) int P| [-] (Delta_inf to ~1e-5/(dF/dDelta))
    double tol_delta_steady = 1e-7;    ///< same: |Delta change| per cycle [-]
    int coarse_iterations = 30;        ///< relaxation sweeps on the coarsest grid per cycle [-]
    double omega_gs = 0.8; ///< Gauss-Seidel under-relaxation of the time steps (steady start: steady.relax);
                           ///< a step that does not converge is repeated with 0.6, then 0.4 [-]
    std::vector<double> snapshot_times; ///< field snapshots (P, H) at the steps nearest these T [-]
    bool trace = false;                 ///< one line per cycle on stderr (diagnostics)
};

/// Throws common::Error naming the first field out of range (steady part included).
void validate(const TransientProblem& p);

/// Time histories, one entry per time level T_n = n dT, n = 0..steps.
struct TransientHistory {
    std::vector<double> T;              ///< time [-]
    std::vector<double> delta;          ///< approach Delta [-]
    std::vector<double> velocity;       ///< dDelta/dT [-]
    std::vector<double> acceleration;   ///< d2Delta/dT2 [-]
    std::vector<double> force;          ///< contact force (3/(2 pi)) int P [-]
    std::vector<double> hc;             ///< film H at X = Y = 0 [-]
    std::vector<double> hmin;           ///< minimum film H [-]
    std::vector<double> pmax;           ///< maximum pressure P [-]
    std::vector<double> residual;       ///< mean |Reynolds residual| at the end of the step [-]
    std::vector<double> force_residual; ///< load-equation residual at the end of the step (0 when forced) [-]
    std::vector<int> cycles;            ///< FAS cycles used by the step (0 at n = 0) [-]
};

/// Pressure and film at one time level.
struct FieldSnapshot {
    double T = 0.0; ///< time [-]
    Field P;        ///< P [-], Field layout of grid.hpp
    Field H;        ///< H [-]
};

/// Output of a transient run.
struct EhlTransientResult {
    TransientHistory history;
    std::vector<FieldSnapshot> snapshots;
    SteadySolution steady;  ///< the steady start (polished to the step tolerances): delta_inf, domain, X, Y
    Domain domain;          ///< computational domain [-]
    int grid = 0;           ///< points per side [-]
    double dx = 0.0;        ///< mesh size in X [-]
    double dt = 0.0;        ///< time step used [-]
    double omega = 0.0;     ///< Omega [-]
    int steps = 0;          ///< time steps taken [-]
    double delta_inf = 0.0; ///< equilibrium approach of this discretization [-]
    double delta0 = 0.0;    ///< Delta at release [-]
    double force0 = 0.0;    ///< contact force at release (held film) [-]
    double velocity0 = 0.0; ///< dDelta/dT at release [-]
    bool converged = false; ///< steady start and every step met the tolerances
    std::string reason;     ///< why not (empty when converged)
    int unconverged_steps = 0; ///< steps that hit max_cycles_per_step (after the repeats) [-]
    int relax_fallbacks = 0;   ///< step repeats with damped relaxation (0.6, 0.4, heavily_damped) [-]
    long total_cycles = 0;     ///< FAS cycles of all time steps [-]
    double work_units = 0.0;   ///< relaxation work of the time steps [finest-grid sweeps]
    double setup_s = 0.0;      ///< wall time of the steady start and the release [s]
    double wall_s = 0.0;       ///< total wall time [s]
    double cpu_s = 0.0;        ///< CPU time of the calling thread for the whole run [s]
    double steps_cpu_s = 0.0;  ///< CPU time of the time steps alone [s]
};

/// Runs one transient (never throws for numerical failure: converged = false with the reason; throws
/// common::Error for invalid input).
EhlTransientResult run_ehl_transient(const TransientProblem& problem);

/// Steady solve tightened to the given tolerances (solve_steady, then further FAS cycles with the secant
/// Delta update): the equilibria and spring points of the damping fit must be converged beyond the
/// default steady tolerances. Returns the solution with converged = false if the tolerances were not met.
SteadySolution solve_steady_tight(const SteadyProblem& problem, double tol_residual, double tol_force,
                                  double tol_delta, int max_extra_cycles = 40);

/// Low-frequency limit of the contact's response to a motion of the approach, from steady solves alone
/// (no time stepping): the held films at Delta_inf +- eps give k0 = dI/dDelta at fixed M and the
/// quasi-static film sensitivity d(rho H)/dDelta; with the squeeze term replaced by its w -> 0 form
/// V d(rho H)/dDelta (approach velocity V, Delta held at Delta_inf), C0 = dI/dV is the w -> 0 limit of the
/// forced-oscillation damping C(w) (contact_impedance.hpp). Central differences in eps and in V.
/// Default approach step of low_frequency_response's held films [-].
inline constexpr double low_frequency_eps = 2e-3;

struct LowFrequencyResponse {
    double k0 = 0.0;        ///< dI/dDelta at fixed M [-]
    double C0 = 0.0;        ///< lim_{w -> 0} C(w) (eq 8 convention) [-]
    double delta_inf = 0.0; ///< equilibrium approach of this discretization [-]
    bool converged = false; ///< every steady solve met the tolerances
    std::string reason;     ///< why not
};

/// Uses the contact, grid, domain and steady tolerances of `problem` (its time-stepping fields unused).
/// eps: approach step of the held films [-], in [1e-6, 0.1]; velocity: approach velocity V of the squeeze
/// source [-], in [1e-6, 1].
LowFrequencyResponse low_frequency_response(const TransientProblem& problem, double eps = low_frequency_eps,
                                            double velocity = 0.05);

/// Scheme check without physical damping: pure advection q_T + q_X = 0 discretised like the wedge and
/// squeeze terms (second-order upwind in X, BDF2 in T) with inflow q = sin(w T) at X = 0, on the mesh
/// size dx and step dt, run until periodic. Returns the amplitude ratio of q at X = length to the inflow
/// amplitude (exact: 1); its shortfall is the scheme's own damping of film modulations over that length.
double advection_amplitude_ratio(double dx, double dt, double w, double length);

} // namespace ehl
