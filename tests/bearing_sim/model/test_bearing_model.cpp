#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/contact/rigid_ring_statics.hpp"
#include "bearing_sim/model/bearing_model.hpp"
#include "bearing_sim/model/modal.hpp"
#include "bearing_sim/model/statics.hpp"
#include "bearing_sim/transient/modal_damping.hpp"
#include "common/core/error.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/physics/hertz.hpp"
#include "common/physics/moes.hpp"
#include "common/table/ehl_table.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <numbers>

using namespace bearing;

namespace {

BearingConfig reference(std::vector<std::string> overrides = {}) {
    return load_bearing_config(std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml", overrides);
}

std::shared_ptr<const OuterRing> rigid_ring(const BearingConfig& c) {
    return std::make_shared<RigidOuterRing>(ring_section_of(c), c.materials.ring_density);
}

/// Largest error of the analytic tangent d f_int / dx of `model` at x against central differences with
/// step h [m], entry by entry over the largest entry of the contact part of its column (the tangent less
/// the constant ring stiffness, whose finite difference is exact up to rounding) [-]. Columns without
/// contact coupling (fixed-interface modes vanish on the raceway) are measured against the largest contact
/// entry of the whole tangent.
double tangent_error(const BearingModel& model, const Eigen::VectorXd& x, double h) {
    const int n = model.size();
    const int nr = model.ring_size();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd K(n, n);
    model.evaluate(x, zero, {nullptr, &K, nullptr, nullptr});
    Eigen::MatrixXd Kc = K;
    Kc.topLeftCorner(nr, nr) -= model.ring().stiffness();
    const double kc_max = Kc.lpNorm<Eigen::Infinity>();
    Eigen::VectorXd fp(n), fm(n);
    double worst = 0.0;
    for (int j = 0; j < n; ++j) {
        Eigen::VectorXd xp = x, xm = x;
        xp(j) += h;
        xm(j) -= h;
        model.evaluate(xp, zero, {&fp, nullptr, nullptr, nullptr});
        model.evaluate(xm, zero, {&fm, nullptr, nullptr, nullptr});
        Eigen::VectorXd diff = K.col(j) - (fp - fm) / (2 * h);
        // The analytic tangent adds 1 N/m to ball DOFs (regularisation of open dry contacts).
        if (j >= nr) diff(j) -= 1.0;
        const double scale = std::max(Kc.col(j).lpNorm<Eigen::Infinity>(), 1e-3 * kc_max);
        worst = std::max(worst, diff.lpNorm<Eigen::Infinity>() / scale);
    }
    return worst;
}

} // namespace

TEST(BearingModel, RigidRingDryStaticsEqualsHarris) {
    const BearingConfig c = reference({"contact.model=dry", "operating.centrifugal=false"});
    BearingModel model(c, rigid_ring(c));
    const StaticResult s = solve_static(model);
    ASSERT_TRUE(s.converged) << s.message;
    const HarrisAxialEquilibrium h =
        harris_axial_equilibrium(c.geometry, c.materials, 60.0, 0.0, dry_approach);
    for (const auto& b : s.balls) {
        EXPECT_NEAR(b.inner.angle, h.contact_angle, 1e-9);
        EXPECT_NEAR(b.outer.angle, h.contact_angle, 1e-9);
        EXPECT_NEAR(b.inner.force, h.ball_load, 1e-7 * h.ball_load);
        EXPECT_NEAR(b.outer.force, h.ball_load, 1e-7 * h.ball_load);
    }
    EXPECT_NEAR(s.axial_stiffness, h.axial_stiffness, 1e-4 * h.axial_stiffness);
}

TEST(BearingModel, JacobianMatchesFiniteDifferences) {
    // Rigid and flexible (CMS) outer ring, every contact law, rotating and at rest, off equilibrium
    // (radial load: the balls are loaded unequally). FD error: central differences with h = 1e-10 m on
    // approaches >= ~1 um have a truncation error ~ (h/delta)^2/24 < 1e-9 and a rounding error ~ eps |f| / h
    // ~ 1e-4 N/m against contact stiffnesses ~ 1e7 N/m. A missing or wrong term is larger than 1e-5: the
    // smallest one, the geometric stiffness F/l of a contact (~1e5 N/m), is ~1e-3 of the contact stiffness.
    const BearingConfig c0 = reference();
    const std::shared_ptr<const OuterRing> rings[] = {rigid_ring(c0), build_outer_ring(c0)};
    for (const auto& ring : rings)
        for (const char* law : {"dry", "ehl-fit", "ehl-table"})
            for (const char* rpm : {"6000", "0"}) {
                const std::string what = std::string(ring->size() > 6 ? "flexible" : "rigid") + " ring, " +
                                         law + ", " + rpm + " rpm";
                const BearingConfig c =
                    reference({std::string("contact.model=") + law,
                               std::string("operating.shaft_speed=") + rpm, "operating.radial_load=20"});
                BearingModel model(c, ring);
                const StaticResult s = solve_static(model);
                ASSERT_TRUE(s.converged) << what << ": " << s.message;
                Eigen::VectorXd x = s.x;
                for (int i = 0; i < x.size(); ++i)
                    x(i) += 1e-8 * std::sin(1.0 + i); // off equilibrium
                const double e = tangent_error(model, x, 1e-10);
                EXPECT_LT(e, 1e-5) << what;
            }
}

TEST(BearingModel, RigidRingModesAndLabels) {
    const BearingConfig c = reference({"contact.model=dry", "operating.centrifugal=false"});
    BearingModel model(c, rigid_ring(c));
    const StaticResult s = solve_static(model);
    ASSERT_TRUE(s.converged);
    const auto modes = solve_modes(model, s.x, 1e6);
    ASSERT_EQ(modes.size(), static_cast<std::size_t>(model.size()));
    std::map<std::string, int> count;
    for (const auto& m : modes)
        count[m.label]++;
    EXPECT_EQ(count["tilting"], 2);
    EXPECT_EQ(count["axial"], 1);
    EXPECT_EQ(count["radial"], 2);
    EXPECT_EQ(count["ball"], 16);
    // Ring modes in the order of Table 1: tilting < axial < radial. Ball modes (balls rocking across
    // their contact line on the geometric stiffness F/l) interleave and are skipped here.
    std::vector<std::string> ring_labels;
    for (const auto& m : modes)
        if (m.label != "ball") ring_labels.push_back(m.label);
    ASSERT_EQ(ring_labels.size(), 5u);
    EXPECT_EQ(ring_labels[0], "tilting");
    EXPECT_EQ(ring_labels[1], "tilting");
    EXPECT_EQ(ring_labels[2], "axial");
    EXPECT_EQ(ring_labels[3], "radial");
}

TEST(BearingModel, AxialModeWithMasslessBallsIsRingOnAxialStiffness) {
    // With (nearly) massless balls the axial mode is the ring mass on the statically condensed axial
    // stiffness of the bearing: f = sqrt(K_a/m)/(2 pi).
    const BearingConfig c =
        reference({"contact.model=dry", "operating.centrifugal=false", "materials.ball_density=1e-3"});
    BearingModel model(c, rigid_ring(c));
    const StaticResult s = solve_static(model);
    ASSERT_TRUE(s.converged);
    const double m_ring = model.ring().mass()(2, 2);
    const double f_axial = std::sqrt(s.axial_stiffness / m_ring) / (2 * std::numbers::pi);
    int found = 0;
    for (const auto& m : solve_modes(model, s.x, 1e5)) {
        if (m.label != "axial") continue;
        ++found;
        EXPECT_NEAR(m.f_hz, f_axial, 1e-4 * f_axial);
    }
    EXPECT_EQ(found, 1);
}

TEST(BearingModel, Figure10To12TrendsAt6000rpm) {
    // Paper section 6.1: with EHL contacts the contact angle falls and the contact force rises
    // with speed; the axial mode drops below its dry frequency and the tilting mode rises above it.
    // (The paper also shows the radial and in-plane flexural modes rising; this model has them
    // slightly below dry - see docs/paper_reproduction.md, "Figures 10-12" - so they are not asserted here.)
    const BearingConfig c = reference({"sweep.speed_min=0", "sweep.speed_max=6000", "sweep.points=3"});
    const auto ring = build_outer_ring(c);
    const SweepResult sw = run_speed_sweep(c, ring);
    ASSERT_EQ(sw.points.size(), 3u);
    const SweepPoint& p0 = sw.points[0];
    const SweepPoint& p1 = sw.points[1];
    const SweepPoint& p2 = sw.points[2];
    EXPECT_LT(p1.alpha_inner_nocf, p0.alpha_inner_nocf);
    EXPECT_LT(p2.alpha_inner_nocf, p1.alpha_inner_nocf);
    EXPECT_GT(p1.force_inner_nocf, p0.force_inner_nocf);
    EXPECT_GT(p2.force_inner_nocf, p1.force_inner_nocf);
    EXPECT_LT(p2.alpha_outer, p2.alpha_outer_nocf); // centrifugal force lowers the outer contact angle
    EXPECT_GT(p2.alpha_inner, p2.alpha_inner_nocf); // and raises the inner one
    int checked = 0;
    for (std::size_t k = 0; k < sw.keys.size(); ++k) {
        const double ratio = p2.f_lubricated[k] / p2.f_dry[k];
        if (sw.keys[k].rfind("axial", 0) == 0) {
            EXPECT_LT(ratio, 0.97) << sw.keys[k];
            ++checked;
        }
        if (sw.keys[k].rfind("tilting", 0) == 0) {
            EXPECT_GT(ratio, 1.02) << sw.keys[k];
            ++checked;
        }
    }
    EXPECT_EQ(checked, 3);
}

TEST(BearingModel, Figure10TrendsWithDynamicContactStiffness) {
    // With each mode at its own frequency and the contacts' dynamic stiffness k(w) from the shipped table's
    // impedance section, every Figure 10 ratio at 6000 rpm is above 1 except the axial mode's, as in the
    // paper (with the static spring the radial and in-plane modes end below 1: the test above).
    const BearingConfig c = reference(
        {"sweep.speed_min=0", "sweep.speed_max=6000", "sweep.points=2", "contact.stiffness=dynamic"});
    const auto ring = build_outer_ring(c);
    const SweepResult sw = run_speed_sweep(c, ring);
    ASSERT_EQ(sw.points.size(), 2u);
    const SweepPoint& p = sw.points[1];
    int axial = 0, others = 0;
    for (std::size_t k = 0; k < sw.keys.size(); ++k) {
        EXPECT_EQ(p.dynamic_flags[k] & common::contact_flag_impedance_static, 0u) << sw.keys[k];
        const double ratio = p.f_lubricated[k] / p.f_dry[k];
        if (sw.keys[k].rfind("axial", 0) == 0) {
            EXPECT_LT(ratio, 0.97) << sw.keys[k];
            ++axial;
        } else if (p.f_dry[k] < 14000.0) { // the paper's modes (Table 1, up to 12.7 kHz)
            EXPECT_GT(ratio, 1.0) << sw.keys[k] << " " << ratio;
            ++others;
        }
    }
    EXPECT_EQ(axial, 1);
    EXPECT_GE(others, 7); // tilting, radial, out-of-plane and in-plane pairs
}

TEST(BearingModel, TableContactLawMatchesFitLawWithAFitTable) {
    // A table filled from the paper's fits on the default axes must reproduce the ehl-fit bearing
    // (differences: interpolation in M, L, ln kappa; the fits' kink at kappa = 0.22 is smoothed).
    std::vector<double> M, L{0, 1, 2.5, 5, 7.5, 10, 15, 20, 25}, K;
    for (int i = 0; i < 31; ++i)
        M.push_back(5.0 * std::pow(2e4 / 5.0, i / 30.0));
    for (int i = 0; i < 7; ++i)
        K.push_back(0.05 * std::pow(20.0, i / 6.0));
    common::EhlTable t(M, L, K);
    for (std::size_t ik = 0; ik < K.size(); ++ik)
        for (std::size_t iL = 0; iL < L.size(); ++iL)
            for (std::size_t iM = 0; iM < M.size(); ++iM) {
                const std::size_t i = t.index(ik, iL, iM);
                t.delta_inf[i] = common::delta_inf_fit(M[iM], L[iL], K[ik], common::MRange::power_law).value;
                t.status[i] = 0;
            }
    t.meta.grid = 0;
    t.meta.viscosity = "fit";
    const std::filesystem::path p = std::filesystem::temp_directory_path() / "ehlb_fit_table.h5";
    t.write(p);
    const BearingConfig cf = reference({"operating.shaft_speed=6000", "contact.model=ehl-fit"});
    const BearingConfig ct = reference({"operating.shaft_speed=6000", "contact.model=ehl-table",
                                        "contact.table=" + p.string(), "contact.damping=eq11"});
    BearingModel mf(cf, rigid_ring(cf));
    BearingModel mt(ct, rigid_ring(ct));
    const StaticResult sf = solve_static(mf);
    const StaticResult st = solve_static(mt);
    ASSERT_TRUE(sf.converged && st.converged) << st.message;
    for (std::size_t s = 0; s < sf.balls.size(); ++s) {
        EXPECT_NEAR(st.balls[s].inner.angle, sf.balls[s].inner.angle, 0.02 * std::numbers::pi / 180);
        EXPECT_NEAR(st.balls[s].inner.force, sf.balls[s].inner.force, 0.002 * sf.balls[s].inner.force);
        EXPECT_NEAR(st.balls[s].inner.stiffness, sf.balls[s].inner.stiffness,
                    0.01 * sf.balls[s].inner.stiffness);
        EXPECT_NEAR(st.balls[s].inner.damping, sf.balls[s].inner.damping, 0.005 * sf.balls[s].inner.damping);
    }
}

TEST(BearingModel, StaticsFallsBackToLoadContinuation) {
    // From the unloaded state x = 0 every dry contact is open (gap P_d/4) and the rigid ring has no
    // stiffness: the tangent is singular and Newton cannot start. The load continuation from the dry
    // rigid-ring start must find the equilibrium of the direct solve.
    const BearingConfig c =
        reference({"contact.model=dry", "operating.shaft_speed=6000", "operating.radial_load=20"});
    BearingModel model(c, rigid_ring(c));
    const StaticResult direct = solve_static(model);
    ASSERT_TRUE(direct.converged) << direct.message;
    const Eigen::VectorXd open = Eigen::VectorXd::Zero(model.size());
    StaticOptions no_continuation;
    no_continuation.continuation_steps = 0;
    const StaticResult failed = solve_static(model, &open, no_continuation);
    EXPECT_FALSE(failed.converged);
    EXPECT_NE(failed.message.find("Newton did not converge"), std::string::npos) << failed.message;
    const StaticResult s = solve_static(model, &open);
    ASSERT_TRUE(s.converged) << s.message;
    EXPECT_LT((s.x - direct.x).lpNorm<Eigen::Infinity>(), 1e-6 * direct.x.lpNorm<Eigen::Infinity>());
}

TEST(BearingModel, LoadContinuationStopsAtAFailedStep) {
    // Three Newton iterations are too few for the first load step: the continuation must stop there with
    // an error naming the step, not carry on from the unconverged state (which used to end "converged"
    // after 4 of 8 failed steps).
    const BearingConfig c =
        reference({"contact.model=dry", "operating.shaft_speed=6000", "operating.radial_load=20"});
    BearingModel model(c, rigid_ring(c));
    StaticOptions o;
    o.max_newton = 3;
    o.continuation_steps = 8;
    const StaticResult s = solve_static(model, nullptr, o);
    EXPECT_FALSE(s.converged);
    EXPECT_NE(s.message.find("load continuation failed at step 1 of 8 (load fraction 0.125"),
              std::string::npos)
        << s.message;
}

namespace {
/// The shipped table with a synthetic impedance section at w = 0, 1, 2, 4 on every converged case:
/// k(w) = 1.4 k_ratio(w), C(w) = C_of_w(w); with damping_C > 0 also /damping/C = damping_C on every case.
std::filesystem::path synthetic_table(const std::string& name, const std::function<double(double)>& k_ratio,
                                      const std::function<double(double)>& C_of_w, double damping_C = 0.0) {
    common::EhlTable t =
        common::EhlTable::read(std::string(EHLB_SOURCE_DIR) + "/configs/tables/ehl_default.h5");
    if (damping_C > 0.0) {
        common::TableDamping d;
        d.omega = 5.13;
        d.C.assign(t.size(), damping_C);
        d.status.assign(t.size(), 0);
        d.numerical_error.assign(t.size(), 0.0);
        d.fit_rms.assign(t.size(), 0.0);
        t.damping = std::move(d);
    }
    common::TableImpedance z;
    z.amplitude = 0.02;
    z.grid = 65;
    z.w = {0.0, 1.0, 2.0, 4.0};
    z.k.assign(t.size() * z.w.size(), 0.0);
    z.C.assign(t.size() * z.w.size(), 0.0);
    z.status.assign(t.size() * z.w.size(), -1);
    for (std::size_t i = 0; i < t.size(); ++i)
        if (t.status[i] == 0)
            for (std::size_t j = 0; j < z.w.size(); ++j) {
                z.k[z.index(i, j)] = 1.4 * k_ratio(z.w[j]);
                z.C[z.index(i, j)] = C_of_w(z.w[j]);
                z.status[z.index(i, j)] = 0;
            }
    t.impedance = std::move(z);
    const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
    t.write(p);
    return p;
}

/// k(w)/k(0) = 1 + slope w, C = 0.1.
std::filesystem::path synthetic_impedance_table(double slope, const std::string& name) {
    return synthetic_table(
        name, [slope](double w) { return 1.0 + slope * w; }, [](double) { return 0.1; });
}
} // namespace

TEST(BearingModel, DynamicContactStiffnessModesAreEigenpairsAtTheirOwnFrequency) {
    // Each mode solved with the contacts' k(w) at its own frequency: with k(w) = k(0) the static modes
    // come back; with a rising k(w) every ring mode rises and (f, shape) is an eigenpair of the stiffness
    // assembled at f (Rayleigh quotient of the returned shape), found by a few fixed-point iterations.
    for (const double slope : {0.0, 0.05}) {
        const auto p = synthetic_impedance_table(slope, "ehlb_impedance_" + std::to_string(slope) + ".h5");
        const BearingConfig c = reference(
            {"operating.shaft_speed=6000", "contact.table=" + p.string(), "contact.stiffness=dynamic"});
        const auto ring = build_outer_ring(c);
        BearingModel model(c, ring);
        model.set_speed(6000.0);
        const StaticResult s = run_static(model);
        ASSERT_TRUE(s.converged) << s.message;
        const double fmax = 15000.0;
        const auto stat = solve_modes(model, s.x, fmax);
        const auto dyn = solve_modes(model, s.x, fmax, 1000, true);
        ASSERT_EQ(stat.size(), dyn.size());
        const int n = model.size();
        for (std::size_t i = 0; i < dyn.size(); ++i) {
            const BearingMode& m = dyn[i];
            ASSERT_GT(m.dynamic_iterations, 0) << i;
            EXPECT_LE(m.dynamic_iterations, 8) << i;
            EXPECT_EQ(m.dynamic_flags & common::contact_flag_impedance_static, 0u) << i;
            if (slope == 0.0) {
                EXPECT_NEAR(m.f_hz, stat[i].f_hz, 1e-9 * stat[i].f_hz) << i;
                continue;
            }
            // the stiffness is taken at the mode's own frequency, or at its cluster's mean (nearly equal
            // modes)
            EXPECT_NEAR(m.stiffness_f_hz, m.f_hz, dynamic_cluster_gap * m.f_hz) << i;
            if (i + 1 < dyn.size() && std::fabs(dyn[i + 1].f_hz - m.f_hz) < 1e-9 * m.f_hz) {
                EXPECT_EQ(dyn[i + 1].stiffness_f_hz, m.stiffness_f_hz) << i; // a degenerate pair together
            }
            Eigen::MatrixXd K(n, n);
            EvalRequest req{nullptr, &K, nullptr, nullptr};
            req.dynamic_frequency_hz = m.stiffness_f_hz;
            model.evaluate(s.x, Eigen::VectorXd::Zero(n), req);
            const double lam = m.shape.dot(K * m.shape) / m.shape.dot(model.mass() * m.shape);
            EXPECT_NEAR(std::sqrt(lam) / (2 * std::numbers::pi), m.f_hz, 1e-7 * m.f_hz) << i;
            // distinct modes: no two shapes alike (the nearly equal ball modes mix under a stiffness change)
            for (std::size_t j = 0; j < i; ++j) {
                const double c = dyn[j].shape.dot(model.mass() * m.shape);
                EXPECT_LT(c * c, 0.01) << i << " " << j;
            }
            EXPECT_GT(m.f_hz, m.static_f_hz) << m.label;       // a stiffer contact raises every mode
            EXPECT_LT(m.f_hz, m.static_f_hz * 1.2) << m.label; // k ratio <= 1.2 up to w = 4
        }
    }
    // a table without an impedance section: the error names the key and the table
    common::EhlTable t =
        common::EhlTable::read(std::string(EHLB_SOURCE_DIR) + "/configs/tables/ehl_default.h5");
    t.impedance.reset();
    const auto plain = std::filesystem::temp_directory_path() / "ehlb_no_impedance.h5";
    t.write(plain);
    const BearingConfig c = reference({"contact.table=" + plain.string(), "contact.stiffness=dynamic"});
    try {
        BearingModel model(c, build_outer_ring(c));
        ADD_FAILURE() << "no error for a table without /impedance";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("contact.stiffness = dynamic: the table"), std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find("no impedance section"), std::string::npos) << e.what();
    }
}

