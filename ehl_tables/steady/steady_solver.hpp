#pragma once
/// Steady EHL point/elliptical contact solver: full-approximation-scheme multigrid with a
/// full-multigrid start, line relaxation (relaxation.hpp), FFT deformation (deformation.hpp), the load
/// balance closed through the approach Delta, continuation from lighter loads when the direct start fails.
/// Everything in the paper's Hertzian scaling (X = x/a, Y = y/b, P = p/p_h, H = h/c, Delta = delta/c).

#include "common/physics/lubricant.hpp"
#include "ehl_tables/multigrid/grid.hpp"
#include "ehl_tables/multigrid/relaxation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace ehl {

struct CycleParams; // fas_cycle.hpp

/// Result code of a solve; the integer values go into the HDF5 tables (never renumber).
enum class SolveStatus {
    converged = 0,     ///< all convergence tests met
    max_cycles = 1,    ///< cycle limit reached before the tolerances
    diverged = 2,      ///< non-finite or exploding iterate, or negative film at the end
    invalid_input = 3, ///< a problem field out of range (reason names it)
};

/// Text of a status ("converged", "max_cycles", ...).
const char* to_string(SolveStatus s);

/// Input of one steady solve.
struct SteadyProblem {
    double M = 200.0;   ///< Moes load parameter [-]
    double L = 10.0;    ///< Moes lubricant parameter [-] (0 = isoviscous)
    double kappa = 1.0; ///< ellipticity a/b in [0.03, 1] [-]
    common::ViscosityModel viscosity = common::ViscosityModel::roelands;
    common::DensityModel density = common::DensityModel::dowson_higginson;
    double alpha_ref = 2.2e-8;               ///< closure p_h = alpha_bar/alpha_ref [1/Pa]
    double z = common::roelands_z_default;   ///< Roelands index [-]
    double p0 = common::roelands_p0_default; ///< Roelands reference pressure [Pa]
    int grid = 129;                          ///< points per side of the finest grid, 2^k + 1 [-]
    int coarse_grid = 17;                    ///< minimum points per side of the coarsest grid, 2^k + 1 [-]
    int max_coarse_grid = 65;                ///< maximum points per side of the coarsest grid [-]
    int fast_max_coarse_grid = 33;           ///< same, for the first (fast) attempt [-]
    bool robust_fallback = true;             ///< retry with the robust cycle when the fast one fails
    int stagnation_cycles = 6;               ///< stop an attempt when (residual + |load residual|) fell by
    double stagnation_factor = 0.7;          ///< less than this factor over stagnation_cycles cycles [-]
    double coarse_film_factor = 0.4;         ///< coarsest grid: h^2 <= factor * (central film estimate) [-]
    std::optional<Domain> domain;            ///< computational domain; default: default_domain(M, L, kappa)
    double tol_residual = 5e-5;              ///< mean |Reynolds residual| on the finest grid [-]
    double tol_force = 1e-5;                 ///< |1 - (3/(2 pi)) int P| [-]
    double tol_delta = 1e-5;                 ///< |Delta change| over the last cycle [-]
    int max_cycles = 40;         ///< cycles on the finest grid after the FMG start, per strategy attempt [-]
    int fmg_cycles = 2;          ///< cycles on each intermediate level during FMG [-]
    int gamma = 1;               ///< cycle index: 1 = V-cycle, 2 = W-cycle [-]
    int pre_sweeps = 1;          ///< relaxation sweeps before the coarse-grid correction [-]
    int post_sweeps = 1;         ///< relaxation sweeps after it [-]
    int coarse_iterations = 20;  ///< (relaxation + Delta update) passes on the coarsest grid [-]
    double delta_relax = 0.1;    ///< under-relaxation of the Delta update on the coarsest grid [-]
    bool delta_in_cycle = false; ///< true: Delta updated on the coarsest grid inside the cycle (FAS);
                                 ///< false: outer secant update after each finest-grid cycle [-]
    double delta_outer_relax = 0.7; ///< relaxation of the outer secant Delta update [-]
    double delta_min_slope = 0.05;  ///< lower bound of the secant slope d(load)/d(Delta) [-] (for
                                    ///< estimated films > 30 it falls to 0.5/|Delta| when Delta < -10)
    bool correction_mask_neighbours = true; ///< no coarse-grid correction at nodes next to cavitation
    bool line_search = false;        ///< damp/reject coarse-grid corrections that increase the fine residual
    double line_search_growth = 1.0; ///< accepted growth of (mean |res| + |load residual|) [-]
    bool continuation = true;        ///< on failure, retry from lighter loads (smaller M) [-]
    RelaxParams relax;               ///< relaxation tuning
    double omega_gs_start = 1.0;     ///< > 0: Gauss-Seidel factor of the fast attempt's finest-grid cycles
                                     ///< until the first cycle that reduces the residual by less than
                                     ///< omega_switch_ratio; from there relax.omega_gs (a cycle that raised
                                     ///< the residual is undone first); 0: relax.omega_gs throughout [-]
    double omega_switch_ratio = 0.8; ///< see omega_gs_start [-]
    bool trace = false;              ///< print one line per cycle to stderr (diagnostics)
};

