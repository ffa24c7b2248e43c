// The bearing transient: the fast residual path of BearingModel, the tabulated contact laws,
// small-amplitude response frequencies against the eigen-analysis, the damping pipeline on the Table 2
// setting, and the [transient] config checks.
#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/contact/contact_law_builder.hpp"
#include "bearing_sim/contact/kinematics.hpp"
#include "bearing_sim/contact/rigid_ring_statics.hpp"
#include "bearing_sim/transient/transient_analysis.hpp"
#include "common/core/error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace bearing;

namespace {

constexpr double pi = std::numbers::pi;

BearingConfig reference(std::vector<std::string> overrides = {}) {
    return load_bearing_config(std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml", overrides);
}

std::string error_of(const std::vector<std::string>& overrides) {
    try {
        reference(overrides);
    } catch (const common::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(BearingFastPath, InternalForceMatchesEvaluate) {
    // The residual path (sparse ring stiffness, compact raceway maps, offset geometry, closed-form Hertz,
    // tabulated EHL laws) must reproduce evaluate()'s internal force off equilibrium and with velocities.
    struct Case {
        std::vector<std::string> overrides;
        bool rigid;
        double tol;
        double interpolation_tol; ///< bound on the tabulated laws' verified force error [-]
    };
    const std::vector<Case> cases = {
        {{"contact.model=dry", "contact.damping=fixed"}, false, 1e-12, 1e-10},
        {{"contact.model=ehl-fit", "operating.shaft_speed=6000", "operating.radial_load=20"},
         false,
         1e-9,
         1e-10}, // ehl-fit tabulated, eq 11 damping
        {{"contact.model=ehl-fit", "operating.shaft_speed=3000", "contact.damping=fixed"}, true, 1e-9, 1e-10},
        // the shipped EHL table: its spring inversion is converged to ~1e-10, so is the tabulated copy
        {{"contact.model=ehl-table", "operating.shaft_speed=6000", "operating.radial_load=20"},
         false,
         1e-8,
         1e-9},
    };
    for (const Case& c : cases) {
        const BearingConfig cfg = reference(c.overrides);
        std::shared_ptr<const OuterRing> ring =
            c.rigid ? std::make_shared<RigidOuterRing>(ring_section_of(cfg), cfg.materials.ring_density)
                    : build_outer_ring(cfg);
        BearingModel model(cfg, ring);
        const StaticResult s = run_static(model);
        ASSERT_TRUE(s.converged) << s.message;
        model.enable_contact_interpolation(s.x);
        const int n = model.size();
        for (int trial = 0; trial < 3; ++trial) {
            model.set_time(1e-4 * trial);
            Eigen::VectorXd x = s.x, v(n);
            for (int i = 0; i < n; ++i) {
                x(i) += 2e-8 * std::sin(1.0 + i + trial);
                v(i) = 1e-3 * std::cos(2.0 + i * trial);
            }
            Eigen::VectorXd f_exact(n), f_fast;
            model.evaluate(x, v, {&f_exact, nullptr, nullptr, nullptr});
            model.internal_force(x, v, f_fast);
            const double scale = f_exact.lpNorm<Eigen::Infinity>();
            EXPECT_LT((f_fast - f_exact).lpNorm<Eigen::Infinity>(), c.tol * scale)
                << c.overrides[0] << " trial " << trial;
        }
        if (cfg.operating.shaft_speed_rpm > 0) {
            EXPECT_EQ(model.interpolated_contacts(), 2 * model.balls());
        }
        EXPECT_LE(model.interpolation_force_error(), c.interpolation_tol);
    }
}

TEST(ContactInterpolant, MatchesTheLawInsideAndFallsBackOutside) {
    const BearingConfig cfg = reference({"contact.model=ehl-fit"});
    const double alpha = 0.2;
    const auto law = make_contact_law(cfg, contact_hertz_geometry(cfg.geometry, cfg.materials, true, alpha));
    const double us = sum_velocity(cfg.geometry, rpm_to_rad_s(6000.0), alpha);
    const double d0 = 1.5e-6;
    const ContactInterpolant t(*law, us, d0);
    EXPECT_LE(t.force_error(), ContactInterpolantOptions{}.force_tolerance);
    double worst_f = 0.0, worst_k = 0.0, worst_c = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const double d =
            t.delta_min() * std::pow(t.delta_max() / t.delta_min(), i / 1000.0 + 1e-4 * std::sin(i));
        if (d > t.delta_max()) continue;
        const auto a = t.evaluate(d, 0.0), e = law->evaluate(d, 0.0, us);
        worst_f = std::max(worst_f, std::fabs(a.force - e.force) / e.force);
        worst_k = std::max(worst_k, std::fabs(a.stiffness - e.stiffness) / e.stiffness);
        worst_c = std::max(worst_c, std::fabs(a.damping - e.damping) / e.damping);
    }
    EXPECT_LT(worst_f, 2e-10); // off the verified midpoints
    EXPECT_LT(worst_k, 1e-5);
    EXPECT_LT(worst_c, 1e-7);
    // Outside the grid: the exact law.
    const double far = 10.0 * t.delta_max();
    EXPECT_EQ(t.evaluate(far, 0.0).force, law->evaluate(far, 0.0, us).force);
}

TEST(BearingTransient, SmallAmplitudeFrequenciesMatchEigenAnalysis) {
    // Undamped 6202 (60 N, 0 rpm: dry contacts), free vibration from a ~1e-9 m initial velocity in every
    // mode below 20 kHz, integrated by the nonlinear model. Each natural coordinate oscillates at its
    // eigenfrequency, shifted only by the known period error of the average-acceleration rule,
    // f_num = atan(pi f dt)/(pi dt).
    const BearingConfig cfg = reference({"contact.damping=none"});
    BearingModel model(cfg, build_outer_ring(cfg));
    const StaticResult s = run_static(model);
    ASSERT_TRUE(s.converged);
    const auto modes = solve_modes(model, s.x, 20000.0);
    ASSERT_GE(modes.size(), 11u);
    const int n = model.size();
    Eigen::VectorXd v0 = Eigen::VectorXd::Zero(n);
    for (const auto& m : modes)
        v0 += m.shape * (2 * pi * m.f_hz) * 1e-9 / m.shape.cwiseAbs().maxCoeff();
    BearingDynamics sys(model);
    NewmarkOptions o = newmark_options(cfg.transient);
    o.residual_absolute = 1e-11;
    ASSERT_DOUBLE_EQ(o.dt, 1.25e-6);
    NewmarkIntegrator nm(sys, o);
    nm.initialize(0.0, s.x, v0);
    const std::size_t m = modes.size();
    Eigen::MatrixXd PhiT_M(m, n);
    for (std::size_t k = 0; k < m; ++k)
        PhiT_M.row(static_cast<Eigen::Index>(k)) = (model.mass() * modes[k].shape).transpose();
    std::vector<double> first(m, -1.0), last(m, -1.0);
    std::vector<int> crossings(m, 0);
    Eigen::VectorXd prev = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m)),
                    eta(static_cast<Eigen::Index>(m));
    double t_prev = 0.0;
    const long long steps = 40000; // 0.05 s
    for (long long i = 0; i < steps; ++i) {
        nm.step();
        eta.noalias() = PhiT_M * (nm.state().x - s.x);
        const double t = nm.state().t;
        for (std::size_t k = 0; k < m; ++k) {
            const double a = prev(static_cast<Eigen::Index>(k)), b = eta(static_cast<Eigen::Index>(k));
            if (i > 0 && a < 0.0 && b >= 0.0) { // upward zero crossing, linearly interpolated
                const double tc = t_prev + (t - t_prev) * (-a) / (b - a);
                if (first[k] < 0) first[k] = tc;
                last[k] = tc;
                ++crossings[k];
            }
        }
        prev = eta;
        t_prev = t;
    }
    double worst = 0.0, worst_num = 0.0;
    for (std::size_t k = 0; k < m; ++k) {
        ASSERT_GE(crossings[k], 20) << modes[k].label;
        const double f = (crossings[k] - 1) / (last[k] - first[k]);
        const double f_num = std::atan(pi * modes[k].f_hz * o.dt) / (pi * o.dt);
        worst = std::max(worst, std::fabs(f / modes[k].f_hz - 1.0));
        worst_num = std::max(worst_num, std::fabs(f / f_num - 1.0));
        EXPECT_NEAR(f, modes[k].f_hz, 0.01 * modes[k].f_hz) << modes[k].label << " " << modes[k].f_hz;
        EXPECT_NEAR(f, f_num, 2e-4 * f_num) << modes[k].label << " " << modes[k].f_hz;
    }
    std::printf(
        "[ info ] %zu modes below 20 kHz: largest |f_response/f_eigen - 1| = %.2e, against the Newmark-"
        "warped eigenfrequency %.2e\n",
        m, worst, worst_num);
}

TEST(BearingTransient, DampingPipelineOnTheTable2Setting) {
    // 100 N axial, c = 100 N s/m per contact (the paper's Table 2 setting), 0.1 s of bearing time: the
    // well-damped ring modes (radial, in-plane flexural n = 2, 3; resolved) are identified by both FRF
    // estimates close to the complex eigenvalues; the eigenvalue and the modal projection agree; the lightly
    // damped tilting and out-of-plane modes are reported unresolved, not as numbers.
    const BearingConfig cfg =
        reference({"operating.axial_load=100", "contact.damping=fixed", "transient.duration=0.1",
                   "transient.segment=8192", "transient.store=none"});
    const BearingTransientResult r = run_bearing_transient(cfg, build_outer_ring(cfg));
    ASSERT_FALSE(r.modes.empty());
    EXPECT_EQ(r.newmark.max_step_iterations, 1);
    int checked = 0;
    for (const TransientModeDamping& d : r.modes) {
        if (!d.excited) {
            EXPECT_FALSE(d.frf.resolved);
            continue;
        }
        // The modal projection phi^T C phi/(2 w) is the first-order (proportional-damping) value: it agrees
        // with the complex eigenvalue unless a mode overlaps a heavily damped neighbour. The out-of-plane
        // flexural mode (10.1 kHz) sits inside the half-power band of the radial mode (9.8 kHz, zeta 0.066)
        // and is coupled to it by C: there the two differ by ~10 % and only the eigenvalue is exact.
        if (d.mode.label != "ball" && d.mode.label != "flexural out-of-plane") {
            EXPECT_NEAR(d.zeta_eigen, d.zeta_projection, 0.02 * d.zeta_projection + 1e-9) << d.mode.label;
        }
        if (d.mode.label == "radial" || d.mode.label == "flexural in-plane") {
            ASSERT_TRUE(d.frf.resolved) << d.mode.label << ": " << d.frf.note;
            EXPECT_NEAR(d.frf.zeta_real_part, d.zeta_eigen, 0.1 * d.zeta_eigen)
                << d.mode.label << " " << d.mode.f_hz;
            EXPECT_NEAR(d.frf.zeta_half_power, d.zeta_eigen, 0.1 * d.zeta_eigen)
                << d.mode.label << " " << d.mode.f_hz;
            EXPECT_GT(d.frf.coherence, 0.99);
            ++checked;
        }
        if (d.mode.label == "tilting" || d.mode.label == "flexural out-of-plane") {
            EXPECT_LT(d.zeta_eigen, 1e-3) << d.mode.label;
            EXPECT_FALSE(d.frf.resolved) << d.mode.label;
        }
    }
    EXPECT_EQ(checked, 3);
}

TEST(TransientConfig, ChecksNameTheKey) {
    EXPECT_NE(error_of({"transient.band_max=150000"}).find("transient.band_max"), std::string::npos);
    EXPECT_NE(error_of({"transient.band_max=150000"}).find("Nyquist"), std::string::npos);
    EXPECT_NE(error_of({"transient.ball=9"}).find("transient.ball"), std::string::npos);
    EXPECT_NE(error_of({"transient.duration=0.1"}).find("transient.segment"), std::string::npos);
    EXPECT_NE(error_of({"transient.discard=0.5"}).find("transient.discard"), std::string::npos);
    EXPECT_NE(error_of({"transient.band_min=30000"}).find("transient.band_min"), std::string::npos);
    EXPECT_NE(error_of({"transient.excitation=shaft"}).find("transient.excitation"), std::string::npos);
    const BearingConfig c =
        reference({"transient.excitation=ring", "transient.ring_angle=30", "transient.seed=7"});
    EXPECT_EQ(c.transient.site, ExcitationSite::ring);
    EXPECT_EQ(c.transient.seed, 7u);
    EXPECT_EQ(c.transient.substeps, 4);
    EXPECT_NE(c.effective_toml.find("[transient]"), std::string::npos);
}
