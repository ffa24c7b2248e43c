#pragma once
/// `ehl_tables impedance`: dynamic stiffness k(w) and damping C(w) of one lubricated contact by forced
/// oscillation of the approach (contact_impedance.hpp) or (--method linear) from the linearised problem in
/// the frequency domain (linear_impedance.hpp), at a list of angular frequencies. Reports a text
/// table, one JSON object (--json) and/or a CSV file (--out, rewritten after every frequency, so a killed
/// run keeps the finished ones), each with the effective inputs.

#include <CLI/CLI.hpp>
#include <memory>

namespace ehl {

/// Registers the `impedance` subcommand on `app`; run() executes it when chosen (returns -1 otherwise;
/// 0 all frequencies converged, 2 otherwise).
class ImpedanceCommand {
public:
    explicit ImpedanceCommand(CLI::App& app);
    ~ImpedanceCommand();
    int run();

private:
    struct State;
    std::unique_ptr<State> s_;
};

} // namespace ehl
