#include "ehl_tables/app/impedance_app.hpp"

#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "common/io/output.hpp"
#include "common/physics/lubricant.hpp"
#include "ehl_tables/app/contact_cli_options.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/impedance/linear_impedance.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ehl {

struct ImpedanceCommand::State {
    ImpedanceSettings settings;
    std::vector<double> w{1.0, 2.0, 3.0, 4.5, 6.5};
    ContactCliOptions contact; ///< laws, closure, domain
    bool quasi_static = false;
    std::string method = "time"; ///< time: forced oscillation; linear: the linearised problem
    std::string out;
    bool json = false;
    CLI::App* cmd = nullptr;
};

ImpedanceCommand::ImpedanceCommand(CLI::App& app) : s_(std::make_unique<State>()) {
    State& s = *s_;
    ImpedanceSettings& st = s.settings;
    TransientProblem& p = st.run;
    p.steady.M = 200.0;
    p.steady.L = 10.0;
    p.steady.kappa = 1.0;
    p.steady.grid = 129;
    p.tol_force = impedance_tol_force;
    p.tol_residual = impedance_tol_residual;
    p.lift = 0.0;
    auto* c = app.add_subcommand(
        "impedance",
        "dynamic stiffness k(w) and damping C(w) of one contact at (M, L, kappa) by forced oscillation at "
        "each frequency of --w: Delta(T) = Delta_inf + A sin(w T) prescribed, the contact force's first "
        "harmonic = A (k sin + w C cos) (eq 8 convention, Hertzian units), or (--method linear) from the "
        "linearised problem in the frequency domain; prints a table (text or --json) "
        "and writes it as CSV (--out)");
    s.cmd = c;
    c->add_option("--M", p.steady.M, "Moes load parameter M [-]")->capture_default_str();
    c->add_option("--L", p.steady.L, "Moes lubricant parameter L [-]")->capture_default_str();
    c->add_option("--kappa", p.steady.kappa, "ellipticity a/b in [0.03, 1] [-]")->capture_default_str();
    c->add_option("--grid", p.steady.grid, "points per side of the finest grid, 2^k + 1")
        ->capture_default_str();
    c->add_option("--w", s.w,
                  "angular frequencies of the motion [1/unit T] (list; a free oscillation of eq 8 at Omega "
                  "has w ~ Omega sqrt(k): Omega 5.13 -> w ~ 2 pi)")
        ->capture_default_str()
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->delimiter(',');
    c->add_option("--amplitude", st.amplitude, "A of the motion [-]")->capture_default_str();
    c->add_option("--fit-periods", st.fit_periods, "whole periods in the fit window")->capture_default_str();
    c->add_option(
        "--settle", st.settle,
        "settling time before the window [-] (default: domain length x_out - x_in plus one period)");
    c->add_option("--dt", p.dt, "time step dT [-] (default: mesh size dX)");
    c->add_option("--method", s.method,
                  "time: forced oscillation in the time domain; linear: the linearised problem in the "
                  "frequency domain around the steady solution (dense solve, --grid <= " +
                      std::to_string(linear_impedance_max_grid) +
                      "; --amplitude, --fit-periods, --settle, "
                      "--dt, --tol-*, --max-cycles unused)")
        ->check(CLI::IsMember({"time", "linear"}))
        ->capture_default_str();
    c->add_flag("--quasi-static", s.quasi_static,
                "without the squeeze term d(rho H)/dT: C must come out 0 and k the steady dI/dDelta");
    add_contact_options(*c, s.contact, p.steady);
    c->add_option("--tol-residual", p.tol_residual, "per step: mean |Reynolds residual|")
        ->capture_default_str();
    c->add_option("--tol-force", p.tol_force, "per step: |contact force change| over the last cycle")
        ->capture_default_str();
    c->add_option("--max-cycles", p.max_cycles_per_step, "FAS cycles per time step")->capture_default_str();
    c->add_option("--out", s.out, "CSV file, one row per frequency (rewritten after each)");
    c->add_flag("--json", s.json, "print one JSON object on stdout");
    c->footer("Exit code: 0 every frequency converged, 2 otherwise (the rows are still written), 1 invalid "
              "input or error.");
}

ImpedanceCommand::~ImpedanceCommand() = default;

