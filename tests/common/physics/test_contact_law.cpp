#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"
#include "common/physics/ehl_spring.hpp"
#include "common/physics/elliptic.hpp"
#include "common/physics/moes.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace common;

namespace {
const double e_steel = reduced_modulus(206e9, 0.3, 206e9, 0.3);
const Lubricant oil{0.1, 1e-8};
// 6202-like inner contact: kappa ~ 0.1
HertzGeometry inner() {
    return hertz_geometry(2.32e-3, 2.0e-2, e_steel);
}
} // namespace

TEST(ContactLaw, DryHertz) {
    const DryHertzLaw law(inner());
    EXPECT_EQ(law.evaluate(-1e-6, 0.0, 0.0).force, 0.0);
    EXPECT_EQ(law.evaluate(0.0, 0.0, 0.0).stiffness, 0.0);
    const double d = 4e-6;
    const ContactResponse r = law.evaluate(d, 0.1, 5.0);
    EXPECT_NEAR(r.force, hertz_load_from_approach(inner(), d), 1e-12 * r.force);
    EXPECT_EQ(r.damping, 0.0);
    const double h = 1e-11;
    EXPECT_NEAR(r.stiffness, (law.evaluate(d + h, 0, 0).force - law.evaluate(d - h, 0, 0).force) / (2 * h),
                1e-6 * r.stiffness);
}

TEST(ContactLaw, EhlFitRoundTripLoadApproach) {
    const EhlFitLaw law(inner(), oil);
    for (double us : {0.1, 2.0, 14.0}) {
        for (double f : {2.0, 30.0, 300.0}) {
            const double d = law.approach_from_load(f, us);
            const ContactResponse r = law.evaluate(d, 0.0, us);
            EXPECT_NEAR(r.force, f, 1e-10 * f) << us << " " << f;
        }
    }
}

TEST(ContactLaw, EhlFitStiffnessMatchesFiniteDifference) {
    const EhlFitLaw law(inner(), oil);
    for (double d : {-2e-7, 1e-7, 3e-6}) {
        const double us = 8.0;
        const ContactResponse r = law.evaluate(d, 0.0, us);
        const double h = 1e-12;
        const double fd = (law.evaluate(d + h, 0, us).force - law.evaluate(d - h, 0, us).force) / (2 * h);
        EXPECT_NEAR(r.stiffness, fd, 1e-5 * fd) << d;
    }
}

TEST(ContactLaw, EhlTendsToHertzForLargeM) {
    const EhlFitLaw law(inner(), oil);
    const DryHertzLaw dry(inner());
    const double d = 3e-6;
    // u_s = 1e-9 m/s gives M ~ 1e9: the fitted tail is Hertz to ~1e-5.
    const ContactResponse r = law.evaluate(d, 0.0, 1e-9);
    EXPECT_GT(r.M, 1e8);
    EXPECT_NEAR(r.force, dry.evaluate(d, 0, 0).force, 1e-4 * r.force);
    EXPECT_TRUE(r.flags & contact_flag_M_above_fit);
    // u_s = 0 is exactly dry
    EXPECT_EQ(law.evaluate(d, 0.0, 0.0).force, dry.evaluate(d, 0, 0).force);
    EXPECT_TRUE(law.evaluate(d, 0.0, 0.0).flags & contact_flag_dry_no_speed);
}

TEST(ContactLaw, EhlStiffnessVsDry) {
    // Figure 5 of the paper: stiffer than dry at equal approach, softer than dry at equal load.
    const EhlFitLaw law(inner(), oil);
    const DryHertzLaw dry(inner());
    const double us = 10.0;
    for (double d : {1e-6, 3e-6, 6e-6}) {
        const ContactResponse e = law.evaluate(d, 0, us);
        const ContactResponse h = dry.evaluate(d, 0, us);
        EXPECT_GT(e.force, h.force);
        EXPECT_GT(e.stiffness, h.stiffness);
    }
    for (double f : {10.0, 50.0, 200.0}) {
        const ContactResponse e = law.evaluate(law.approach_from_load(f, us), 0, us);
        const ContactResponse h = dry.evaluate(hertz_approach_from_load(inner(), f), 0, us);
        EXPECT_LT(e.stiffness, h.stiffness) << f;
    }
    // Lubricant stiffness at negative approach (film thicker than the Hertzian approach).
    EXPECT_GT(law.evaluate(-1e-7, 0, us).force, 0.0);
}

