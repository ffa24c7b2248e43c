// Steady EHL solver at coarse grids: dry limit, grid convergence, published references,
// status reporting. The 257^2 validation runs are in scripts/ehl_validate.sh.
#include "common/core/error.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/physics/elliptic.hpp"
#include "common/physics/film_formulas.hpp"
#include "common/physics/moes.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <utility>

using namespace ehl;

namespace {
SteadyProblem problem(double M, double L, double kappa, int grid) {
    SteadyProblem p;
    p.M = M;
    p.L = L;
    p.kappa = kappa;
    p.grid = grid;
    return p;
}
SteadyProblem barus(double M, double L, double kappa, int grid) {
    SteadyProblem p = problem(M, L, kappa, grid);
    p.viscosity = common::ViscosityModel::barus;
    p.density = common::DensityModel::incompressible;
    return p;
}
/// The problem solved with its fast Gauss-Seidel start (omega_gs_start) and with relax.omega_gs throughout.
std::pair<SteadySolution, SteadySolution> with_and_without_fast_start(const SteadyProblem& p) {
    SteadyProblem fixed = p;
    fixed.omega_gs_start = 0.0;
    return {solve_steady(p), solve_steady(fixed)};
}
void expect_finite(const SteadySolution& s) {
    EXPECT_TRUE(s.P.allFinite());
    EXPECT_TRUE(s.H.allFinite());
    for (double v : {s.delta_inf, s.hc, s.hmin, s.pmax, s.residual, s.force_error, s.hc_moes, s.hmin_moes})
        EXPECT_TRUE(std::isfinite(v));
}
} // namespace

TEST(EhlSteady, DryLimitIsoviscousHighLoad) {
    // L = 0 and large M: Delta -> 1 and the pressure tends to Hertz (within the discretization error).
    // 1 - Delta is only ~0.013 at M = 500, so the approach is checked against the isoviscous law of eq 6
    // (1 - Delta = p M^q, q(0) = -0.946) and the trend in M, not just against 1.
    auto hertz_dev = [](const SteadySolution& s) {
        double dev = 0.0;
        for (std::size_t j = 0; j < s.Y.size(); ++j)
            for (std::size_t i = 0; i < s.X.size(); ++i) {
                const double r2 = s.X[i] * s.X[i] + s.Y[j] * s.Y[j];
                if (r2 < 0.5) dev = std::max(dev, std::fabs(s.P(j, i) - std::sqrt(1.0 - r2)));
            }
        return dev;
    };
    const auto s = solve_steady(problem(500.0, 0.0, 1.0, 129));
    ASSERT_TRUE(s.converged) << s.reason;
    expect_finite(s);
    EXPECT_GT(s.hmin, 0.0);
    const double dev = hertz_dev(s);
    std::printf("dry limit M = 500, L = 0: Delta %.5f, max |P - P_hertz| (r < 0.71) %.4f\n", s.delta_inf,
                dev);
    EXPECT_LT(dev, 0.02);
    EXPECT_NEAR((3.0 / (2.0 * M_PI)) * s.P.sum() * (s.X[1] - s.X[0]) * (s.Y[1] - s.Y[0]), 1.0, 1e-5);
    const double fit500 = common::delta_inf_fit(500.0, 0.0, 1.0).value;
    EXPECT_NEAR(s.delta_inf, fit500, 0.003); // measured 0.98726 vs 0.98830
    // lighter load: further from Hertz, by the isoviscous power law
    const auto light = solve_steady(problem(100.0, 0.0, 1.0, 129));
    ASSERT_TRUE(light.converged) << light.reason;
    EXPECT_NEAR(light.delta_inf, common::delta_inf_fit(100.0, 0.0, 1.0).value, 0.01); // 0.93978 vs 0.94632
    const double q = std::log((1.0 - s.delta_inf) / (1.0 - light.delta_inf)) / std::log(5.0);
    EXPECT_NEAR(q, -(0.6 + 0.6 / std::sqrt(3.0)), 0.06) << "exponent of 1 - Delta in M"; // measured -0.966
    EXPECT_LT(dev, hertz_dev(light));
}

TEST(EhlSteady, SecondOrderGridConvergence) {
    double d[3], h[3];
    int k = 0;
    for (int n : {65, 129, 257}) {
        const auto s = solve_steady(problem(200.0, 10.0, 1.0, n));
        ASSERT_TRUE(s.converged) << n << ": " << s.reason;
        d[k] = s.delta_inf;
        h[k] = s.hc;
        ++k;
    }
    const double pd = std::log2((d[0] - d[1]) / (d[1] - d[2]));
    const double ph = std::log2((h[0] - h[1]) / (h[1] - h[2]));
    EXPECT_GT(pd, 1.5);
    EXPECT_LT(pd, 2.6);
    EXPECT_GT(ph, 1.5);
    EXPECT_LT(ph, 2.6);
}

