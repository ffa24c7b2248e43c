#include "bearing_sim/config/bearing_config.hpp"
#include "common/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>

using namespace bearing;

namespace {
const std::string reference = std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml";

/// `key=value` with the value to full precision.
std::string set(const std::string& key, double value) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s=%.17g", key.c_str(), value);
    return buf;
}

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
    // groove bottom diameter = d_m + D + P_d/2 (docs/physics_conventions.md, Reference bearing 6202)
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
    EXPECT_EQ(c.overrides, (std::vector<std::string>{"operating.axial_load=100", "contact.model=dry"}));
}

TEST(BearingConfig, EffectiveConfigRunsFromAnyDirectory) {
    // The reference config names its table relative to itself; the effective config names it absolutely,
    // so that an output's effective_config.toml can be run again from anywhere.
    const BearingConfig c = load_bearing_config(reference);
    ASSERT_EQ(c.contact.model, ContactModel::ehl_table);
    const std::string abs =
        std::filesystem::absolute(std::string(EHLB_SOURCE_DIR) + "/configs/tables/ehl_default.h5")
            .lexically_normal()
            .string();
    EXPECT_NE(c.effective_toml.find("table = \"" + abs + "\""), std::string::npos) << c.effective_toml;
    const BearingConfig again = parse_bearing_config(c.effective_toml, "effective.toml");
    EXPECT_EQ(again.effective_toml, c.effective_toml);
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

TEST(BearingConfig, BallsMustFitOnThePitchCircle) {
    // 6202: D = 5.953 mm on d_m = 25 mm; d_m sin(pi/Z) > D holds up to Z = 13 (chord 5.97 mm), not for 14
    // (5.56 mm).
    EXPECT_EQ(error_of({"geometry.balls=13"}), "");
    const std::string e = error_of({"geometry.balls=14"});
    EXPECT_NE(e.find("--set: geometry.balls = 14: "), std::string::npos) << e;
    EXPECT_NE(e.find("at most 13 balls fit"), std::string::npos) << e;
    EXPECT_NE(error_of({"geometry.balls=9", "geometry.pitch_diameter=16e-3", "geometry.bore=9e-3",
                        "geometry.outer_shoulder_diameter=20e-3", "geometry.outer_diameter=26e-3"})
                  .find("at most 8 balls fit"),
              std::string::npos);
}

TEST(BearingConfig, FreeContactMustLieOnTheOuterRaceway) {
    // The unloaded contact at the free contact angle (cos a0 = 1 - P_d/(2 A0)) must lie inside the groove
    // (a0 < asin(z0/(f_o D)), z0 the groove half-width at the shoulders). For the 6202 the edge angle is
    // ~24.8 deg, reached at P_d ~ 54.8 um.
    const std::string e = error_of({"geometry.radial_clearance=60e-6"});
    EXPECT_NE(
        e.find("geometry.radial_clearance = 6e-05: puts the unloaded outer contact beyond the groove edge"),
        std::string::npos)
        << e;
    const auto at = e.find("must be below ");
    ASSERT_NE(at, std::string::npos) << e;
    const double max_clearance = std::stod(e.substr(at + 14));
    EXPECT_GT(max_clearance, 50e-6);
    EXPECT_LT(max_clearance, 60e-6);
    EXPECT_EQ(error_of({set("geometry.radial_clearance", 0.999 * max_clearance)}), "");
    EXPECT_NE(
        error_of({set("geometry.radial_clearance", 1.001 * max_clearance)}).find("beyond the groove edge"),
        std::string::npos);
    // A shallow groove (shoulder close to the groove bottom) does the same at the default clearance.
    EXPECT_NE(error_of({"geometry.outer_shoulder_diameter=30.9e-3"}).find("beyond the groove edge"),
              std::string::npos);
}

TEST(BearingConfig, OuterConformityBelowOne) {
    // The outer ring section needs f_o < 1; the error must come from the config, naming the key.
    EXPECT_NE(
        error_of({"geometry.outer_conformity=1.0"}).find("geometry.outer_conformity = 1.0: must be < 1"),
        std::string::npos);
    EXPECT_EQ(error_of({"geometry.outer_conformity=0.99"}), "");
    EXPECT_EQ(error_of({"geometry.inner_conformity=1.0"}), ""); // the inner groove has no such limit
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
