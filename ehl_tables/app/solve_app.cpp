#include "ehl_tables/app/solve_app.hpp"

#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "common/io/config.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "ehl_tables/app/contact_cli_options.hpp"
#include "ehl_tables/app/json_attributes.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace ehl {

namespace {

/// Inputs of `solve` (from --config, then command-line flags on top).
struct SolveInputs {
    SteadyProblem problem;
    std::string viscosity = "roelands";
    std::string density = "dowson-higginson";
    double x_in = 0.0, x_out = 0.0, y_half = 0.0; // 0 = default domain rule
    std::string config;
    std::vector<std::string> overrides;
    std::string out;
    bool json = false;
    CLI::App* cmd = nullptr; ///< the `solve` subcommand
};

common::ConfigSchema solve_schema() {
    common::ConfigSchema s;
    const SteadyProblem d;
    s.real("M", d.M, "", "Moes load parameter", 1e-2, 1e6);
    s.real("L", d.L, "", "Moes lubricant parameter (0 = isoviscous)", 0.0, 100.0);
    s.real("kappa", d.kappa, "", "ellipticity a/b (x = rolling direction)", 0.03, 1.0);
    s.integer("grid", d.grid, "points per side of the finest grid, 2^k + 1", 5, 4097);
    s.string("viscosity", std::string("roelands"), "viscosity-pressure law", {"roelands", "barus"});
    s.string("density", std::string("dowson-higginson"), "density-pressure law",
             {"dowson-higginson", "incompressible"});
    s.real("alpha_ref", d.alpha_ref, "1/Pa", "closure p_h = alpha_bar/alpha_ref of Roelands/Dowson-Higginson",
           0.0, 1e-6, true);
    s.real("z", d.z, "", "Roelands pressure-viscosity index", 1e-3, 2.0);
    s.real("p0", d.p0, "Pa", "Roelands reference pressure", 0.0, 1e12, true);
    s.real("domain.x_in", 0.0, "", "inlet X = x/a (0 = rule from M, L, kappa)", -1e3, 0.0);
    s.real("domain.x_out", 0.0, "", "outlet X (0 = rule)", 0.0, 1e3);
    s.real("domain.y_half", 0.0, "", "half width in Y = y/b (0 = rule)", 0.0, 1e3);
    s.integer("solver.max_cycles", d.max_cycles, "cycle limit on the finest grid", 0, 10000);
    s.real("solver.tol_residual", d.tol_residual, "", "mean |Reynolds residual| tolerance", 0.0, 1.0, true);
    s.real("solver.tol_force", d.tol_force, "", "load balance tolerance", 0.0, 1.0, true);
    s.real("solver.tol_delta", d.tol_delta, "", "Delta change per cycle tolerance", 0.0, 1.0, true);
    return s;
}

nlohmann::json summary_json(const SolveInputs& in, const SteadySolution& s) {
    const SteadyProblem& p = in.problem;
    nlohmann::json j;
    j["command"] = "solve";
    j["version"] = common::program_version();
    j["commit"] = common::git_commit();
    j["M"] = p.M;
    j["L"] = p.L;
    j["kappa"] = p.kappa;
    j["grid"] = p.grid;
    j["viscosity"] = common::to_string(p.viscosity);
    j["density"] = common::to_string(p.density);
    j["alpha_ref"] = p.alpha_ref;
    j["z"] = p.z;
    j["p0"] = p.p0;
    j["max_cycles"] = p.max_cycles;
    j["tol_residual"] = p.tol_residual;
    j["tol_force"] = p.tol_force;
    j["tol_delta"] = p.tol_delta;
    j["config"] = in.config;
    j["set"] = in.overrides;
    j["alpha_bar"] = s.alpha_bar;
    j["lambda"] = s.lambda;
    j["p_h"] = s.p_h;
    j["domain"] = {{"x_in", s.domain.x_in}, {"x_out", s.domain.x_out}, {"y_half", s.domain.y_half}};
    j["coarse_grid"] = s.coarse_grid;
    j["delta_inf"] = s.delta_inf;
    j["hc"] = s.hc;
    j["hmin"] = s.hmin;
    j["hc_moes"] = s.hc_moes;
    j["hmin_moes"] = s.hmin_moes;
    j["pmax"] = s.pmax;
    j["converged"] = s.converged;
    j["status"] = to_string(s.status);
    j["status_code"] = static_cast<int>(s.status);
    j["reason"] = s.reason;
    j["residual"] = s.residual;
    j["force_error"] = s.force_error;
    j["delta_change"] = s.delta_change;
    j["cycles"] = s.cycles;
    j["work_units"] = s.work_units;
    j["continuation_steps"] = s.continuation_steps;
    j["strategy"] = s.strategy;
    j["omega_switch_cycle"] = s.omega_switch_cycle;
    j["wall_s"] = s.wall_s;
    return j;
}

void write_h5(const std::string& target, const SolveInputs& in, const SteadySolution& s) {
    common::TemporaryFile tmp(target);
    {
        auto f = common::h5::File::create(tmp.path());
        const std::size_t ny = static_cast<std::size_t>(s.P.rows()),
                          nx = static_cast<std::size_t>(s.P.cols());
        f.write("/P", std::span<const double>(s.P.data(), ny * nx), {ny, nx});
        f.write("/H", std::span<const double>(s.H.data(), ny * nx), {ny, nx});
        f.write("/X", s.X);
        f.write("/Y", s.Y);
        f.set_attribute("/P", "description",
                        "P = p/p_h on the nodes, row j = Y_j, column i = X_i (X = rolling)");
        f.set_attribute("/H", "description", "H = h/c (Hertzian approach c), same layout as /P");
        const nlohmann::json j = summary_json(in, s);
        write_json_attributes(f, "/", j);
        f.set_attribute("/", "domain", std::vector<double>{s.domain.x_in, s.domain.x_out, s.domain.y_half});
        std::string overrides; // the --set overrides, one "key=value" a line (JSON arrays are no attributes)
        for (const auto& o : in.overrides)
            overrides += (overrides.empty() ? "" : "\n") + o;
        f.set_attribute("/", "set", overrides);
        f.set_attribute("/", "scaling", "Hertzian: X = x/a, Y = y/b, P = p/p_h, H = h/c, Delta = delta/c");
        f.flush();
    }
    tmp.commit();
}

/// Takes the inputs of --config / --set into `in`, except those given as command-line flags (they win).
void apply_config(SolveInputs& in) {
    SteadyProblem& p = in.problem;
    const auto schema = solve_schema();
    const common::Config cfg = in.config.empty()
                                   ? common::parse_config_string(schema, "", "--set", in.overrides)
                                   : common::parse_config_file(schema, in.config, in.overrides);
    auto use = [&](const char* flag) { return in.cmd->count(flag) == 0; };
    if (use("--M")) p.M = cfg.real("M");
    if (use("--L")) p.L = cfg.real("L");
    if (use("--kappa")) p.kappa = cfg.real("kappa");
    if (use("--grid")) p.grid = static_cast<int>(cfg.integer("grid"));
    if (use("--viscosity")) in.viscosity = cfg.string("viscosity");
    if (use("--density")) in.density = cfg.string("density");
    if (use("--alpha-ref")) p.alpha_ref = cfg.real("alpha_ref");
    if (use("--z")) p.z = cfg.real("z");
    if (use("--p0")) p.p0 = cfg.real("p0");
    if (use("--x-in")) in.x_in = cfg.real("domain.x_in");
    if (use("--x-out")) in.x_out = cfg.real("domain.x_out");
    if (use("--y-half")) in.y_half = cfg.real("domain.y_half");
    if (use("--max-cycles")) p.max_cycles = static_cast<int>(cfg.integer("solver.max_cycles"));
    if (use("--tol-residual")) p.tol_residual = cfg.real("solver.tol_residual");
    if (use("--tol-force")) p.tol_force = cfg.real("solver.tol_force");
    if (use("--tol-delta")) p.tol_delta = cfg.real("solver.tol_delta");
}

int run_solve(SolveInputs& in) {
    SteadyProblem& p = in.problem;
    if (!in.config.empty() || !in.overrides.empty()) apply_config(in);
    apply_contact_options(ContactCliOptions{in.viscosity, in.density, in.x_in, in.x_out, in.y_half}, p);
    validate(p); // throws common::Error naming the field
    const SteadySolution s = solve_steady(p);
    if (!in.out.empty()) write_h5(in.out, in, s);
    if (in.json) {
        std::cout << summary_json(in, s).dump(2) << "\n";
    } else {
        std::printf("ehl_tables solve: M = %g, L = %g, kappa = %g, grid %d^2 (coarsest %d^2), %s + %s, "
                    "alpha_ref = %g 1/Pa\n"
                    "  domain X [%g, %g], Y [-%g, %g]\n"
                    "  %s after %d cycles (%.1f work units, %.3f s): residual %.3e, force error %.3e\n"
                    "  Delta_inf = %.6f   hc = %.6f   hmin = %.6f   pmax = %.5f   (Hertzian units)\n"
                    "  hc_moes = %.5f   hmin_moes = %.5f\n",
                    p.M, p.L, p.kappa, p.grid, s.coarse_grid, common::to_string(p.viscosity).c_str(),
                    common::to_string(p.density).c_str(), p.alpha_ref, s.domain.x_in, s.domain.x_out,
                    s.domain.y_half, s.domain.y_half, to_string(s.status), s.cycles, s.work_units, s.wall_s,
                    s.residual, s.force_error, s.delta_inf, s.hc, s.hmin, s.pmax, s.hc_moes, s.hmin_moes);
        if (!s.converged) std::printf("  NOT CONVERGED: %s\n", s.reason.c_str());
        if (!in.out.empty()) std::printf("  wrote %s\n", in.out.c_str());
    }
    return s.converged ? 0 : 2;
}

} // namespace

