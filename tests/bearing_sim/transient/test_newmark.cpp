// Newmark average acceleration with modified Newton-Raphson: energy conservation, accuracy order,
// period error against theory, the modified Newton-Raphson on a nonlinear system, clear failures.
#include "bearing_sim/transient/newmark.hpp"
#include "common/core/error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace bearing;

namespace {

constexpr double pi = std::numbers::pi;

/// A 4-DOF spring-mass chain fixed at one end (distinct masses and springs).
LinearDynamicSystem chain(double damping = 0.0) {
    const int n = 4;
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
    const double m[] = {1.0, 0.5, 2.0, 0.8}, k[] = {4e4, 2e4, 6e4, 1e4};
    for (int i = 0; i < n; ++i) {
        M(i, i) = m[i];
        K(i, i) += k[i];
        if (i + 1 < n) {
            K(i, i) += k[i + 1];
            K(i, i + 1) -= k[i + 1];
            K(i + 1, i) -= k[i + 1];
        }
    }
    return LinearDynamicSystem(M, damping * K, K);
}

/// m x'' + k x + k3 x^3 = 0 (Duffing), with a tangent that can be made stale or wrong.
class Duffing final : public DynamicSystem {
public:
    Duffing(double m, double k, double k3) : M_(Eigen::MatrixXd::Constant(1, 1, m)), k_(k), k3_(k3) {}
    int size() const override { return 1; }
    const Eigen::MatrixXd& mass() const override { return M_; }
    void set_time(double) override {}
    void internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::VectorXd& f) override {
        f.resize(1);
        f(0) = k_ * x(0) + k3_ * x(0) * x(0) * x(0);
        if (nan_beyond_ > 0 && std::fabs(x(0)) > nan_beyond_) f(0) = std::nan("");
    }
    void external_force(double, Eigen::VectorXd& f) override { f.setZero(1); }
    void tangent(const Eigen::VectorXd& x, const Eigen::VectorXd&, Eigen::MatrixXd& K,
                 Eigen::MatrixXd& C) override {
        K.resize(1, 1);
        K(0, 0) = wrong_tangent_ ? wrong_k_ : k_ + 3 * k3_ * x(0) * x(0);
        C = Eigen::MatrixXd::Zero(1, 1);
        ++tangents;
    }
    bool wrong_tangent_ = false;
    double wrong_k_ = 0.0; ///< tangent reported when wrong_tangent_ [N/m]
    double nan_beyond_ = 0.0;
    int tangents = 0;

private:
    Eigen::MatrixXd M_;
    double k_, k3_;
};

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const common::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Newmark, UndampedLinearConservesEnergyOver1e5Steps) {
    LinearDynamicSystem sys = chain();
    NewmarkOptions o;
    o.dt = 2e-4; // highest mode ~ 60 Hz: omega dt ~ 0.08 .. resolves every mode
    o.residual_absolute = 0.0;
    NewmarkIntegrator nm(sys, o);
    Eigen::VectorXd x0(4), v0(4);
    x0 << 1e-3, -2e-3, 0.5e-3, 3e-3;
    v0 << 0.1, 0.0, -0.2, 0.05;
    nm.initialize(0.0, x0, v0);
    const double e0 = sys.energy(x0, v0);
    double worst = 0.0;
    for (int i = 0; i < 100000; ++i) {
        nm.step();
        if (i % 10 == 0) worst = std::max(worst, std::fabs(sys.energy(nm.state().x, nm.state().v) - e0) / e0);
    }
    const double drift = std::fabs(sys.energy(nm.state().x, nm.state().v) - e0) / e0;
    EXPECT_LT(drift, 1e-6);
    EXPECT_LT(worst, 1e-6);
    RecordProperty("energy_drift", std::to_string(drift));
    std::printf("[ info ] 4-DOF chain, 1e5 steps: final relative energy drift %.3e, largest excursion %.3e\n",
                drift, worst);
    // A linear system with its exact tangent converges with at most one correction per step.
    EXPECT_EQ(nm.stats().max_step_iterations, 1);
    EXPECT_EQ(nm.stats().tangent_updates, 1);
}

