// The linearised EHL problem in the frequency domain (33^2 grids): the kernel against finite differences
// of the discrete steady operator, the squeeze part against its closed form, the w = 0 limit against held
// steady films, k(w), C(w) against the time-domain forced oscillation, and GMRES against the dense LU.
#include "common/core/error.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/impedance/linear_impedance.hpp"

#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <string>

using namespace ehl;

namespace {

/// M, L = 10, kappa = 1 (Figure 7's contact at M = 200) on a coarse grid.
SteadyProblem circular_contact(int grid, double M) {
    SteadyProblem p;
    p.M = M;
    p.L = 10.0;
    p.kappa = 1.0;
    p.grid = grid;
    return p;
}

/// A converged base state on 33^2 (M = 50: 33^2 does not resolve M = 200) and its linearisation.
struct Base {
    SteadyProblem problem = circular_contact(33, 50.0);
    SteadySolution s;
    Grid g;
    Physics phys;
    Base() {
        s = solve_steady_tight(problem, 5e-5, 1e-5, 1e-7);
        g = make_grid(s.domain, s.grid);
        phys = physics_at(problem, problem.M);
    }
};

/// The discrete Reynolds operator L (no squeeze, no f) of the nonlinear problem at (P, Delta), on the
/// interior nodes.
Field steady_operator(const Base& b, const Field& P, double delta) {
    Level lv(b.g, b.phys);
    lv.P = P;
    lv.delta = delta;
    compute_film(lv);
    compute_coefficients(lv, b.phys);
    Field L = Field::Zero(b.g.ny, b.g.nx);
    for (int j = 1; j < b.g.ny - 1; ++j)
        for (int i = 1; i < b.g.nx - 1; ++i)
            L(j, i) = reynolds_operator(lv, b.phys, i, j);
    return L;
}

/// max |a - b| over the unknowns of lb, relative to max |b| there.
double relative_difference(const LinearBase& lb, const Field& a, const Field& b) {
    double d = 0.0, m = 0.0;
    for (int c : lb.nodes) {
        d = std::max(d, std::fabs(a.data()[c] - b.data()[c]));
        m = std::max(m, std::fabs(b.data()[c]));
    }
    return d / m;
}

/// A random direction at the unknowns, scaled by P0 (so that P0 +- t v stays positive), zero elsewhere.
Field random_direction(const LinearBase& lb, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Field v = Field::Zero(lb.lv.g.ny, lb.lv.g.nx);
    for (int c : lb.nodes)
        v.data()[c] = u(gen) * lb.lv.P.data()[c];
    return v;
}

} // namespace

TEST(LinearImpedance, KernelMatchesFiniteDifferencesOfTheSteadyOperator) {
    const Base b;
    ASSERT_TRUE(b.s.converged) << b.s.reason;
    LinearBase lb(b.g, b.phys, b.s.P, b.s.delta_inf);
    ASSERT_GT(lb.nodes.size(), 100u);
    Field l1(b.g.ny, b.g.nx), q1(b.g.ny, b.g.nx);
    const double t = 1e-5;
    for (unsigned seed : {1u, 2u, 3u})
        for (double A : {0.0, 0.7}) {
            const Field v = random_direction(lb, seed);
            const Field fd = (steady_operator(b, b.s.P + t * v, b.s.delta_inf + t * A) -
                              steady_operator(b, b.s.P - t * v, b.s.delta_inf - t * A)) /
                             (2.0 * t);
            linear_reynolds(lb, v, A, l1, q1);
            const double rel = relative_difference(lb, fd, l1);
            std::printf("seed %u, A = %g: max |FD - linear| / max |linear| = %.3e\n", seed, A, rel);
            EXPECT_LT(rel, 1e-6) << "seed " << seed << ", A = " << A;
        }
    // the approach alone (p1 = 0): h1 = -A everywhere
    const Field zero = Field::Zero(b.g.ny, b.g.nx);
    const Field fd =
        (steady_operator(b, b.s.P, b.s.delta_inf + t) - steady_operator(b, b.s.P, b.s.delta_inf - t)) /
        (2.0 * t);
    linear_reynolds(lb, zero, 1.0, l1, q1);
    EXPECT_LT(relative_difference(lb, fd, l1), 1e-6);
}

