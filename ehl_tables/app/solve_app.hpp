#pragma once
/// `ehl_tables solve`: one steady EHL solve at (M, L, kappa), from command-line flags and/or a TOML file
/// (--config, --set); reports it as text, as one JSON object (--json) and/or as an HDF5 file
/// (--out case.h5) with the fields P, H on the nodes X, Y and every input as attributes.

#include <CLI/CLI.hpp>
#include <memory>

namespace ehl {

/// Registers the `solve` subcommand on `app`; run() executes it when chosen (returns -1 otherwise;
/// 0 converged, 2 not converged). Throws common::Error on invalid input.
class SolveCommand {
public:
    explicit SolveCommand(CLI::App& app);
    ~SolveCommand();
    int run();

private:
    struct State;
    std::unique_ptr<State> s_;
};

} // namespace ehl
