#pragma once
/// `ehl_tables transient`: one transient EHL run with the ball's equation of motion (eq 4),
/// released by a lift or an initial velocity, the self-consistent spring-damper fit (eqs 8, 10) and
/// optionally the numerical-error estimate of C (two grids, two time steps). Reports as text, one JSON
/// object (--json) and/or an HDF5 file (--out run.h5) with the time histories, the fitted model, the
/// spring samples and optional field snapshots.

#include <CLI/CLI.hpp>
#include <memory>

namespace ehl {

/// Registers the `transient` subcommand on `app`; run() executes it when chosen (returns -1 otherwise;
/// 0 converged and fitted, 2 not converged or fit failed).
class TransientCommand {
public:
    explicit TransientCommand(CLI::App& app);
    ~TransientCommand();
    int run();

private:
    struct State;
    std::unique_ptr<State> s_;
};

} // namespace ehl
