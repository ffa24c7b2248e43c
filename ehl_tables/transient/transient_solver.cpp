#include "ehl_tables/transient/transient_solver.hpp"

#include "common/core/error.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/multigrid/fas_cycle.hpp"
#include "ehl_tables/steady/discretization.hpp"
#include "ehl_tables/steady/solver_timing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <numbers>

namespace ehl {

namespace {

/// The cycle settings of the runs that continue from a converged steady solution (the tightened steady
/// solve, the time steps, the held films): those of the steady solve with `coarse_iterations`, Delta by
/// the outer secant update at full step, no thick-film slope floor and no line search.
CycleParams restart_cycle_params(const SteadyProblem& p, int coarse_grid, int coarse_iterations) {
    CycleParams cp = cycle_params(p, coarse_grid);
    cp.coarse_iterations = coarse_iterations;
    cp.delta_in_cycle = false;
    cp.delta_outer_relax = 1.0;
    cp.thick_film = false;
    cp.line_search = false; // (line_search_growth then unused)
    return cp;
}

/// Convergence state of the finest level after a cycle.
struct StepState {
    double res = 0.0;  ///< mean |Reynolds residual|
    double ferr = 0.0; ///< load-equation residual
    double dd = 0.0;   ///< |Delta change| over the cycle
    bool finite = true;
};

/// Cycles on the finest level until the tolerances are met. With update_delta the load equation
/// (force_rhs, delta_coef of the level) closes Delta by the secant update; else Delta stays fixed and the
/// load equation is not enforced (with force_settled, the contact force must then change by less than
/// tol_force over the last cycle). Returns the cycles used (negative if not converged).
int iterate(FasSolver& fs, bool update_delta, double tol_res, double tol_force, double tol_delta,
            int max_cycles, StepState& st, bool trace = false, double delta_weight = 1.0,
            bool force_settled = false) {
    Level& t = fs.top();
    fs.reset_secant();
    double fold = load_integral(t);
    for (int c = 1; c <= max_cycles; ++c) {
        const double dold = t.delta;
        fs.cycle(fs.ntop());
        if (update_delta) fs.delta_update(t);
        compute_residual(t, fs.phys, true);
        st.res = mean_abs_residual(t);
        st.ferr = load_residual(t);
        st.dd = std::fabs(t.delta - dold);
        st.finite = std::isfinite(st.res) && std::isfinite(t.delta) && t.P.allFinite();
        if (!st.finite) return -c;
        if (trace) {
            Eigen::Index mi = 0, mj = 0;
            const double mx = t.res.abs().maxCoeff(&mj, &mi);
            std::fprintf(stderr,
                         "  cycle %d: res %.3e ferr %.3e delta %.9f dd %.3e  max|res| %.3e at (i %ld, j %ld) "
                         "P %.4g H %.4g\n",
                         c, st.res, st.ferr, t.delta, st.dd, mx, static_cast<long>(mi), static_cast<long>(mj),
                         t.P(mj, mi), t.H(mj, mi));
        }
        const double f = load_integral(t);
        const bool force_ok = update_delta    ? std::fabs(st.ferr) < tol_force
                              : force_settled ? std::fabs(f - fold) < tol_force
                                              : true;
        fold = f;
        if (st.res < tol_res && force_ok && st.dd * delta_weight < tol_delta) return c;
    }
    return -max_cycles;
}

void set_start(Level& t, const SteadySolution& s) {
    t.P = s.P;
    t.delta = s.delta_inf;
}

} // namespace

void validate(const TransientProblem& p) {
    validate(p.steady);
    common::require_range("omega", p.omega, 1e-3, 1e4);
    common::require_range("lift", p.lift, -0.5, 0.5);
    common::require_range("velocity", p.velocity, -10.0, 10.0);
    common::require_range("t_end", p.t_end, 0.0, 1e4);
    common::require_range("dt", p.dt, 0.0, 10.0);
    common::require_range("max_cycles_per_step", p.max_cycles_per_step, 1, 10000);
    common::require_positive("tol_residual", p.tol_residual);
    common::require_positive("tol_force", p.tol_force);
    common::require_positive("tol_delta", p.tol_delta);
    common::require_range("coarse_iterations", p.coarse_iterations, 1, 100000);
    common::require_range("omega_gs", p.omega_gs, 1e-3, 1.5);
    common::require_positive("tol_residual_steady", p.tol_residual_steady);
    common::require_positive("tol_force_steady", p.tol_force_steady);
    common::require_positive("tol_delta_steady", p.tol_delta_steady);
    for (double t : p.snapshot_times)
        common::require_range("snapshot time", t, 0.0, p.t_end);
    if (p.forced_amplitude != 0.0) {
        common::require_range("forced_amplitude", p.forced_amplitude, -0.5, 0.5);
        common::require_range("forced_w", p.forced_w, 1e-3, 1e3);
        if (p.lift != 0.0 || p.velocity != 0.0)
            throw common::Error(
                "forced oscillation (forced_amplitude = " + common::format_value(p.forced_amplitude) +
                ") starts from equilibrium: lift and velocity must be 0, got lift = " +
                common::format_value(p.lift) + ", velocity = " + common::format_value(p.velocity));
    }
}

SteadySolution solve_steady_tight(const SteadyProblem& problem, double tol_residual, double tol_force,
                                  double tol_delta, int max_extra_cycles) {
    const auto t0 = Clock::now();
    SteadySolution s = solve_steady(problem);
    if (!s.converged) return s;
    const Physics phys = physics_at(problem, problem.M);
    FasSolver fs(restart_cycle_params(problem, s.coarse_grid, problem.coarse_iterations), phys,
                 make_grid(s.domain, s.grid));
    Level& t = fs.top();
    set_start(t, s);
    t.force_rhs = 1.0;
    t.delta_coef = 0.0;
    fs.pb.delta_outer_relax = problem.delta_outer_relax;
    fs.refresh(t);
    compute_residual(t, phys, true);
    StepState st{mean_abs_residual(t), load_residual(t), 0.0, true};
    int used = 0;
    if (!(st.res < tol_residual && std::fabs(st.ferr) < tol_force)) {
        used = iterate(fs, true, tol_residual, tol_force, tol_delta, max_extra_cycles, st);
        if (used < 0 || !st.finite) {
            s.converged = false;
            s.status = st.finite ? SolveStatus::max_cycles : SolveStatus::diverged;
            s.reason = "tight polish of the steady solution: residual " + common::format_value(st.res) +
                       " (tol " + common::format_value(tol_residual) + "), force error " +
                       common::format_value(st.ferr) + " (tol " + common::format_value(tol_force) +
                       ") after " + std::to_string(max_extra_cycles) + " extra cycles";
            return s;
        }
    }
    s.P = t.P;
    s.H = t.H;
    s.delta_inf = t.delta;
    s.hc = centre_film(t.g, t.H);
    s.hmin = t.H.minCoeff();
    s.pmax = t.P.maxCoeff();
    s.residual = st.res;
    s.force_error = st.ferr;
    s.delta_change = st.dd;
    s.cycles += std::max(used, 0);
    s.work_units += fs.work;
    s.wall_s = seconds_since(t0);
    return s;
}

namespace {

/// Approach, velocity and acceleration of the ball (Newmark average acceleration) [-].
struct Ball {
    double D = 0.0; ///< Delta [-]
    double V = 0.0; ///< dDelta/dT [-]
    double A = 0.0; ///< d2Delta/dT2 [-]
};

/// Appends the time level T (ball b, fields of t, step statistics) to the histories.
void record(TransientHistory& h, const Level& t, const Ball& b, double T, int cycles, double res,
            double ferr) {
    h.T.push_back(T);
    h.delta.push_back(b.D);
    h.velocity.push_back(b.V);
    h.acceleration.push_back(b.A);
    h.force.push_back(load_integral(t));
    h.hc.push_back(centre_film(t.g, t.H));
    h.hmin.push_back(t.H.minCoeff());
    h.pmax.push_back(t.P.maxCoeff());
    h.residual.push_back(res);
    h.force_residual.push_back(ferr);
    h.cycles.push_back(cycles);
}

/// Stores P and H of step n when n is one of the snapshot steps.
void snapshot(EhlTransientResult& out, const Level& t, const std::vector<int>& snap_steps, int n, double dt) {
    for (int k : snap_steps)
        if (k == n) {
            out.snapshots.push_back({n * dt, t.P, t.H});
            break;
        }
}

/// Release: holds the ball at Delta_0 = Delta_inf - lift until the film is steady (Reynolds at fixed
/// Delta). Returns false, with the reason, when that does not converge.
bool hold_at_lift(FasSolver& fs, const TransientProblem& pb, double delta_inf, StepState& st,
                  std::string& reason) {
    if (pb.lift == 0.0) return true;
    Level& t = fs.top();
    t.delta = delta_inf - pb.lift;
    fs.refresh(t);
    const int c = iterate(fs, false, pb.tol_residual_steady, pb.tol_force_steady, pb.tol_delta_steady,
                          4 * pb.max_cycles_per_step, st);
    if (c >= 0) return true;
    reason = "held film at Delta_0 = " + common::format_value(t.delta) + " not converged: residual " +
             common::format_value(st.res);
    return false;
}

/// The squeeze term of step n: BDF2 from rho H at n-1 (q1) and n-2 (q2), implicit Euler when bdf1.
void set_squeeze(Level& t, const TransientProblem& pb, bool bdf1, double dt, const Field& q1,
                 const Field& q2) {
    if (pb.squeeze) {
        t.squeeze_coef = (bdf1 ? 1.0 : 1.5) / dt;
        t.squeeze_src = bdf1 ? Field(-q1 / dt) : Field(-(2.0 * q1 - 0.5 * q2) / dt);
    } else {
        t.squeeze_coef = 0.0;
        t.squeeze_src.resize(0, 0);
    }
}

/// The load equation of step n with its start value of Delta: the equation of motion through the Newmark
/// predictor dpred, or (forced oscillation) the prescribed Delta(T_n) with no load equation.
void set_load_equation(Level& t, const TransientProblem& pb, const Ball& b, double delta_inf, int n,
                       double dt, double dpred) {
    if (pb.forced_amplitude != 0.0) {
        t.delta_coef = 0.0;
        t.force_rhs = 1.0;
        t.delta = delta_inf + pb.forced_amplitude * std::sin(pb.forced_w * n * dt);
    } else {
        t.delta_coef = 4.0 / (pb.omega * pb.omega * dt * dt);
        t.force_rhs = 1.0 + t.delta_coef * dpred;
        t.delta = b.D + dt * b.V + 0.5 * dt * dt * b.A; // guess: acceleration unchanged
    }
}

/// Solves step n from its start guess (Delta dguess, pressure P0). A step that does not converge is
/// repeated from the same guess with damped Gauss-Seidel (0.6, then 0.4, then 0.3 with Jacobi distributive
/// 0.2: the steady solver's values), which is then kept for the rest of the run. Returns the cycles of the
/// last attempt (negative if it did not converge); counts cycles and repeats in out.
int solve_step(FasSolver& fs, const TransientProblem& pb, int n, double dguess, const Field& P0,
               StepState& st, EhlTransientResult& out) {
    Level& t = fs.top();
    const bool forced = pb.forced_amplitude != 0.0;
    // a Delta error e becomes an acceleration error 4 e/dT^2 in Newmark: the Delta change is weighed as the
    // force it stands for, (delta_coef + dry stiffness 1.5) * |change|
    int c = iterate(fs, !forced, pb.tol_residual, pb.tol_force, pb.tol_delta, pb.max_cycles_per_step, st,
                    pb.trace, t.delta_coef + 1.5, forced);
    out.total_cycles += std::abs(c);
    for (double w : {0.6, 0.4, 0.3}) {
        if (c >= 0 || !(w < fs.pb.relax.omega_gs)) continue;
        fs.pb.relax.omega_gs = w;
        if (w < 0.4) fs.pb.relax = heavily_damped(fs.pb.relax);
        ++out.relax_fallbacks;
        t.delta = dguess;
        t.P = P0;
        fs.refresh(t);
        if (pb.trace)
            std::fprintf(stderr, "step %d repeated with omega_gs = %g, omega_jd = %g\n", n, w,
                         fs.pb.relax.omega_jd);
        c = iterate(fs, !forced, pb.tol_residual, pb.tol_force, pb.tol_delta, pb.max_cycles_per_step, st,
                    pb.trace, t.delta_coef + 1.5, forced);
        out.total_cycles += std::abs(c);
    }
    return c;
}

/// The ball after step n with the solved approach Dn: Newmark average acceleration, or the prescribed
/// motion of a forced oscillation.
void advance_ball(Ball& b, const TransientProblem& pb, double Dn, double dpred, int n, double dt) {
    const double fa = pb.forced_amplitude, fw = pb.forced_w;
    if (fa != 0.0) {
        b.V = fa * fw * std::cos(fw * n * dt);
        b.A = -fa * fw * fw * std::sin(fw * n * dt);
    } else {
        const double An = 4.0 * (Dn - dpred) / (dt * dt);
        b.V += 0.5 * dt * (b.A + An);
        b.A = An;
    }
    b.D = Dn;
}

/// Marches the time steps n = 1..nsteps from the released state (ball b, fields of the finest level),
/// recording every time level in out; out.converged is false if a step failed.
void march(FasSolver& fs, const TransientProblem& pb, Ball b, int nsteps, const std::vector<int>& snap_steps,
           StepState& st, EhlTransientResult& out) {
    Level& t = fs.top();
    const double dt = out.dt;
    const bool forced = pb.forced_amplitude != 0.0;
    Field q1 = t.rho * t.H, q2 = q1; // rho H at n-1 and n-2 (the held film was steady: q(-dT) = q(0))
    Field p1 = t.P, p2 = t.P;        // pressure at n-1, n-2 (start guess by extrapolation)
    Field pguess = t.P;              // start guess of the step (kept for a repeated step)
    const double work0 = fs.work;
    out.converged = true;
    for (int n = 1; n <= nsteps; ++n) {
        const bool bdf1 = n == 1 && out.velocity0 != 0.0; // moving start: no consistent history before T = 0
        set_squeeze(t, pb, bdf1, dt, q1, q2);
        const double dpred = b.D + dt * b.V + 0.25 * dt * dt * b.A; // Newmark predictor (beta = 1/4)
        set_load_equation(t, pb, b, out.delta_inf, n, dt, dpred);
        if (n >= 2) t.P = (2.0 * p1 - p2).max(0.0);
        fs.refresh(t);
        if (pb.trace) std::fprintf(stderr, "step %d (T = %.4f):\n", n, n * dt);
        const double dguess = t.delta;
        if (n >= 2) pguess = t.P;
        const int c = solve_step(fs, pb, n, dguess, n >= 2 ? pguess : p1, st, out);
        if (!st.finite) {
            out.converged = false;
            out.reason = "non-finite iterate at step " + std::to_string(n) +
                         " (T = " + common::format_value(n * dt) + ")";
            break;
        }
        if (c < 0) {
            if (out.unconverged_steps == 0)
                out.reason = "step " + std::to_string(n) + " (T = " + common::format_value(n * dt) +
                             ") not converged: residual " + common::format_value(st.res) +
                             (forced ? std::string()
                                     : ", force residual " + common::format_value(st.ferr) +
                                           ", Delta change " + common::format_value(st.dd));
            ++out.unconverged_steps;
            out.converged = false;
        }
        advance_ball(b, pb, t.delta, dpred, n, dt);
        out.steps = n;
        record(out.history, t, b, n * dt, std::abs(c), st.res, forced ? 0.0 : st.ferr); // forced: no load eq.
        snapshot(out, t, snap_steps, n, dt);
        q2 = q1;
        q1 = t.rho * t.H;
        p2 = p1;
        p1 = t.P;
        if (t.H.minCoeff() <= 0.0 && out.converged) {
            out.converged = false;
            out.reason = "film closed (hmin <= 0) at step " + std::to_string(n);
        }
    }
    if (out.unconverged_steps > 1)
        out.reason += " (" + std::to_string(out.unconverged_steps) + " steps not converged)";
    out.work_units = fs.work - work0;
}

} // namespace

EhlTransientResult run_ehl_transient(const TransientProblem& pb) {
    validate(pb);
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    EhlTransientResult out;
    out.omega = pb.omega;
    out.domain =
        pb.steady.domain ? *pb.steady.domain : default_domain(pb.steady.M, pb.steady.L, pb.steady.kappa);
    out.grid = pb.steady.grid;
    out.dx = make_grid(out.domain, out.grid).hx;
    out.dt = pb.dt > 0.0 ? pb.dt : out.dx;
    // 1. steady start, polished to the step tolerances (the equilibrium of this discretization)
    SteadySolution s =
        solve_steady_tight(pb.steady, pb.tol_residual_steady, pb.tol_force_steady, pb.tol_delta_steady);
    if (!s.converged) {
        out.reason = "steady start not converged: " + s.reason;
        out.steady = std::move(s);
        out.wall_s = seconds_since(t0);
        return out;
    }
    const Physics phys = physics_at(pb.steady, pb.steady.M);
    const Grid fine = make_grid(s.domain, s.grid);
    FasSolver fs(restart_cycle_params(pb.steady, s.coarse_grid, pb.coarse_iterations), phys, fine);
    const RelaxParams steady_relax = fs.pb.relax;
    Level& t = fs.top();
    const double dt = out.dt;
    const int nsteps = static_cast<int>(std::llround(pb.t_end / dt));
    out.delta_inf = s.delta_inf;
    set_start(t, s);
    t.force_rhs = 1.0;
    t.delta_coef = 0.0;
    fs.refresh(t);

    // 2. release: held at Delta_0 (Reynolds at fixed Delta, steady film), then let go
    StepState st;
    const bool held = hold_at_lift(fs, pb, s.delta_inf, st, out.reason);
    out.steady = std::move(s);
    if (!held) {
        out.wall_s = seconds_since(t0);
        return out;
    }
    const bool forced = pb.forced_amplitude != 0.0;
    out.delta0 = t.delta;
    out.velocity0 = forced ? pb.forced_amplitude * pb.forced_w : pb.velocity;
    out.force0 = load_integral(t);
    const Ball b{t.delta, out.velocity0, forced ? 0.0 : pb.omega * pb.omega * (1.0 - out.force0)};
    std::vector<int> snap_steps;
    for (double ts : pb.snapshot_times)
        snap_steps.push_back(std::clamp(static_cast<int>(std::llround(ts / dt)), 0, nsteps));
    compute_residual(t, phys, true);
    record(out.history, t, b, 0.0, 0, mean_abs_residual(t), 0.0);
    snapshot(out, t, snap_steps, 0, dt);
    out.setup_s = seconds_since(t0);
    const double c1 = thread_cpu_s();

    // 3. time steps
    fs.pb.relax = steady_relax;
    fs.pb.relax.omega_gs = pb.omega_gs;
    march(fs, pb, b, nsteps, snap_steps, st, out);
    out.wall_s = seconds_since(t0);
    out.cpu_s = thread_cpu_s() - c0;
    out.steps_cpu_s = thread_cpu_s() - c1;
    return out;
}

LowFrequencyResponse low_frequency_response(const TransientProblem& pb, double eps, double velocity) {
    validate(pb);
    common::require_range("eps", eps, 1e-6, 0.1);
    common::require_range("velocity", velocity, 1e-6, 1.0);
    LowFrequencyResponse out;
    const SteadySolution s =
        solve_steady_tight(pb.steady, pb.tol_residual_steady, pb.tol_force_steady, pb.tol_delta_steady);
    if (!s.converged) {
        out.reason = "steady start not converged: " + s.reason;
        return out;
    }
    out.delta_inf = s.delta_inf;
    const Physics phys = physics_at(pb.steady, pb.steady.M);
    FasSolver fs(restart_cycle_params(pb.steady, s.coarse_grid, pb.coarse_iterations), phys,
                 make_grid(s.domain, s.grid));
    Level& t = fs.top();
    t.force_rhs = 1.0;
    t.delta_coef = 0.0;
    // a held film (Delta fixed) with the given squeeze source, from the equilibrium pressure; force change
    // per cycle an order below the steady force tolerance (the differences below are ~1e-3)
    auto held = [&](double delta, const Field* src, const char* what) {
        t.P = s.P;
        t.delta = delta;
        t.squeeze_coef = 0.0;
        if (src)
            t.squeeze_src = *src;
        else
            t.squeeze_src.resize(0, 0);
        fs.refresh(t);
        StepState st;
        const int c = iterate(fs, false, pb.tol_residual_steady, 0.1 * pb.tol_force_steady,
                              pb.tol_delta_steady, 4 * pb.max_cycles_per_step, st, false, 1.0, true);
        if (c < 0 && out.reason.empty())
            out.reason = std::string(what) + " not converged: residual " + common::format_value(st.res);
        return c >= 0;
    };
    bool ok = held(s.delta_inf + eps, nullptr, "held film at Delta_inf + eps");
    const double fp = load_integral(t);
    const Field qp = t.rho * t.H;
    ok = held(s.delta_inf - eps, nullptr, "held film at Delta_inf - eps") && ok;
    const double fm = load_integral(t);
    const Field dq = (qp - t.rho * t.H) / (2.0 * eps); // d(rho H)/dDelta, quasi-static
    out.k0 = (fp - fm) / (2.0 * eps);
    Field src = velocity * dq;
    ok = held(s.delta_inf, &src, "squeeze source +V") && ok;
    const double vp = load_integral(t);
    src = -velocity * dq;
    ok = held(s.delta_inf, &src, "squeeze source -V") && ok;
    const double vm = load_integral(t);
    out.C0 = (vp - vm) / (2.0 * velocity);
    out.converged = ok;
    return out;
}

double advection_amplitude_ratio(double dx, double dt, double w, double length) {
    common::require_positive("dx", dx);
    common::require_positive("dt", dt);
    common::require_positive("w", w);
    common::require_positive("length", length);
    const int i0 = 5;
    const int i1 = i0 + static_cast<int>(std::llround(length / dx));
    const int n = i1 + 3;
    std::vector<double> q(n, 0.0), q1(n, 0.0), q2(n, 0.0);
    const double period = 2.0 * std::numbers::pi / w;
    const double t_run = 3.0 * (i1 * dx) + 6.0 * period; // transit plus several periods: periodic state
    const int steps = static_cast<int>(std::ceil(t_run / dt));
    const int last = static_cast<int>(std::ceil(2.0 * period / dt));
    double a0 = 0.0, a1 = 0.0;
    for (int s = 1; s <= steps; ++s) {
        const bool bdf1 = s == 1;
        const double ct = bdf1 ? 1.0 / dt : 1.5 / dt;
        q[0] = std::sin(w * s * dt);
        for (int i = 1; i < n; ++i) {
            const auto wts = wedge_weights(i);
            const double hist = bdf1 ? q1[i] / dt : (2.0 * q1[i] - 0.5 * q2[i]) / dt;
            double up = -wts[1] * q[i - 1];
            if (wts[2] != 0.0) up -= wts[2] * q[i - 2];
            q[i] = (hist + up / dx) / (ct + wts[0] / dx);
        }
        if (s > steps - last) {
            a0 = std::max(a0, std::fabs(q[i0]));
            a1 = std::max(a1, std::fabs(q[i1]));
        }
        q2 = q1;
        q1 = q;
    }
    return a0 > 0.0 ? a1 / a0 : 0.0;
}

} // namespace ehl
