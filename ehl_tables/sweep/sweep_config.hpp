#pragma once
/// Configuration of an EHL table sweep (`ehl_tables sweep <sweep.toml>`): the axes, the solver
/// options of `ehl_tables solve`, the Roelands/Dowson-Higginson closure, and the optional [damping] and
/// [impedance] sections. Strict TOML (common/io/config.hpp).

#include "common/io/config.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ehl {

/// Optional damping section of a sweep (`[damping]`): transient runs at Omega for the kappa values
/// listed, over the axes' (L, M) within [M_min, M_max] x [L_min (per kappa), L_max], each with the
/// numerical-error estimate.
struct DampingSweep {
    bool enabled = false;             ///< compute /damping/* (default false)
    double omega = 5.130199320647456; ///< Omega of the transient runs (table attribute) [-]
    std::vector<double> kappa;        ///< ellipticities where damping is computed (subset of axes.kappa) [-]
    double M_min = 0.0;               ///< smallest M with damping [-]
    double M_max = 1e9;               ///< largest M with damping [-]
    double L_max = 100.0;             ///< largest L with damping [-]
    std::vector<double> L_min{0.0};   ///< smallest L with damping, one for all kappa or one per kappa [-]
    int grid = 0;                ///< grid of the base run (0 = the case's stiffness grid, grid_for(M)) [-]
    int coarse_grid = 0;         ///< grid of the spatial error estimate (0 = (grid + 1)/2) [-]
    double dt = 0.0;             ///< time step (0 = dX of the base grid) [-]
    double dt_ratio = 0.5;       ///< time step of the temporal error estimate = dt_ratio * dt [-]
    double lift = 0.05;          ///< release lift of Delta [-]
    double t_end = 10.0;         ///< end time of each run (the fit window) [-]
    double flag_fraction = 0.2;  ///< flag C when |numerical part| > flag_fraction * C [-]
    bool estimate_error = true;  ///< run the two extra discretizations (else numerical_error = 0, unflagged)
    bool refine_estimate = true; ///< spatial estimate on grid 2n - 1 where the coarse-grid run fails
    int spring_points = 5;       ///< steady solves of the self-consistent spring per grid [-]
};

/// Optional impedance section of a sweep (`[impedance]`): forced oscillations (contact_impedance.hpp) at the
/// frequencies w for the kappa values listed, over the axes' (L, M) within [M_min, M_max] x [L_min, L_max],
/// plus the steady low-frequency limit (w = 0). One job per (kappa, L, M, w).
struct ImpedanceSweep {
    bool enabled = false;      ///< compute /impedance/* (default false)
    std::vector<double> w;     ///< angular frequencies > 0, strictly increasing (the node 0 is added) [-]
    std::vector<double> kappa; ///< ellipticities (subset of axes.kappa) [-]
    double M_min = 0.0;        ///< smallest M [-]
    double M_max = 1e9;        ///< largest M [-]
    double L_min = 0.0;        ///< smallest L [-]
    double L_max = 100.0;      ///< largest L [-]
    int grid = 0;              ///< grid of the forced runs (0 = solver.grid) [-]
    double amplitude = 0.02;   ///< A of Delta_inf + A sin(w T) [-]
    int fit_periods = 2;       ///< whole periods in the harmonic fit window [-]
    /// Axis of the table: 0 followed by w.
    std::vector<double> axis() const {
        std::vector<double> a{0.0};
        a.insert(a.end(), w.begin(), w.end());
        return a;
    }
};

struct SweepConfig {
    std::vector<double> M;     ///< load parameters, strictly increasing [-]
    std::vector<double> L;     ///< lubricant parameters, strictly increasing [-]
    std::vector<double> kappa; ///< ellipticities, strictly increasing, in [0.03, 1] [-]
    SteadyProblem solver;      ///< template of every case (M, L, kappa overwritten per case)
    bool retry = true;         ///< retry a failed case once from a converged neighbour
    int fine_grid = 0;         ///< grid of the high-load cases (0: solver.grid everywhere) [-]
    double fine_grid_M = 0.0;  ///< cases with M >= this use fine_grid [-]
    /// Grid of a case with load parameter M.
    int grid_for(double M) const { return fine_grid > 0 && M >= fine_grid_M ? fine_grid : solver.grid; }
    /// Text of the grid rule recorded in the table.
    std::string grid_rule() const;
    DampingSweep damping;                     ///< optional damping section
    std::vector<std::size_t> damping_cases;   ///< flat table indices (kappa, L, M) of the damping jobs
    ImpedanceSweep impedance;                 ///< optional impedance section
    std::vector<std::size_t> impedance_cases; ///< flat table indices (kappa, L, M) with impedance jobs
    std::string domain_rule;                  ///< description of the domain rule recorded in the table
    std::string effective_toml; ///< every key, as used (the [damping] and [impedance] sections only when
                                ///< enabled, so the fingerprint of a sweep without them is that of earlier
                                ///< versions)
    std::string stiffness_toml; ///< effective_toml without [damping]: what a reusable stiffness table records
    std::string source;         ///< config file name
    /// Steady (stiffness) cases: one per table entry.
    std::size_t stiffness_cases() const { return M.size() * L.size() * kappa.size(); }
    /// Impedance jobs: (1 + w.size()) per impedance case.
    std::size_t impedance_jobs() const { return impedance_cases.size() * (impedance.w.size() + 1); }
    /// All jobs of the sweep: the stiffness cases (job = table index), the damping jobs, the impedance jobs.
    std::size_t cases() const { return stiffness_cases() + damping_cases.size() + impedance_jobs(); }
};

/// Settings of the impedance job at (M, L, kappa) and angular frequency w > 0 (w = 0: its run settings for
/// low_frequency_response): the solver template with the [impedance] grid, tight step tolerances
/// (impedance_tol_force), no lift, the section's amplitude and fit window.
ImpedanceSettings impedance_settings(const SweepConfig& cfg, double M, double L, double kappa, double w);

/// The sweep config schema (every key with unit, default, range, doc).
const common::ConfigSchema& sweep_schema();

/// An effective sweep config text without its [damping] and [impedance] sections (what a reusable stiffness
/// table records).
std::string without_damping_section(const std::string& effective_toml);

/// Reads and validates a sweep config; throws common::Error naming the key and its file position.
SweepConfig load_sweep_config(const std::filesystem::path& path,
                              const std::vector<std::string>& overrides = {});
SweepConfig parse_sweep_config(const std::string& text, const std::string& source,
                               const std::vector<std::string>& overrides = {});

/// `count` values log-spaced from lo to hi (both included).
std::vector<double> log_spaced(double lo, double hi, int count);

} // namespace ehl