TEST(ContactLaw, EhlSpringMonotoneOverFitDomain) {
    // For every kappa of the fits and L in [0, 25], approach increases strictly with load for M in [5, 2000].
    for (double kappa : {1.0, 0.5, 0.22, 0.1, 0.05}) {
        const double D = radii_ratio_from_ellipticity(kappa);
        const HertzGeometry g = hertz_geometry(2e-3, 2e-3 / D, e_steel);
        const EhlFitLaw law(g, oil);
        for (double L : {0.5, 5.0, 12.0, 25.0}) {
            const double us = sum_velocity_from_moes_L(L, e_steel, g.Rx, oil.eta0, oil.alpha);
            double prev = -INFINITY;
            for (double M = 5.0; M <= 2000.0; M *= 1.25) {
                const double f = load_from_moes_M(M, e_steel, g.Rx, oil.eta0, us);
                const double d = law.approach_from_load(f, us);
                EXPECT_GT(d, prev) << kappa << " " << L << " " << M;
                prev = d;
                EXPECT_GT(law.evaluate(d, 0, us).stiffness, 0.0);
            }
        }
    }
}

TEST(ContactLaw, EhlDampingEq11) {
    const double D = 1.0;
    const HertzGeometry g = hertz_geometry(2e-3, 2e-3 / D, e_steel);
    const EhlFitLaw law(g, oil);
    const double L = 10.0;
    const double us = sum_velocity_from_moes_L(L, e_steel, g.Rx, oil.eta0, oil.alpha);
    const double f = load_from_moes_M(200.0, e_steel, g.Rx, oil.eta0, us);
    const ContactResponse r = law.evaluate(law.approach_from_load(f, us), 0.0, us);
    EXPECT_NEAR(r.M, 200.0, 1e-8);
    EXPECT_NEAR(r.L, 10.0, 1e-12);
    EXPECT_NEAR(damping_dimensionless(g, f, us, r.damping), 0.006551357146086357, 1e-12);
    EXPECT_FALSE(r.flags & contact_flag_damping_noncircular);
    EXPECT_NEAR(r.total_force(1e-3), r.force + r.damping * 1e-3, 1e-12);
    const EhlFitLaw law_i(inner(), oil);
    EXPECT_TRUE(law_i.evaluate(1e-6, 0, us).flags & contact_flag_damping_noncircular);
}

TEST(ContactLaw, DimensionlessSpringEq10) {
    // At Delta = Delta_inf(M, L) the dimensionless force is exactly 1.
    for (double kappa : {1.0, 0.22, 0.07}) {
        const double M = 150, L = 8;
        const double d = delta_inf_fit(M, L, kappa).value;
        const DimensionlessSpring s = ehl_fit_dimensionless_force(d, M, L, kappa);
        EXPECT_NEAR(s.I, 1.0, 1e-12);
        const double h = 1e-6;
        const double fd = (ehl_fit_dimensionless_force(d + h, M, L, kappa).I -
                           ehl_fit_dimensionless_force(d - h, M, L, kappa).I) /
                          (2 * h);
        EXPECT_NEAR(s.dI_dDelta, fd, 1e-6 * fd);
    }
}

TEST(ContactLaw, SpringInversionConvergesInFewEvaluations) {
    // Dimensionless spring with Delta_inf = 1 - p M^q: Newton from the dry load converges quadratically; a
    // converged iterate must not be bisected away (it once took ~50 evaluations when the last Newton step
    // rounded onto the bracket end).
    const double p = 2.0, q = -0.4;
    int worst = 0;
    for (double M : {5.0, 20.0, 72.0, 125.0, 213.0, 1000.0, 5000.0})
        for (double I : {0.3, 0.9, 1.0, 1.1, 3.0}) {
            const double d_inf = 1.0 - p * std::pow(M * I, q);
            const double target = d_inf * std::cbrt(I * I);
            int calls = 0;
            const SpringSolution s = solve_ehl_spring(target, M, 1.0, [&](double m) {
                ++calls;
                return DeltaInfSample{1.0 - p * std::pow(m, q), -q * p * std::pow(m, q)};
            });
            EXPECT_NEAR(s.force, I, 1e-12 * I) << "M " << M << " I " << I;
            worst = std::max(worst, calls);
        }
    EXPECT_LE(worst, 12);
}

TEST(ContactLaw, BadInputs) {
    const EhlFitLaw law(inner(), oil);
    EXPECT_THROW(law.evaluate(std::nan(""), 0, 1.0), Error);
    EXPECT_THROW(law.evaluate(1e-6, 0, -1.0), Error);
    // L > 25: very high speed
    EXPECT_THROW(law.evaluate(1e-6, 0, 1e4), Error);
    // kappa below the fits' range
    const HertzGeometry thin = hertz_geometry(1e-3, 1.0, e_steel);
    EXPECT_THROW(EhlFitLaw(thin, oil), Error);
    EXPECT_THROW(EhlFitLaw(inner(), Lubricant{-1.0, 1e-8}), Error);
}
