#pragma once
/// The MPI layer of the table sweep (the only code that includes mpi.h): RAII MPI environment
/// (MPI_Init_thread / MPI_Finalize), dynamic scheduling (rank 0 runs a light master thread that hands out
/// cases on request while its main thread computes cases too), progress on stderr, fault injection for tests,
/// and the final assembly of the table by rank 0 from the journal.
///
/// Fault injection (tests): EHLB_SWEEP_KILL_AFTER=N makes a rank SIGKILL itself right after journaling
/// its N-th case; EHLB_SWEEP_KILL_RANK=r restricts it to rank r.

#include <string>
#include <vector>

namespace ehl {

struct SweepOptions {
    std::string config;                 ///< sweep TOML
    std::vector<std::string> overrides; ///< --set key=value
    std::string out;                    ///< table path (.h5)
    bool resume = false;                ///< continue an interrupted sweep from its journal
    std::string stiffness_from; ///< finished table whose stiffness cases are reused (a damping-only run)
    std::string damping_from;   ///< finished table whose damping jobs are reused (same damping run settings)
    std::string impedance_from; ///< finished table whose impedance jobs are reused (same forced-run settings)
    std::string retry_failed;   ///< "", "stiffness", "damping", "impedance" or "all": failed cases of that
                                ///< kind in the --*-from tables are recomputed, not reused
};

/// Runs or resumes the sweep on all ranks of MPI_COMM_WORLD (a single process without mpirun). Returns
/// the exit code: 0 complete (failed cases are recorded, not fatal). Throws common::Error on rank 0 for
/// bad input; other ranks then return 1 quietly.
int run_sweep(int argc, char** argv, const SweepOptions& options);

} // namespace ehl
