#pragma once
/// `bearing_sim transient <config> [--set k=v ...] [--out dir] [--json]`: runs the transient analysis
/// (transient_analysis.hpp) and writes
///   transient.h5        time, force, generalised coordinates (transient.store = all), modal coordinates and
///                       velocities (store != none), drive-point velocity, modes, transfer functions,
///                       damping table, Newmark counters, effective configuration;
///   modal_damping.csv   per mode: f, label, participation, peak, real-part / half-power / eigen / projection
///                       damping ratios, bandwidth in FRF lines, coherence, notes;
///   mobility.csv        per excited mode the modal mobility Y = H1 / participation (real, imaginary,
///                       coherence) and the drive-point mobility;
///   effective_config.toml.
/// --json prints {"modes": [{"f_hz", "label", "zeta_real_part", "zeta_half_power", "zeta_eigen", ...}], ...}
/// on stdout (NaN as null), everything else on stderr. Names: output_fields.hpp.

#include "bearing_sim/app/app_common.hpp"

namespace bearing {

/// Runs the command; returns the exit code. Throws common::Error on bad input or failed analyses.
int run_transient_command(const CommonOptions& o);

} // namespace bearing