namespace {
/// The shipped table with /damping/C = C0 on every case and C(w) = C0 (1 + slope w), k(w) = k(0) (linear in
/// w, so the table's linear interpolation in w is exact).
std::filesystem::path synthetic_damping_table(double C0, double slope, const std::string& name) {
    return synthetic_table(
        name, [](double) { return 1.0; }, [C0, slope](double w) { return C0 * (1.0 + slope * w); }, C0);
}
} // namespace

TEST(ModalDamping, ConstantDampingMatchesTheComplexEigenvalues) {
    // phi^T C phi / (2 omega) against the damped system's complex eigenvalues (an independent method): the
    // 6202 at 6000 rpm with the table's contact damping, every ring mode damped above 1e-3.
    const BearingConfig c =
        reference({"operating.shaft_speed=6000", "contact.damping=table", "analysis.modal_damping=constant"});
    BearingModel model(c, build_outer_ring(c));
    model.set_speed(6000.0);
    const StaticResult s = run_static(model);
    ASSERT_TRUE(s.converged) << s.message;
    std::vector<BearingMode> modes = solve_modes(model, s.x, 15000.0);
    modal_damping(model, s.x, modes, false);
    const int n = model.size();
    Eigen::MatrixXd K(n, n), C(n, n);
    model.evaluate(s.x, Eigen::VectorXd::Zero(n), EvalRequest{nullptr, &K, &C, nullptr});
    const auto cm = complex_modes(model.mass(), C, 0.5 * (K + K.transpose()));
    const auto match = match_complex_modes(model.mass(), modes, cm);
    int checked = 0;
    for (std::size_t i = 0; i < modes.size(); ++i) {
        const BearingMode& m = modes[i];
        ASSERT_TRUE(std::isfinite(m.zeta)) << i;
        EXPECT_GT(m.zeta, 0.0) << i;
        EXPECT_EQ(m.damping_flags, 0u) << i;
        if (m.label == "ball" || m.zeta < 1e-3) continue;
        ASSERT_GE(match[i].index, 0) << i;
        const double ze = cm[static_cast<std::size_t>(match[i].index)].zeta;
        EXPECT_NEAR(m.zeta / ze, 1.0, 0.05) << m.label << " " << m.f_hz << " Hz";
        ++checked;
    }
    EXPECT_GE(checked, 5); // axial, radial pair, in-plane n = 2 pair
}