TEST(LinearImpedance, SqueezePartIsItsClosedForm) {
    const Base b;
    ASSERT_TRUE(b.s.converged) << b.s.reason;
    LinearBase lb(b.g, b.phys, b.s.P, b.s.delta_inf);
    const Field pr = random_direction(lb, 7), pi = random_direction(lb, 8);
    const double A = 0.3, w = 2.5;
    // q1 = drho/dP p1 H0 + rho0 (-A + D[p1]) from the lubricant laws and the direct deformation sum
    Deformation def(b.g, b.phys.kappa);
    auto closed_q = [&](const Field& p, double a) {
        Field d(b.g.ny, b.g.nx);
        def.apply_direct(p.data(), d.data());
        Field q(b.g.ny, b.g.nx);
        for (int c = 0; c < b.g.size(); ++c) {
            const double P0 = b.s.P.data()[c];
            q.data()[c] = b.phys.lub.drho_dP(P0) * p.data()[c] * b.s.H.data()[c] +
                          b.phys.lub.rho(P0) * (d.data()[c] - a);
        }
        return q;
    };
    const Field qr = closed_q(pr, A), qi = closed_q(pi, 0.0);
    Field lr(b.g.ny, b.g.nx), li(b.g.ny, b.g.nx), q(b.g.ny, b.g.nx), rr(b.g.ny, b.g.nx), ri(b.g.ny, b.g.nx);
    linear_reynolds(lb, pr, A, lr, q);
    EXPECT_LT(relative_difference(lb, q, qr), 1e-10);
    linear_reynolds(lb, pi, 0.0, li, q);
    EXPECT_LT(relative_difference(lb, q, qi), 1e-10);
    // (l1 - i w q1)(pr + i pi): real part lr + w qi, imaginary part li - w qr
    linear_residual(lb, pr, pi, A, {0.0, w}, rr, ri);
    EXPECT_LT(relative_difference(lb, rr, Field(lr + w * qi)), 1e-10);
    EXPECT_LT(relative_difference(lb, ri, Field(li - w * qr)), 1e-10);
}

TEST(LinearImpedance, InvalidInputIsAnErrorNamingTheField) {
    LinearImpedanceProblem p;
    p.steady = circular_contact(129, 200.0);
    try {
        solve_linear_impedance(p);
        FAIL() << "expected an error";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("grid <= 65"), std::string::npos) << e.what();
    }
    p.steady.grid = 33;
    p.w = {1.0, -2.0};
    EXPECT_THROW(solve_linear_impedance(p), common::Error);
    p.w = {};
    EXPECT_THROW(solve_linear_impedance(p), common::Error);
}

namespace {

/// The linear problem of the circular contact at the frequencies w.
LinearImpedanceProblem linear_problem(std::vector<double> w, int grid = 33, double M = 50.0) {
    LinearImpedanceProblem p;
    p.steady = circular_contact(grid, M);
    p.w = std::move(w);
    return p;
}

} // namespace

TEST(LinearImpedance, ZeroFrequencyIsTheHeldFilmLimit) {
    // k(0) = dI/dDelta at fixed Delta and C(0) = dI/dV of the quasi-static squeeze source, both from
    // nonlinear steady solves of held films at Delta_inf +- 2e-3 (low_frequency_response)
    const LinearImpedanceResult r = solve_linear_impedance(linear_problem({0.0, 1e-3}));
    ASSERT_TRUE(r.converged) << r.reason;
    TransientProblem tp;
    tp.steady = circular_contact(33, 50.0);
    const LowFrequencyResponse lf = low_frequency_response(tp);
    ASSERT_TRUE(lf.converged) << lf.reason;
    std::printf(
        "k(0) = %.6f (held films %.6f), C(0) = %.6f (held films %.6f); k(1e-3) = %.6f, C(1e-3) = %.6f; "
        "%d unknowns\n",
        r.points[0].k, lf.k0, r.points[0].C, lf.C0, r.points[1].k, r.points[1].C, r.unknowns);
    EXPECT_NEAR(r.points[0].k / lf.k0, 1.0, 5e-3); // measured 8e-5
    // measured -0.58 %: the held films move the free boundary, the linear problem freezes it
    EXPECT_NEAR(r.points[0].C / lf.C0, 1.0, 1e-2);
    // the w = 0 expansion is the limit of the complex solve
    EXPECT_NEAR(r.points[1].k / r.points[0].k, 1.0, 1e-5);
    EXPECT_NEAR(r.points[1].C / r.points[0].C, 1.0, 1e-4);
}

TEST(LinearImpedance, QuasiStaticSwitchGivesNoDampingAndTheStaticStiffness) {
    LinearImpedanceProblem p = linear_problem({0.0, 1.0, 3.0});
    p.squeeze = false;
    const LinearImpedanceResult r = solve_linear_impedance(p);
    ASSERT_TRUE(r.converged) << r.reason;
    for (const LinearImpedancePoint& pt : r.points) {
        EXPECT_EQ(pt.C, 0.0) << "w = " << pt.w;
        EXPECT_NEAR(pt.k, r.points[0].k, 1e-12 * r.points[0].k) << "w = " << pt.w;
    }
    const LinearImpedanceResult with = solve_linear_impedance(linear_problem({0.0}));
    EXPECT_NEAR(with.points[0].k, r.points[0].k, 1e-12 * r.points[0].k); // squeeze term O(w)
}

