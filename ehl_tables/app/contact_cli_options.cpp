#include "ehl_tables/app/contact_cli_options.hpp"

#include "common/physics/lubricant.hpp"

namespace ehl {

void add_contact_options(CLI::App& c, ContactCliOptions& o, SteadyProblem& p) {
    c.add_option("--viscosity", o.viscosity, "roelands | barus")->capture_default_str();
    c.add_option("--density", o.density, "dowson-higginson | incompressible")->capture_default_str();
    c.add_option("--alpha-ref", p.alpha_ref, "closure p_h = alpha_bar/alpha_ref [1/Pa]")
        ->capture_default_str();
    c.add_option("--z", p.z, "Roelands index z [-]")->capture_default_str();
    c.add_option("--p0", p.p0, "Roelands reference pressure p0 [Pa]")->capture_default_str();
    c.add_option("--x-in", o.x_in, "inlet X = x/a (default: rule from M, L, kappa)");
    c.add_option("--x-out", o.x_out, "outlet X (default: rule)");
    c.add_option("--y-half", o.y_half, "half width Y = y/b (default: rule)");
}

void apply_contact_options(const ContactCliOptions& o, SteadyProblem& p) {
    p.viscosity = common::parse_viscosity_model(o.viscosity, "--viscosity");
    p.density = common::parse_density_model(o.density, "--density");
    if (o.x_in != 0.0 || o.x_out != 0.0 || o.y_half != 0.0) {
        const Domain rule = default_domain(p.M, p.L, p.kappa);
        p.domain = Domain{o.x_in != 0.0 ? o.x_in : rule.x_in, o.x_out != 0.0 ? o.x_out : rule.x_out,
                          o.y_half != 0.0 ? o.y_half : rule.y_half};
    }
}

} // namespace ehl
