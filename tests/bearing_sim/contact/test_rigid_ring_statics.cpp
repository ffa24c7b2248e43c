#include "bearing_sim/analysis/contact_analysis.hpp"
#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/contact/kinematics.hpp"
#include "bearing_sim/contact/rigid_ring_statics.hpp"
#include "common/physics/contact_law.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace bearing;

namespace {
BearingConfig reference() {
    return load_bearing_config(std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml");
}
} // namespace

TEST(Kinematics, SumVelocityFromSurfaceSpeeds) {
    const BearingConfig c = reference();
    const auto& g = c.geometry;
    const double w = rpm_to_rad_s(6000.0);
    const double alpha = 0.3;
    const double wm = cage_speed(g, w, alpha);
    // Surface speeds relative to the cage at the inner and outer contact points.
    const double ri = 0.5 * (g.pitch_diameter - g.ball_diameter * std::cos(alpha));
    const double ro = 0.5 * (g.pitch_diameter + g.ball_diameter * std::cos(alpha));
    EXPECT_NEAR((w - wm) * ri, wm * ro, 1e-12); // pure rolling: the ball has one spin speed
    EXPECT_NEAR(sum_velocity(g, w, alpha), 2.0 * (w - wm) * ri, 1e-12);
    EXPECT_NEAR(centrifugal_force(g, c.materials, w, alpha),
                ball_mass(g, c.materials) * wm * wm * g.pitch_diameter / 2.0, 1e-12);
    // Inner contact is the more conforming in x and more elliptical: kappa ~ 0.10 inner, ~0.18 outer.
    const auto ci = race_curvature(g, Race::inner, alpha);
    const auto co = race_curvature(g, Race::outer, alpha);
    EXPECT_LT(ci.Rx, co.Rx);
    EXPECT_NEAR(ci.Ry, 0.52 * g.ball_diameter / 0.04, 1e-15);
}

TEST(HarrisStatics, DryEquilibriumMatchesIndependentGeometricSolution) {
    // Independent formulation: unknown axial shift s of the outer groove centre; distance of the groove
    // centres A(s) = |(A0 cos a0, A0 sin a0 + s)|, ball load Q = Kn (A - A0)^1.5 (inner and outer Hertz
    // springs in series), F_a = Z Q sin(alpha), sin(alpha) = (A0 sin a0 + s)/A. Bisection on s.
    const BearingConfig c = reference();
    const auto& g = c.geometry;
    const double Fa = 60.0;
    const HarrisAxialEquilibrium e = harris_axial_equilibrium(g, c.materials, Fa, 0.0, dry_approach);
    const double A0 = g.centre_distance();
    const double a0 = g.free_contact_angle();
    auto axial_force = [&](double s) {
        const double x = A0 * std::cos(a0), y = A0 * std::sin(a0) + s;
        const double A = std::hypot(x, y);
        const double alpha = std::atan2(y, x);
        const double ki = contact_hertz_geometry(g, c.materials, true, alpha).k_hertz;
        const double ko = contact_hertz_geometry(g, c.materials, false, alpha).k_hertz;
        const double Kn = std::pow(std::pow(ki, -2.0 / 3.0) + std::pow(ko, -2.0 / 3.0), -1.5);
        return g.balls * Kn * std::pow(A - A0, 1.5) * std::sin(alpha);
    };
    double lo = 0.0, hi = 1e-3;
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (axial_force(mid) < Fa ? lo : hi) = mid;
    }
    const double s = 0.5 * (lo + hi);
    const double alpha = std::atan2(A0 * std::sin(a0) + s, A0 * std::cos(a0));
    EXPECT_NEAR(e.axial_shift, s, 1e-9 * s);
    EXPECT_NEAR(e.contact_angle, alpha, 1e-9);
    EXPECT_NEAR(e.ball_load, Fa / (g.balls * std::sin(alpha)), 1e-8);
    // Stiffness vs finite difference of the independent solution.
    const double h = 1e-9;
    const double k_ref = (axial_force(s + h) - axial_force(s - h)) / (2 * h);
    EXPECT_NEAR(e.axial_stiffness, k_ref, 1e-4 * k_ref);
    // The 6202 at 60 N: free angle ~10.5 deg, loaded angle larger.
    EXPECT_NEAR(e.free_angle * 180 / std::numbers::pi, 10.5, 0.2);
    EXPECT_GT(e.contact_angle, e.free_angle);
}

TEST(HarrisStatics, LubricationLowersTheContactAngle) {
    // Figure 11 trend: the film takes up clearance, so the contact angle falls with speed and the ball
    // load rises (F_a = Z Q sin alpha).
    const BearingConfig c = reference();
    const ContactAnalysis a = run_contact_analysis(c);
    ASSERT_EQ(a.rows.size(), 2u * 24u); // 25 speeds, 0 rpm skipped
    double prev_alpha = a.dry.contact_angle;
    for (std::size_t i = 0; i < a.rows.size(); i += 2) {
        EXPECT_LT(a.rows[i].alpha_ehl, prev_alpha) << a.rows[i].speed_rpm;
        prev_alpha = a.rows[i].alpha_ehl;
        EXPECT_GT(a.rows[i].load_ehl, a.dry.ball_load);
        // Inner contact: kappa ~ 0.1 and L from 2.5 to 17 over 10-12000 rpm
        // (docs/physics_conventions.md, Reference bearing 6202).
        EXPECT_GT(a.rows[i].L, 2.0);
        EXPECT_LT(a.rows[i].L, 18.0);
        EXPECT_GT(a.rows[i].stiffness_ehl, 0.0);
        EXPECT_LT(a.rows[i].stiffness_ehl, a.rows[i].stiffness_dry); // softer at equal load
    }
    EXPECT_NEAR(a.contacts[0].kappa, 0.10, 0.02);
    EXPECT_NEAR(a.contacts[1].kappa, 0.18, 0.02);
    EXPECT_GT(a.contacts[0].p_h, 0.9e9);
    EXPECT_LT(a.contacts[0].p_h, 1.5e9);
}