TEST(ModalDamping, DynamicDampingIsEachContactsCAtTheModeFrequency) {
    // With C(w) = C0 the dynamic modal damping equals the constant one of a table whose damping is C0
    // everywhere; with C(w) = C0 (1 + s w) each contact's damper at frequency f is c(C0 (1 + s w)),
    // w = 2 pi f 2a/u_s, a the contact's Hertzian semi-axis (checked against contact_hertz_geometry), and
    // every mode's zeta lies between the ratios 1 + s w of its inner and outer contacts.
    const double C0 = 0.08, slope = 0.1;
    const auto flat = synthetic_damping_table(C0, 0.0, "ehlb_damping_flat.h5");
    const auto rising = synthetic_damping_table(C0, slope, "ehlb_damping_rising.h5");
    auto model_of = [](const std::filesystem::path& p, const std::string& damping) {
        return reference({"operating.shaft_speed=6000", "contact.table=" + p.string(),
                          "contact.damping=table", "analysis.modal_damping=" + damping});
    };
    const BearingConfig cf = model_of(flat, "dynamic"), cr = model_of(rising, "dynamic");
    const auto ring = build_outer_ring(cf);
    BearingModel mf(cf, ring), mr(cr, ring);
    mf.set_speed(6000.0);
    mr.set_speed(6000.0);
    const StaticResult s = run_static(mf);
    ASSERT_TRUE(s.converged) << s.message;
    // the same equilibrium and contact points (set_reference) in both models: only the damping differs
    const StaticResult sr = run_static(mr);
    ASSERT_TRUE(sr.converged) << sr.message;
    ASSERT_LE((sr.x - s.x).lpNorm<Eigen::Infinity>(), 1e-12 * s.x.lpNorm<Eigen::Infinity>());
    std::vector<BearingMode> constant = solve_modes(mf, s.x, 15000.0);
    std::vector<BearingMode> dyn_flat = constant, dyn_rising = constant;
    modal_damping(mf, s.x, constant, false);
    modal_damping(mf, s.x, dyn_flat, true);
    modal_damping(mr, s.x, dyn_rising, true);
    // per-contact dampers at one frequency
    const int n = mr.size();
    const double f = 9000.0;
    Eigen::MatrixXd C(n, n);
    std::vector<BallEval> b0, b1;
    mr.evaluate(s.x, Eigen::VectorXd::Zero(n), EvalRequest{nullptr, nullptr, &C, &b0});
    EvalRequest req{nullptr, nullptr, &C, &b1};
    unsigned flags = 0;
    req.dynamic_frequency_hz = f;
    req.dynamic_flags = &flags;
    req.dynamic_damping = true;
    mr.evaluate(s.x, Eigen::VectorXd::Zero(n), req);
    EXPECT_EQ(flags, 0u);
    double ratio_min = INFINITY, ratio_max = 0.0;
    for (std::size_t k = 0; k < b1.size(); ++k)
        for (const bool inner : {true, false}) {
            const ContactEval& e0 = inner ? b0[k].inner : b0[k].outer;
            const ContactEval& e1 = inner ? b1[k].inner : b1[k].outer;
            const common::HertzGeometry g =
                contact_hertz_geometry(cr.geometry, cr.materials, inner, e1.angle);
            const double a = common::hertz_contact(g, e1.force).a;
            const double w = 2.0 * std::numbers::pi * f * 2.0 * a / e1.sum_velocity;
            EXPECT_NEAR(e0.damping, common::damping_dimensional(g, e0.force, e0.sum_velocity, C0),
                        0.02 * e0.damping)
                << k << inner;
            EXPECT_NEAR(e1.damping / e0.damping, 1.0 + slope * w, 0.02 * slope * w) << k << inner;
            ratio_min = std::min(ratio_min, 1.0 + slope * w);
            ratio_max = std::max(ratio_max, 1.0 + slope * w);
        }
    EXPECT_GT(ratio_max, 1.02); // the frequency matters at 9 kHz
    for (std::size_t i = 0; i < constant.size(); ++i) {
        const BearingMode& m = constant[i];
        if (!(m.zeta > 1e-6)) continue;
        EXPECT_NEAR(dyn_flat[i].zeta, m.zeta, 1e-9 * m.zeta) << i;
        EXPECT_EQ(dyn_flat[i].damping_flags, 0u) << i;
        // the dampers scale by 1 + s w(f_i) per contact: zeta between the extreme contact ratios at f_i
        const double lo = 1.0 + (ratio_min - 1.0) * m.f_hz / f, hi = 1.0 + (ratio_max - 1.0) * m.f_hz / f;
        EXPECT_GE(dyn_rising[i].zeta / m.zeta, lo * (1.0 - 0.02)) << m.label << " " << m.f_hz;
        if (m.label == "axial") { // the frequency matters: at least 2 % more damping
            EXPECT_GT(dyn_rising[i].zeta / m.zeta - 1.0, 0.02) << m.f_hz;
        }
        EXPECT_LE(dyn_rising[i].zeta / m.zeta, hi * (1.0 + 0.02)) << m.label << " " << m.f_hz;
    }
}

