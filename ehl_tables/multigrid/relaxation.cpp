#include "ehl_tables/multigrid/relaxation.hpp"

#include "common/core/cpu_dispatch.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace ehl {

namespace {
constexpr int bw = 7; // band storage width: columns r-2 .. r+4
inline double& at(double* band, int r, int c) {
    return band[r * bw + (c - r + 2)];
}

/// Elimination step t of solve_band (pivot search, row swap, elimination of rows t+1, t+2) when rows
/// t .. t+2 and columns t .. t+4 all exist (t + 4 < m): fixed trip counts, the same arithmetic as the
/// general step. Row r holds column c at band[r * bw + c - r + 2].
inline bool eliminate_interior(double* band, double* rhs, int t) {
    double* r0 = band + static_cast<std::ptrdiff_t>(t) * bw; // row t: columns t .. t+4 at r0[2 .. 6]
    double* r1 = r0 + bw;                                    // row t+1: columns t .. t+4 at r1[1 .. 5]
    double* r2 = r1 + bw;                                    // row t+2: columns t .. t+4 at r2[0 .. 4]
    int p = 0;
    double best = std::fabs(r0[2]);
    if (const double v = std::fabs(r1[1]); v > best) {
        best = v;
        p = 1;
    }
    if (const double v = std::fabs(r2[0]); v > best) {
        best = v;
        p = 2;
    }
    if (!(best > 0.0) || !std::isfinite(best)) return false;
    if (p == 1) {
        for (int c = 0; c < 5; ++c)
            std::swap(r0[2 + c], r1[1 + c]);
        std::swap(rhs[t], rhs[t + 1]);
    } else if (p == 2) {
        for (int c = 0; c < 5; ++c)
            std::swap(r0[2 + c], r2[c]);
        std::swap(rhs[t], rhs[t + 2]);
    }
    const double piv = r0[2];
    if (const double l = r1[1] / piv; l != 0.0) {
        for (int c = 1; c < 5; ++c)
            r1[1 + c] -= l * r0[2 + c];
        r1[1] = 0.0;
        rhs[t + 1] -= l * rhs[t];
    }
    if (const double l = r2[0] / piv; l != 0.0) {
        for (int c = 1; c < 5; ++c)
            r2[c] -= l * r0[2 + c];
        r2[0] = 0.0;
        rhs[t + 2] -= l * rhs[t];
    }
    return true;
}
} // namespace

EHLB_CLONES_X86_64_V3 bool solve_band(double* band, double* rhs, int m) {
    int t = 0;
    for (; t + 4 < m; ++t)
        if (!eliminate_interior(band, rhs, t)) return false;
    for (; t < m; ++t) {
        // pivot among rows t .. t+2 in column t
        int p = t;
        double best = std::fabs(at(band, t, t));
        for (int r = t + 1; r <= std::min(t + 2, m - 1); ++r) {
            const double v = std::fabs(at(band, r, t));
            if (v > best) {
                best = v;
                p = r;
            }
        }
        if (!(best > 0.0) || !std::isfinite(best)) return false;
        const int cmax = std::min(t + 4, m - 1);
        if (p != t) {
            for (int c = t; c <= cmax; ++c)
                std::swap(at(band, t, c), at(band, p, c));
            std::swap(rhs[t], rhs[p]);
        }
        const double piv = at(band, t, t);
        for (int r = t + 1; r <= std::min(t + 2, m - 1); ++r) {
            const double l = at(band, r, t) / piv;
            if (l == 0.0) continue;
            for (int c = t + 1; c <= cmax; ++c)
                at(band, r, c) -= l * at(band, t, c);
            at(band, r, t) = 0.0;
            rhs[r] -= l * rhs[t];
        }
    }
    for (t = m - 1; t >= 0 && t + 4 >= m; --t) {
        double s = rhs[t];
        const int cmax = std::min(t + 4, m - 1);
        for (int c = t + 1; c <= cmax; ++c)
            s -= at(band, t, c) * rhs[c];
        rhs[t] = s / at(band, t, t);
    }
    for (; t >= 0; --t) {
        const double* r0 = band + static_cast<std::ptrdiff_t>(t) * bw;
        double s = rhs[t];
        s -= r0[3] * rhs[t + 1];
        s -= r0[4] * rhs[t + 2];
        s -= r0[5] * rhs[t + 3];
        s -= r0[6] * rhs[t + 4];
        rhs[t] = s / r0[2];
    }
    return true;
}

LineRelaxer::LineRelaxer(int max_nx, int max_ny)
    : types_(static_cast<std::size_t>(max_nx) * max_ny), gs_change_(max_nx),
      band_(static_cast<std::size_t>(max_nx) * bw), rhs_(max_nx), res_(max_nx), jd_(max_nx), active_(max_nx) {
}

