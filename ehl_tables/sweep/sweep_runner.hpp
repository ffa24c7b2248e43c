#pragma once
/// The MPI-free part of a table sweep: the list of cases, running one case (deterministic first
/// attempt; one retry from a converged neighbour in M), and assembling the table from case records.

#include "common/table/ehl_table.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ehl {

/// What a job computes.
enum class CaseKind {
    stiffness = 0, ///< steady solve: /stiffness/*
    damping = 1,   ///< transient runs with the damping fit and its error estimate: /damping/*
    impedance = 2, ///< one forced oscillation (or, at w = 0, the steady limit): /impedance/*
};

/// One job of the sweep: a steady case of the table grid, or a damping case.
struct CaseSpec {
    std::size_t index = 0; ///< job index: stiffness cases 0..N-1 (= table index), then damping jobs
    std::size_t ik = 0, iL = 0, iM = 0;
    double M = 0, L = 0, kappa = 0;
    CaseKind kind = CaseKind::stiffness;
    std::size_t table_index = 0; ///< flat table index (kappa, L, M), M fastest
    std::size_t iw = 0;          ///< impedance jobs: index on the table's w axis (0: steady limit)
    double w = 0;                ///< impedance jobs: angular frequency [-]
};

/// Result of one job as journaled.
struct CaseRecord {
    CaseSpec spec;
    std::int32_t status = -1; ///< common::table::CaseStatus (damping: converged, flagged or a failure)
    double delta_inf = 0, hc = 0, hmin = 0, pmax = 0, residual = 0, wall_s = 0;
    int attempts = 0;   ///< 1, or 2 with the neighbour retry
    std::string reason; ///< why not converged (empty if converged)
    // damping jobs only
    double C = 0;                         ///< fitted damping of the base run (eq 9) [-]
    double numerical_error = 0;           ///< estimated numerical part of C [-]
    double time_part = 0, space_part = 0; ///< its temporal and spatial parts [-]
    int space_grid = 0;                   ///< grid of the spatial-estimate run (0 = none) [-]
    double fit_rms = 0;                   ///< rms misfit of the base fit [-]
    // impedance jobs (C above holds C(w))
    double k = 0; ///< dynamic stiffness k(w) [-]
};

/// All cases in table order.
std::vector<CaseSpec> enumerate_cases(const SweepConfig& cfg);

/// Order in which cases are handed out: damping jobs first (each costs ~100 steady solves), then impedance
/// jobs (lowest w first: the longest runs), then largest M first (the slow high-load cases start early, so
/// they do not stall the end of the sweep), then smaller kappa first.
std::vector<std::size_t> schedule_order(const SweepConfig& cfg, const std::vector<std::size_t>& pending);

/// Runs one case. The first attempt starts from scratch (so results do not depend on which rank ran
/// what); a failed case is retried once from its neighbour in M (solved from scratch, so also
/// deterministic) when cfg.retry. Never throws for solver failures. A damping job runs
/// ehl::estimate_damping with the [damping] settings (deterministic too); an impedance job
/// ehl::measure_impedance at its w (tight step tolerances, impedance_tol_force), or at w = 0
/// ehl::low_frequency_response.
CaseRecord run_case(const SweepConfig& cfg, const CaseSpec& spec);

/// The stiffness records of a finished table made by a sweep with the same axes and solver settings (the
/// config text without its [damping] section equal to cfg's), for a sweep that adds damping to it
/// (`ehl_tables sweep --stiffness-from`): status, Delta_inf, hc, hmin, pmax, residual, wall time and the
/// failure reasons, so that assemble_table reproduces the stiffness section exactly. Throws common::Error
/// naming `source` if the table was made with different settings.
std::vector<CaseRecord> stiffness_records_from_table(const SweepConfig& cfg, const common::EhlTable& table,
                                                     const std::string& source);

/// Names of the [damping] keys whose values differ between two effective sweep config texts, i.e. the
/// settings that change the result of a damping job (comma-separated, empty when a job of one equals the
/// same job of the other). The job selection keys (enabled, kappa, M_min, M_max, L_min, L_max) are not
/// compared.
std::string damping_run_settings_difference(const std::string& a_effective_toml,
                                            const std::string& b_effective_toml);

/// Jobs of cfg already present in a finished table (`ehl_tables sweep --damping-from / --impedance-from`).
struct JobReuse {
    std::vector<CaseRecord> records; ///< the jobs' results and failure reasons as the table holds them
    std::string not_reused;          ///< why none were taken (empty if the settings matched)
};
using DampingReuse = JobReuse;

/// The damping records of a finished table for the damping jobs of cfg that it holds. Throws common::Error
/// naming `source` unless the table's axes and solver settings equal cfg's and cfg has an enabled [damping]
/// section; gives none, with the reason, if the table's damping runs used other settings. A sweep that adds
/// kappa values, L or M to a damping section so computes only the new jobs. The temporal/spatial split of
/// the numerical part is not in the table and stays 0 in these records.
DampingReuse damping_records_from_table(const SweepConfig& cfg, const common::EhlTable& table,
                                        const std::string& source);

/// Impedance jobs of cfg already present in a finished table: k, C, status per (case, w), by equal w.
using ImpedanceReuse = JobReuse;

/// The impedance records of a finished table for the impedance jobs of cfg that it holds (same w value).
/// Throws common::Error naming `source` unless the table's axes and solver settings equal cfg's; gives none,
/// with the reason, if cfg has no enabled [impedance] section or the table's forced runs used another grid,
/// amplitude or fit window.
ImpedanceReuse impedance_records_from_table(const SweepConfig& cfg, const common::EhlTable& table,
                                            const std::string& source);

/// The table of a sweep from its records (missing cases stay not_computed).
common::EhlTable assemble_table(const SweepConfig& cfg, const std::vector<CaseRecord>& records);

} // namespace ehl