TEST(EhlSteady, CentralFilmMatchesNijenbanningBarus) {
    // Barus + incompressible, kappa = 1: Richardson-extrapolated (second order) hc from 65^2 and 129^2
    // within 5 % of the Nijenbanning-Venner-Moes formula.
    const double M = 100.0, L = 10.0;
    const auto a = solve_steady(barus(M, L, 1.0, 65));
    const auto b = solve_steady(barus(M, L, 1.0, 129));
    ASSERT_TRUE(a.converged && b.converged) << a.reason << b.reason;
    const double hc = b.hc_moes + (b.hc_moes - a.hc_moes) / 3.0;
    const double ref = common::nijenbanning_central_film(M, L, 1.0);
    EXPECT_NEAR(hc / ref, 1.0, 0.05) << "hc_moes " << hc << " formula " << ref;
}

// The narrow contact of the kappa = 0.05 fit, whose Delta_inf deviates from eqs 25-26 (docs/validation.md): its central
// film, Barus + incompressible, Richardson-extrapolated from 65^2 and 129^2, within 5 % of the
// Nijenbanning-Venner-Moes formula (measured -3.9 %; 257^2 alone: -4.1 %).
TEST(EhlSteady, CentralFilmMatchesNijenbanningNarrowContact) {
    const double M = 500.0, L = 10.0, kappa = 0.05;
    const auto a = solve_steady(barus(M, L, kappa, 65));
    const auto b = solve_steady(barus(M, L, kappa, 129));
    ASSERT_TRUE(a.converged && b.converged) << a.reason << b.reason;
    const double hc = b.hc_moes + (b.hc_moes - a.hc_moes) / 3.0;
    const double ref = common::nijenbanning_central_film(M, L, common::radii_ratio_from_ellipticity(kappa));
    EXPECT_NEAR(hc / ref, 1.0, 0.05) << "hc_moes " << hc << " formula " << ref;
}

TEST(EhlSteady, DeltaMatchesCorrectedFitCircular) {
    const auto s = solve_steady(problem(200.0, 10.0, 1.0, 129));
    ASSERT_TRUE(s.converged) << s.reason;
    EXPECT_NEAR(s.delta_inf, common::delta_inf_fit(200.0, 10.0, 1.0).value, 0.01);
    EXPECT_NEAR(s.p_h, s.alpha_bar / 2.2e-8, 1e-6 * s.p_h);
    EXPECT_NEAR(s.hc_moes * common::moes_to_hertz_film_factor(200.0, 1.0), s.hc, 1e-12);
}

TEST(EhlSteady, EllipticContactConvergesAndIsSymmetric) {
    const auto s = solve_steady(problem(100.0, 10.0, 0.22, 65));
    ASSERT_TRUE(s.converged) << s.reason;
    expect_finite(s);
    const auto ny = s.P.rows();
    EXPECT_LT((s.P - s.P.colwise().reverse()).abs().maxCoeff(), 1e-3);
    EXPECT_EQ(ny, 65);
    EXPECT_GT(s.hmin, 0.0);
    EXPECT_LT(s.hmin, s.hc);
}

TEST(EhlSteady, InvalidInputIsReportedNotThrown) {
    auto p = problem(200.0, 10.0, 1.5, 65);
    EXPECT_THROW(validate(p), common::Error);
    const auto s = solve_steady(p);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.status, SolveStatus::invalid_input);
    EXPECT_NE(s.reason.find("kappa"), std::string::npos) << s.reason;
    p = problem(200.0, 10.0, 1.0, 100);
    EXPECT_EQ(solve_steady(p).status, SolveStatus::invalid_input);
    EXPECT_EQ(static_cast<int>(SolveStatus::converged), 0);
    EXPECT_EQ(static_cast<int>(SolveStatus::max_cycles), 1);
    EXPECT_EQ(static_cast<int>(SolveStatus::diverged), 2);
    EXPECT_EQ(static_cast<int>(SolveStatus::invalid_input), 3);
}

TEST(EhlSteady, CycleLimitGivesReasonAndFiniteFields) {
    auto p = problem(200.0, 10.0, 1.0, 65);
    p.max_cycles = 1;
    p.tol_residual = 1e-12;
    p.continuation = false;
    const auto s = solve_steady(p);
    EXPECT_FALSE(s.converged);
    EXPECT_EQ(s.status, SolveStatus::max_cycles);
    EXPECT_NE(s.reason.find("residual"), std::string::npos) << s.reason;
    expect_finite(s);
}

