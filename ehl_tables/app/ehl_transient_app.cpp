#include "ehl_tables/app/ehl_transient_app.hpp"

#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/table/table_schema.hpp"
#include "ehl_tables/app/contact_cli_options.hpp"
#include "ehl_tables/app/json_attributes.hpp"
#include "ehl_tables/transient/damping_fit.hpp"
#include "ehl_tables/transient/transient_solver.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

namespace ehl {

struct TransientCommand::State {
    TransientProblem problem;
    ContactCliOptions contact; ///< laws, closure, domain
    bool quasi_static = false;
    bool estimate_error = false;
    int coarse_grid = 0;
    double dt_ratio = 0.5;
    double flag_fraction = 0.2;
    int spring_points = 5;
    std::string out;
    bool json = false;
    CLI::App* cmd = nullptr;
};

TransientCommand::TransientCommand(CLI::App& app) : s_(std::make_unique<State>()) {
    State& s = *s_;
    TransientProblem& p = s.problem;
    p.steady.M = 200.0;
    p.steady.L = 10.0;
    p.steady.kappa = 1.0;
    p.steady.grid = 129;
    auto* c = app.add_subcommand(
        "transient",
        "transient EHL run of one contact at (M, L, kappa) with the ball's equation of motion (eq 4), "
        "released by a lift or an initial velocity, and the least-squares damping C of the spring-damper "
        "model (eqs 8, 10) fitted to its motion; prints C with the run statistics (text or --json) and "
        "writes the time histories to HDF5 (--out)");
    s.cmd = c;
    c->add_option("--M", p.steady.M, "Moes load parameter M [-]")->capture_default_str();
    c->add_option("--L", p.steady.L, "Moes lubricant parameter L [-]")->capture_default_str();
    c->add_option("--kappa", p.steady.kappa, "ellipticity a/b in [0.03, 1] [-]")->capture_default_str();
    c->add_option("--omega", p.omega, "dimensionless frequency Omega (eq 5; 5.13: dry undamped period 1) [-]")
        ->capture_default_str();
    c->add_option("--grid", p.steady.grid, "points per side of the finest grid, 2^k + 1")
        ->capture_default_str();
    c->add_option("--lift", p.lift, "release: ball held at Delta_inf - lift, then let go [-]")
        ->capture_default_str();
    c->add_option("--velocity", p.velocity, "release velocity dDelta/dT [-]")->capture_default_str();
    c->add_option("--t-end", p.t_end, "end time T [-]")->capture_default_str();
    c->add_option("--dt", p.dt, "time step dT [-] (default: mesh size dX)");
    c->add_option("--snapshot", p.snapshot_times, "store P, H at this time T (repeatable)")
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    c->add_flag("--quasi-static", s.quasi_static,
                "check run without the squeeze term d(rho H)/dT: no physical damping, the fit measures the "
                "method's own damping");
    c->add_flag("--error-estimate", s.estimate_error,
                "also run dT * dt-ratio and the coarse grid (the refined grid 2 grid - 1 where the coarse "
                "run fails): numerical part of C (Richardson), flag > 20 %");
    c->add_option("--coarse-grid", s.coarse_grid,
                  "grid of the spatial error estimate (default (grid + 1)/2)");
    c->add_option("--dt-ratio", s.dt_ratio, "time step ratio of the temporal error estimate")
        ->capture_default_str();
    c->add_option("--flag-fraction", s.flag_fraction, "flag when |numerical part| > fraction * C")
        ->capture_default_str();
    c->add_option("--spring-points", s.spring_points, "steady solves of the self-consistent spring")
        ->capture_default_str();
    add_contact_options(*c, s.contact, p.steady);
    c->add_option("--tol-residual", p.tol_residual, "per step: mean |Reynolds residual|")
        ->capture_default_str();
    c->add_option("--tol-force", p.tol_force, "per step: |load-equation residual|")->capture_default_str();
    c->add_option("--tol-delta", p.tol_delta, "per step: |Delta change| per cycle")->capture_default_str();
    c->add_option("--max-cycles", p.max_cycles_per_step, "FAS cycles per time step")->capture_default_str();
    c->add_option("--out", s.out,
                  "write histories, fit, spring, snapshots and inputs (attributes) to this HDF5 file");
    c->add_flag("--json", s.json, "print one JSON object on stdout");
    c->footer("Exit code: 0 converged and fitted, 2 not converged or fit failed (the results are still "
              "written), 1 invalid input or error.");
}

TransientCommand::~TransientCommand() = default;

namespace {

nlohmann::json run_json(const DampingRun& r) {
    return {{"grid", r.grid},
            {"dt", r.dt},
            {"C", r.C},
            {"C_fit_rms", r.fit_rms},
            {"C_energy", r.C_energy},
            {"zeta", r.zeta},
            {"ok", r.ok},
            {"reason", r.reason},
            {"steps", r.steps},
            {"cycles", r.cycles},
            {"delta_inf", r.delta_inf},
            {"wall_s", r.wall_s},
            {"cpu_s", r.cpu_s}};
}

/// The inputs of the run into j.
void add_inputs(nlohmann::json& j, const TransientProblem& p, const EhlTransientResult& t,
                bool quasi_static) {
    j["command"] = "transient";
    j["version"] = common::program_version();
    j["commit"] = common::git_commit();
    j["M"] = p.steady.M;
    j["L"] = p.steady.L;
    j["kappa"] = p.steady.kappa;
    j["omega"] = p.omega;
    j["grid"] = t.grid;
    j["dt"] = t.dt;
    j["dx"] = t.dx;
    j["lift"] = p.lift;
    j["velocity"] = p.velocity;
    j["t_end"] = p.t_end;
    j["quasi_static"] = quasi_static;
    j["viscosity"] = common::to_string(p.steady.viscosity);
    j["density"] = common::to_string(p.steady.density);
    j["alpha_ref"] = p.steady.alpha_ref;
    j["z"] = p.steady.z;
    j["p0"] = p.steady.p0;
    j["domain"] = {{"x_in", t.domain.x_in}, {"x_out", t.domain.x_out}, {"y_half", t.domain.y_half}};
}

/// The release, the fitted spring-damper model and its spring, and eq 11 where it applies, into j.
void add_fit(nlohmann::json& j, const TransientProblem& p, const DampingRunResult& r) {
    const EhlTransientResult& t = r.transient;
    const DampingFit& f = r.fit;
    j["delta_inf"] = t.delta_inf;
    j["delta0"] = t.delta0;
    j["force0"] = t.force0;
    j["C"] = f.C;
    j["C_fit_rms"] = f.rms;
    j["C_fit_rms_relative"] = f.rms_relative;
    j["C_energy"] = f.C_energy;
    j["zeta"] = f.zeta;
    j["zeta_log"] = f.zeta_log;
    j["stiffness"] = f.stiffness;
    j["period"] = f.period;
    j["spring_misfit"] = r.summary.spring_misfit;
    if (r.spring)
        j["spring"] = {{"M", r.spring->M_samples()},
                       {"delta_inf", r.spring->delta_samples()},
                       {"max_sample_misfit", r.spring->max_sample_misfit()}};
    if (p.steady.kappa == 1.0 && p.steady.L <= common::fit_domain.L_max &&
        p.steady.M >= common::fit_domain.M_min && p.steady.M <= common::fit_domain.M_max)
        j["C_eq11"] = common::eq11_damping(p.steady.M, p.steady.L).value;
}

/// Step counts and times of the run, and the scheme's own damping of film modulations, into j.
void add_run_statistics(nlohmann::json& j, const EhlTransientResult& t, const DampingFit& f) {
    j["steps"] = t.steps;
    j["unconverged_steps"] = t.unconverged_steps;
    j["relax_fallbacks"] = t.relax_fallbacks;
    j["cycles"] = t.total_cycles;
    j["cycles_per_step"] = t.steps > 0 ? static_cast<double>(t.total_cycles) / t.steps : 0.0;
    j["work_units_per_step"] = t.steps > 0 ? t.work_units / t.steps : 0.0;
    j["time_per_step_s"] = t.steps > 0 ? (t.wall_s - t.setup_s) / t.steps : 0.0;
    j["transient_wall_s"] = t.wall_s;
    j["transient_cpu_s"] = t.cpu_s;
    j["cpu_per_step_s"] = t.steps > 0 ? t.steps_cpu_s / t.steps : 0.0;
    j["setup_s"] = t.setup_s;
    if (t.dx > 0.0 && f.period > 0.0) // scheme's own damping of film modulations at this dX, dT and frequency
        j["advection_amplitude_ratio"] =
            advection_amplitude_ratio(t.dx, t.dt, 2.0 * std::numbers::pi / f.period, 2.0);
}

/// The numerical-error estimate of C and its three runs into j.
void add_estimate(nlohmann::json& j, const DampingEstimate& est) {
    j["numerical_error"] = est.numerical_error;
    j["time_part"] = est.time_part;
    j["space_part"] = est.space_part;
    j["C_extrapolated"] = est.C_extrapolated;
    j["status"] = common::table::to_string(static_cast<common::table::CaseStatus>(est.status));
    j["status_code"] = est.status;
    j["status_reason"] = est.reason;
    j["runs"] = {run_json(est.base), run_json(est.fine_time), run_json(est.space_run)};
}

nlohmann::json summary_json(const TransientProblem& p, const DampingRunResult& r, const DampingEstimate* est,
                            bool quasi_static, double wall_s) {
    const EhlTransientResult& t = r.transient;
    namespace tb = common::table;
    // with an error estimate, "converged" also needs the estimate runs (a flagged C is converged)
    const bool est_ok = !est || est->status == static_cast<std::int32_t>(tb::CaseStatus::converged) ||
                        est->status == static_cast<std::int32_t>(tb::CaseStatus::flagged);
    const bool base_ok = r.summary.ok && t.converged;
    const bool ok = base_ok && est_ok;
    nlohmann::json j;
    add_inputs(j, p, t, quasi_static);
    add_fit(j, p, r);
    j["converged"] = ok;
    j["reason"] = ok        ? std::string()
                  : base_ok ? "error estimate: " + est->reason
                            : (t.converged ? r.summary.reason : t.reason);
    add_run_statistics(j, t, r.fit);
    if (est) add_estimate(j, *est);
    j["cpu_s"] = est ? est->cpu_s : r.summary.cpu_s;
    j["wall_s"] = wall_s;
    return j;
}

void write_h5(const std::string& target, const nlohmann::json& summary, const DampingRunResult& r) {
    const EhlTransientResult& t = r.transient;
    const TransientHistory& h = t.history;
    common::TemporaryFile tmp(target);
    {
        auto f = common::h5::File::create(tmp.path());
        f.write("/history/T", h.T);
        f.write("/history/delta", h.delta);
        f.write("/history/velocity", h.velocity);
        f.write("/history/acceleration", h.acceleration);
        f.write("/history/force", h.force);
        f.write("/history/hc", h.hc);
        f.write("/history/hmin", h.hmin);
        f.write("/history/pmax", h.pmax);
        f.write("/history/residual", h.residual);
        const std::vector<std::int32_t> cyc(h.cycles.begin(), h.cycles.end());
        f.write("/history/cycles", std::span<const std::int32_t>(cyc), {cyc.size()});
        f.set_attribute(
            "/history", "meaning",
            "time levels T_n = n dT: approach Delta, dDelta/dT, d2Delta/dT2, contact force (3/(2 pi)) int "
            "P, central film H(0,0), minimum film, maximum pressure, final mean |Reynolds residual|, FAS "
            "cycles of the step (Hertzian units)");
        if (!r.fit.model.empty()) {
            f.write("/fit/delta", r.fit.model);
            f.set_attribute(
                "/fit/delta", "meaning",
                "Delta(T) of the fitted spring-damper model eq 8 (Newmark + Newton, same time levels)");
            f.set_attribute("/fit", "C", r.fit.C);
            f.set_attribute("/fit", "rms", r.fit.rms);
        }
        if (r.spring) {
            f.write("/spring/M", r.spring->M_samples());
            f.write("/spring/delta_inf", r.spring->delta_samples());
            f.set_attribute("/spring", "meaning",
                            "steady Delta_inf(M') of the same discretization (same physical domain and grid) "
                            "defining the EHL spring of eq 10");
        }
        if (t.steady.P.size() > 0) {
            const std::size_t ny = static_cast<std::size_t>(t.steady.P.rows()),
                              nx = static_cast<std::size_t>(t.steady.P.cols());
            f.write("/X", t.steady.X);
            f.write("/Y", t.steady.Y);
            f.write("/steady/P", std::span<const double>(t.steady.P.data(), ny * nx), {ny, nx});
            f.write("/steady/H", std::span<const double>(t.steady.H.data(), ny * nx), {ny, nx});
            f.set_attribute("/steady", "meaning",
                            "equilibrium (steady) P and H, row j = Y_j, column i = X_i");
            if (!t.snapshots.empty()) {
                std::vector<double> ts, P, H;
                for (const FieldSnapshot& s : t.snapshots) {
                    ts.push_back(s.T);
                    P.insert(P.end(), s.P.data(), s.P.data() + s.P.size());
                    H.insert(H.end(), s.H.data(), s.H.data() + s.H.size());
                }
                f.write("/snapshots/T", ts);
                f.write("/snapshots/P", std::span<const double>(P), {ts.size(), ny, nx});
                f.write("/snapshots/H", std::span<const double>(H), {ts.size(), ny, nx});
                f.set_attribute("/snapshots", "meaning",
                                "P and H at the times /snapshots/T, dims (time, Y, X)");
            }
        }
        write_json_attributes(f, "/", summary);
        f.set_attribute("/", "summary_json", summary.dump());
        f.set_attribute("/", "scaling",
                        "Hertzian: X = x/a, Y = y/b, P = p/p_h, H = h/c, Delta = delta/c, T = t u_s/(2a)");
        f.flush();
    }
    tmp.commit();
}

} // namespace

int TransientCommand::run() {
    State& s = *s_;
    if (!*s.cmd) return -1;
    const auto t0 = std::chrono::steady_clock::now();
    TransientProblem& p = s.problem;
    apply_contact_options(s.contact, p.steady);
    p.squeeze = !s.quasi_static;
    common::require_range("--spring-points", s.spring_points, 2, 20);
    validate(p); // throws common::Error naming the field
    DampingSettings ds;
    ds.run = p;
    ds.estimate_error = s.estimate_error;
    ds.coarse_grid = s.coarse_grid;
    ds.dt_ratio = s.dt_ratio;
    ds.flag_fraction = s.flag_fraction;
    ds.spring_points = s.spring_points;
    DampingRunResult base;
    const DampingEstimate est = estimate_damping(ds, &base);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const nlohmann::json j = summary_json(p, base, s.estimate_error ? &est : nullptr, s.quasi_static, wall);
    if (!s.out.empty()) write_h5(s.out, j, base);
    namespace tb = common::table;
    const bool est_ok = est.status == static_cast<std::int32_t>(tb::CaseStatus::converged) ||
                        est.status == static_cast<std::int32_t>(tb::CaseStatus::flagged);
    const bool ok = j["converged"].get<bool>() && (!s.estimate_error || est_ok);
    if (s.json) {
        std::cout << j.dump(2) << "\n";
    } else {
        const EhlTransientResult& t = base.transient;
        std::printf(
            "ehl_tables transient: M = %g, L = %g, kappa = %g, Omega = %g, grid %d^2, dT = %.6g (dX = %.6g), "
            "%s%s release: lift %g, velocity %g, T_end %g\n",
            p.steady.M, p.steady.L, p.steady.kappa, p.omega, t.grid, t.dt, t.dx,
            s.quasi_static ? "QUASI-STATIC (no squeeze term), " : "", "", p.lift, p.velocity, p.t_end);
        std::printf("  equilibrium Delta_inf = %.6f, Delta_0 = %.6f, force at release %.6f\n", t.delta_inf,
                    t.delta0, t.force0);
        std::printf("  %d steps, %.2f cycles/step, %.1f work units/step, %.4f s/step, setup %.2f s, "
                    "transient %.2f s\n",
                    t.steps, t.steps ? double(t.total_cycles) / t.steps : 0.0,
                    t.steps ? t.work_units / t.steps : 0.0, t.steps ? (t.wall_s - t.setup_s) / t.steps : 0.0,
                    t.setup_s, t.wall_s);
        if (base.summary.ok)
            std::printf(
                "  C = %.6g (least squares, eq 8 with the self-consistent spring), fit rms %.3g (%.2f %% of "
                "the "
                "amplitude)\n  C_energy = %.6g, zeta = %.5g (linearised), zeta_log = %.5g (decrement), "
                "stiffness dI/dDelta = %.5g\n",
                base.fit.C, base.fit.rms, 100.0 * base.fit.rms_relative, base.fit.C_energy, base.fit.zeta,
                base.fit.zeta_log, base.fit.stiffness);
        if (j.contains("C_eq11"))
            std::printf("  eq 11 (fit at Omega = 5.13): C = %.6g\n", j["C_eq11"].get<double>());
        if (s.estimate_error && est_ok)
            std::printf(
                "  numerical part of C: %.3g (time %.3g from dT*%g: C = %.6g; space %.3g from grid %d: C = "
                "%.6g) -> C_extrapolated %.6g, status %s%s%s\n",
                est.numerical_error, est.time_part, s.dt_ratio, est.fine_time.C, est.space_part,
                est.space_run.grid, est.space_run.C, est.C_extrapolated,
                common::table::to_string(static_cast<common::table::CaseStatus>(est.status)),
                est.reason.empty() ? "" : ": ", est.reason.c_str());
        if (!ok)
            std::printf("  NOT CONVERGED: %s\n", (j["reason"].get<std::string>() + " " + est.reason).c_str());
        if (!s.out.empty()) std::printf("  wrote %s\n", s.out.c_str());
    }
    return ok ? 0 : 2;
}

} // namespace ehl
