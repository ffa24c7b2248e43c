#include "ehl_tables/steady/steady_solver.hpp"

#include "common/physics/elliptic.hpp"
#include "common/core/error.hpp"
#include "common/physics/film_formulas.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/steady/discretization.hpp"
#include "ehl_tables/multigrid/fas_cycle.hpp"
#include "ehl_tables/multigrid/grid_transfer.hpp"

#include <algorithm>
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

SteadySolution solve_direct(const SteadyProblem& pb0, const SteadySolution* start) {
    const SteadyProblem& pb = pb0;
    const auto t0 = Clock::now();
    SteadySolution out;
    const double abar = common::alpha_bar(pb.M, pb.L, pb.kappa);
    const auto lub = common::scale_with_closure(pb.viscosity, pb.density, abar, pb.alpha_ref, pb.z, pb.p0);
    const Physics phys = make_physics(pb.M, pb.kappa, lub);
    out.alpha_bar = abar;
    out.lambda = phys.lambda;
    out.p_h = lub.p_h;
    out.domain = pb.domain ? *pb.domain : default_domain(pb.M, pb.L, pb.kappa);
    out.grid = pb.grid;
    out.M = pb.M;
    const Grid fine = make_grid(out.domain, pb.grid);
    // Coarsest grid: fine enough to resolve the film (h^2 <= coarse_film_factor * hc estimate: coarser grids
    // cannot carry the high-load contact and destabilise the cycle), at most max_coarse_grid.
    SteadyProblem pbl = pb;
    {
        const double hc = film_estimate(pb.M, pb.L, pb.kappa);
        const double width = std::max(out.domain.x_out - out.domain.x_in, 2.0 * out.domain.y_half);
        int n = pb.coarse_grid;
        while (n < pb.max_coarse_grid && n < pb.grid) {
            const double h = width / (n - 1);
            if (h * h <= pb.coarse_film_factor * hc) break;
            n = 2 * n - 1;
        }
        pbl.coarse_grid = std::min(n, pb.grid);
    }
    out.coarse_grid = pbl.coarse_grid;
    CycleParams cp;
    cp.coarse_grid = pbl.coarse_grid;
    cp.pre_sweeps = pb.pre_sweeps;
    cp.post_sweeps = pb.post_sweeps;
    cp.gamma = pb.gamma;
    cp.coarse_iterations = pb.coarse_iterations;
    cp.delta_relax = pb.delta_relax;
    cp.delta_in_cycle = pb.delta_in_cycle;
    cp.delta_outer_relax = pb.delta_outer_relax;
    cp.delta_min_slope = pb.delta_min_slope;
    cp.thick_film = film_estimate(pb.M, pb.L, pb.kappa) > 30.0;
    cp.correction_mask_neighbours = pb.correction_mask_neighbours;
    cp.line_search = pb.line_search;
    cp.line_search_growth = pb.line_search_growth;
    cp.relax = pb.relax;
    FasSolver s(cp, phys, fine);
    // Load ramp of the FMG start: a level whose mesh cannot resolve the film of the target load is
    // started at the largest lighter load it can resolve (h^2 <= coarse_film_factor * hc estimate).
    auto physics_for = [&](double m) {
        const double ab = common::alpha_bar(m, pb.L, pb.kappa);
        return make_physics(
            m, pb.kappa, common::scale_with_closure(pb.viscosity, pb.density, ab, pb.alpha_ref, pb.z, pb.p0));
    };
    auto resolvable_load = [&](const Grid& g) {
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
    };

    double m_top = pb.M;
    auto m_ramp_start = [&]() { return m_top; };
    if (start && start->P.size() > 0 && std::isfinite(start->delta_inf)) {
        Level& t = s.top();
        const Grid from = make_grid(start->domain, start->grid);
        resample_bilinear(from, start->P, t.g, t.P);
        t.P = t.P.max(0.0);
        t.P.row(0).setZero();
        t.P.row(t.g.ny - 1).setZero();
        t.P.col(0).setZero();
        t.P.col(t.g.nx - 1).setZero();
        t.delta = start->delta_inf;
        s.refresh(t);
    } else {
        // FMG: Hertzian start on the coarsest grid, then cubic interpolation upwards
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
        double m_stage = resolvable_load(c.g);
        s.phys = physics_for(m_stage);
        s.refresh(c);
        // 4 coarse_iterations sweeps, continued in blocks of coarse_iterations (up to 4
        // max(coarse_iterations, 60)) while the load balance or Delta has not settled to fmg_coarse_tol:
        // light loads (thick films) move Delta far from the estimate
        const int fmg_max = 4 * std::max(pb.coarse_iterations, 60);
        s.coarse_solve(c, 3 * pb.coarse_iterations, true);
        for (int it = 3 * pb.coarse_iterations; it < fmg_max; it += pb.coarse_iterations) {
            const double d0 = c.delta;
            s.coarse_solve(c, pb.coarse_iterations, true);
            if (std::fabs(load_residual(c)) < fmg_coarse_tol && std::fabs(c.delta - d0) < fmg_coarse_tol)
                break;
        }
        if (pb.trace) {
            compute_residual(c, phys, true);
            std::fprintf(stderr, "fmg coarsest (%d): res %.3e ferr %.3e delta %.6f hmin %.4g pmax %.4g\n",
                         c.g.nx, mean_abs_residual(c), load_residual(c), c.delta, c.H.minCoeff(),
                         c.P.maxCoeff());
        }
        for (int k = 1; k <= s.ntop(); ++k) {
            Level& f = *s.lv[k];
            Level& cc = *s.lv[k - 1];
            interpolate_cubic(cc.P, f.P);
            f.P = f.P.max(0.0);
            f.P.row(0).setZero();
            f.P.row(f.g.ny - 1).setZero();
            f.P.col(0).setZero();
            f.P.col(f.g.nx - 1).setZero();
            f.delta = cc.delta;
            f.f.setZero();
            f.htau.resize(0, 0);
            f.force_rhs = 1.0;
            m_stage = resolvable_load(f.g);
            s.phys = physics_for(m_stage);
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
                            "fmg level %d (%d) cycle %d: res %.3e ferr %.3e delta %.6f hmin %.4g pmax %.4g\n",
                            k, f.g.nx, r, mean_abs_residual(f), load_residual(f), f.delta, f.H.minCoeff(),
                            f.P.maxCoeff());
                    }
                }
        }
    }

    Level& t = s.top();
    // finish the load ramp on the finest grid (load doubled every ramp_cycles cycles)
    for (double m = m_ramp_start(); m < pb.M;) {
        m = std::min(pb.M, 2.0 * m);
        s.phys = physics_for(m);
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
    compute_residual(t, phys, true);
    double r0 = mean_abs_residual(t);
    double res = r0, ferr = load_residual(t), dd = 0.0;
    int cyc = 0;
    SolveStatus status = SolveStatus::max_cycles;
    std::string reason;
    std::vector<double> hist;
    bool stagnated = false;
    bool omega_start = pb.omega_gs_start > 0.0;
    if (omega_start) s.pb.relax.omega_gs = pb.omega_gs_start;
    double res_prev = r0;
    Field p_prev;
    double delta_prev = 0.0;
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
        res = mean_abs_residual(t);
        ferr = load_residual(t);
        dd = std::fabs(t.delta - dold);
        if (omega_start && !(res < pb.omega_switch_ratio * res_prev)) {
            // the factor falls back to relax.omega_gs; a cycle that raised the residual is undone (the
            // iterate before it, a fresh secant for Delta)
            omega_start = false;
            s.pb.relax.omega_gs = pb.relax.omega_gs;
            const double res_before = res;
            if (!(res < res_prev)) {
                rejected = true;
                t.P = p_prev;
                t.delta = delta_prev;
                s.refresh(t);
                s.reset_secant();
                compute_residual(t, phys, true);
                res = mean_abs_residual(t);
                ferr = load_residual(t);
                dd = 0.0;
            }
            out.omega_switch_cycle = rejected ? -cyc : cyc;
            if (pb.trace)
                std::fprintf(stderr, "cycle %d: residual ratio %.3f, %s; omega_gs %.3g from here\n", cyc,
                             res_prev > 0.0 ? res_before / res_prev : 0.0, rejected ? "cycle undone" : "kept",
                             pb.relax.omega_gs);
        }
        res_prev = res;
        if (pb.trace)
            std::fprintf(stderr, "cycle %d: res %.3e ferr %.3e delta %.8f dd %.3e wu %.1f\n", cyc, res, ferr,
                         t.delta, dd, s.work);
        if (!std::isfinite(res) || !std::isfinite(t.delta) || !finite_field(t.P)) {
            status = SolveStatus::diverged;
            reason = "non-finite iterate in cycle " + std::to_string(cyc);
            break;
        }
        if (res > 1e4 * std::max(r0, 1e-12) && cyc > 2) {
            status = SolveStatus::diverged;
            reason = "residual grew from " + common::format_value(r0) + " to " + common::format_value(res);
            break;
        }
        if (!rejected && res < pb.tol_residual && std::fabs(ferr) < pb.tol_force && dd < pb.tol_delta) {
            status = SolveStatus::converged;
            break;
        }
        hist.push_back(res + std::fabs(ferr));
        const int nh = static_cast<int>(hist.size());
        if (pb.stagnation_cycles > 0 && nh > pb.stagnation_cycles &&
            hist[nh - 1] > pb.stagnation_factor * hist[nh - 1 - pb.stagnation_cycles]) {
            stagnated = true;
            break;
        }
    }
    if (cyc > pb.max_cycles) cyc = pb.max_cycles;
    if (status == SolveStatus::max_cycles)
        reason = std::string(stagnated ? "stagnated" : "not converged") + " after " + std::to_string(cyc) +
                 " cycles: residual " + common::format_value(res) + " (tol " +
                 common::format_value(pb.tol_residual) + "), force error " + common::format_value(ferr) +
                 " (tol " + common::format_value(pb.tol_force) + "), Delta change " +
                 common::format_value(dd) + " (tol " + common::format_value(pb.tol_delta) + ")";

    // results (finite by construction: a non-finite iterate is replaced by zeros)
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
    out.residual = std::isfinite(res) ? res : 0.0;
    out.force_error = std::isfinite(ferr) ? ferr : 0.0;
    out.delta_change = std::isfinite(dd) ? dd : 0.0;
    out.cycles = cyc;
    out.work_units = s.work;
    if (status == SolveStatus::converged && !(out.hmin > 0.0)) {
        status = SolveStatus::diverged;
        reason = "negative film thickness hmin = " + common::format_value(out.hmin);
    }
    out.status = status;
    out.converged = status == SolveStatus::converged;
    out.reason = reason;
    out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    return out;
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
    const SteadyProblem* variants[5] = {&fast, &damped, &robust, &heavy_fast, &heavy};
    const int nvar = problem.robust_fallback ? 5 : 1;
    SteadySolution sol2;
    double work = 0.0;
    int cycles = 0;
    const SteadySolution* from = start;
    SteadySolution last;
    for (int v = 0; v < nvar; ++v) {
        // the heavily damped attempts start afresh: the stagnated iterates of the others carry spurious
        // pressure lobes (Barus, large L) that small steps would have to undo
        SteadySolution r = solve_direct(*variants[v], v >= 3 ? start : from);
        work += r.work_units;
        cycles += r.cycles;
        r.work_units = work;
        r.cycles = cycles;
        r.strategy = v + 1;
        if (r.converged || v == nvar - 1) {
            r.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
            if (r.converged || !problem.continuation || start) return r;
            sol2 = std::move(r);
            break;
        }
        const bool sane = r.status != SolveStatus::diverged && r.hmin > 0.0 && r.P.size() > 0;
        if (sane) {
            last = std::move(r);
            from = &last;
        }
    }
    // continuation from lighter loads: M/2^k, ..., M/2, M
    std::vector<double> ladder;
    for (double m = problem.M / 2.0; m >= 10.0 && ladder.size() < 8; m /= 2.0)
        ladder.push_back(m);
    if (ladder.empty()) return sol2;
    std::reverse(ladder.begin(), ladder.end());
    SteadyProblem sub = heavy;
    SteadySolution prev;
    bool have = false;
    int steps = 0;
    work = sol2.work_units;
    cycles = sol2.cycles;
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
        sol2.cycles = cycles;
        sol2.work_units = work;
        sol2.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
        return sol2;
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

} // namespace ehl