TEST(EhlSteady, StartSolutionIsUsed) {
    const auto light = solve_steady(problem(100.0, 10.0, 1.0, 65));
    ASSERT_TRUE(light.converged);
    const auto direct = solve_steady(problem(200.0, 10.0, 1.0, 65));
    const auto cont = solve_steady(problem(200.0, 10.0, 1.0, 65), &light);
    ASSERT_TRUE(direct.converged && cont.converged) << direct.reason << cont.reason;
    EXPECT_NEAR(cont.delta_inf, direct.delta_inf, 1e-4);
    EXPECT_NEAR(cont.hc, direct.hc, 1e-4);
}

TEST(EhlSteady, DomainRuleIsRecordedAndOverridable) {
    const Domain lo = default_domain(20.0, 10.0, 0.22), hi = default_domain(500.0, 10.0, 0.22);
    EXPECT_LT(lo.x_in, hi.x_in); // small M: longer inlet (numerical starvation)
    EXPECT_LE(hi.x_in, -4.5);
    EXPECT_DOUBLE_EQ(default_domain(200.0, 10.0, 1.0).x_in, -4.5); // standard domain at moderate loads
    auto p = problem(200.0, 10.0, 1.0, 33);
    p.max_cycles = 2;
    p.domain = Domain{-5.0, 2.0, 2.5};
    const auto s = solve_steady(p);
    EXPECT_DOUBLE_EQ(s.domain.x_in, -5.0);
    EXPECT_DOUBLE_EQ(s.X.front(), -5.0);
    EXPECT_DOUBLE_EQ(s.X.back(), 2.0);
    EXPECT_DOUBLE_EQ(s.Y.back(), 2.5);
}

// Light loads on narrow contacts (rigid-isoviscous side, Delta << 0): the secant Delta update must not be
// throttled by the dry-contact slope floor (these stagnated before). The film then follows the
// rigid-isoviscous law Hc_moes ~ M^-2 (Nijenbanning's H_RI): from M = 5 to 10 it falls by 4.
TEST(EhlSteady, LightLoadThickFilmConverges) {
    const SteadySolution a = solve_steady(problem(5.0, 0.0, 0.05, 65));
    const SteadySolution b = solve_steady(problem(10.0, 0.0, 0.05, 65));
    const SteadySolution c = solve_steady(problem(10.0, 5.0, 0.075, 65));
    for (const SteadySolution* s : {&a, &b, &c}) {
        EXPECT_EQ(s->status, SolveStatus::converged) << s->reason;
        EXPECT_LT(s->delta_inf, -10.0);
        EXPECT_LT(std::fabs(s->force_error), 1e-5);
        expect_finite(*s);
    }
    EXPECT_NEAR(a.hc_moes / b.hc_moes, 4.0, 0.2);
}

// Barus at large L: a tall, narrow pressure spike (pmax ~ 1.9 at 129^2) on which the default relaxation
// factors oscillate (residual stalls near 1e-2); the heavily damped attempts must reach the tolerances, and
// the film must match Nijenbanning within the 5 % of the validation.
TEST(EhlSteady, SteepBarusSpikeConverges) {
    const double M = 50.0, L = 20.0;
    const SteadySolution s = solve_steady(barus(M, L, 1.0, 129));
    ASSERT_EQ(s.status, SolveStatus::converged) << s.reason;
    std::printf("Barus M = 50, L = 20, 129^2: strategy %d, pmax %.3f, hc_moes %.4f\n", s.strategy, s.pmax,
                s.hc_moes);
    expect_finite(s);
    EXPECT_GT(s.pmax, 1.5);
    EXPECT_LT(s.residual, 5e-5);
    EXPECT_NEAR(s.hc_moes / common::nijenbanning_central_film(M, L, 1.0), 1.0, 0.05);
}

