#pragma once
/// The MPI-free part of a table sweep: the list of cases, running one case (deterministic first
/// attempt; one retry from a converged neighbour in M), and assembling the table from case records.

#include "ehl_tables/sweep_config.hpp"

#include "common/ehl_table.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ehl {

/// One case of the sweep grid.
struct CaseSpec {
    std::size_t index = 0;          ///< flat index (kappa, L, M), M fastest
    std::size_t ik = 0, iL = 0, iM = 0;
    double M = 0, L = 0, kappa = 0;
};

/// Result of one case as journaled.
struct CaseRecord {
    CaseSpec spec;
    std::int32_t status = -1;       ///< common::table::CaseStatus
    double delta_inf = 0, hc = 0, hmin = 0, pmax = 0, residual = 0, wall_s = 0;
    int attempts = 0;               ///< 1, or 2 with the neighbour retry
    std::string reason;             ///< why not converged (empty if converged)
};

/// All cases in table order.
std::vector<CaseSpec> enumerate_cases(const SweepConfig& cfg);

/// Order in which cases are handed out: largest M first (the slow high-load cases start early, so they
/// do not stall the end of the sweep), then smaller kappa first.
std::vector<std::size_t> schedule_order(const SweepConfig& cfg, const std::vector<std::size_t>& pending);

/// Runs one case. The first attempt starts from scratch (so results do not depend on which rank ran
/// what); a failed case is retried once from its neighbour in M (solved from scratch, so also
/// deterministic) when cfg.retry. Never throws for solver failures.
CaseRecord run_case(const SweepConfig& cfg, const CaseSpec& spec);

/// The table of a sweep from its records (missing cases stay not_computed).
common::EhlTable assemble_table(const SweepConfig& cfg, const std::vector<CaseRecord>& records);

} // namespace ehl
