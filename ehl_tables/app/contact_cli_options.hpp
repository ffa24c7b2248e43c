#pragma once
/// Command-line options shared by `ehl_tables transient` and `ehl_tables impedance`: the lubricant laws with
/// their closure and the computational domain (0 = the rule of default_domain). `solve` registers its own
/// (ranged help texts, also read from a config file) and shares apply_contact_options.

#include "ehl_tables/steady/steady_solver.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace ehl {

/// Option values that are not fields of SteadyProblem as they stand.
struct ContactCliOptions {
    std::string viscosity = "roelands";           ///< roelands | barus
    std::string density = "dowson-higginson";     ///< dowson-higginson | incompressible
    double x_in = 0.0, x_out = 0.0, y_half = 0.0; ///< domain [-]; 0 = rule from M, L, kappa
};

/// Registers --viscosity, --density, --alpha-ref, --z, --p0, --x-in, --x-out, --y-half on `cmd`, bound to
/// `o` and `p` (which must outlive the parse).
void add_contact_options(CLI::App& cmd, ContactCliOptions& o, SteadyProblem& p);

/// Parses the laws into `p` and sets p.domain when a domain option was given (the others from the rule);
/// throws common::Error naming the option.
void apply_contact_options(const ContactCliOptions& o, SteadyProblem& p);

} // namespace ehl
