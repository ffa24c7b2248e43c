#include "ehl_tables/steady/steady_solver.hpp"

#include "common/core/error.hpp"
#include "common/physics/elliptic.hpp"
#include "common/physics/film_formulas.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/multigrid/fas_cycle.hpp"
#include "ehl_tables/multigrid/grid_transfer.hpp"
#include "ehl_tables/steady/discretization.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

namespace ehl {

const char* to_string(SolveStatus s) {
    switch (s) {
    case SolveStatus::converged:
        return "converged";
    case SolveStatus::max_cycles:
        return "max_cycles";
    case SolveStatus::diverged:
        return "diverged";
    case SolveStatus::invalid_input:
        return "invalid_input";
    }
    return "unknown";
}

void validate(const SteadyProblem& p) {
    common::require_range("M", p.M, 1e-2, 1e6);
    common::require_range("L", p.L, 0.0, 100.0);
    common::require_range("kappa", p.kappa, 0.03, 1.0);
    common::require_positive("alpha_ref", p.alpha_ref, "1/Pa");
    common::require_range("z", p.z, 1e-3, 2.0);
    common::require_positive("p0", p.p0, "Pa");
    if (!is_multigrid_size(p.grid) || p.grid > 4097)
        throw common::Error("grid = " + std::to_string(p.grid) + " is not 2^k + 1 in [5, 4097]");
    if (!is_multigrid_size(p.coarse_grid) || p.coarse_grid > p.grid)
        throw common::Error("coarse_grid = " + std::to_string(p.coarse_grid) +
                            " is not 2^k + 1 in [5, grid = " + std::to_string(p.grid) + "]");
    common::require_positive("tol_residual", p.tol_residual);
    common::require_positive("tol_force", p.tol_force);
    common::require_positive("tol_delta", p.tol_delta);
    common::require_range("max_cycles", p.max_cycles, 0, 10000);
    common::require_range("gamma", p.gamma, 1, 2);
    common::require_range("pre_sweeps", p.pre_sweeps, 0, 20);
    common::require_range("post_sweeps", p.post_sweeps, 0, 20);
    common::require_range("coarse_iterations", p.coarse_iterations, 1, 100000);
    common::require_range("delta_relax", p.delta_relax, 1e-4, 2.0);
    common::require_range("relax.omega_gs", p.relax.omega_gs, 1e-3, 1.5);
    common::require_range("relax.omega_jd", p.relax.omega_jd, 1e-3, 1.0);
    if (p.omega_gs_start != 0.0) common::require_range("omega_gs_start", p.omega_gs_start, 1e-3, 1.5);
    common::require_range("omega_switch_ratio", p.omega_switch_ratio, 1e-3, 1.0);
    common::require_range("relax.xi_threshold", p.relax.xi_threshold, 0.0, 1e6);
    if (p.domain) validate(*p.domain);
}

namespace {

/// Central film estimate in Hertzian units (Nijenbanning, Barus/incompressible) for domain and start.
double film_estimate(double M, double L, double kappa) {
    const double D = common::radii_ratio_from_ellipticity(kappa);
    return common::nijenbanning_central_film(M, std::max(L, 0.1), std::max(D, 1e-6)) *
           common::moes_to_hertz_film_factor(M, kappa);
}

} // namespace

Domain default_domain(double M, double L, double kappa) {
    const auto [K, E] = common::elliptic_ke(kappa);
    const double D = common::radii_ratio_from_ellipticity(kappa);
    const double cx = E / ((1.0 + D) * K);
    const double cy = D * E / ((1.0 + D) * kappa * kappa * K);
    const double hc = film_estimate(M, L, kappa);
    // Length scales of the inlet pressure build-up: the gap outside the contact grows like cx X^2 and
    // cy Y^2, so the zone where it is a few central films wide has half-lengths ~ sqrt(hc/cx), sqrt(hc/cy).
    // Standard Hertzian-size domain, enlarged for thick films (small M), as in the paper.
    const double sx = std::sqrt(hc / cx), sy = std::sqrt(hc / cy);
    Domain d;
    d.x_in = -std::max(4.5, 1.0 + 3.0 * sx);
    d.x_out = std::max(1.5, 1.0 + sx);
    d.y_half = std::max(kappa >= 0.5 ? 3.0 : 2.5, 1.0 + 2.0 * sy);
    return d;
}

namespace {

using Clock = std::chrono::steady_clock;

bool finite_field(const Field& a) {
    return a.allFinite();
}

} // namespace

Physics physics_at(const SteadyProblem& p, double M) {
    const double abar = common::alpha_bar(M, p.L, p.kappa);
    return make_physics(M, p.kappa,
                        common::scale_with_closure(p.viscosity, p.density, abar, p.alpha_ref, p.z, p.p0));
}

CycleParams cycle_params(const SteadyProblem& p, int coarse_grid) {
    CycleParams cp;
    cp.coarse_grid = coarse_grid;
    cp.pre_sweeps = p.pre_sweeps;
    cp.post_sweeps = p.post_sweeps;
    cp.gamma = p.gamma;
    cp.coarse_iterations = p.coarse_iterations;
    cp.delta_relax = p.delta_relax;
    cp.delta_in_cycle = p.delta_in_cycle;
    cp.delta_outer_relax = p.delta_outer_relax;
    cp.delta_min_slope = p.delta_min_slope;
    cp.thick_film = film_estimate(p.M, p.L, p.kappa) > 30.0;
    cp.correction_mask_neighbours = p.correction_mask_neighbours;
    cp.line_search = p.line_search;
    cp.line_search_growth = p.line_search_growth;
    cp.relax = p.relax;
    return cp;
}

double centre_film(const Grid& g, const Field& H) {
    const int j = (g.ny - 1) / 2;
    const double u = (0.0 - g.x0) / g.hx;
    int i = static_cast<int>(std::floor(u));
    i = std::clamp(i, 1, g.nx - 3);
    const double t = u - i;
    if (std::fabs(t) < 1e-12) return H(j, i);
    const double y0 = H(j, i - 1), y1 = H(j, i), y2 = H(j, i + 1), y3 = H(j, i + 2);
    return y0 * (-t * (t - 1) * (t - 2) / 6) + y1 * ((t + 1) * (t - 1) * (t - 2) / 2) +
           y2 * (-(t + 1) * t * (t - 2) / 2) + y3 * ((t + 1) * t * (t - 1) / 6);
}

namespace {

/// Load residual and Delta change per block of the coarsest FMG solve below which it stops [-].
constexpr double fmg_coarse_tol = 1e-4;

/// Coarsest grid: fine enough to resolve the film (h^2 <= coarse_film_factor * hc estimate: coarser grids
/// cannot carry the high-load contact and destabilise the cycle), at most max_coarse_grid.
int coarsest_grid(const SteadyProblem& pb, const Domain& domain) {
    const double hc = film_estimate(pb.M, pb.L, pb.kappa);
    const double width = std::max(domain.x_out - domain.x_in, 2.0 * domain.y_half);
    int n = pb.coarse_grid;
    while (n < pb.max_coarse_grid && n < pb.grid) {
        const double h = width / (n - 1);
        if (h * h <= pb.coarse_film_factor * hc) break;
        n = 2 * n - 1;
    }
    return std::min(n, pb.grid);
}

/// Load ramp of the FMG start: a level whose mesh cannot resolve the film of the target load is started at
/// the largest lighter load it can resolve (h^2 <= coarse_film_factor * hc estimate).
double resolvable_load(const SteadyProblem& pb, const Grid& g) {
    const double h2 = std::max(g.hx * g.hx, g.hy * g.hy);
    auto ok = [&](double m) { return h2 <= pb.coarse_film_factor * film_estimate(m, pb.L, pb.kappa); };
    if (ok(pb.M)) return pb.M;
    double lo = std::log(std::min(pb.M, 1.0)), hi = std::log(pb.M);
    if (!ok(std::exp(lo))) return std::exp(lo);
    for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (lo + hi);
        (ok(std::exp(mid)) ? lo : hi) = mid;
    }
    return std::exp(lo);
}

/// A start pressure made admissible: no negative values, zero on the boundary.
void clip_start_pressure(Level& l) {
    l.P = l.P.max(0.0);
    l.P.row(0).setZero();
    l.P.row(l.g.ny - 1).setZero();
    l.P.col(0).setZero();
    l.P.col(l.g.nx - 1).setZero();
}

/// Start on the finest grid from a previous solution (any grid or domain; resampled).
void start_from(FasSolver& s, const SteadySolution& start) {
    Level& t = s.top();
    const Grid from = make_grid(start.domain, start.grid);
    resample_bilinear(from, start.P, t.g, t.P);
    clip_start_pressure(t);
    t.delta = start.delta_inf;
    s.refresh(t);
}

/// FMG on the coarsest grid: Hertzian start, 4 coarse_iterations sweeps, continued in blocks of
/// coarse_iterations (up to 4 max(coarse_iterations, 60)) while the load balance or Delta has not settled
/// to fmg_coarse_tol: light loads (thick films) move Delta far from the estimate.
void fmg_coarsest(FasSolver& s, const SteadyProblem& pb, const Physics& phys) {
    Level& c = *s.lv[0];
    for (int j = 0; j < c.g.ny; ++j)
        for (int i = 0; i < c.g.nx; ++i) {
            const double x = c.g.x(i), y = c.g.y(j);
            const double r2 = x * x + y * y;
            c.P(j, i) = r2 < 1.0 ? std::sqrt(1.0 - r2) : 0.0;
        }
    c.delta = std::clamp(1.0 - film_estimate(pb.M, pb.L, pb.kappa), -50.0, 0.95);
    c.f.setZero();
    c.force_rhs = 1.0;
    s.phys = physics_at(pb, resolvable_load(pb, c.g));
    s.refresh(c);
    const int fmg_max = 4 * std::max(pb.coarse_iterations, 60);
    s.coarse_solve(c, 3 * pb.coarse_iterations, true);
    for (int it = 3 * pb.coarse_iterations; it < fmg_max; it += pb.coarse_iterations) {
        const double d0 = c.delta;
        s.coarse_solve(c, pb.coarse_iterations, true);
        if (std::fabs(load_residual(c)) < fmg_coarse_tol && std::fabs(c.delta - d0) < fmg_coarse_tol) break;
    }
    if (pb.trace) {
        compute_residual(c, phys, true);
        std::fprintf(stderr, "fmg coarsest (%d): res %.3e ferr %.3e delta %.6f hmin %.4g pmax %.4g\n", c.g.nx,
                     mean_abs_residual(c), load_residual(c), c.delta, c.H.minCoeff(), c.P.maxCoeff());
    }
}

/// FMG: the coarsest-grid solve, then cubic interpolation upwards with fmg_cycles cycles on every
/// intermediate level, each at the load its mesh resolves. Returns the load reached on the finest grid.
double fmg_start(FasSolver& s, const SteadyProblem& pb, const Physics& phys) {
    fmg_coarsest(s, pb, phys);
    double m_top = pb.M;
    for (int k = 1; k <= s.ntop(); ++k) {
        Level& f = *s.lv[k];
        Level& cc = *s.lv[k - 1];
        interpolate_cubic(cc.P, f.P);
        clip_start_pressure(f);
        f.delta = cc.delta;
        f.f.setZero();
        f.htau.resize(0, 0);
        f.force_rhs = 1.0;
        const double m_stage = resolvable_load(pb, f.g);
        s.phys = physics_at(pb, m_stage);
        s.refresh(f);
        if (k == s.ntop()) m_top = m_stage;
        s.reset_secant();
        if (k < s.ntop())
            for (int r = 0; r < pb.fmg_cycles; ++r) {
                s.cycle(k);
                if (!pb.delta_in_cycle) s.delta_update(f);
                if (pb.trace) {
                    compute_residual(f, phys, true);
                    std::fprintf(
                        stderr,
                        "fmg level %d (%d) cycle %d: res %.3e ferr %.3e delta %.6f hmin %.4g pmax %.4g\n", k,
                        f.g.nx, r, mean_abs_residual(f), load_residual(f), f.delta, f.H.minCoeff(),
                        f.P.maxCoeff());
                }
            }
    }
    return m_top;
}

/// Finishes the load ramp on the finest grid from m_top to the problem's M (load doubled every two cycles),
/// then restores the problem's physics.
void finish_load_ramp(FasSolver& s, const SteadyProblem& pb, const Physics& phys, double m_top) {
    Level& t = s.top();
    for (double m = m_top; m < pb.M;) {
        m = std::min(pb.M, 2.0 * m);
        s.phys = physics_at(pb, m);
        s.refresh(t);
        s.reset_secant();
        for (int r = 0; r < 2; ++r) {
            s.cycle(s.ntop());
            if (!pb.delta_in_cycle) s.delta_update(t);
        }
    }
    s.reset_secant();
    s.phys = phys;
    s.refresh(t);
}

/// State of the finest-grid iteration.
struct FinestCycles {
    double r0 = 0.0;   ///< mean |residual| before the first cycle [-]
    double res = 0.0;  ///< mean |residual| [-]
    double ferr = 0.0; ///< load residual [-]
    double dd = 0.0;   ///< |Delta change| of the last cycle [-]
    int cycles = 0;    ///< cycles done (at most max_cycles) [-]
    SolveStatus status = SolveStatus::max_cycles;
    std::string reason;
    bool stagnated = false;
    int omega_switch_cycle = 0; ///< see SteadySolution::omega_switch_cycle
};

/// The fast attempt's Gauss-Seidel factor falls back to relax.omega_gs after the cycle `cyc` that reduced
/// the residual by less than omega_switch_ratio; a cycle that raised the residual is undone (the iterate
/// before it, a fresh secant for Delta). Returns true if the cycle was undone.
bool switch_omega(FasSolver& s, const SteadyProblem& pb, const Physics& phys, FinestCycles& it, int cyc,
                  double res_prev, const Field& p_prev, double delta_prev) {
    Level& t = s.top();
    s.pb.relax.omega_gs = pb.relax.omega_gs;
    const double res_before = it.res;
    bool rejected = false;
    if (!(it.res < res_prev)) {
        rejected = true;
        t.P = p_prev;
        t.delta = delta_prev;
        s.refresh(t);
        s.reset_secant();
        compute_residual(t, phys, true);
        it.res = mean_abs_residual(t);
        it.ferr = load_residual(t);
        it.dd = 0.0;
    }
    it.omega_switch_cycle = rejected ? -cyc : cyc;
    if (pb.trace)
        std::fprintf(stderr, "cycle %d: residual ratio %.3f, %s; omega_gs %.3g from here\n", cyc,
                     res_prev > 0.0 ? res_before / res_prev : 0.0, rejected ? "cycle undone" : "kept",
                     pb.relax.omega_gs);
    return rejected;
}

/// Cycles on the finest grid until converged, diverged, stagnated or max_cycles.
FinestCycles finest_cycles(FasSolver& s, const SteadyProblem& pb, const Physics& phys) {
    Level& t = s.top();
    FinestCycles it;
    compute_residual(t, phys, true);
    it.r0 = mean_abs_residual(t);
    it.res = it.r0;
    it.ferr = load_residual(t);
    std::vector<double> hist;
    bool omega_start = pb.omega_gs_start > 0.0;
    if (omega_start) s.pb.relax.omega_gs = pb.omega_gs_start;
    double res_prev = it.r0;
    Field p_prev;
    double delta_prev = 0.0;
    int cyc = 0;
    for (cyc = 1; cyc <= pb.max_cycles; ++cyc) {
        const double dold = t.delta;
        bool rejected = false; // this cycle undone: no convergence test on the restored iterate
        if (omega_start) {
            p_prev = t.P;
            delta_prev = t.delta;
        }
        s.cycle(s.ntop());
        if (!pb.delta_in_cycle) s.delta_update(t);
        compute_residual(t, phys, true);
        it.res = mean_abs_residual(t);
        it.ferr = load_residual(t);
        it.dd = std::fabs(t.delta - dold);
        if (omega_start && !(it.res < pb.omega_switch_ratio * res_prev)) {
            omega_start = false;
            rejected = switch_omega(s, pb, phys, it, cyc, res_prev, p_prev, delta_prev);
        }
        res_prev = it.res;
        if (pb.trace)
            std::fprintf(stderr, "cycle %d: res %.3e ferr %.3e delta %.8f dd %.3e wu %.1f\n", cyc, it.res,
                         it.ferr, t.delta, it.dd, s.work);
        if (!std::isfinite(it.res) || !std::isfinite(t.delta) || !finite_field(t.P)) {
            it.status = SolveStatus::diverged;
            it.reason = "non-finite iterate in cycle " + std::to_string(cyc);
            break;
        }
        if (it.res > 1e4 * std::max(it.r0, 1e-12) && cyc > 2) {
            it.status = SolveStatus::diverged;
            it.reason =
                "residual grew from " + common::format_value(it.r0) + " to " + common::format_value(it.res);
            break;
        }
        if (!rejected && it.res < pb.tol_residual && std::fabs(it.ferr) < pb.tol_force &&
            it.dd < pb.tol_delta) {
            it.status = SolveStatus::converged;
            break;
        }
        hist.push_back(it.res + std::fabs(it.ferr));
        const int nh = static_cast<int>(hist.size());
        if (pb.stagnation_cycles > 0 && nh > pb.stagnation_cycles &&
            hist[nh - 1] > pb.stagnation_factor * hist[nh - 1 - pb.stagnation_cycles]) {
            it.stagnated = true;
            break;
        }
    }
    it.cycles = std::min(cyc, pb.max_cycles);
    if (it.status == SolveStatus::max_cycles)
        it.reason = std::string(it.stagnated ? "stagnated" : "not converged") + " after " +
                    std::to_string(it.cycles) + " cycles: residual " + common::format_value(it.res) +
                    " (tol " + common::format_value(pb.tol_residual) + "), force error " +
                    common::format_value(it.ferr) + " (tol " + common::format_value(pb.tol_force) +
                    "), Delta change " + common::format_value(it.dd) + " (tol " +
                    common::format_value(pb.tol_delta) + ")";
    return it;
}

/// The fields and summary of the finest level into `out` (finite by construction: a non-finite iterate is
/// replaced by zeros; a converged solve with a negative film becomes diverged).
void store_result(SteadySolution& out, const SteadyProblem& pb, const Level& t, const FinestCycles& it,
                  double work) {
    const bool ok_fields = finite_field(t.P) && finite_field(t.H) && std::isfinite(t.delta);
    out.P = ok_fields ? t.P : Field::Zero(t.g.ny, t.g.nx);
    out.H = ok_fields ? t.H : Field::Zero(t.g.ny, t.g.nx);
    out.X.resize(t.g.nx);
    out.Y.resize(t.g.ny);
    for (int i = 0; i < t.g.nx; ++i)
        out.X[i] = t.g.x(i);
    for (int j = 0; j < t.g.ny; ++j)
        out.Y[j] = t.g.y(j);
    out.delta_inf = ok_fields ? t.delta : 0.0;
    out.hc = ok_fields ? centre_film(t.g, t.H) : 0.0;
    out.hmin = ok_fields ? t.H.minCoeff() : 0.0;
    out.pmax = ok_fields ? t.P.maxCoeff() : 0.0;
    const double fac = common::moes_to_hertz_film_factor(pb.M, pb.kappa);
    out.hc_moes = out.hc / fac;
    out.hmin_moes = out.hmin / fac;
    out.residual = std::isfinite(it.res) ? it.res : 0.0;
    out.force_error = std::isfinite(it.ferr) ? it.ferr : 0.0;
    out.delta_change = std::isfinite(it.dd) ? it.dd : 0.0;
    out.cycles = it.cycles;
    out.work_units = work;
    out.omega_switch_cycle = it.omega_switch_cycle;
    SolveStatus status = it.status;
    std::string reason = it.reason;
    if (status == SolveStatus::converged && !(out.hmin > 0.0)) {
        status = SolveStatus::diverged;
        reason = "negative film thickness hmin = " + common::format_value(out.hmin);
    }
    out.status = status;
    out.converged = status == SolveStatus::converged;
    out.reason = reason;
}

/// One attempt of one strategy: FMG start (or the given start), load ramp, finest-grid cycles.
SteadySolution solve_direct(const SteadyProblem& pb, const SteadySolution* start) {
    const auto t0 = Clock::now();
    SteadySolution out;
    const Physics phys = physics_at(pb, pb.M);
    out.alpha_bar = common::alpha_bar(pb.M, pb.L, pb.kappa);
    out.lambda = phys.lambda;
    out.p_h = phys.lub.p_h;
    out.domain = pb.domain ? *pb.domain : default_domain(pb.M, pb.L, pb.kappa);
    out.grid = pb.grid;
    out.M = pb.M;
    out.coarse_grid = coarsest_grid(pb, out.domain);
    const Grid fine = make_grid(out.domain, pb.grid);
    FasSolver s(cycle_params(pb, out.coarse_grid), phys, fine);
    double m_top = pb.M;
    if (start && start->P.size() > 0 && std::isfinite(start->delta_inf))
        start_from(s, *start);
    else
        m_top = fmg_start(s, pb, phys);
    finish_load_ramp(s, pb, phys, m_top);
    const FinestCycles it = finest_cycles(s, pb, phys);
    store_result(out, pb, s.top(), it, s.work);
    out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;
}

} // namespace

