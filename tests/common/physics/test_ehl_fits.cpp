#include "common/core/error.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/physics/film_formulas.hpp"
#include "common/physics/moes.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace common;

TEST(EhlFits, HandComputedValues) {
    // Values evaluated by hand (Python, independent of this code) from the corrected fits
    // (docs/physics_conventions.md, Corrected equations).
    EXPECT_NEAR(delta_inf_fit(200, 10, 1.0).value, 0.9223945644818068, 1e-13);
    EXPECT_NEAR(delta_inf_fit(200, 10, 0.22).value, 0.8006141807170583, 1e-13);
    EXPECT_NEAR(delta_inf_fit(200, 10, 0.05).value, 0.5916129262717578, 1e-13);
    EXPECT_NEAR(delta_inf_fit(1000, 2.5, 1.0).value, 0.9891276632703326, 1e-13);
    EXPECT_NEAR(delta_inf_fit(50, 25, 0.22).value, 0.1847717649714662, 1e-13);
    const PowerLaw k1 = delta_inf_fit_kappa_1(10);
    EXPECT_NEAR(k1.p, 4.50219887304876, 1e-12);
    EXPECT_NEAR(k1.q, -0.7664100588675687, 1e-14);
    const PowerLaw k005 = delta_inf_fit_kappa_005(10);
    EXPECT_NEAR(k005.p, 30.5, 1e-12);
    EXPECT_NEAR(k005.q, -0.8140823264092805, 1e-14);
    // eq 11: C(200, 10) = 0.0066 (docs/physics_conventions.md, Corrected equations)
    EXPECT_NEAR(eq11_damping(200, 10).value, 0.006551357146086357, 1e-15);
}

TEST(EhlFits, LnKappaInterpolation) {
    const double M = 300;
    const double L = 7;
    const double k_mid = std::sqrt(0.22 * 1.0); // halfway in ln(kappa)
    EXPECT_NEAR(delta_inf_fit(M, L, k_mid).value,
                0.5 * (delta_inf_fit(M, L, 0.22).value + delta_inf_fit(M, L, 1.0).value), 1e-14);
    const double k_low = std::sqrt(0.05 * 0.22);
    EXPECT_NEAR(delta_inf_fit(M, L, k_low).value,
                0.5 * (delta_inf_fit(M, L, 0.05).value + delta_inf_fit(M, L, 0.22).value), 1e-14);
}

TEST(EhlFits, DerivativeMatchesFiniteDifference) {
    for (double kappa : {1.0, 0.4, 0.1, 0.05}) {
        for (double M : {8.0, 120.0, 1500.0}) {
            const double L = 6.0;
            const double h = 1e-5;
            const double fd = (delta_inf_fit(M * std::exp(h), L, kappa).value -
                               delta_inf_fit(M * std::exp(-h), L, kappa).value) /
                              (2 * h);
            EXPECT_NEAR(delta_inf_fit(M, L, kappa).dlnM, fd, 1e-7 * std::fabs(fd) + 1e-12);
        }
    }
}

TEST(EhlFits, TendsToHertzAndIncreasesWithM) {
    for (double kappa : {1.0, 0.22, 0.05}) {
        for (double L : {0.0, 5.0, 10.0, 25.0}) {
            double prev = -1e300;
            for (double M = 5.0; M <= 2000.0; M *= 1.2) {
                const double d = delta_inf_fit(M, L, kappa).value;
                EXPECT_GT(d, prev);
                EXPECT_LT(d, 1.0);
                prev = d;
            }
            EXPECT_NEAR(delta_inf_fit(1e9, L, kappa, MRange::power_law).value, 1.0, 1e-4);
        }
    }
}

TEST(EhlFits, FilmConsistentWithNijenbanning) {
    // With near-Hertzian pressure 1 - Delta_inf ~ Hc in Hertzian units (docs/physics_conventions.md,
    // Validation formulas); the fits were made with Roelands + Dowson-Higginson, which gives films 10-20 %
    // thinner than the Barus/incompressible Nijenbanning formula. Independent check: the ratio lies in
    // [0.65, 1.0].
    for (double M : {50.0, 200.0, 1000.0}) {
        for (double L : {5.0, 10.0}) {
            const double hc = nijenbanning_central_film(M, L, 1.0) * moes_to_hertz_film_factor(M, 1.0);
            const double ratio = (1.0 - delta_inf_fit(M, L, 1.0).value) / hc;
            EXPECT_GT(ratio, 0.65) << M << " " << L;
            EXPECT_LT(ratio, 1.0) << M << " " << L;
        }
    }
}

TEST(EhlFits, OutOfDomain) {
    EXPECT_THROW(delta_inf_fit(2.0, 10, 1.0), Error);
    EXPECT_THROW(delta_inf_fit(5000.0, 10, 1.0), Error);
    EXPECT_NO_THROW(delta_inf_fit(5000.0, 10, 1.0, MRange::power_law));
    EXPECT_FALSE(delta_inf_fit(5000.0, 10, 1.0, MRange::power_law).in_domain);
    EXPECT_THROW(delta_inf_fit(100.0, 30, 1.0, MRange::power_law), Error);
    EXPECT_THROW(delta_inf_fit(100.0, -1, 1.0), Error);
    EXPECT_THROW(delta_inf_fit(100.0, 10, 0.03), Error);
    EXPECT_THROW(delta_inf_fit(100.0, 10, 1.2), Error);
    EXPECT_THROW(delta_inf_fit(std::nan(""), 10, 1.0), Error);
    EXPECT_THROW(eq11_damping(100.0, 60.0), Error);
    try {
        delta_inf_fit(100.0, 30, 1.0);
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "L = 30 is out of range [0, 25]");
    }
}

TEST(FilmFormulas, HamrockDowsonAgainstHandValue) {
    // Circular steel contact: U, G, W evaluated by hand.
    const double ep = 2.2637e11, Rx = 5e-3, f = 100.0, eta0 = 0.1, alpha = 1e-8, us = 2.0;
    const HamrockDowsonFilm h = hamrock_dowson_film(f, ep, Rx, 1.0, eta0, alpha, us);
    const double U = eta0 * 1.0 / (ep * Rx), G = alpha * ep, W = f / (ep * Rx * Rx);
    EXPECT_NEAR(h.hc / Rx,
                2.69 * std::pow(U, 0.67) * std::pow(G, 0.53) * std::pow(W, -0.067) *
                    (1 - 0.61 * std::exp(-0.73)),
                1e-15);
    EXPECT_GT(h.hc, h.hmin);
}
