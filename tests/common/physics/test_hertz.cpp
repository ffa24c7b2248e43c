#include "common/core/error.hpp"
#include "common/physics/hertz.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace common;

namespace {
const double e_steel = reduced_modulus(206e9, 0.3, 206e9, 0.3);
}

TEST(Hertz, ReducedModulusSteel) {
    EXPECT_NEAR(e_steel, 206e9 / 0.91, 1e-3);
}

TEST(Hertz, CircularClosedForm) {
    // Ball of radius r on a flat: classic Hertz with R_eff = r, 1/E* = 2/E':
    // a = (3 F r/(4 E*))^(1/3), delta = a^2/r, p0 = 3F/(2 pi a^2). The paper's R = r/2.
    const double r = 0.01;
    const double F = 100.0;
    const double e_star = e_steel / 2.0;
    const double a_ref = std::cbrt(3.0 * F * r / (4.0 * e_star));
    const double delta_ref = a_ref * a_ref / r;
    const double p0_ref = 3.0 * F / (2.0 * std::numbers::pi * a_ref * a_ref);

    const HertzGeometry g = hertz_geometry(r, r, e_steel);
    EXPECT_DOUBLE_EQ(g.kappa, 1.0);
    EXPECT_DOUBLE_EQ(g.R, r / 2.0);
    const HertzContact c = hertz_contact(g, F);
    EXPECT_NEAR(c.a, a_ref, 1e-12 * a_ref);
    EXPECT_NEAR(c.b, a_ref, 1e-12 * a_ref);
    EXPECT_NEAR(c.approach, delta_ref, 1e-12 * delta_ref);
    EXPECT_NEAR(c.p_h, p0_ref, 1e-9 * p0_ref);
    // p_h = E' a/(4 R E) (docs/physics_conventions.md, Conventions)
    EXPECT_NEAR(c.p_h, e_steel * c.a / (4.0 * g.R * g.E), 1e-9 * p0_ref);
    // Numbers: a = 0.187826 mm, delta = 3.52785 um, p0 = 1.35342 GPa
    EXPECT_NEAR(c.a, 1.87826e-4, 1e-9);
    EXPECT_NEAR(c.approach, 3.52785e-6, 1e-11);
    EXPECT_NEAR(c.p_h, 1.35342e9, 1e4);
}

TEST(Hertz, EllipticalKappaFromRadii) {
    // Rx/Ry = 0.0983994 is kappa = 0.22 (docs/physics_conventions.md, Conventions); check a and b against the
    // closed-form semi-axes.
    const double Rx = 2e-3;
    const double Ry = Rx / 0.0983994;
    const HertzGeometry g = hertz_geometry(Rx, Ry, e_steel);
    EXPECT_NEAR(g.kappa, 0.22, 2e-7);
    const HertzContact c = hertz_contact(g, 50.0);
    EXPECT_NEAR(c.b * g.kappa, c.a, 1e-15);
    EXPECT_NEAR(c.p_h, 3.0 * 50.0 / (2.0 * std::numbers::pi * c.a * c.b), 1e-6 * c.p_h);
    EXPECT_NEAR(c.p_h, e_steel * c.a / (4.0 * g.R * g.E), 1e-9 * c.p_h);
}

TEST(Hertz, LoadApproachRoundTrip) {
    const HertzGeometry g = hertz_geometry(2.3e-3, 2.9e-2, e_steel);
    for (double f : {1e-3, 0.5, 25.0, 600.0, 1e4}) {
        const double d = hertz_approach_from_load(g, f);
        EXPECT_NEAR(hertz_load_from_approach(g, d), f, 1e-10 * f);
        EXPECT_NEAR(hertz_contact(g, f).approach, d, 1e-12 * d);
    }
    EXPECT_EQ(hertz_load_from_approach(g, -1e-6), 0.0);
    EXPECT_EQ(hertz_load_from_approach(g, 0.0), 0.0);
}

TEST(Hertz, StiffnessMatchesFiniteDifference) {
    const HertzGeometry g = hertz_geometry(2.3e-3, 2.9e-2, e_steel);
    const double f = 30.0;
    const HertzContact c = hertz_contact(g, f);
    const double h = 1e-5 * c.approach;
    const double fd =
        (hertz_load_from_approach(g, c.approach + h) - hertz_load_from_approach(g, c.approach - h)) / (2 * h);
    EXPECT_NEAR(c.stiffness, fd, 1e-7 * fd);
}

TEST(Hertz, BadInputs) {
    EXPECT_THROW(hertz_geometry(-1e-3, 1e-2, e_steel), Error);
    EXPECT_THROW(hertz_geometry(1e-3, std::nan(""), e_steel), Error);
    EXPECT_THROW(hertz_geometry(2e-2, 1e-2, e_steel), Error); // kappa > 1
    EXPECT_THROW(hertz_geometry(1e-3, 1e-2, 0.0), Error);
    const HertzGeometry g = hertz_geometry(1e-3, 1e-2, e_steel);
    EXPECT_THROW(hertz_contact(g, -1.0), Error);
    EXPECT_THROW(hertz_load_from_approach(g, INFINITY), Error);
    try {
        hertz_geometry(-1e-3, 1e-2, e_steel);
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "Rx = -0.001 m must be > 0");
    }
}