namespace {

/// The problem as strategies 1-5 solve it (see solve_steady): fast, damped, robust, heavily damped fast,
/// heavily damped robust.
std::array<SteadyProblem, 5> strategy_variants(const SteadyProblem& problem) {
    SteadyProblem fast = problem;
    fast.max_coarse_grid = std::min(problem.fast_max_coarse_grid, problem.max_coarse_grid);
    SteadyProblem damped = fast;
    damped.relax.omega_gs = std::min(problem.relax.omega_gs, 0.4);
    damped.omega_gs_start = 0.0; // the fallbacks keep their factors throughout
    SteadyProblem robust = problem;
    robust.omega_gs_start = 0.0;
    robust.coarse_grid = std::min(problem.max_coarse_grid, problem.grid);
    robust.coarse_iterations = std::max(problem.coarse_iterations, 60);
    robust.gamma = 2;
    robust.relax.xi_threshold = problem.relax.xi_threshold / 3.0; // more Jacobi distributive nodes
    SteadyProblem heavy_fast = fast, heavy = robust;
    heavy_fast.relax = heavily_damped(fast.relax);
    heavy_fast.omega_gs_start = 0.0;
    heavy_fast.coarse_iterations = robust.coarse_iterations;
    heavy.relax = heavily_damped(robust.relax);
    return {fast, damped, robust, heavy_fast, heavy};
}

/// Strategy 6: continuation from lighter loads M/2^k, ..., M/2 with the cycle of `heavy`, then M.
/// `failed`: the result of the last strategy, returned (with the work of the rungs added) when no rung
/// converges. t0: start of the whole solve.
SteadySolution continue_from_lighter_loads(const SteadyProblem& heavy, SteadySolution failed,
                                           Clock::time_point t0) {
    std::vector<double> ladder;
    for (double m = heavy.M / 2.0; m >= 10.0 && ladder.size() < 8; m /= 2.0)
        ladder.push_back(m);
    if (ladder.empty()) return failed;
    std::reverse(ladder.begin(), ladder.end());
    SteadyProblem sub = heavy;
    SteadySolution prev;
    bool have = false;
    int steps = 0;
    double work = failed.work_units;
    int cycles = failed.cycles;
    for (double m : ladder) {
        sub.M = m;
        SteadySolution r = solve_direct(sub, have ? &prev : nullptr);
        ++steps;
        work += r.work_units;
        cycles += r.cycles;
        if (!r.converged && !have) continue; // try the next (heavier) rung from scratch
        if (!r.converged) break;
        prev = std::move(r);
        have = true;
    }
    if (!have) {
        failed.cycles = cycles;
        failed.work_units = work;
        failed.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
        return failed;
    }
    const double m_from = prev.M;
    SteadySolution fin = solve_direct(heavy, &prev);
    fin.continuation_steps = steps;
    fin.strategy = 6;
    fin.work_units += work;
    fin.cycles += cycles;
    fin.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (!fin.converged) fin.reason += " (after continuation from M = " + common::format_value(m_from) + ")";
    return fin;
}

} // namespace

