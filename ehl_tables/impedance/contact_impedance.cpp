#include "ehl_tables/impedance/contact_impedance.hpp"

#include "common/core/error.hpp"
#include "ehl_tables/multigrid/grid.hpp"
#include "ehl_tables/steady/solver_timing.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>

namespace ehl {

HarmonicFit fit_harmonics(std::span<const double> T, std::span<const double> y, double w, double t_from) {
    common::require_positive("w", w);
    if (T.size() != y.size())
        throw common::Error("fit_harmonics: " + std::to_string(T.size()) + " times but " +
                            std::to_string(y.size()) + " values");
    int n = 0;
    for (double t : T)
        if (t >= t_from) ++n;
    if (n < 6)
        throw common::Error("fit_harmonics: " + std::to_string(n) +
                            " samples at T >= " + common::format_value(t_from) + ", at least 6 needed");
    Eigen::MatrixXd A(n, 5);
    Eigen::VectorXd b(n);
    int r = 0;
    for (std::size_t i = 0; i < T.size(); ++i) {
        if (T[i] < t_from) continue;
        const double p = w * T[i];
        A.row(r) << 1.0, std::sin(p), std::cos(p), std::sin(2.0 * p), std::cos(2.0 * p);
        b(r) = y[i];
        ++r;
    }
    const Eigen::VectorXd x = A.colPivHouseholderQr().solve(b);
    HarmonicFit f;
    f.mean = x(0);
    f.s1 = x(1);
    f.c1 = x(2);
    f.s2 = x(3);
    f.c2 = x(4);
    f.rms = std::sqrt((A * x - b).squaredNorm() / n);
    f.samples = n;
    return f;
}

namespace {

/// The transient problem of a forced run (t_end from the settling time and the fit window); throws
/// common::Error for invalid settings, including fewer than 8 time steps per period.
TransientProblem forced_problem(const ImpedanceSettings& st) {
    common::require_range("forced amplitude", st.amplitude, 1e-6, 0.5);
    common::require_range("forced w", st.w, 1e-3, 1e3);
    common::require_range("fit_periods", st.fit_periods, 1, 1000);
    common::require_range("settle", st.settle, 0.0, 1e4);
    TransientProblem p = st.run;
    p.lift = 0.0;
    p.velocity = 0.0;
    p.forced_amplitude = st.amplitude;
    p.forced_w = st.w;
    const Domain dom =
        p.steady.domain ? *p.steady.domain : default_domain(p.steady.M, p.steady.L, p.steady.kappa);
    const double period = 2.0 * std::numbers::pi / st.w;
    const double settle = st.settle > 0.0 ? st.settle : (dom.x_out - dom.x_in) + period;
    p.t_end = settle + st.fit_periods * period;
    validate(p);
    const double dt = p.dt > 0.0 ? p.dt : make_grid(dom, p.steady.grid).hx;
    if (period < 8.0 * dt)
        throw common::Error("forced w = " + common::format_value(st.w) + ": its period " +
                            common::format_value(period) +
                            " has fewer than 8 time steps of dT = " + common::format_value(dt) +
                            " (w <= " + common::format_value(std::numbers::pi / (4.0 * dt)) +
                            " at this dT; give a smaller dT or a finer grid)");
    return p;
}

} // namespace

void validate(const ImpedanceSettings& settings) {
    (void)forced_problem(settings);
}

ImpedancePoint measure_impedance(const ImpedanceSettings& st) {
    const auto t0 = Clock::now();
    const TransientProblem p = forced_problem(st);
    const double period = 2.0 * std::numbers::pi / st.w;
    ImpedancePoint out;
    out.w = st.w;
    out.amplitude = st.amplitude;
    out.t_end = p.t_end;
    const EhlTransientResult r = run_ehl_transient(p);
    out.delta_inf = r.delta_inf;
    out.steps = r.steps;
    out.cycles_per_step = r.steps > 0 ? static_cast<double>(r.total_cycles) / r.steps : 0.0;
    out.converged = r.converged;
    out.reason = r.reason;
    const int planned = static_cast<int>(std::llround(p.t_end / r.dt));
    if (r.steps < planned) { // stopped early: no periodic window to fit
        out.k = out.C = out.omega_equiv = std::numeric_limits<double>::quiet_NaN();
        out.converged = false;
        if (out.reason.empty()) out.reason = "stopped at step " + std::to_string(r.steps);
    } else {
        // the window: the last fit_periods whole periods, on the time levels
        out.t_from = r.history.T.back() - st.fit_periods * period - 0.5 * r.dt;
        const HarmonicFit f = fit_harmonics(r.history.T, r.history.force, st.w, out.t_from);
        const double first = std::hypot(f.s1, f.c1);
        out.k = f.s1 / st.amplitude;
        out.C = f.c1 / (st.w * st.amplitude);
        out.omega_equiv = out.k > 0.0 ? st.w / std::sqrt(out.k) : 0.0;
        out.mean_force = f.mean;
        out.second_harmonic = first > 0.0 ? std::hypot(f.s2, f.c2) / first : 0.0;
        out.fit_rms = first > 0.0 ? f.rms / first : 0.0;
    }
    out.wall_s = seconds_since(t0);
    return out;
}

} // namespace ehl
