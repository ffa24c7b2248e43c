// Discretization (eqs 1, 3, 4) on tiny grids: hand-checkable operator values, load integral, band solver.
#include "common/physics/elliptic.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/multigrid/grid_transfer.hpp"
#include "ehl_tables/multigrid/relaxation.hpp"
#include "ehl_tables/steady/discretization.hpp"

#include <Eigen/LU>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace ehl;

namespace {
Physics test_physics(double kappa) {
    common::ScaledLubricant lub;
    lub.viscosity = common::ViscosityModel::barus;
    lub.density = common::DensityModel::incompressible;
    lub.alpha_bar = 0.0;
    return make_physics(100.0, kappa, lub);
}
} // namespace

TEST(EhlDiscretization, GeometryCoefficientsRegularAtKappaOne) {
    const Physics p = test_physics(1.0);
    EXPECT_NEAR(p.cx, 0.5, 1e-15);
    EXPECT_NEAR(p.cy, 0.5, 1e-15);
    EXPECT_NEAR(p.lambda, common::lambda_parameter(100.0, 1.0), 1e-15);
    // printed form (E - k^2 K)/(K - k^2 K) agrees away from kappa = 1
    const Physics q = test_physics(0.22);
    const auto [K, E] = common::elliptic_ke(0.22);
    EXPECT_NEAR(q.cx, (E - 0.22 * 0.22 * K) / (K - 0.22 * 0.22 * K), 1e-13);
    EXPECT_NEAR(q.cy, (K - E) / (K - 0.22 * 0.22 * K), 1e-13);
}

TEST(EhlDiscretization, OperatorExactForQuadratics) {
    // eps = const, P = X^2 + 3 Y^2, rho H = a X^2 + b X: central Poiseuille and second-order upwind wedge
    // are exact: L = eps (2 + 6 kappa^2) - (2 a X + b).
    const double kappa = 0.5;
    const Physics phys = test_physics(kappa);
    const Grid g = make_grid(Domain{-2.0, 1.5, 1.5}, 9);
    Level lv(g, phys);
    const double eps0 = 0.7, a = 0.3, b = -0.2;
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
            const double x = g.x(i), y = g.y(j);
            lv.P(j, i) = x * x + 3 * y * y;
            lv.eps(j, i) = eps0;
            lv.rho(j, i) = 1.0;
            lv.H(j, i) = a * x * x + b * x;
        }
    for (int j = 1; j < g.ny - 1; ++j)
        for (int i = 2; i < g.nx - 1; ++i) {
            const double x = g.x(i);
            EXPECT_NEAR(reynolds_operator(lv, phys, i, j), eps0 * (2 + 6 * kappa * kappa) - (2 * a * x + b),
                        1e-12);
        }
    // i = 1: first-order upwind, exact for linear q
    for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i)
            lv.H(j, i) = b * g.x(i);
    EXPECT_NEAR(reynolds_operator(lv, phys, 1, 4), eps0 * (2 + 6 * kappa * kappa) - b, 1e-12);
    // squeeze hook: subtracts squeeze_coef rho H + squeeze_src
    lv.squeeze_coef = 2.0;
    lv.squeeze_src = Field::Constant(g.ny, g.nx, 0.25);
    EXPECT_NEAR(reynolds_operator(lv, phys, 1, 4),
                eps0 * (2 + 6 * kappa * kappa) - b - 2.0 * b * g.x(1) - 0.25, 1e-12);
}

TEST(EhlDiscretization, LoadIntegralOfHertzIsOne) {
    const Physics phys = test_physics(1.0);
    double e[2];
    int k = 0;
    for (int n : {65, 129}) {
        Level lv(make_grid(Domain{-1.5, 1.5, 1.5}, n), phys);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double r2 = lv.g.x(i) * lv.g.x(i) + lv.g.y(j) * lv.g.y(j);
                lv.P(j, i) = r2 < 1 ? std::sqrt(1 - r2) : 0.0;
            }
        e[k++] = std::fabs(load_integral(lv) - 1.0);
        EXPECT_NEAR(load_residual(lv), 1.0 - load_integral(lv), 1e-15);
    }
    EXPECT_LT(e[1], 3e-3);
    EXPECT_LT(e[1], e[0]);
}

TEST(EhlDiscretization, FilmUsesDeltaGeometryAndDeformation) {
    const Physics phys = test_physics(0.3);
    Level lv(make_grid(Domain{-2.0, 1.5, 2.0}, 9), phys);
    lv.P(4, 4) = 1.0;
    lv.delta = 0.25;
    compute_film(lv);
    const int i = 6, j = 3;
    const double x = lv.g.x(i), y = lv.g.y(j);
    EXPECT_NEAR(lv.H(j, i), -0.25 + phys.cx * x * x + phys.cy * y * y + lv.def.coefficient(i - 4, j - 4),
                1e-14);
}

TEST(EhlDiscretization, BandSolverMatchesDenseWithPivoting) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int m = 12;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m, m);
    std::vector<double> band(static_cast<std::size_t>(m) * 7, 0.0), rhs(m);
    Eigen::VectorXd b(m);
    for (int r = 0; r < m; ++r) {
        for (int c = std::max(0, r - 2); c <= std::min(m - 1, r + 2); ++c) {
            double v = u(rng);
            if (c == r) v *= 0.01; // small diagonal: pivoting needed
            A(r, c) = v;
            band[r * 7 + (c - r + 2)] = v;
        }
        b(r) = rhs[r] = u(rng);
    }
    ASSERT_TRUE(solve_band(band.data(), rhs.data(), m));
    const Eigen::VectorXd x = A.fullPivLu().solve(b);
    for (int r = 0; r < m; ++r)
        EXPECT_NEAR(rhs[r], x(r), 1e-10 * (1 + std::fabs(x(r))));
}

TEST(EhlDiscretization, TransfersPreserveSmoothFields) {
    const Grid f = make_grid(Domain{-2.0, 2.0, 2.0}, 17), c = coarsen(f);
    Field cf(c.ny, c.nx), ff(f.ny, f.nx), back(c.ny, c.nx);
    for (int j = 0; j < c.ny; ++j)
        for (int i = 0; i < c.nx; ++i)
            cf(j, i) = std::pow(c.x(i), 3) - c.x(i) * c.y(j) * c.y(j);
    interpolate_cubic(cf, ff);
    for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < f.nx; ++i)
            if (i > 2 && i < f.nx - 3 && j > 2 && j < f.ny - 3) {
                EXPECT_NEAR(ff(j, i), std::pow(f.x(i), 3) - f.x(i) * f.y(j) * f.y(j), 1e-12);
            }
    inject(ff, back);
    EXPECT_LT((back - cf).abs().maxCoeff(), 1e-14);
    Field lin(f.ny, f.nx);
    for (int j = 0; j < f.ny; ++j)
        for (int i = 0; i < f.nx; ++i)
            lin(j, i) = 2 * f.x(i) - f.y(j);
    restrict_full_weighting(lin, back);
    EXPECT_NEAR(back(3, 5), 2 * c.x(5) - c.y(3), 1e-14);
}