namespace {

nlohmann::json inputs_json(const ImpedanceSettings& st, const Domain& dom, bool quasi_static) {
    const TransientProblem& p = st.run;
    return {{"M", p.steady.M},
            {"L", p.steady.L},
            {"kappa", p.steady.kappa},
            {"grid", p.steady.grid},
            {"dt", p.dt},
            {"amplitude", st.amplitude},
            {"fit_periods", st.fit_periods},
            {"settle", st.settle},
            {"quasi_static", quasi_static},
            {"viscosity", common::to_string(p.steady.viscosity)},
            {"density", common::to_string(p.steady.density)},
            {"alpha_ref", p.steady.alpha_ref},
            {"z", p.steady.z},
            {"p0", p.steady.p0},
            {"domain", {{"x_in", dom.x_in}, {"x_out", dom.x_out}, {"y_half", dom.y_half}}},
            {"tol_residual", p.tol_residual},
            {"tol_force", p.tol_force},
            {"max_cycles", p.max_cycles_per_step}};
}

nlohmann::json point_json(const ImpedancePoint& r) {
    return {{"w", r.w},
            {"omega_equiv", r.omega_equiv},
            {"k", r.k},
            {"C", r.C},
            {"mean_force", r.mean_force},
            {"second_harmonic", r.second_harmonic},
            {"fit_rms", r.fit_rms},
            {"delta_inf", r.delta_inf},
            {"t_from", r.t_from},
            {"t_end", r.t_end},
            {"steps", r.steps},
            {"cycles_per_step", r.cycles_per_step},
            {"converged", r.converged},
            {"reason", r.reason},
            {"wall_s", r.wall_s}};
}

common::Table rows_table(const std::vector<ImpedancePoint>& pts) {
    common::Table t({"w", "omega_equiv", "k", "C", "mean_force", "second_harmonic", "fit_rms", "steps",
                     "cycles_per_step", "converged", "wall_s", "reason"});
    for (const ImpedancePoint& r : pts)
        t.row()
            .add(r.w)
            .add(r.omega_equiv)
            .add(r.k)
            .add(r.C)
            .add(r.mean_force)
            .add(r.second_harmonic)
            .add(r.fit_rms)
            .add(static_cast<double>(r.steps))
            .add(r.cycles_per_step)
            .add(r.converged ? 1.0 : 0.0)
            .add(r.wall_s)
            .add(r.reason);
    return t;
}

} // namespace

namespace {

/// The low-frequency limit and the points of one run, whichever the method.
struct Measured {
    LowFrequencyResponse lf;
    std::vector<ImpedancePoint> pts;
    bool ok = false;
};

/// Forced oscillation at every w (the CSV rewritten after each), the w -> 0 limit from held films.
Measured run_time_domain(ImpedanceSettings& st, const std::vector<double>& ws, const std::string& provenance,
                         const std::string& out) {
    Measured m;
    // the w -> 0 limit from steady solves alone, the reference the low frequencies must approach
    m.lf = low_frequency_response(st.run);
    const LowFrequencyResponse& lf = m.lf;
    std::fprintf(stderr, "impedance: w -> 0 from steady solves (squeeze term on): k0 = %.6g, C0 = %.6g%s%s\n",
                 lf.k0, lf.C0, lf.converged ? "" : ", NOT CONVERGED: ", lf.reason.c_str());
    const std::string provenance_lf = provenance +
                                      "\nw -> 0 limit from steady solves (held films at Delta_inf +- " +
                                      common::format_value(low_frequency_eps) +
                                      ", quasi-static squeeze source, with the squeeze term also under "
                                      "--quasi-static): k0 = " +
                                      common::format_value(lf.k0) + ", C0 = " + common::format_value(lf.C0) +
                                      (lf.converged ? std::string() : ", not converged: " + lf.reason);
    m.ok = lf.converged;
    for (double w : ws) {
        st.w = w;
        m.pts.push_back(measure_impedance(st));
        const ImpedancePoint& r = m.pts.back();
        m.ok = m.ok && r.converged;
        std::fprintf(stderr,
                     "impedance: w = %g: k = %.6g, C = %.6g, Omega_equiv = %.4g (%d steps, %.2f s)%s%s\n", w,
                     r.k, r.C, r.omega_equiv, r.steps, r.wall_s,
                     r.converged ? "" : ", NOT CONVERGED: ", r.reason.c_str());
        if (!out.empty()) common::write_text_atomic(out, rows_table(m.pts).csv(provenance_lf));
    }
    return m;
}

/// A frequency-domain point in the row format of the forced oscillation (no time steps, no fit: those
/// fields 0; mean force the base state's load).
ImpedancePoint as_row(const LinearImpedancePoint& q, const SteadySolution& base) {
    ImpedancePoint r;
    r.w = q.w;
    r.k = q.k;
    r.C = q.C;
    r.omega_equiv = q.k > 0.0 ? q.w / std::sqrt(q.k) : 0.0;
    r.mean_force = 1.0 - base.force_error;
    r.delta_inf = base.delta_inf;
    r.converged = q.converged;
    r.reason = q.reason;
    r.wall_s = q.wall_s;
    return r;
}

/// The linearised problem at w = 0 and every w (one steady solve); the w -> 0 limit is its w = 0 point.
Measured run_linear(const TransientProblem& p, const std::vector<double>& ws, const std::string& provenance,
                    const std::string& out) {
    LinearImpedanceProblem lp;
    lp.steady = p.steady;
    lp.tol_residual = p.tol_residual_steady;
    lp.tol_force = p.tol_force_steady;
    lp.tol_delta = p.tol_delta_steady;
    lp.squeeze = p.squeeze;
    lp.w = {0.0};
    lp.w.insert(lp.w.end(), ws.begin(), ws.end());
    LinearImpedanceProblem lp0 = lp; // the w -> 0 limit with the squeeze term, as the time method gives it
    lp0.squeeze = true;
    const LinearImpedanceResult r = solve_linear_impedance(lp);
    Measured m;
    m.ok = r.converged;
    m.lf.k0 = r.points.empty() ? 0.0 : r.points[0].k;
    m.lf.C0 = r.points.empty() ? 0.0 : r.points[0].C;
    m.lf.delta_inf = r.steady.delta_inf;
    m.lf.converged = r.converged;
    m.lf.reason = r.reason;
    if (!p.squeeze) {
        lp0.w = {0.0};
        const LinearImpedanceResult r0 = solve_linear_impedance(lp0);
        m.lf.C0 = r0.points.empty() ? 0.0 : r0.points[0].C;
    }
    std::string iterations; // GMRES iterations of the points w > 0
    for (std::size_t k = 1; k < r.points.size(); ++k) {
        m.pts.push_back(as_row(r.points[k], r.steady));
        iterations += (k > 1 ? ", " : "") + std::to_string(r.points[k].iterations);
    }
    std::fprintf(stderr,
                 "impedance (linear): %d unknowns, steady %.2f s, assembly %.2f s; w -> 0: k0 = %.6g, "
                 "C0 = %.6g; GMRES iterations per w: %s%s%s\n",
                 r.unknowns, r.steady_s, r.assembly_s, m.lf.k0, m.lf.C0, iterations.c_str(),
                 r.converged ? "" : ", FAILED: ", r.reason.c_str());
    const std::string provenance_lf = provenance +
                                      "\nlinearised problem in the frequency domain; w -> 0 limit "
                                      "of the same (squeeze term on): k0 = " +
                                      common::format_value(m.lf.k0) +
                                      ", C0 = " + common::format_value(m.lf.C0);
    if (!out.empty()) common::write_text_atomic(out, rows_table(m.pts).csv(provenance_lf));
    return m;
}

} // namespace

