#pragma once
/// The table commands of ehl_tables: `sweep` (MPI-parallel table generation with resume),
/// `info` (axes, coverage, failures) and `fit` (Delta_inf = 1 - p M^q per (kappa, L) next to the
/// paper's corrected fits) and `lookup` (the interpolated values at one point).

#include <CLI/CLI.hpp>
#include <memory>

namespace ehl {

/// Registers the subcommands on `app`; `run` executes the chosen one (returns -1 if none of them was
/// chosen). argc/argv are passed to MPI_Init by `sweep`.
class TableCommands {
public:
    explicit TableCommands(CLI::App& app);
    ~TableCommands();
    int run(int argc, char** argv);

private:
    struct State;
    std::unique_ptr<State> s_;
};

} // namespace ehl
