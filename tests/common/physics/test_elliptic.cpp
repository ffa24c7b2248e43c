#include "common/core/error.hpp"
#include "common/physics/elliptic.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using namespace common;

TEST(Elliptic, CircularLimit) {
    const auto ke = elliptic_ke(1.0);
    EXPECT_DOUBLE_EQ(ke.K, std::numbers::pi / 2);
    EXPECT_DOUBLE_EQ(ke.E, std::numbers::pi / 2);
}

TEST(Elliptic, ParameterHalfAgainstTabulated) {
    // m = 0.5 <=> kappa = sqrt(0.5); Abramowitz & Stegun table 17.1: K = 1.854074677301372, E
    // = 1.350643881047675
    const auto ke = elliptic_ke(std::sqrt(0.5));
    EXPECT_NEAR(ke.K, 1.854074677301372, 1e-14);
    EXPECT_NEAR(ke.E, 1.350643881047675, 3e-13);
}

TEST(Elliptic, MatchesStdWithModulusConvention) {
    for (double kappa : {0.03, 0.05, 0.1, 0.22, 0.5, 0.9, 0.999}) {
        const double k = std::sqrt(1.0 - kappa * kappa);
        const auto ke = elliptic_ke(kappa);
        EXPECT_NEAR(ke.K, std::comp_ellint_1(k), 1e-13 * ke.K) << kappa;
        EXPECT_NEAR(ke.E, std::comp_ellint_2(k), 3e-13) << kappa;
    }
}

TEST(Elliptic, RadiiRatioReferenceValues) {
    // docs/physics_conventions.md, Conventions: kappa = 0.22 -> D = 0.0983994; kappa = 0.05 -> D = 0.0085001
    EXPECT_NEAR(radii_ratio_from_ellipticity(0.22), 0.0983994, 5e-8);
    EXPECT_NEAR(radii_ratio_from_ellipticity(0.05), 0.0085001, 5e-8);
    EXPECT_DOUBLE_EQ(radii_ratio_from_ellipticity(1.0), 1.0);
}

TEST(Elliptic, EllipticityInverseRoundTrip) {
    EXPECT_NEAR(ellipticity_from_radii_ratio(0.0983994), 0.22, 1e-6);
    EXPECT_NEAR(ellipticity_from_radii_ratio(0.0085001), 0.05, 1e-6);
    for (double kappa : {0.01, 0.03, 0.07, 0.1, 0.18, 0.5, 0.8, 0.99}) {
        const double D = radii_ratio_from_ellipticity(kappa);
        EXPECT_NEAR(ellipticity_from_radii_ratio(D), kappa, 1e-12 * kappa) << kappa;
    }
    // Near kappa = 1, K - E and E - kappa^2 K cancel (~m/4): expect ~1e-16/m relative accuracy.
    EXPECT_NEAR(ellipticity_from_radii_ratio(radii_ratio_from_ellipticity(0.99999)), 0.99999, 1e-10);
    EXPECT_DOUBLE_EQ(ellipticity_from_radii_ratio(1.0), 1.0);
}

TEST(Elliptic, BadInputs) {
    EXPECT_THROW(elliptic_ke(1.2), Error);
    EXPECT_THROW(elliptic_ke(std::nan("")), Error);
    EXPECT_THROW(ellipticity_from_radii_ratio(-0.1), Error);
    EXPECT_THROW(ellipticity_from_radii_ratio(1.5), Error);
    try {
        elliptic_ke(1.2);
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "kappa = 1.2 is out of range [1e-12, 1]");
    }
}