int ImpedanceCommand::run() {
    State& s = *s_;
    if (!*s.cmd) return -1;
    ImpedanceSettings& st = s.settings;
    TransientProblem& p = st.run;
    apply_contact_options(s.contact, p.steady);
    p.squeeze = !s.quasi_static;
    const bool linear = s.method == "linear";
    if (s.w.empty()) throw common::Error("--w: at least one frequency needed");
    for (double w : s.w)
        common::require_range("--w", w, 1e-2, 1e3);
    common::require_range("--amplitude", st.amplitude, 1e-6, 0.5);
    common::require_range("--fit-periods", st.fit_periods, 1, 1000);
    if (linear && p.steady.grid > linear_impedance_max_grid)
        throw common::Error("--method linear: --grid " + std::to_string(p.steady.grid) +
                            " is above the limit " + std::to_string(linear_impedance_max_grid) +
                            " of its dense solve (use --grid " + std::to_string(linear_impedance_max_grid) +
                            " or less, or --method time)");
    for (double w : s.w) { // every frequency checked before the first run: no partial output
        ImpedanceSettings check = st;
        check.w = w;
        if (!linear) validate(check);
    }
    const Domain dom =
        p.steady.domain ? *p.steady.domain : default_domain(p.steady.M, p.steady.L, p.steady.kappa);
    const nlohmann::json inputs = inputs_json(st, dom, s.quasi_static);
    const std::string provenance = "ehl_tables impedance " + std::string(common::program_version()) + " (" +
                                   common::git_commit() + "); inputs " + inputs.dump() +
                                   (linear ? "; method linear" : "") +
                                   "; Hertzian units, force - mean = A (k sin(w T) + w C cos(w T))";
    const Measured m =
        linear ? run_linear(p, s.w, provenance, s.out) : run_time_domain(st, s.w, provenance, s.out);
    const LowFrequencyResponse& lf = m.lf;
    if (s.json) {
        nlohmann::json j;
        j["command"] = "impedance";
        j["version"] = common::program_version();
        j["commit"] = common::git_commit();
        j["method"] = s.method;
        j["inputs"] = inputs;
        j["points"] = nlohmann::json::array();
        for (const ImpedancePoint& r : m.pts)
            j["points"].push_back(point_json(r));
        j["low_frequency"] = {
            {"k0", lf.k0}, {"C0", lf.C0}, {"converged", lf.converged}, {"reason", lf.reason}};
        j["converged"] = m.ok;
        std::cout << j.dump(2) << "\n";
    } else {
        std::printf("ehl_tables impedance: M = %g, L = %g, kappa = %g, grid %d^2, amplitude %g%s%s\n%s",
                    p.steady.M, p.steady.L, p.steady.kappa, p.steady.grid, st.amplitude,
                    s.quasi_static ? ", QUASI-STATIC (no squeeze term)" : "",
                    linear ? ", linearised problem (frequency domain)" : "",
                    rows_table(m.pts).pretty().c_str());
        std::printf("w -> 0 limit from %s (squeeze term on): k0 = %.6g, C0 = %.6g%s\n",
                    linear ? "the linearised problem" : "steady solves", lf.k0, lf.C0,
                    lf.converged ? "" : " (NOT CONVERGED)");
        if (!s.out.empty()) std::printf("wrote %s\n", s.out.c_str());
    }
    return m.ok ? 0 : 2;
}

} // namespace ehl