TEST(Newmark, SecondOrderAndPeriodErrorOfTheTrapezoidalRule) {
    // SDOF free vibration x = cos(w t): the average acceleration rule oscillates at
    // w_num = (2/dt) atan(w dt/2) exactly (no amplitude error), so x_n = cos(w_num t_n).
    const double w = 2 * pi * 100.0;
    LinearDynamicSystem sys(Eigen::MatrixXd::Constant(1, 1, 1.0), Eigen::MatrixXd::Zero(1, 1),
                            Eigen::MatrixXd::Constant(1, 1, w * w));
    double err_prev = 0.0;
    for (int level = 0; level < 3; ++level) {
        const int per_period = 40 << level;
        NewmarkOptions o;
        o.dt = 1.0 / (100.0 * per_period);
        NewmarkIntegrator nm(sys, o);
        nm.initialize(0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
        nm.advance(per_period + per_period / 4); // 1.25 periods: sin(w t) = 1, the error is the phase error
        const double t = nm.state().t;
        const double w_num = 2.0 / o.dt * std::atan(w * o.dt / 2.0);
        EXPECT_NEAR(nm.state().x(0), std::cos(w_num * t), 1e-9);
        const double err = std::fabs(nm.state().x(0) - std::cos(w * t));
        if (level > 0) {
            EXPECT_GT(err_prev / err, 3.8); // second order: halving dt divides the error by 4
            EXPECT_LT(err_prev / err, 4.2);
        }
        err_prev = err;
    }
}

TEST(Newmark, ModifiedNewtonRaphsonMatchesFullNewtonOnDuffing) {
    // Hardening Duffing oscillator at large amplitude (k3 x^2 = 2 k): the stale tangent of the modified
    // Newton-Raphson must converge to the same solution as a full Newton-Raphson (tangent every iteration).
    auto run = [](double refresh_ratio, int& tangents, NewmarkStats& stats) {
        Duffing sys(1.0, 1e4, 2e4);
        NewmarkOptions o;
        o.dt = 1e-3; // K_eff = K + 4e6 N/m: the tangent (1e4 .. 7e4 N/m) matters at the 1 % level
        o.residual_tolerance = 1e-12;
        o.increment_tolerance = 1e-10;
        o.refresh_ratio = refresh_ratio;
        o.refresh_after = refresh_ratio > 0.5 ? 1000 : 1;
        NewmarkIntegrator nm(sys, o);
        nm.initialize(0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
        nm.advance(2000);
        tangents = sys.tangents;
        stats = nm.stats();
        return nm.state().x(0);
    };
    int t_mod = 0, t_full = 0;
    NewmarkStats s_mod, s_full;
    const double x_mod = run(0.9, t_mod, s_mod);
    const double x_full = run(1e-12, t_full, s_full);
    EXPECT_NEAR(x_mod, x_full, 1e-8);
    // Modified NR: far fewer tangents than steps; full NR: about one per correction.
    EXPECT_LT(t_mod, 200);
    EXPECT_GT(t_full, 2000);
    EXPECT_GT(s_mod.iterations, s_full.iterations); // it pays with more (cheap) corrections
}

TEST(Newmark, FailsClearlyInsteadOfBlowingUp) {
    // A wrong tangent (K = -2 m/(beta dt^2): K_eff = -m/(beta dt^2), every correction points away from the
    // solution) cannot converge: the step must throw naming the step, the time and the residual.
    {
        Duffing sys(1.0, 1e4, 2e4);
        sys.wrong_tangent_ = true;
        sys.wrong_k_ = -2.0 / (0.25 * 1e-4 * 1e-4);
        NewmarkOptions o;
        o.dt = 1e-4;
        o.max_iterations = 12;
        NewmarkIntegrator nm(sys, o);
        nm.initialize(0.0, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Zero(1));
        const std::string e = error_of([&] { nm.advance(10); });
        ASSERT_FALSE(e.empty());
        EXPECT_NE(e.find("Newmark step 1 "), std::string::npos) << e;
        EXPECT_NE(e.find("(t = 1e-04 s)"), std::string::npos) << e;
        EXPECT_TRUE(e.find("did not converge") != std::string::npos ||
                    e.find("non-finite") != std::string::npos)
            << e;
        EXPECT_NE(e.find("residual"), std::string::npos) << e;
        EXPECT_EQ(nm.state().t, 0.0); // the failed step left the state alone
    }
    // A model that returns NaN beyond some state: a non-finite residual is reported, not propagated.
    {
        Duffing sys(1.0, 1e4, 0.0);
        sys.nan_beyond_ = 0.5;
        NewmarkOptions o;
        o.dt = 1e-3;
        NewmarkIntegrator nm(sys, o);
        nm.initialize(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Constant(1, 100.0));
        const std::string e = error_of([&] { nm.advance(100); });
        EXPECT_NE(e.find("non-finite residual"), std::string::npos) << e;
        EXPECT_NE(e.find("Newmark step"), std::string::npos) << e;
    }
    // Bad options name the option.
    {
        LinearDynamicSystem sys = chain();
        NewmarkOptions o;
        o.dt = 0.0;
        EXPECT_NE(error_of([&] { NewmarkIntegrator nm(sys, o); }).find("Newmark dt"), std::string::npos);
        o.dt = 1e-3;
        o.beta = 0.7;
        EXPECT_NE(error_of([&] { NewmarkIntegrator nm(sys, o); }).find("Newmark beta"), std::string::npos);
    }
}

TEST(Newmark, DampedLinearResponseToHarmonicForce) {
    // Steady state of m x'' + c x' + k x = F sin(W t) against the analytic amplitude (fine step: the
    // discretisation error of the amplitude is ~ (W dt)^2 / 12).
    const double m = 2.0, k = 8e4, zeta = 0.05, W = 2 * pi * 30.0;
    const double wn = std::sqrt(k / m), c = 2 * zeta * wn * m;
    LinearDynamicSystem sys(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, c),
                            Eigen::MatrixXd::Constant(1, 1, k),
                            [&](double t, Eigen::VectorXd& f) { f(0) = 10.0 * std::sin(W * t); });
    NewmarkOptions o;
    o.dt = 1e-5;
    NewmarkIntegrator nm(sys, o);
    nm.initialize(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
    nm.advance(
        static_cast<long long>(1.0 / o.dt)); // 1 s: the transient (decay time 1/(zeta wn) = 0.1 s) is gone
    double peak = 0.0;
    for (int i = 0; i < 4000; ++i) {
        nm.step();
        peak = std::max(peak, std::fabs(nm.state().x(0)));
    }
    const double amp = 10.0 / std::sqrt((k - m * W * W) * (k - m * W * W) + (c * W) * (c * W));
    EXPECT_NEAR(peak, amp, 1e-4 * amp);
}
