#pragma once
/// Command-line front end of bearing_sim: builds the CLI11 parser with every subcommand and runs the
/// chosen one. main() only calls run_bearing_sim and reports errors.

namespace bearing {

/// Parses argv and runs the subcommand; returns the process exit code. Throws common::Error on bad
/// input or failed analyses.
int run_bearing_sim(int argc, char** argv);

} // namespace bearing