/// Throws common::Error naming the first field out of range.
void validate(const SteadyProblem& p);

/// Default domain from M, L, kappa: inlet far enough upstream for the film estimate (the paper
/// enlarges the inlet for small M), outlet behind the constriction; see steady_solver.cpp.
Domain default_domain(double M, double L, double kappa);

/// Output of a steady solve. Fields P, H: Field layout of grid.hpp (row j = Y_j, column i = X_i).
struct SteadySolution {
    Field P;                ///< pressure P = p/p_h [-]
    Field H;                ///< film H = h/c [-]
    std::vector<double> X;  ///< node coordinates X_i [-]
    std::vector<double> Y;  ///< node coordinates Y_j [-]
    Domain domain;          ///< domain used
    int grid = 0;           ///< points per side [-]
    int coarse_grid = 0;    ///< points per side of the coarsest multigrid level used [-]
    double delta_inf = 0.0; ///< dimensionless approach Delta [-]
    double hc = 0.0;        ///< H at X = Y = 0 (cubic interpolation in X) [-]
    double hmin = 0.0;      ///< minimum of H over the grid [-]
    double pmax = 0.0;      ///< maximum of P [-]
    double hc_moes = 0.0;   ///< hc in Moes units hc/Rx (E' Rx/(eta0 u_s))^(1/2) [-]
    double hmin_moes = 0.0; ///< hmin in Moes units [-]
    double alpha_bar = 0.0; ///< alpha p_h [-]
    double lambda = 0.0;    ///< eq 2 [-]
    double p_h = 0.0;       ///< closure p_h = alpha_bar/alpha_ref [Pa]
    bool converged = false;
    SolveStatus status = SolveStatus::max_cycles;
    std::string reason;         ///< why not converged (empty when converged)
    double residual = 0.0;      ///< mean |Reynolds residual| on the finest grid [-]
    double force_error = 0.0;   ///< 1 - (3/(2 pi)) int P [-]
    double delta_change = 0.0;  ///< |Delta change| over the last cycle [-]
    int cycles = 0;             ///< finest-grid cycles after FMG, all attempts and rungs [-]
    double work_units = 0.0;    ///< relaxation work in finest-grid sweep equivalents, all attempts [-]
    int continuation_steps = 0; ///< lighter-load solves used before this one [-]
    int omega_switch_cycle = 0; ///< fast attempt (omega_gs_start): finest-grid cycle at which the
                                ///< Gauss-Seidel factor fell back to relax.omega_gs, negative when that cycle
                                ///< was undone; 0: no switch (or another strategy returned) [-]
    int strategy = 1;           ///< 1 fast cycle, 2 damped Gauss-Seidel, 3 robust W-cycle, 4 and 5: 1 and 3
                                ///< heavily damped, 6 continuation in M [-]
    double M = 0.0;             ///< load parameter of this solution [-]
    double wall_s = 0.0;        ///< wall time [s]
};

/// The problem's dimensionless constants at load parameter M (its lubricant closed by p_h =
/// alpha_bar(M, L, kappa)/alpha_ref).
Physics physics_at(const SteadyProblem& p, double M);

/// The FAS cycle settings of a steady solve of `p` whose coarsest grid has `coarse_grid` points per side:
/// the cycle fields of SteadyProblem, and thick_film when the central film estimate exceeds 30.
CycleParams cycle_params(const SteadyProblem& p, int coarse_grid);

/// H at X = Y = 0 of a film on grid g (centre row Y = 0; cubic Lagrange interpolation in X) [-].
double centre_film(const Grid& g, const Field& H);

/// Solves the steady problem. `start` (optional): a previous solution used as initial guess (any grid or
/// domain; resampled), e.g. for continuation. Never throws for bad numbers: invalid input returns
/// status invalid_input with the reason; a failed solve returns converged = false, finite fields.
SteadySolution solve_steady(const SteadyProblem& problem, const SteadySolution* start = nullptr);

} // namespace ehl
