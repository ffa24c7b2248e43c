#include "ehl_tables/transient/damping_fit.hpp"

#include "common/core/error.hpp"
#include "common/table/table_schema.hpp"
#include "ehl_tables/steady/solver_timing.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>

namespace ehl {

namespace {
namespace tb = common::table;
} // namespace

// ---------------------------------------------------------------------------------------------- spring

SolverSpring::SolverSpring(double M, std::vector<double> Ms, std::vector<double> Ds)
    : M_(M), Ms_(std::move(Ms)), Ds_(std::move(Ds)) {
    common::require_positive("spring reference M", M_);
    if (Ms_.size() != Ds_.size() || Ms_.size() < 2)
        throw common::Error("spring: needs at least 2 (M, Delta_inf) samples, got " +
                            std::to_string(Ms_.size()));
    const int n = static_cast<int>(Ms_.size());
    const int deg = std::min(3, n - 1);
    Eigen::MatrixXd A(n, deg + 1);
    Eigen::VectorXd b(n);
    for (int k = 0; k < n; ++k) {
        common::require_positive("spring sample M", Ms_[k]);
        common::require_finite("spring sample Delta_inf", Ds_[k]);
        const double x = std::log(Ms_[k] / M_);
        double p = 1.0;
        for (int d = 0; d <= deg; ++d, p *= x)
            A(k, d) = p;
        b(k) = Ds_[k];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    coef_.assign(c.data(), c.data() + c.size());
    for (int k = 0; k < n; ++k)
        misfit_ = std::max(misfit_, std::fabs(delta_inf(Ms_[k]).value - Ds_[k]));
}

common::DeltaInfSample SolverSpring::delta_inf(double Mp) const {
    const double x = std::log(Mp / M_);
    double v = 0.0, d = 0.0;
    for (int k = static_cast<int>(coef_.size()) - 1; k >= 0; --k) {
        d = d * x + v;
        v = v * x + coef_[k];
    }
    return {v, d};
}

common::DimensionlessSpring SolverSpring::force(double Delta) const {
    const common::SpringSolution s =
        common::solve_ehl_spring(Delta, M_, 1.0, [this](double Mp) { return delta_inf(Mp); });
    return {s.force, s.stiffness};
}

SpringBuild build_solver_spring(const SteadyProblem& reference, const Domain& domain, double I_lo,
                                double I_hi, int points, double tol_residual, double tol_force,
                                double tol_delta) {
    const auto t0 = Clock::now();
    common::require_range("spring I_lo", I_lo, 0.05, 1.0);
    common::require_range("spring I_hi", I_hi, 1.0, 20.0);
    common::require_range("spring points", points, 2, 20);
    std::vector<double> loads;
    const double a = std::log(I_lo), b = std::log(I_hi);
    for (int k = 0; k < points; ++k) {
        const double c =
            points == 1 ? 0.0 : -std::cos(std::numbers::pi * k / (points - 1)); // Chebyshev-Lobatto
        loads.push_back(std::exp(0.5 * (a + b) + 0.5 * (b - a) * c));
    }
    bool has_one = false;
    for (double I : loads)
        has_one = has_one || std::fabs(I - 1.0) < 1e-9;
    if (!has_one) loads.push_back(1.0);
    std::sort(loads.begin(), loads.end());
    SpringBuild out;
    std::vector<double> Ms, Ds;
    for (double I : loads) {
        SteadyProblem p = reference;
        p.M = reference.M * I;
        const double s = std::cbrt(I); // a' = a I^(1/3): the same physical domain in the scaling of M'
        p.domain = Domain{domain.x_in / s, domain.x_out / s, domain.y_half / s};
        const SteadySolution sol = solve_steady_tight(p, tol_residual, tol_force, tol_delta);
        if (!sol.converged) {
            out.reason = "spring point I = " + common::format_value(I) +
                         " (M = " + common::format_value(p.M) + "): " + sol.reason;
            out.wall_s = seconds_since(t0);
            return out;
        }
        Ms.push_back(p.M);
        Ds.push_back(sol.delta_inf);
    }
    out.spring.emplace(reference.M, std::move(Ms), std::move(Ds));
    out.wall_s = seconds_since(t0);
    return out;
}

// ---------------------------------------------------------------------------------------------- model

ModelResponse integrate_spring_damper(const SpringFunction& spring, double omega, double C, double delta0,
                                      double v0, double dt, int steps) {
    common::require_positive("omega", omega);
    common::require_positive("dt", dt);
    common::require_finite("C", C);
    const double beta = 0.25, gamma = 0.5;
    const double iw2 = 1.0 / (omega * omega);
    ModelResponse r;
    r.delta.reserve(steps + 1);
    r.velocity.reserve(steps + 1);
    r.force.reserve(steps + 1);
    double D = delta0, V = v0;
    common::DimensionlessSpring s = spring(D);
    double A = (1.0 - C * V - s.I) / iw2;
    r.delta.push_back(D);
    r.velocity.push_back(V);
    r.force.push_back(s.I);
    const double ca = 1.0 / (beta * dt * dt), cv = gamma / (beta * dt);
    for (int n = 1; n <= steps; ++n) {
        const double Dp = D + dt * V + (0.5 - beta) * dt * dt * A;
        const double Vp = V + (1.0 - gamma) * dt * A;
        double x = Dp + beta * dt * dt * A;
        for (int it = 0; it < 50; ++it) {
            s = spring(x);
            const double g = iw2 * ca * (x - Dp) + C * (Vp + cv * (x - Dp)) + s.I - 1.0;
            const double dg = iw2 * ca + C * cv + s.dI_dDelta;
            const double dx = -g / dg;
            x += dx;
            if (std::fabs(dx) < 1e-15 + 1e-13 * std::fabs(x)) break;
        }
        s = spring(x);
        A = ca * (x - Dp);
        V = Vp + gamma * dt * A;
        D = x;
        r.delta.push_back(D);
        r.velocity.push_back(V);
        r.force.push_back(s.I);
    }
    return r;
}

namespace {

/// Sum of squared differences of a model run from the data.
double misfit(const std::vector<double>& model, const std::vector<double>& data) {
    double s = 0.0;
    for (std::size_t i = 0; i < data.size(); ++i)
        s += (model[i] - data[i]) * (model[i] - data[i]);
    return s;
}

/// Damping ratio from the logarithmic decrement of successive maxima of x (parabolic peak values).
double log_decrement_zeta(const std::vector<double>& x) {
    std::vector<double> peaks;
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
        if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0) {
            const double a = x[i - 1], b = x[i], c = x[i + 1];
            const double den = a - 2.0 * b + c;
            peaks.push_back(den < 0.0 ? b - 0.125 * (c - a) * (c - a) / den : b);
        }
    if (peaks.size() < 2 || !(peaks.back() > 0.0)) return 0.0;
    const double dlog = std::log(peaks.front() / peaks.back()) / (peaks.size() - 1.0);
    return dlog / std::sqrt(4.0 * std::numbers::pi * std::numbers::pi + dlog * dlog);
}

} // namespace

DampingFit fit_damping(const SpringFunction& spring, double omega, double dt,
                       const std::vector<double>& delta, const std::vector<double>& velocity,
                       const std::vector<double>& force) {
    if (delta.size() < 3 || velocity.size() != delta.size() || force.size() != delta.size())
        throw common::Error("damping fit: histories need >= 3 equal-length samples, got " +
                            std::to_string(delta.size()));
    const int steps = static_cast<int>(delta.size()) - 1;
    DampingFit f;
    // equilibrium and linear stiffness of the spring: I(Delta_eq) = 1
    double deq = delta.back();
    for (int it = 0; it < 60; ++it) {
        const auto s = spring(deq);
        const double d = (s.I - 1.0) / s.dI_dDelta;
        deq -= d;
        if (std::fabs(d) < 1e-15) break;
    }
    f.stiffness = spring(deq).dI_dDelta;
    f.period = 2.0 * std::numbers::pi / (omega * std::sqrt(f.stiffness));
    // energy estimate (trapezoidal in T): dissipated work of the non-elastic part of the force
    {
        double num = 0.0, den = 0.0;
        for (int n = 0; n <= steps; ++n) {
            const double w = (n == 0 || n == steps) ? 0.5 : 1.0;
            num += w * (force[n] - spring(delta[n]).I) * velocity[n];
            den += w * velocity[n] * velocity[n];
        }
        f.C_energy = den > 0.0 ? num / den : 0.0;
    }
    double amp = 0.0;
    std::vector<double> dev(delta.size());
    for (std::size_t i = 0; i < delta.size(); ++i) {
        amp = std::max(amp, std::fabs(delta[i] - deq));
        dev[i] = delta[i] - deq;
    }
    f.zeta_log = log_decrement_zeta(dev);
    // Gauss-Newton on C (finite-difference sensitivity), started from the energy estimate
    auto run = [&](double C) {
        return integrate_spring_damper(spring, omega, C, delta[0], velocity[0], dt, steps).delta;
    };
    double C = std::isfinite(f.C_energy) ? f.C_energy : 0.0;
    std::vector<double> m = run(C);
    double S = misfit(m, delta);
    for (int it = 1; it <= 30; ++it) {
        f.iterations = it;
        const double h = 1e-6 + 1e-3 * std::fabs(C);
        const std::vector<double> mh = run(C + h);
        double jr = 0.0, jj = 0.0;
        for (std::size_t i = 0; i < delta.size(); ++i) {
            const double J = (mh[i] - m[i]) / h;
            jr += J * (m[i] - delta[i]);
            jj += J * J;
        }
        if (!(jj > 0.0)) break;
        double step = -jr / jj;
        bool accepted = false;
        for (int ls = 0; ls < 30; ++ls, step *= 0.5) {
            const std::vector<double> mt = run(C + step);
            const double St = misfit(mt, delta);
            if (St <= S) {
                C += step;
                m = mt;
                S = St;
                accepted = true;
                break;
            }
        }
        if (!accepted || std::fabs(step) < 1e-10 + 1e-8 * std::fabs(C)) break;
    }
    f.C = C;
    f.model = m;
    f.rms = std::sqrt(S / delta.size());
    f.rms_relative = amp > 0.0 ? f.rms / amp : 0.0;
    f.zeta = C * omega / (2.0 * std::sqrt(f.stiffness));
    return f;
}

// ---------------------------------------------------------------------------------------------- runs

DampingRunResult run_damping(const TransientProblem& problem, int spring_points) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    DampingRunResult r;
    r.transient = run_ehl_transient(problem);
    const EhlTransientResult& tr = r.transient;
    DampingRun& s = r.summary;
    s.grid = tr.grid;
    s.dt = tr.dt;
    s.steps = tr.steps;
    s.cycles = tr.total_cycles;
    s.delta_inf = tr.delta_inf;
    if (!tr.converged || tr.history.T.size() < 3) {
        s.reason = "transient: " + tr.reason;
        s.wall_s = seconds_since(t0);
        s.cpu_s = thread_cpu_s() - c0;
        return r;
    }
    // spring over the run's force range with a margin (the model may swing slightly further)
    const auto [fmin, fmax] = std::minmax_element(tr.history.force.begin(), tr.history.force.end());
    const double span = std::max(*fmax - *fmin, 0.02);
    const double lo = std::clamp(*fmin - 0.25 * span, 0.05, 0.999),
                 hi = std::clamp(*fmax + 0.25 * span, 1.001, 20.0);
    SteadyProblem ref = problem.steady;
    ref.domain = tr.domain;
    ref.grid = tr.grid;
    SpringBuild sb = build_solver_spring(ref, tr.domain, lo, hi, spring_points, problem.tol_residual_steady,
                                         problem.tol_force_steady, problem.tol_delta_steady);
    if (!sb.spring) {
        s.reason = "spring: " + sb.reason;
        s.wall_s = seconds_since(t0);
        s.cpu_s = thread_cpu_s() - c0;
        return r;
    }
    r.spring = std::move(sb.spring);
    const SolverSpring& sp = *r.spring;
    const SpringFunction fn = [&sp](double D) { return sp.force(D); };
    try {
        s.spring_misfit = std::fabs(sp.force(tr.delta0).I - tr.force0);
        r.fit = fit_damping(fn, tr.omega, tr.dt, tr.history.delta, tr.history.velocity, tr.history.force);
    } catch (const common::Error& e) { // spring inversion outside its monotone range: a failed fit
        s.reason = std::string("fit: ") + e.what();
        s.wall_s = seconds_since(t0);
        s.cpu_s = thread_cpu_s() - c0;
        return r;
    }
    s.C = r.fit.C;
    s.fit_rms = r.fit.rms;
    s.fit_rms_relative = r.fit.rms_relative;
    s.C_energy = r.fit.C_energy;
    s.zeta = r.fit.zeta;
    s.zeta_log = r.fit.zeta_log;
    s.stiffness = r.fit.stiffness;
    s.ok = std::isfinite(s.C);
    if (!s.ok) s.reason = "fit: non-finite C";
    s.wall_s = seconds_since(t0);
    s.cpu_s = thread_cpu_s() - c0;
    return r;
}

