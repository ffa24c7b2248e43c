#include "common/core/error.hpp"
#include "common/physics/lubricant.hpp"

#include <cmath>
#include <gtest/gtest.h>

using namespace common;

TEST(Lubricant, RoelandsReferenceValues) {
    const Lubricant lub{0.1, 1e-8};
    EXPECT_DOUBLE_EQ(viscosity_ratio(lub, 0.0), 1.0);
    // ln(eta/eta0) = (alpha p0/z)((1 + p/p0)^z - 1) at 1 GPa, by hand: 2.925373 * (6.102041^0.67 - 1)
    const double expected = std::exp(1e-8 * 1.96e8 / 0.67 * (std::pow(1.0 + 1e9 / 1.96e8, 0.67) - 1.0));
    EXPECT_NEAR(viscosity_ratio(lub, 1e9), expected, 1e-12 * expected);
    EXPECT_NEAR(std::log(viscosity_ratio(lub, 1e9)), 6.902275, 1e-6);
    // Low-pressure slope is alpha.
    const double h = 1.0;
    EXPECT_NEAR(std::log(viscosity_ratio(lub, h)) / h, 1e-8, 1e-14);
    // Roelands is below Barus at high pressure.
    Lubricant barus = lub;
    barus.viscosity = ViscosityModel::barus;
    EXPECT_NEAR(viscosity_ratio(barus, 1e9), std::exp(10.0), 1e-9 * std::exp(10.0));
    EXPECT_LT(viscosity_ratio(lub, 1e9), viscosity_ratio(barus, 1e9));
}

TEST(Lubricant, DowsonHigginson) {
    const Lubricant lub{0.1, 1e-8};
    EXPECT_DOUBLE_EQ(density_ratio(lub, 0.0), 1.0);
    EXPECT_NEAR(density_ratio(lub, 1e9), (5.9e8 + 1.34e9) / (5.9e8 + 1e9), 1e-15);
    EXPECT_NEAR(density_ratio(lub, 1e14), 1.34, 1e-5);
    Lubricant inc = lub;
    inc.density = DensityModel::incompressible;
    EXPECT_DOUBLE_EQ(density_ratio(inc, 1e9), 1.0);
}

TEST(Lubricant, ScaledMatchesDimensionalAndDerivatives) {
    const Lubricant lub{0.1, 1.7e-8};
    const double p_h = 1.1e9;
    const ScaledLubricant s = scale(lub, p_h);
    EXPECT_NEAR(s.alpha_bar, 1.7e-8 * 1.1e9, 1e-12);
    for (double P : {0.0, 0.3, 1.0, 1.4}) {
        EXPECT_NEAR(s.eta(P), viscosity_ratio(lub, P * p_h), 1e-12 * s.eta(P));
        EXPECT_NEAR(s.rho(P), density_ratio(lub, P * p_h), 1e-15);
        const double h = 1e-6;
        if (P > 0.0) {
            EXPECT_NEAR(s.dln_eta_dP(P), (s.ln_eta(P + h) - s.ln_eta(P - h)) / (2 * h),
                        1e-6 * s.dln_eta_dP(P));
            EXPECT_NEAR(s.drho_dP(P), (s.rho(P + h) - s.rho(P - h)) / (2 * h), 1e-8);
        }
    }
    // Negative (cavitated) pressure is treated as zero.
    EXPECT_DOUBLE_EQ(s.eta(-0.5), 1.0);
    EXPECT_DOUBLE_EQ(s.rho(-0.5), 1.0);
}

TEST(Lubricant, ClosureFixesPh) {
    const ScaledLubricant s =
        scale_with_closure(ViscosityModel::roelands, DensityModel::dowson_higginson, 22.0, 2.2e-8);
    EXPECT_NEAR(s.p_h, 1e9, 1e-3);
    EXPECT_NEAR(s.alpha_bar, 22.0, 1e-12);
}

TEST(Lubricant, ParseAndBadInputs) {
    EXPECT_EQ(parse_viscosity_model("barus"), ViscosityModel::barus);
    EXPECT_EQ(parse_density_model("dowson-higginson"), DensityModel::dowson_higginson);
    EXPECT_THROW(parse_viscosity_model("roeland"), Error);
    EXPECT_THROW(parse_density_model("dh"), Error);
    EXPECT_THROW(validate(Lubricant{-0.1, 1e-8}), Error);
    EXPECT_THROW(validate(Lubricant{0.1, std::nan("")}), Error);
    EXPECT_THROW(scale(Lubricant{0.1, 1e-8}, 0.0), Error);
}