/// The inputs, bound to the subcommand's options.
struct SolveCommand::State : SolveInputs {};

SolveCommand::SolveCommand(CLI::App& app) : s_(std::make_unique<State>()) {
    SolveInputs& in = *s_;
    auto* sub = app.add_subcommand(
        "solve", "solve one steady EHL contact at (M, L, kappa): pressure P and film H on a square grid by "
                 "multigrid, in the Hertzian scaling; prints the approach Delta_inf, the central and minimum "
                 "film and the peak pressure (text or --json) and writes the fields to HDF5 (--out)");
    in.cmd = sub;
    SteadyProblem& p = in.problem;
    sub->add_option("--config", in.config,
                    "TOML file with the same inputs (keys below; flags given here win over it)")
        ->check(CLI::ExistingFile);
    sub->add_option("--set", in.overrides,
                    "override a config key, e.g. --set solver.max_cycles=60 (repeatable; keys below)")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    // Ranges as checked by validate(SteadyProblem) / validate(Domain) after parsing (not by CLI11).
    sub->add_option("--M", p.M, "Moes load parameter M [-], in [0.01, 1e6]")->capture_default_str();
    sub->add_option("--L", p.L, "Moes lubricant parameter L [-], in [0, 100] (0 = isoviscous)")
        ->capture_default_str();
    sub->add_option("--kappa", p.kappa, "ellipticity a/b [-], in [0.03, 1]")->capture_default_str();
    sub->add_option("--grid", p.grid, "points per side of the finest grid, 2^k + 1 in [5, 4097]")
        ->capture_default_str();
    sub->add_option("--viscosity", in.viscosity, "viscosity-pressure law: roelands | barus")
        ->capture_default_str();
    sub->add_option("--density", in.density, "density-pressure law: dowson-higginson | incompressible")
        ->capture_default_str();
    sub->add_option("--alpha-ref", p.alpha_ref, "closure p_h = alpha_bar/alpha_ref [1/Pa], > 0")
        ->capture_default_str();
    sub->add_option("--z", p.z, "Roelands pressure-viscosity index z [-], in [0.001, 2]")
        ->capture_default_str();
    sub->add_option("--p0", p.p0, "Roelands reference pressure p0 [Pa], > 0")->capture_default_str();
    sub->add_option("--x-in", in.x_in, "inlet X = x/a, in [-1000, -1]; 0 = rule from M, L, kappa")
        ->capture_default_str();
    sub->add_option("--x-out", in.x_out, "outlet X, in [1, 1000]; 0 = rule")->capture_default_str();
    sub->add_option("--y-half", in.y_half, "half width Y = y/b, in [1, 1000]; 0 = rule")
        ->capture_default_str();
    sub->add_option("--max-cycles", p.max_cycles,
                    "finest-grid cycle limit per strategy attempt, integer in [0, 10000]")
        ->capture_default_str();
    sub->add_option("--tol-residual", p.tol_residual, "tolerance of the mean |Reynolds residual|, > 0")
        ->capture_default_str();
    sub->add_option("--tol-force", p.tol_force, "tolerance of the load balance |1 - load|, > 0")
        ->capture_default_str();
    sub->add_option("--tol-delta", p.tol_delta, "tolerance of the Delta change per cycle, > 0")
        ->capture_default_str();
    sub->add_option("--out", in.out,
                    "write P, H, X, Y and all inputs/summary (attributes) to this HDF5 file");
    sub->add_flag("--json", in.json, "print one JSON object on stdout");
    sub->footer(
        "Exit code: 0 converged, 2 not converged (the results are still written), 1 invalid input or "
        "error.\n\nConfig keys of --config / --set (ranges checked when the file is read: tolerances, "
        "alpha_ref and p0 are bounded there more tightly than as flags):\n" +
        solve_schema().describe());
}

SolveCommand::~SolveCommand() = default;

int SolveCommand::run() {
    if (!*s_->cmd) return -1;
    return run_solve(*s_);
}

} // namespace ehl