TEST(ModalDamping, SweepReportsTheModesDampingPerTrackedMode) {
    // The speed sweep's zeta of each tracked ring mode is the modes analysis's at that speed; none at 0 rpm
    // (u_s = 0: dry contacts, no EHL damping); absent without analysis.modal_damping.
    const BearingConfig c = reference({"sweep.speed_min=0", "sweep.speed_max=6000", "sweep.points=2",
                                       "contact.damping=table", "analysis.modal_damping=constant"});
    const auto ring = build_outer_ring(c);
    const SweepResult sw = run_speed_sweep(c, ring);
    ASSERT_EQ(sw.points.size(), 2u);
    const SweepPoint& p = sw.points[1];
    ASSERT_EQ(p.zeta_lubricated.size(), sw.keys.size());
    ASSERT_EQ(sw.points[0].zeta_lubricated.size(), sw.keys.size());
    for (double z : sw.points[0].zeta_lubricated)
        EXPECT_EQ(z, 0.0);
    BearingModel model(c, ring);
    model.set_speed(6000.0);
    const StaticResult s = run_static(model);
    ASSERT_TRUE(s.converged) << s.message;
    std::vector<BearingMode> modes = solve_modes(model, s.x, 1.5 * c.analysis.max_frequency_hz);
    modal_damping(model, s.x, modes, false);
    int checked = 0;
    for (std::size_t k = 0; k < sw.keys.size(); ++k) {
        ASSERT_TRUE(std::isfinite(p.zeta_lubricated[k])) << sw.keys[k];
        EXPECT_GT(p.zeta_lubricated[k], 0.0) << sw.keys[k];
        if (sw.keys[k].rfind("axial", 0) != 0 && sw.keys[k].rfind("radial", 0) != 0) continue;
        // the mode of the same frequency in the direct analysis
        for (const BearingMode& m : modes)
            if (std::fabs(m.f_hz - p.f_lubricated[k]) < 1e-6 * m.f_hz) {
                EXPECT_NEAR(p.zeta_lubricated[k], m.zeta, 1e-6 * m.zeta) << sw.keys[k];
                ++checked;
                break;
            }
    }
    EXPECT_GE(checked, 3); // axial, the radial pair
    const SweepResult none =
        run_speed_sweep(reference({"sweep.speed_min=6000", "sweep.speed_max=6000", "sweep.points=1"}), ring);
    EXPECT_TRUE(none.points[0].zeta_lubricated.empty());
}