// Strategy 6, continuation from lighter loads (M/2^k, ..., M/2, then M with the strategy-5 cycle), where the
// direct start fails. No coarse case reaches it by itself: in a scan of about 70 cases on 33^2 and 65^2
// (kappa 1, 0.22, 0.1, 0.05; L 0-25; M 60-5e4; Barus at L 15-25; 2026-12-16) every case where strategies
// 1-5 fail is one the grid cannot resolve (negative film), and the continuation then fails as well. So the
// direct start is made to fail with the solver's own settings: the fast cycle on a 5^2 coarsest grid
// (coarse_grid 5, coarse_film_factor 100; the film rule would pick 33^2), which cannot carry the contact, and
// no strategies 2-5 (robust_fallback = false). The continuation's cycle has its coarsest grid
// min(max_coarse_grid, grid) and is not affected.
TEST(EhlSteady, ContinuationFromLighterLoadsWhenTheDirectStartFails) {
    SteadyProblem p = problem(100.0, 10.0, 1.0, 33);
    p.coarse_grid = 5;
    p.coarse_film_factor = 100.0;
    p.coarse_iterations =
        60; // with the default 20 and the fast Gauss-Seidel start the direct start converges
    p.omega_gs_start = 0.0;
    p.robust_fallback = false;
    SteadyProblem direct_only = p;
    direct_only.continuation = false;
    const SteadySolution d = solve_steady(direct_only);
    ASSERT_FALSE(d.converged) << "the settings no longer make the direct start fail";
    EXPECT_EQ(d.strategy, 1);
    const SteadySolution c = solve_steady(p);
    // reference: the same discrete problem solved directly with the default settings (fast V-cycle)
    const SteadySolution r = solve_steady(problem(100.0, 10.0, 1.0, 33));
    std::printf("continuation: strategy %d, %d rungs, %d cycles, Delta %.7f, hc %.6f; direct (default): "
                "strategy %d, Delta %.7f, hc %.6f; |dDelta| %.2e, |dhc| %.2e\n",
                c.strategy, c.continuation_steps, c.cycles, c.delta_inf, c.hc, r.strategy, r.delta_inf, r.hc,
                std::fabs(c.delta_inf - r.delta_inf), std::fabs(c.hc - r.hc));
    ASSERT_TRUE(c.converged) << c.reason;
    ASSERT_TRUE(r.converged) << r.reason;
    EXPECT_EQ(c.strategy, 6);
    EXPECT_EQ(c.continuation_steps, 3); // M = 12.5, 25, 50
    EXPECT_DOUBLE_EQ(c.M, 100.0);
    EXPECT_GT(c.cycles, d.cycles); // the failed direct attempt and every rung are counted
    EXPECT_LT(std::fabs(c.force_error), p.tol_force);
    expect_finite(c);
    // both are converged to |Delta change| < 1e-5 and |load residual| < 1e-5: they agree to a few 1e-5
    EXPECT_NEAR(c.delta_inf, r.delta_inf, 2e-5);
    EXPECT_NEAR(c.hc, r.hc, 2e-5);
}

// The fast attempt starts the finest-grid cycles with Gauss-Seidel factor 1 (omega_gs_start) and falls back
// to relax.omega_gs at the first cycle that reduces the residual by less than omega_switch_ratio. At the
// benchmark case (257^2, M = 200, L = 10, kappa = 1) that takes 7 cycles against 12 with 0.6 throughout; the
// solution is the same to the convergence tolerances.
TEST(EhlSteady, FastGaussSeidelStartCutsCyclesAndKeepsTheSolution) {
    const auto [a, b] = with_and_without_fast_start(problem(200.0, 10.0, 1.0, 257));
    ASSERT_TRUE(a.converged) << a.reason;
    ASSERT_TRUE(b.converged) << b.reason;
    std::printf("257^2: cycles %d (start factor 1) vs %d (0.6 throughout), Delta %.7f vs %.7f\n", a.cycles,
                b.cycles, a.delta_inf, b.delta_inf);
    EXPECT_EQ(a.strategy, 1);
    EXPECT_LE(a.cycles + 3, b.cycles);
    EXPECT_NEAR(a.delta_inf, b.delta_inf, 2e-5);
    EXPECT_NEAR(a.hc, b.hc, 2e-4 * b.hc);
}

// Where a cycle with factor 1 raises the residual (65^2, M = 200, L = 10, kappa = 0.22: the fifth finest-grid
// cycle), that cycle is undone and the attempt goes on with relax.omega_gs: still strategy 1, the same
// solution as with 0.6 throughout.
TEST(EhlSteady, FastGaussSeidelStartUndoesACycleThatRaisesTheResidual) {
    SteadyProblem p = problem(200.0, 10.0, 0.22, 65);
    p.omega_switch_ratio = 1.0; // switch only on a rise (the undo path)
    const auto [a, b] = with_and_without_fast_start(p);
    ASSERT_TRUE(a.converged) << a.reason;
    ASSERT_TRUE(b.converged) << b.reason;
    EXPECT_EQ(a.strategy, 1);
    EXPECT_EQ(a.omega_switch_cycle, -5);
    EXPECT_EQ(b.omega_switch_cycle, 0);
    EXPECT_NEAR(a.delta_inf, b.delta_inf, 2e-5);
    EXPECT_NEAR(a.hc, b.hc, 2e-4 * b.hc);
}
