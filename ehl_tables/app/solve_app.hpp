#pragma once
/// The `ehl_tables` command line (issue 3): `ehl_tables solve ...` runs one steady EHL solve and reports
/// it as text, as one JSON object (--json) and/or as an HDF5 file (--out case.h5).

namespace ehl {

/// Entry point of the ehl_tables program; returns the process exit code (0 converged, 2 not converged).
/// Throws common::Error on invalid input.
int run_ehl_tables(int argc, char** argv);

} // namespace ehl
