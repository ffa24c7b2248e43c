#pragma once
/// `bearing_sim contact <config> [--set k=v ...] [--out dir] [--json]`: the ball-raceway contacts of the
/// rigid-ring bearing under the axial load (contact_analysis.hpp). Writes
///   contact_static.csv     Hertzian quantities of the inner and outer contact at the dry equilibrium;
///   contact_speed.csv      per speed of the sweep and contact: u_s, M, L, Delta_inf, approach, dry and EHL
///                          stiffness, damping, and the rigid-ring equilibrium with EHL contacts;
///   contact_stiffness.csv  inner-contact stiffness vs approach, EHL and dry, at 1000 rpm, 6000 rpm and the
///                          sweep's top speed (paper Figure 5);
///   effective_config.toml.
/// Prints the tables (or, with --json, one JSON object on stdout).

#include "bearing_sim/app/app_common.hpp"

namespace bearing {

/// Runs the command; returns the exit code. Throws common::Error on bad input or failed analyses.
int run_contact_command(const CommonOptions& o);

} // namespace bearing
