#pragma once
/// Configuration of an EHL table sweep (`ehl_tables sweep <sweep.toml>`, issue 5): the axes, the solver
/// options of `ehl_tables solve` and the Roelands/Dowson-Higginson closure. Strict TOML (common/config).

#include "ehl_tables/steady_solver.hpp"

#include "common/config.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ehl {

struct SweepConfig {
    std::vector<double> M;      ///< load parameters, strictly increasing [-]
    std::vector<double> L;      ///< lubricant parameters, strictly increasing [-]
    std::vector<double> kappa;  ///< ellipticities, strictly increasing, in [0.03, 1] [-]
    SteadyProblem solver;       ///< template of every case (M, L, kappa overwritten per case)
    bool retry = true;          ///< retry a failed case once from a converged neighbour
    int fine_grid = 0;          ///< grid of the high-load cases (0: solver.grid everywhere) [-]
    double fine_grid_M = 0.0;   ///< cases with M >= this use fine_grid [-]
    /// Grid of a case with load parameter M.
    int grid_for(double M) const { return fine_grid > 0 && M >= fine_grid_M ? fine_grid : solver.grid; }
    /// Text of the grid rule recorded in the table.
    std::string grid_rule() const;
    std::string domain_rule;    ///< description of the domain rule recorded in the table
    std::string effective_toml; ///< every key, as used
    std::string source;         ///< config file name
    std::size_t cases() const { return M.size() * L.size() * kappa.size(); }
};

/// The sweep config schema (every key with unit, default, range, doc).
const common::ConfigSchema& sweep_schema();

/// Reads and validates a sweep config; throws common::Error naming the key and its file position.
SweepConfig load_sweep_config(const std::filesystem::path& path, const std::vector<std::string>& overrides = {});
SweepConfig parse_sweep_config(const std::string& text, const std::string& source,
                               const std::vector<std::string>& overrides = {});

/// `count` values log-spaced from lo to hi (both included).
std::vector<double> log_spaced(double lo, double hi, int count);

} // namespace ehl
