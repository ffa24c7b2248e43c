#include "ehl_tables/steady/discretization.hpp"

#include "common/physics/elliptic.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/steady/coefficient_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ehl {

Physics make_physics(double M, double kappa, const common::ScaledLubricant& lub) {
    Physics p;
    p.kappa = kappa;
    p.kappa2 = kappa * kappa;
    p.lambda = common::lambda_parameter(M, kappa);
    const auto [K, E] = common::elliptic_ke(kappa);
    const double D = common::radii_ratio_from_ellipticity(kappa);
    p.cx = E / ((1.0 + D) * K);
    p.cy = D * E / ((1.0 + D) * kappa * kappa * K);
    p.lub = lub;
    return p;
}

Level::Level(const Grid& grid, const Physics& phys) : g(grid), def(grid, phys.kappa) {
    const int ny = g.ny, nx = g.nx;
    for (Field* a : {&P, &H, &D, &hgeo, &rho, &drho, &eps, &mob, &f, &res, &phat, &pend, &psave})
        a->setZero(ny, nx);
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const double x = g.x(i), y = g.y(j);
            hgeo(j, i) = phys.cx * x * x + phys.cy * y * y;
        }
    for (int dj = 0; dj < 2; ++dj)
        for (int di = -stencil_radius; di <= stencil_radius; ++di)
            kloc[dj][di + stencil_radius] = def.coefficient(di, dj);
}

void compute_film(Level& lv) {
    lv.def.apply(lv.P.data(), lv.D.data());
    update_film(lv);
}

void update_film(Level& lv) {
    const int n = lv.g.size();
    const double* hg = lv.hgeo.data();
    const double* d = lv.D.data();
    double* h = lv.H.data();
    const double delta = lv.delta;
    if (lv.htau.size() == n) {
        const double* tau = lv.htau.data();
        for (int k = 0; k < n; ++k)
            h[k] = hg[k] + d[k] - delta + tau[k];
    } else {
        for (int k = 0; k < n; ++k)
            h[k] = hg[k] + d[k] - delta;
    }
}

void compute_coefficients(Level& lv, const Physics& phys) {
    lubricant_coefficients(phys.lub, 1.0 / phys.lambda, lv.P.data(), lv.rho.data(), lv.drho.data(),
                           lv.mob.data(), lv.g.size());
    update_eps(lv);
}

void update_eps(Level& lv) {
    const int n = lv.g.size();
    const double* mob = lv.mob.data();
    const double* H = lv.H.data();
    double* eps = lv.eps.data();
    for (int k = 0; k < n; ++k) {
        const double h = H[k] > 0.0 ? H[k] : 0.0;
        eps[k] = mob[k] * (h * h * h);
    }
}

void compute_residual(Level& lv, const Physics& phys, bool complementarity) {
    const int nx = lv.g.nx, ny = lv.g.ny;
    double* res = lv.res.data();
    const double* f = lv.f.data();
    const double* P = lv.P.data();
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int c = j * nx + i;
            if (i == 0 || j == 0 || i == nx - 1 || j == ny - 1) {
                res[c] = 0.0;
                continue;
            }
            double r = f[c] - reynolds_operator(lv, phys, i, j);
            // dL/dP < 0, so a Newton change r/(dL/dP) is negative when r > 0: a cavitated node with
            // r > 0 satisfies the complementarity condition.
            if (complementarity && r > 0.0) {
                if (P[c] <= 0.0) {
                    r = 0.0;
                } else {
                    // a node can lower its pressure only down to 0: the complementarity residual is
                    // min(r, P |dL/dP|) (keeps nodes at the free boundary from dominating the norm)
                    const double* eps = lv.eps.data();
                    const double ex = 0.5 * (2.0 * eps[c] + eps[c - 1] + eps[c + 1]) / (lv.g.hx * lv.g.hx);
                    const double ey =
                        0.5 * (2.0 * eps[c] + eps[c - nx] + eps[c + nx]) * phys.kappa2 / (lv.g.hy * lv.g.hy);
                    const double diag = ex + ey + 1.5 * lv.rho.data()[c] * lv.k(0, 0) / lv.g.hx;
                    r = std::min(r, P[c] * diag);
                }
            }
            res[c] = r;
        }
}

double load_integral(const Level& lv) {
    const int nx = lv.g.nx, ny = lv.g.ny;
    double s = 0.0;
    for (int j = 1; j < ny - 1; ++j) {
        const double* row = lv.P.data() + j * nx;
        for (int i = 1; i < nx - 1; ++i)
            s += row[i];
    }
    return 1.5 / std::numbers::pi * lv.g.hx * lv.g.hy * s;
}

double load_residual(const Level& lv) {
    return lv.force_rhs - lv.delta_coef * lv.delta - load_integral(lv);
}

double mean_abs_residual(const Level& lv) {
    const int nx = lv.g.nx, ny = lv.g.ny;
    double s = 0.0;
    for (int j = 1; j < ny - 1; ++j) {
        const double* row = lv.res.data() + j * nx;
        for (int i = 1; i < nx - 1; ++i)
            s += std::fabs(row[i]);
    }
    return s / ((nx - 2.0) * (ny - 2.0));
}

} // namespace ehl
