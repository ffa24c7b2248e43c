#include "ehl_tables/multigrid/fas_cycle.hpp"

#include "ehl_tables/multigrid/grid_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace ehl {

FasSolver::FasSolver(const CycleParams& p, const Physics& ph, const Grid& fine)
    : pb(p), phys(ph), relaxer(fine.nx, fine.ny) {
    std::vector<Grid> grids{fine};
    while (grids.back().nx > pb.coarse_grid)
        grids.push_back(coarsen(grids.back()));
    std::reverse(grids.begin(), grids.end());
    for (const auto& g : grids)
        lv.push_back(std::make_unique<Level>(g, phys));
    finest_size = fine.size();
}

void FasSolver::refresh(Level& l) {
    compute_film(l);
    compute_coefficients(l, phys);
}

void FasSolver::refresh_delta(Level& l) {
    update_film(l);
    update_eps(l);
}

void FasSolver::sweep(Level& l) {
    relaxer.sweep(l, phys, pb.relax);
    work += l.g.size() / finest_size;
}

void FasSolver::delta_update(Level& f) {
    const double r = load_residual(f);
    // d(residual)/d(Delta) = -(delta_coef + d(load)/d(Delta)); d(load)/d(Delta) of the dry contact: 1.5.
    // delta_coef is 0 when steady and 4/(Omega^2 dT^2) with the transient equation of motion.
    const double dc = f.delta_coef;
    double slope = std::max(1.5, pb.delta_min_slope) + dc;
    // Thick films (rigid-isoviscous side, Delta << 0): the load varies roughly like Hc^-2 with Hc ~ -Delta,
    // so d(load)/d(Delta) ~ 2/Hc, far below the dry 1.5 and the default floor; there the floor follows
    // 0.5/|Delta| so that the secant step is not throttled.
    const double floor =
        (pb.thick_film ? std::min(pb.delta_min_slope, 0.5 / std::max(1.0, -f.delta)) : pb.delta_min_slope) +
        dc;
    if (sec_have && std::fabs(f.delta - sec_delta) > 1e-12) {
        const double s = -(r - sec_res) / (f.delta - sec_delta);
        if (std::isfinite(s) && s > floor) slope = std::min(s, 1e4 + dc);
    }
    sec_delta = f.delta;
    sec_res = r;
    sec_have = true;
    f.delta += pb.delta_outer_relax * r / slope;
    refresh_delta(f); // P unchanged since the last sweep or correction
}

void FasSolver::coarse_solve(Level& l, int iterations, bool update_delta) {
    for (int it = 0; it < iterations; ++it) {
        sweep(l); // ends with the film and coefficients of the new P
        if (update_delta) {
            l.delta += pb.delta_relax * load_residual(l);
            refresh_delta(l);
        }
    }
}

void FasSolver::cycle(int k) {
    Level& f = *lv[k];
    if (k == 0) {
        coarse_solve(f, pb.coarse_iterations, pb.delta_in_cycle);
        return;
    }
    for (int s = 0; s < pb.pre_sweeps; ++s)
        sweep(f);
    compute_residual(f, phys, true);
    Level& c = *lv[k - 1];
    inject(f.P, c.P);
    c.phat = c.P;
    c.delta = f.delta;
    c.delta_hat = f.delta;
    c.delta_coef = f.delta_coef;
    c.squeeze_coef = f.squeeze_coef;
    if (f.squeeze_src.size() != 0) {
        c.squeeze_src.resize(c.g.ny, c.g.nx);
        inject(f.squeeze_src, c.squeeze_src);
    }
    // FAS for the film equation too: at P = P_hat the coarse film equals the injected fine film, so
    // the coarse-grid discretization error of the deformation (which exceeds the film at high
    // loads) does not enter the coarse problem.
    c.htau.resize(0, 0);
    compute_film(c);
    c.htau.resize(c.g.ny, c.g.nx);
    inject(f.H, c.htau);
    c.htau -= c.H;
    update_film(c);
    compute_coefficients(c, phys);
    restrict_full_weighting(f.res, c.f);
    for (int j = 1; j < c.g.ny - 1; ++j)
        for (int i = 1; i < c.g.nx - 1; ++i)
            c.f(j, i) += reynolds_operator(c, phys, i, j);
    c.force_rhs = load_integral(c) + c.delta_coef * c.delta + load_residual(f);
    const int reps = (k - 1 == 0) ? 1 : pb.gamma;
    for (int r = 0; r < reps; ++r)
        cycle(k - 1);
    // coarse-grid correction where the fine pressure is positive, then projection; safeguarded by a
    // backtracking line search on the fine residual (a correction from a coarse grid that cannot
    // represent the contact is damped or rejected instead of destroying the iterate).
    const double before = mean_abs_residual(f) + std::fabs(load_residual(f));
    c.phat = c.P - c.phat;
    f.pend.setZero();
    interpolate_bilinear_add(c.phat, f.pend);
    f.psave = f.P;
    const double dsave = f.delta;
    const double ddelta = c.delta - c.delta_hat;
    double theta = 1.0;
    for (int attempt = 0; attempt < 4; ++attempt, theta *= 0.5) {
        for (int j = 1; j < f.g.ny - 1; ++j)
            for (int i = 1; i < f.g.nx - 1; ++i) {
                const double p = f.psave(j, i);
                // not at the free (cavitation) boundary: the node and its four neighbours pressurised
                const bool inner = p > 0.0 && (!pb.correction_mask_neighbours ||
                                               (f.psave(j, i - 1) > 0.0 && f.psave(j, i + 1) > 0.0 &&
                                                f.psave(j - 1, i) > 0.0 && f.psave(j + 1, i) > 0.0));
                f.P(j, i) = inner ? std::max(0.0, p + theta * f.pend(j, i)) : p;
            }
        f.delta = dsave + theta * ddelta;
        refresh(f);
        if (!pb.line_search) break;
        compute_residual(f, phys, true);
        const double after = mean_abs_residual(f) + std::fabs(load_residual(f));
        work += 0.5 * f.g.size() / finest_size;
        if (std::isfinite(after) && after <= pb.line_search_growth * before) break;
        if (attempt == 3) { // reject
            f.P = f.psave;
            f.delta = dsave;
            refresh(f);
        }
    }
    for (int s = 0; s < pb.post_sweeps; ++s)
        sweep(f);
}

} // namespace ehl