SteadySolution solve_steady(const SteadyProblem& problem, const SteadySolution* start) {
    const auto t0 = Clock::now();
    try {
        validate(problem);
    } catch (const common::Error& e) {
        SteadySolution bad;
        bad.status = SolveStatus::invalid_input;
        bad.reason = e.what();
        bad.grid = problem.grid;
        return bad;
    }
    // Strategy 1: the fast cycle (coarsest grid from the film rule, at most fast_max_coarse_grid), stopped
    // early when it stagnates. Strategy 2: the same with stronger Gauss-Seidel under-relaxation (low-L,
    // small-kappa cases). Strategy 3: the robust cycle (coarsest max_coarse_grid, W-cycle, more Jacobi
    // distributive nodes, more coarse-grid work). Each continues from the previous iterate when that is
    // sane (finite, positive film). Strategies 4 and 5: the fast and the robust cycle with heavily damped
    // relaxation (Gauss-Seidel 0.3, Jacobi distributive 0.2), each from a fresh start: the steep Barus
    // spikes at large L and the high-load narrow contacts, where the others oscillate. Strategy 6:
    // continuation from lighter loads with the strategy-5 cycle.
    const std::array<SteadyProblem, 5> variants = strategy_variants(problem);
    const int nvar = problem.robust_fallback ? 5 : 1;
    double work = 0.0;
    int cycles = 0;
    const SteadySolution* from = start;
    SteadySolution last, failed;
    for (int v = 0; v < nvar; ++v) {
        // the heavily damped attempts start afresh: the stagnated iterates of the others carry spurious
        // pressure lobes (Barus, large L) that small steps would have to undo
        SteadySolution r = solve_direct(variants[v], v >= 3 ? start : from);
        work += r.work_units;
        cycles += r.cycles;
        r.work_units = work;
        r.cycles = cycles;
        r.strategy = v + 1;
        if (r.converged || v == nvar - 1) {
            r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
            if (r.converged || !problem.continuation || start) return r;
            failed = std::move(r);
            break;
        }
        const bool sane = r.status != SolveStatus::diverged && r.hmin > 0.0 && r.P.size() > 0;
        if (sane) {
            last = std::move(r);
            from = &last;
        }
    }
    return continue_from_lighter_loads(variants[4], std::move(failed), t0);
}

} // namespace ehl