TEST(LinearImpedance, AgreesWithTheForcedOscillation) {
    // the time-domain forced oscillation at small amplitude and dT = dX/4 on the same grid; the linear
    // problem with the exact symbol i w and with the BDF2 symbol of that step
    const double amplitude = 0.005;
    const int grid = 33;
    const double M = 50.0;
    for (double w : {1.0, 3.0}) {
        ImpedanceSettings st;
        st.run.steady = circular_contact(grid, M);
        st.run.tol_force = impedance_tol_force;
        st.run.tol_residual = impedance_tol_residual;
        const Domain dom = default_domain(M, 10.0, 1.0);
        st.run.dt = 0.25 * make_grid(dom, grid).hx;
        st.w = w;
        st.amplitude = amplitude;
        const ImpedancePoint t = measure_impedance(st);
        ASSERT_TRUE(t.converged) << t.reason;
        LinearImpedanceProblem p = linear_problem({w}, grid, M);
        const LinearImpedanceResult exact = solve_linear_impedance(p);
        p.bdf2_dt = st.run.dt;
        const LinearImpedanceResult bdf2 = solve_linear_impedance(p);
        ASSERT_TRUE(exact.converged && bdf2.converged);
        const LinearImpedancePoint &e = exact.points[0], &b = bdf2.points[0];
        std::printf(
            "w = %g: time domain k = %.6f C = %.6f (%.1f s); linear k = %.6f (%+.3f %%) C = %.6f (%+.3f %%); "
            "linear with the BDF2 symbol k = %.6f (%+.3f %%) C = %.6f (%+.3f %%) (%.2f s)\n",
            w, t.k, t.C, t.wall_s, e.k, 100 * (e.k / t.k - 1), e.C, 100 * (e.C / t.C - 1), b.k,
            100 * (b.k / t.k - 1), b.C, 100 * (b.C / t.C - 1), exact.wall_s);
        // measured (33^2): k -0.06 % at w = 1 and 3; C -0.4 % at w = 1, -2.2 % at w = 3 (i w) and -0.4 %,
        // -0.7 % with the BDF2 symbol: the rest of the difference at w = 3 is the time step
        EXPECT_NEAR(e.k / t.k, 1.0, 2e-3) << "w = " << w;
        EXPECT_NEAR(b.k / t.k, 1.0, 2e-3) << "w = " << w;
        EXPECT_NEAR(e.C / t.C, 1.0, w < 2.0 ? 1e-2 : 3e-2) << "w = " << w;
        EXPECT_NEAR(b.C / t.C, 1.0, 1e-2) << "w = " << w;
    }
}

TEST(LinearImpedance, GmresAgreesWithTheDenseLu) {
    // GMRES preconditioned by the LU of K0 against the dense complex LU, both on the same base state
    LinearImpedanceProblem p = linear_problem({0.25, 1.0, 3.0, 10.0, 30.0});
    const LinearImpedanceResult it = solve_linear_impedance(p);
    p.gmres = false;
    const LinearImpedanceResult lu = solve_linear_impedance(p);
    ASSERT_TRUE(it.converged) << it.reason;
    ASSERT_TRUE(lu.converged) << lu.reason;
    ASSERT_EQ(it.points.size(), lu.points.size());
    for (std::size_t n = 0; n < it.points.size(); ++n) {
        const LinearImpedancePoint &a = it.points[n], &b = lu.points[n];
        std::printf("w = %g: GMRES k = %.12g, C = %.12g (%d iterations); LU k = %.12g, C = %.12g\n", a.w, a.k,
                    a.C, a.iterations, b.k, b.C);
        EXPECT_FALSE(a.dense_fallback) << a.reason;
        EXPECT_GT(a.iterations, 0);
        EXPECT_EQ(b.iterations, 0);
        EXPECT_NEAR(a.k, b.k, 1e-8 * std::fabs(b.k)) << "w = " << a.w;
        EXPECT_NEAR(a.C, b.C, 1e-8 * std::fabs(b.C)) << "w = " << a.w;
    }
}

TEST(LinearImpedance, UnconvergedGmresFallsBackToTheDenseLu) {
    LinearImpedanceProblem p = linear_problem({3.0});
    p.gmres_max_iterations = 1;
    const LinearImpedanceResult it = solve_linear_impedance(p);
    p.gmres = false;
    const LinearImpedanceResult lu = solve_linear_impedance(p);
    ASSERT_TRUE(it.converged) << it.reason;
    ASSERT_EQ(it.points.size(), 1u);
    const LinearImpedancePoint& a = it.points[0];
    EXPECT_TRUE(a.dense_fallback);
    EXPECT_EQ(a.iterations, 1);
    EXPECT_NE(a.reason.find("GMRES not converged"), std::string::npos) << a.reason;
    EXPECT_EQ(a.k, lu.points[0].k);
    EXPECT_EQ(a.C, lu.points[0].C);
    p.gmres_max_iterations = 0;
    EXPECT_THROW(solve_linear_impedance(p), common::Error);
}
