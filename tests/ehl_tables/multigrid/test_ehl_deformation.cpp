// Deformation integral (eq 3): analytic cell integral, FFT convolution, Hertz limit.
#include "common/physics/elliptic.hpp"
#include "ehl_tables/multigrid/deformation.hpp"
#include "ehl_tables/multigrid/grid.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace ehl;

namespace {

/// Integral of 1/r over [0, a] x [0, b] by 1-D composite Simpson in polar angle (r_max(theta) is the
/// radial integral of (1/r) r dr): independent of the closed form.
double polar_corner_integral(double a, double b) {
    const double t0 = std::atan2(b, a);
    auto simpson = [](auto f, double lo, double hi, int n) {
        const double h = (hi - lo) / n;
        double s = f(lo) + f(hi);
        for (int k = 1; k < n; ++k)
            s += (k % 2 ? 4.0 : 2.0) * f(lo + k * h);
        return s * h / 3.0;
    };
    return simpson([&](double t) { return a / std::cos(t); }, 0.0, t0, 2000) +
           simpson([&](double t) { return b / std::sin(t); }, t0, 0.5 * std::numbers::pi, 2000);
}

/// Tensor Gauss-Legendre (order 8 per panel, panels x panels) of the kernel over a rectangle that does
/// not contain the singularity.
double gauss_rectangle(double kappa, double x1, double x2, double y1, double y2, int panels) {
    static const double xg[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                 -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                 0.7966664774136267,  0.9602898564975363};
    static const double wg[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                 0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                 0.2223810344533745, 0.1012285362903763};
    double s = 0.0;
    const double hx = (x2 - x1) / panels, hy = (y2 - y1) / panels;
    for (int px = 0; px < panels; ++px)
        for (int py = 0; py < panels; ++py)
            for (int a = 0; a < 8; ++a)
                for (int b = 0; b < 8; ++b) {
                    const double x = x1 + (px + 0.5 + 0.5 * xg[a]) * hx;
                    const double y = y1 + (py + 0.5 + 0.5 * xg[b]) * hy;
                    s += wg[a] * wg[b] * 0.25 * hx * hy / std::sqrt(kappa * kappa * x * x + y * y);
                }
    return s;
}

} // namespace

TEST(EhlDeformation, SquareSelfCellClosedForm) {
    // int over [-s, s]^2 of 1/r = 8 s ln(1 + sqrt 2)
    for (double s : {0.01, 0.3, 2.0})
        EXPECT_NEAR(kernel_rectangle_integral(1.0, -s, s, -s, s), 8.0 * s * std::log(1.0 + std::sqrt(2.0)),
                    1e-13 * s);
}

TEST(EhlDeformation, SingularCellMatchesPolarQuadrature) {
    // a cell containing the singularity, kappa < 1: split into four corner rectangles (u = kappa x)
    const double kappa = 0.2, x1 = -0.3, x2 = 0.5, y1 = -0.2, y2 = 0.7;
    double ref = 0.0;
    for (double xa : {-x1, x2})
        for (double yb : {-y1, y2})
            ref += polar_corner_integral(kappa * xa, yb) / kappa;
    EXPECT_NEAR(kernel_rectangle_integral(kappa, x1, x2, y1, y2), ref, 1e-9 * ref);
}

TEST(EhlDeformation, OffCellMatchesGaussQuadrature) {
    for (double kappa : {1.0, 0.22, 0.05}) {
        const double v = kernel_rectangle_integral(kappa, 0.4, 0.65, -0.3, 0.1);
        const double ref = gauss_rectangle(kappa, 0.4, 0.65, -0.3, 0.1, 64);
        EXPECT_NEAR(v, ref, 1e-10 * ref) << "kappa " << kappa;
        // far cell, 500 cells away (the largest offsets on a 257^2 grid): cancellation stays small
        const double vf = kernel_rectangle_integral(kappa, 10.0, 10.02, 5.0, 5.02);
        const double rf = gauss_rectangle(kappa, 10.0, 10.02, 5.0, 5.02, 1);
        EXPECT_NEAR(vf, rf, 1e-9 * rf) << "kappa " << kappa;
    }
}