TEST(ModalDamping, TableTwoDampingFollowsTheContactApproaches) {
    // Why Table 2's tilting and out-of-plane flexural modes are almost undamped by normal contact dampers
    // (docs/bearing_transients.md, Table 2), mode by mode: per unit modal amplitude (mass-normalised shape) their contacts'
    // approaches change 360 and 8 times less than in the axial mode (neither the balls nor the raceway move
    // along the contact normals), and zeta = c sum_j (d delta_j)^2 / (2 omega) with the approach changes
    // from the contact geometry (central differences of contact_approaches) equals the modal projection of
    // the damping matrix. Table 2 setting: 100 N axial, 0 rpm, c = 100 N s/m per contact.
    const double c_contact = 100.0;
    const BearingConfig c = reference({"operating.axial_load=100", "contact.damping=fixed",
                                       "contact.damping_value=100", "analysis.modal_damping=constant"});
    BearingModel model(c, build_outer_ring(c));
    const StaticResult s = run_static(model);
    ASSERT_TRUE(s.converged) << s.message;
    std::vector<BearingMode> modes = solve_modes(model, s.x, 15000.0);
    modal_damping(model, s.x, modes, false);
    std::map<std::string, double> approach; // rms approach change over the 2 Z contacts [m/sqrt(kg)]
    for (const BearingMode& m : modes) {
        if (m.label == "ball" || approach.count(m.label)) continue;
        const double h = 1e-9 / m.shape.lpNorm<Eigen::Infinity>();
        Eigen::VectorXd ip, op, im, om;
        model.contact_approaches(s.x + h * m.shape, ip, op);
        model.contact_approaches(s.x - h * m.shape, im, om);
        const double sum2 = ((ip - im).squaredNorm() + (op - om).squaredNorm()) / (4.0 * h * h);
        approach[m.label] = std::sqrt(sum2 / (2.0 * model.balls()));
        const double zeta = c_contact * sum2 / (2.0 * 2.0 * std::numbers::pi * m.f_hz);
        EXPECT_NEAR(m.zeta, zeta, 0.01 * zeta + 1e-9) << m.label;
    }
    for (const char* l : {"tilting", "axial", "radial", "flexural out-of-plane", "flexural in-plane"})
        ASSERT_TRUE(approach.count(l)) << l;
    const double axial = approach["axial"];
    EXPECT_LT(approach["tilting"], 0.01 * axial);
    EXPECT_LT(approach["flexural out-of-plane"], 0.2 * axial);
    EXPECT_GT(approach["radial"], 2.0 * axial);
    EXPECT_GT(approach["flexural in-plane"], 2.0 * axial);
}