EHLB_CLONES_X86_64_V3 int LineRelaxer::sweep(Level& lv, const Physics& phys, const RelaxParams& prm) {
    const int nx = lv.g.nx, ny = lv.g.ny;
    const double hx = lv.g.hx;
    const double ihx = 1.0 / hx;
    const double ihx2 = ihx * ihx;
    const double ihy2 = phys.kappa2 / (lv.g.hy * lv.g.hy);
    const int m = nx - 2;
    double* P = lv.P.data();
    const double* eps = lv.eps.data();
    const double* H = lv.H.data();
    const double* rho = lv.rho.data();
    const double* drho = lv.drho.data();
    const double* f = lv.f.data();
    double* pend = lv.pend.data();
    lv.pend.setZero();
    const double sq = lv.squeeze_coef;
    const double k00 = lv.k(0, 0);
    int n_jd = 0;
    // node types of the whole level (Jacobi distributive where the Poiseuille diagonal is small compared
    // with the elastic wedge coefficient); boundary nodes are never Jacobi distributive
    unsigned char* type = types_.data();
    // for kappa << 1 the kernel couples ~1/kappa lines in Y, which the self coefficient K00 misses
    const double xi = prm.xi_threshold / phys.kappa;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int c = j * nx + i;
            if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) {
                type[c] = 0;
                continue;
            }
            const double ee = 0.5 * (eps[c] + eps[c + 1]), ew = 0.5 * (eps[c] + eps[c - 1]);
            const double en = 0.5 * (eps[c] + eps[c + nx]), es = 0.5 * (eps[c] + eps[c - nx]);
            const double pois = ihx2 * (ee + ew) + ihy2 * (en + es);
            type[c] = pois < xi * rho[c] * k00 * ihx ? 1 : 0;
            // next to a cavitated node the distributed pattern (-d/4 on the neighbours) would be cut by the
            // projection P >= 0: such nodes (the thin outlet film) relax as Gauss-Seidel
            if (type[c] && prm.gs_next_to_cavitation &&
                (P[c - 1] <= 0.0 || P[c + 1] <= 0.0 || P[c - nx] <= 0.0 || P[c + nx] <= 0.0))
                type[c] = 0;
        }

    for (int j = 1; j < ny - 1; ++j) {
        const int row0 = j * nx;
        // 1. residuals, node types and active set
        for (int i = 1; i <= m; ++i) {
            const int c = row0 + i;
            const int t = i - 1;
            res_[t] = f[c] - reynolds_operator(lv, phys, i, j);
            jd_[t] = type[c];
        }
        // 2. band matrix: column k = response of the line residuals to the change pattern of node k
        std::fill(band_.begin(), band_.begin() + static_cast<std::ptrdiff_t>(m) * bw, 0.0);
        for (int i = 1; i <= m; ++i) {
            const int c = row0 + i;
            const int t = i - 1;
            const double ee = 0.5 * (eps[c] + eps[c + 1]), ew = 0.5 * (eps[c] + eps[c - 1]);
            const double en = 0.5 * (eps[c] + eps[c + nx]), es = 0.5 * (eps[c] + eps[c - nx]);
            const std::array<double, 3> w =
                prm.first_order_jacobian ? std::array<double, 3>{1.0, -1.0, 0.0} : wedge_weights(i);
            // wedge weights per upstream node s (q = rho H at i - s), incl. the squeeze term at s = 0
            double ws[3];
            for (int s = 0; s < 3; ++s)
                ws[s] = (w[s] != 0.0) ? w[s] * ihx * rho[c - s] : 0.0;
            ws[0] += sq * rho[c];
            // dL_i/dP at (i + o, j) for o in [-3, 3] (a0) and at (i + o, j -+ 1) for o in [-2, 2] (a1); the
            // outer a0 entries and a1 enter only the distributed patterns of Jacobi distributive columns
            bool near_jd = false;
            for (int d = -2; d <= 2; ++d)
                near_jd = near_jd || (t + d >= 0 && t + d < m && jd_[t + d]);
            double a0[7] = {}, a1[5] = {};
            const int o_lo = near_jd ? -3 : -2, o_hi = near_jd ? 3 : 2;
            for (int o = o_lo; o <= o_hi; ++o) {
                double dw = 0.0;
                for (int s = 0; s < 3; ++s)
                    dw += ws[s] * lv.k(-s - o, 0);
                a0[o + 3] = -dw;
            }
            if (near_jd)
                for (int o = -2; o <= 2; ++o) {
                    double dw = 0.0;
                    for (int s = 0; s < 3; ++s)
                        dw += ws[s] * lv.k(-s - o, 1);
                    a1[o + 2] = -dw;
                }
            for (int s = 0; s < 3; ++s)
                if (i - s >= 1) a0[3 - s] -= (s == 0 ? w[0] * ihx + sq : w[s] * ihx) * drho[c - s] * H[c - s];
            a0[3] -= ihx2 * (ee + ew) + ihy2 * (en + es);
            a0[4] += ihx2 * ee;
            a0[2] += ihx2 * ew;
            double* brow = band_.data() + static_cast<std::ptrdiff_t>(t) * bw;
            for (int d = -2; d <= 2; ++d) {
                const int kk = t + d;
                if (kk < 0 || kk >= m) continue;
                double a = a0[d + 3];
                if (jd_[kk]) {
                    // distributed pattern: -1/4 on the Jacobi distributive neighbours only (not onto
                    // Gauss-Seidel nodes, whose large Poiseuille coupling would turn it into a residual
                    // spike)
                    const int ck = row0 + kk + 1;
                    double dist = 0.0;
                    if (!prm.distribute_to_gs_only_jd || type[ck - 1]) dist += a0[d + 2];
                    if (!prm.distribute_to_gs_only_jd || type[ck + 1]) dist += a0[d + 4];
                    if (!prm.distribute_to_gs_only_jd || type[ck + nx])
                        dist += a1[d + 2] + (d == 0 ? ihy2 * en : 0.0);
                    if (!prm.distribute_to_gs_only_jd || type[ck - nx])
                        dist += a1[d + 2] + (d == 0 ? ihy2 * es : 0.0);
                    a -= 0.25 * dist;
                }
                brow[d + 2] = a;
            }
            if (jd_[t]) brow[2] *= 1.0 + prm.jd_diagonal_boost;
        }
        // 3. active set: a cavitated node takes part only if its own Newton change is positive
        for (int t = 0; t < m; ++t) {
            const int c = row0 + t + 1;
            const double diag = at(band_.data(), t, t);
            active_[t] = (P[c] > 0.0 || (diag != 0.0 && res_[t] / diag > 0.0)) ? 1 : 0;
        }
        for (int t = 0; t < m; ++t) {
            if (!active_[t]) {
                for (int d = -2; d <= 4; ++d)
                    if (t + d >= 0 && t + d < m) at(band_.data(), t, t + d) = 0.0;
                at(band_.data(), t, t) = 1.0;
                rhs_[t] = 0.0;
            } else {
                rhs_[t] = res_[t];
            }
        }
        if (!solve_band(band_.data(), rhs_.data(), m)) continue; // singular line: left unchanged
        // 4. apply: Gauss-Seidel now, Jacobi distributive after the sweep
        std::fill(gs_change_.begin(), gs_change_.begin() + m, 0.0);
        for (int t = 0; t < m; ++t) {
            if (!active_[t]) continue;
            const int c = row0 + t + 1;
            double d = rhs_[t];
            if (!std::isfinite(d)) continue;
            d = std::clamp(d, -prm.max_change, prm.max_change);
            if (jd_[t]) {
                ++n_jd;
                const double dd = prm.omega_jd * d;
                const bool all = !prm.distribute_to_gs_only_jd;
                pend[c] += dd;
                if (all || type[c - 1]) pend[c - 1] -= 0.25 * dd;
                if (all || type[c + 1]) pend[c + 1] -= 0.25 * dd;
                if (all || type[c - nx]) pend[c - nx] -= 0.25 * dd;
                if (all || type[c + nx]) pend[c + nx] -= 0.25 * dd;
            } else {
                const double pn = std::max(0.0, P[c] + prm.omega_gs * d);
                gs_change_[t] = pn - P[c];
                P[c] = pn;
            }
        }
        // film response of the next line to the Gauss-Seidel changes of this one (local coefficients):
        // keeps the sweep consistent when the elastic coupling across lines is strong (kappa << 1)
        if (prm.update_next_line_film && j + 1 < ny - 1) {
            double* Hn = lv.H.data() + (j + 1) * nx;
            for (int t = 0; t < m; ++t) {
                const double g = gs_change_[t];
                if (g == 0.0) continue;
                const int i = t + 1;
                for (int d = -stencil_radius; d <= stencil_radius; ++d) {
                    const int ii = i + d;
                    if (ii >= 0 && ii < nx) Hn[ii] += lv.k(d, 1) * g;
                }
            }
        }
    }
    // Jacobi part, projection, boundary
    for (int j = 1; j < ny - 1; ++j)
        for (int i = 1; i < nx - 1; ++i) {
            const int c = j * nx + i;
            if (pend[c] != 0.0) P[c] = std::max(0.0, P[c] + pend[c]);
        }
    compute_film(lv);
    compute_coefficients(lv, phys);
    return n_jd;
}

} // namespace ehl