DampingEstimate estimate_damping(const DampingSettings& st, DampingRunResult* base_run) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_s();
    common::require_range("dt_ratio", st.dt_ratio, 0.05, 0.95);
    common::require_range("flag_fraction", st.flag_fraction, 0.0, 10.0);
    validate(st.run);
    DampingEstimate e;
    TransientProblem base = st.run;
    if (!base.steady.domain)
        base.steady.domain = default_domain(base.steady.M, base.steady.L, base.steady.kappa);
    if (base.dt <= 0.0) base.dt = make_grid(*base.steady.domain, base.steady.grid).hx;
    const int nc = st.coarse_grid > 0 ? st.coarse_grid : (base.steady.grid + 1) / 2;
    if (st.estimate_error && (!is_multigrid_size(nc) || nc >= base.steady.grid))
        throw common::Error("damping coarse grid = " + std::to_string(nc) +
                            " must be 2^k + 1 and below grid = " + std::to_string(base.steady.grid));
    auto fail = [&](const DampingRun& r, const char* which) {
        e.status = static_cast<std::int32_t>(tb::CaseStatus::diverged);
        e.reason = std::string(which) + " run (grid " + std::to_string(r.grid) + ", dT " +
                   common::format_value(r.dt) + "): " + r.reason;
        e.wall_s = seconds_since(t0);
        e.cpu_s = thread_cpu_s() - c0;
        return e;
    };
    {
        DampingRunResult b = run_damping(base, st.spring_points);
        e.base = b.summary;
        if (base_run) *base_run = std::move(b);
    }
    e.C = e.base.C;
    e.fit_rms = e.base.fit_rms;
    if (!e.base.ok) return fail(e.base, "base");
    if (st.estimate_error) {
        TransientProblem ft = base;
        ft.dt = st.dt_ratio * base.dt;
        e.fine_time = run_damping(ft, st.spring_points).summary;
        if (!e.fine_time.ok) return fail(e.fine_time, "time-step");
        TransientProblem cs = base;
        cs.steady.grid = nc;
        e.space_run = run_damping(cs, st.spring_points).summary;
        if (!e.space_run.ok && st.refine_on_coarse_failure) {
            const DampingRun coarse = e.space_run;
            cs.steady.grid = 2 * base.steady.grid - 1;
            e.space_run = run_damping(cs, st.spring_points).summary;
            if (!e.space_run.ok)
                return fail(e.space_run,
                            ("refined-grid (the coarse-grid run failed: " + coarse.reason + ")").c_str());
        }
        if (!e.space_run.ok) return fail(e.space_run, "coarse-grid");
        const double rho = static_cast<double>(base.steady.grid - 1) /
                           (e.space_run.grid - 1); // h_s/h: 2 coarse, 1/2 refined
        e.time_part = (e.base.C - e.fine_time.C) / (1.0 - st.dt_ratio * st.dt_ratio);
        e.space_part = (e.space_run.C - e.base.C) / (rho * rho - 1.0);
        e.numerical_error = e.time_part + e.space_part;
    }
    e.C_extrapolated = e.C - e.numerical_error;
    e.status = static_cast<std::int32_t>(tb::CaseStatus::converged);
    if (!(e.C > 0.0)) {
        e.status = static_cast<std::int32_t>(tb::CaseStatus::flagged);
        e.reason = "C = " + common::format_value(e.C) + " is not positive";
    } else if (st.estimate_error && std::fabs(e.numerical_error) > st.flag_fraction * e.C) {
        e.status = static_cast<std::int32_t>(tb::CaseStatus::flagged);
        e.reason = "estimated numerical part " + common::format_value(e.numerical_error) + " exceeds " +
                   common::format_value(100.0 * st.flag_fraction) + " % of C = " + common::format_value(e.C);
    }
    e.wall_s = seconds_since(t0);
    e.cpu_s = thread_cpu_s() - c0;
    return e;
}

} // namespace ehl
