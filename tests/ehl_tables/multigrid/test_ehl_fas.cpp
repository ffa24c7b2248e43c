// FAS cycle building block (fas_cycle.hpp) and the transient hooks of the discretization.
#include "common/physics/moes.hpp"
#include "ehl_tables/multigrid/fas_cycle.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace ehl;

TEST(EhlFas, SqueezeHookKeepsSteadyStateFixed) {
    // BDF2 squeeze term with a history equal to the steady film: d(rho H)/dT = 0 at the steady state, so a
    // cycle of the transient equations must leave the steady solution (nearly) unchanged.
    SteadyProblem p;
    p.M = 200.0;
    p.L = 10.0;
    p.kappa = 1.0;
    p.grid = 65;
    const SteadySolution s = solve_steady(p);
    ASSERT_TRUE(s.converged) << s.reason;
    const double abar = common::alpha_bar(p.M, p.L, p.kappa);
    const Physics phys = make_physics(
        p.M, p.kappa, common::scale_with_closure(p.viscosity, p.density, abar, p.alpha_ref, p.z, p.p0));
    CycleParams cp;
    cp.coarse_grid = s.coarse_grid;
    FasSolver fs(cp, phys, make_grid(s.domain, p.grid));
    Level& t = fs.top();
    t.P = s.P;
    t.delta = s.delta_inf;
    fs.refresh(t);
    compute_residual(t, phys);
    const double r0 = mean_abs_residual(t);
    EXPECT_LT(r0, p.tol_residual);
    const double dT = 0.05;
    t.squeeze_coef = 1.5 / dT;
    t.squeeze_src = -(2.0 - 0.5) / dT * (t.rho * t.H); // history rho H^(n-1) = rho H^(n-2) = steady
    compute_residual(t, phys);
    EXPECT_NEAR(mean_abs_residual(t), r0, 1e-9);
    for (int c = 0; c < 3; ++c) {
        fs.cycle(fs.ntop());
        fs.delta_update(t);
    }
    compute_residual(t, phys);
    EXPECT_LT(mean_abs_residual(t), 5.0 * p.tol_residual);
    EXPECT_NEAR(t.delta, s.delta_inf, 1e-4);
    EXPECT_LT((t.P - s.P).abs().maxCoeff(), 5e-3);
}

TEST(EhlFas, SqueezeHookChangesTheSolution) {
    // a film that was thicker in the past (squeeze-out): the current pressure must rise (positive squeeze
    // film force), i.e. the hook acts with the right sign
    SteadyProblem p;
    p.M = 200.0;
    p.L = 10.0;
    p.grid = 65;
    const SteadySolution s = solve_steady(p);
    ASSERT_TRUE(s.converged);
    const double abar = common::alpha_bar(p.M, p.L, p.kappa);
    const Physics phys = make_physics(
        p.M, p.kappa, common::scale_with_closure(p.viscosity, p.density, abar, p.alpha_ref, p.z, p.p0));
    CycleParams cp;
    cp.coarse_grid = s.coarse_grid;
    FasSolver fs(cp, phys, make_grid(s.domain, p.grid));
    Level& t = fs.top();
    t.P = s.P;
    t.delta = s.delta_inf; // same approach: the film can only react through the pressure
    fs.refresh(t);
    const double dT = 0.05, dH = 0.005;
    t.squeeze_coef = 1.5 / dT;
    t.squeeze_src = -(2.0 - 0.5) / dT * (t.rho * (t.H + dH));
    for (int c = 0; c < 4; ++c)
        fs.cycle(fs.ntop()); // Delta fixed: no delta_update
    EXPECT_GT(load_integral(t), 1.0 + 1e-3);
}
