#include "common/core/error.hpp"
#include "common/physics/hertz.hpp"
#include "common/physics/moes.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace common;

namespace {
const double e_steel = reduced_modulus(206e9, 0.3, 206e9, 0.3);
const double eta0 = 0.1;
const double alpha = 1e-8;
} // namespace

TEST(Moes, DimensionalRoundTrip) {
    const double Rx = 2.3e-3;
    for (double f : {5.0, 40.0, 300.0}) {
        for (double us : {0.05, 1.0, 15.0}) {
            const MoesParameters m = moes_parameters(f, e_steel, Rx, eta0, alpha, us);
            EXPECT_NEAR(load_from_moes_M(m.M, e_steel, Rx, eta0, us), f, 1e-12 * f);
            EXPECT_NEAR(sum_velocity_from_moes_L(m.L, e_steel, Rx, eta0, alpha), us, 1e-12 * us);
        }
    }
}

TEST(Moes, SixTwoZeroTwoRange) {
    // docs/physics_conventions.md, Reference bearing 6202: a 6202 at 12000 rpm and ~25-40 N per ball has M of
    // a few tens and L ~ 17.
    const MoesParameters m = moes_parameters(30.0, e_steel, 2.32e-3, eta0, alpha, 14.9);
    EXPECT_GT(m.M, 20.0);
    EXPECT_LT(m.M, 100.0);
    EXPECT_NEAR(m.L, 17.0, 1.5);
}

TEST(Moes, FootnoteMatchesDirectDefinitions) {
    // alpha_bar = alpha p_h and lambda of eq 2 computed from the dimensional contact must equal the
    // footnote formulas in (M, L, kappa) (docs/physics_conventions.md, Conventions: checked to 1e-12).
    for (double ratio : {1.0, 0.5, 0.0983994, 0.0085001}) {
        const double Rx = 2e-3;
        const HertzGeometry g = hertz_geometry(Rx, Rx / ratio, e_steel);
        const double f = 40.0;
        const double us = 3.0;
        const HertzContact c = hertz_contact(g, f);
        const MoesParameters m = moes_parameters(f, e_steel, Rx, eta0, alpha, us);
        EXPECT_NEAR(alpha_bar(m.M, m.L, g.kappa), alpha * c.p_h, 1e-12 * alpha * c.p_h) << ratio;
        const double lam = lambda_parameter(g, c, eta0, us);
        EXPECT_NEAR(lambda_parameter(m.M, g.kappa), lam, 1e-12 * lam) << ratio;
    }
}

TEST(Moes, OmegaGivesUnitDryPeriod) {
    // Linearised dry contact: k = 3f/(2c). Period t = 2 pi sqrt(m/k), T = t u_s/(2a).
    // With Omega = 2 pi/sqrt(1.5) = 5.13 the dimensionless period is 1 (docs/physics_conventions.md,
    // Conventions).
    const HertzGeometry g = hertz_geometry(2.3e-3, 3.0e-2, e_steel);
    const double f = 40.0;
    const double mass = 8.6e-4;
    const double us = 10.0;
    const HertzContact c = hertz_contact(g, f);
    const double t = 2.0 * std::numbers::pi * std::sqrt(mass / c.stiffness);
    const double T = t * us / (2.0 * c.a);
    const double Omega = omega_parameter(g, f, mass, us);
    EXPECT_NEAR(T, 2.0 * std::numbers::pi / (Omega * std::sqrt(1.5)), 1e-12 * T);
    EXPECT_NEAR(2.0 * std::numbers::pi / std::sqrt(1.5), 5.1302, 1e-4);
}

TEST(Moes, DampingScalingFromEquationOfMotion) {
    // m d2delta/dt2 + c ddelta/dt + f(delta) = f0 scaled by delta = Delta c_h, t = 2a T/u_s gives
    // C = c c_h u_s/(2 a f0), which must equal eq 9.
    const HertzGeometry g = hertz_geometry(2.3e-3, 3.0e-2, e_steel);
    const double f = 40.0;
    const double us = 10.0;
    const double cdamp = 100.0;
    const HertzContact c = hertz_contact(g, f);
    const double C = damping_dimensionless(g, f, us, cdamp);
    EXPECT_NEAR(C, cdamp * c.approach * us / (2.0 * c.a * f), 1e-12 * C);
    EXPECT_NEAR(damping_dimensional(g, f, us, C), cdamp, 1e-10 * cdamp);
}

TEST(Moes, FilmConversionCircular) {
    // docs/physics_conventions.md, Validation formulas: kappa = 1 gives H_hertz = 0.7631 M^(-2/3) H_moes.
    for (double M : {10.0, 200.0, 5000.0})
        EXPECT_NEAR(moes_to_hertz_film_factor(M, 1.0), 0.7631 * std::pow(M, -2.0 / 3.0),
                    1e-4 * std::pow(M, -2.0 / 3.0));
}

TEST(Moes, BadInputs) {
    EXPECT_THROW(moes_parameters(10.0, e_steel, 2e-3, eta0, alpha, 0.0), Error);
    EXPECT_THROW(moes_parameters(10.0, e_steel, -2e-3, eta0, alpha, 1.0), Error);
    EXPECT_THROW(moes_parameters(std::nan(""), e_steel, 2e-3, eta0, alpha, 1.0), Error);
    EXPECT_THROW(alpha_bar(100.0, 10.0, 1.3), Error);
    EXPECT_THROW(lambda_parameter(-5.0, 1.0), Error);
}