TEST(EhlDeformation, CoefficientsAreEvenAndScaled) {
    const Grid g = make_grid(Domain{-2.0, 1.5, 1.7}, 9);
    const double kappa = 0.3;
    Deformation d(g, kappa);
    const double scale = 1.0 / (std::numbers::pi * common::elliptic_ke(kappa).K);
    EXPECT_DOUBLE_EQ(d.coefficient(2, 1), d.coefficient(-2, 1));
    EXPECT_DOUBLE_EQ(d.coefficient(2, 1), d.coefficient(2, -1));
    EXPECT_NEAR(d.coefficient(0, 0),
                scale * kernel_rectangle_integral(kappa, -0.5 * g.hx, 0.5 * g.hx, -0.5 * g.hy, 0.5 * g.hy),
                1e-15);
}

TEST(EhlDeformation, FftMatchesDirectSummation) {
    for (double kappa : {1.0, 0.1}) {
        const Grid g = make_grid(Domain{-3.0, 1.5, 2.0}, 17);
        Deformation d(g, kappa);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(0.0, 1.0);
        Field P = Field::Zero(g.ny, g.nx);
        for (int j = 1; j < g.ny - 1; ++j)
            for (int i = 1; i < g.nx - 1; ++i)
                P(j, i) = u(rng);
        Field a(g.ny, g.nx), b(g.ny, g.nx);
        d.apply(P.data(), a.data());
        d.apply_direct(P.data(), b.data());
        EXPECT_LT((a - b).abs().maxCoeff(), 1e-12 * b.abs().maxCoeff()) << "kappa " << kappa;
        // boundary values of P are ignored (Dirichlet P = 0)
        P(0, 3) = 5.0;
        P(g.ny - 1, g.nx - 1) = 2.0;
        d.apply(P.data(), a.data());
        EXPECT_LT((a - b).abs().maxCoeff(), 1e-12 * b.abs().maxCoeff());
        // repeated calls reuse the padded buffers: a new pressure gives its own deformation
        for (int j = 1; j < g.ny - 1; ++j)
            for (int i = 1; i < g.nx - 1; ++i)
                P(j, i) = u(rng) * (i % 3);
        d.apply(P.data(), a.data());
        d.apply_direct(P.data(), b.data());
        EXPECT_LT((a - b).abs().maxCoeff(), 1e-12 * b.abs().maxCoeff()) << "second call, kappa " << kappa;
    }
}

TEST(EhlDeformation, HertzPressureGivesFlatFilmSecondOrder) {
    // Dry Hertz: P = sqrt(1 - X^2 - Y^2), Delta = 1 gives H = 0 in the contact (eq 3). Error O(h^2).
    for (double kappa : {1.0, 0.22}) {
        const auto [K, E] = common::elliptic_ke(kappa);
        const double D = common::radii_ratio_from_ellipticity(kappa);
        const double cx = E / ((1 + D) * K), cy = D * E / ((1 + D) * kappa * kappa * K);
        double err[3];
        int k = 0;
        for (int n : {65, 129, 257}) {
            const Grid g = make_grid(Domain{-1.5, 1.5, 1.5}, n);
            Deformation d(g, kappa);
            Field P = Field::Zero(n, n), Dm(n, n);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double r2 = g.x(i) * g.x(i) + g.y(j) * g.y(j);
                    P(j, i) = r2 < 1 ? std::sqrt(1 - r2) : 0.0;
                }
            d.apply(P.data(), Dm.data());
            double e = 0.0;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    const double x = g.x(i), y = g.y(j);
                    if (x * x + y * y < 0.25)
                        e = std::max(e, std::fabs(-1.0 + cx * x * x + cy * y * y + Dm(j, i)));
                }
            err[k++] = e;
        }
        EXPECT_LT(err[1], 2e-4) << "kappa " << kappa;
        std::printf("kappa %g: max |H| (65) %.3e (129) %.3e (257) %.3e\n", kappa, err[0], err[1], err[2]);
        EXPECT_GT(err[1] / err[2], 2.8) << "kappa " << kappa << " (second order expected)";
    }
}
