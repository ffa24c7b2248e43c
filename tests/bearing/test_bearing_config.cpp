#include "bearing_sim/bearing_config.hpp"
#include "common/error.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <string>

using namespace bearing;

namespace {
const std::string reference = std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml";

std::string error_of(const std::vector<std::string>& overrides) {
    try {
        load_bearing_config(reference, overrides);
    } catch (const common::Error& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(BearingConfig, ReferenceBearingLoads) {
    const BearingConfig c = load_bearing_config(reference);
    EXPECT_EQ(c.geometry.balls, 8);
    EXPECT_DOUBLE_EQ(c.geometry.ball_diameter, 5.953e-3);
    EXPECT_DOUBLE_EQ(c.operating.axial_load, 60.0);
    // NOTES.md 4: groove bottom diameter = d_m + D + P_d/2
    EXPECT_NEAR(c.geometry.outer_groove_diameter(), 25e-3 + 5.953e-3 + 5e-6, 1e-15);
    // free contact angle: cos a0 = 1 - P_d/(2 (f_i + f_o - 1) D)
    EXPECT_NEAR(std::cos(c.geometry.free_contact_angle()), 1.0 - 10e-6 / (2 * 0.05 * 5.953e-3), 1e-14);
    EXPECT_EQ(c.sweep.speeds().size(), 25u);
    EXPECT_DOUBLE_EQ(c.sweep.speeds().back(), 12000.0);
    EXPECT_NE(c.effective_toml.find("axial_load = 60.0"), std::string::npos);
}

TEST(BearingConfig, OverridesAreRecorded) {
    const BearingConfig c = load_bearing_config(reference, {"operating.axial_load=100", "contact.model=dry"});
    EXPECT_DOUBLE_EQ(c.operating.axial_load, 100.0);
    EXPECT_EQ(c.contact.model, ContactModel::dry);
    EXPECT_NE(c.effective_toml.find("axial_load = 100.0"), std::string::npos);
    EXPECT_EQ(c.raw.where("operating.axial_load"), "--set");
}

TEST(BearingConfig, ImpossibleGeometryNamesTheKey) {
    EXPECT_NE(error_of({"geometry.inner_conformity=0.49"}).find("geometry.inner_conformity = 0.49"),
              std::string::npos);
    EXPECT_NE(error_of({"geometry.radial_clearance=2e-3"}).find("geometry.radial_clearance"),
              std::string::npos);
    EXPECT_NE(error_of({"geometry.radial_clearance=7e-4"}).find("can never touch"), std::string::npos);
    EXPECT_NE(error_of({"geometry.outer_diameter=30e-3"}).find("geometry.outer_diameter"), std::string::npos);
    EXPECT_NE(error_of({"geometry.outer_shoulder_diameter=36e-3"}).find("geometry.outer_shoulder_diameter"),
              std::string::npos);
    EXPECT_NE(error_of({"geometry.ball_diameter=14e-3"}).find("half the pitch diameter"), std::string::npos);
    EXPECT_NE(error_of({"geometry.width=2e-3"}).find("narrower than the outer raceway groove"),
              std::string::npos);
    EXPECT_NE(error_of({"contact.model=ehl-table", "contact.table="}).find("contact.table"),
              std::string::npos);
    EXPECT_NE(error_of({"contact.model=ehl-table", "contact.table=/no/such/table.h5"}).find("does not exist"),
              std::string::npos);
    EXPECT_NE(error_of({"sweep.speed_min=100", "sweep.speed_max=50"}).find("sweep.speed_max"),
              std::string::npos);
    EXPECT_NE(error_of({"operating.axial_load=-1"}).find("operating.axial_load = -1"), std::string::npos);
    EXPECT_NE(error_of({"operating.axial_load=nan"}).find("not a finite number"), std::string::npos);
}

TEST(BearingConfig, PositionsInFileErrors) {
    try {
        parse_bearing_config("name = \"x\"\n[geometry]\nballs = 8\nball_diametre = 1e-3\n", "bad.toml");
        FAIL();
    } catch (const common::Error& e) {
        EXPECT_EQ(
            std::string(e.what()),
            "bad.toml:4:1: unknown key 'geometry.ball_diametre' (did you mean 'geometry.ball_diameter'?)");
    }
}
