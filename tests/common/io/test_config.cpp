#include "common/core/error.hpp"
#include "common/io/config.hpp"

#include <gtest/gtest.h>
#include <string>

using namespace common;

namespace {

ConfigSchema schema() {
    ConfigSchema s;
    s.string("name", "test", "case name");
    s.real("geometry.ball_diameter", std::nullopt, "m", "ball diameter", 0.0, 1.0, true);
    s.integer("geometry.balls", 8, "number of balls", 3, 100);
    s.boolean("options.centrifugal", true, "include centrifugal force");
    s.string("contact.model", "dry", "contact law", {"dry", "ehl-fit", "ehl-table"});
    s.real_list("sweep.speeds", std::vector<double>{0.0, 1000.0}, "rpm", "shaft speeds", 0.0, 1e5);
    return s;
}

std::string message(const ConfigSchema& s, const std::string& text, std::vector<std::string> ov = {}) {
    try {
        parse_config_string(s, text, "case.toml", ov);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(Config, ParsesValuesAndDefaults) {
    const ConfigSchema s = schema();
    const Config c = parse_config_string(s, "[geometry]\nball_diameter = 5.953e-3\n", "case.toml");
    EXPECT_DOUBLE_EQ(c.real("geometry.ball_diameter"), 5.953e-3);
    EXPECT_EQ(c.integer("geometry.balls"), 8);
    EXPECT_TRUE(c.boolean("options.centrifugal"));
    EXPECT_EQ(c.string("contact.model"), "dry");
    EXPECT_EQ(c.real_list("sweep.speeds").size(), 2u);
    EXPECT_EQ(c.where("geometry.ball_diameter"), "case.toml:2:1");
    EXPECT_EQ(c.where("geometry.balls"), "default");
    EXPECT_TRUE(c.given("geometry.ball_diameter"));
    EXPECT_FALSE(c.given("geometry.balls"));
}

TEST(Config, IntegerAcceptedForReal) {
    const ConfigSchema s = schema();
    const Config c = parse_config_string(s, "geometry.ball_diameter = 1\n", "x");
    EXPECT_DOUBLE_EQ(c.real("geometry.ball_diameter"), 1.0);
}

TEST(Config, ErrorsNameKeyAndPosition) {
    const ConfigSchema s = schema();
    EXPECT_EQ(message(s, "[geometry]\nball_diameter = 5e-3\nbal = 3\n"),
              "case.toml:3:1: unknown key 'geometry.bal' (did you mean 'geometry.balls'?)");
    EXPECT_EQ(message(s, "[geometry]\nball_diameter = \"big\"\n"),
              "case.toml:2:1: geometry.ball_diameter: expected a number, got a string");
    EXPECT_EQ(message(s, "[geometry]\nballs = 8\n"),
              "case.toml: missing required key 'geometry.ball_diameter' (ball diameter)");
    EXPECT_EQ(message(s, "[geometry]\nball_diameter = -5e-3\n"),
              "case.toml:2:1: geometry.ball_diameter = -0.005 m is out of range (must be > 0 and <= 1)");
    EXPECT_EQ(message(s, "[geometry]\nball_diameter = nan\n"),
              "case.toml:2:1: geometry.ball_diameter = nan m is not a finite number");
    EXPECT_EQ(message(s, "[geometry]\nball_diameter = inf\n"),
              "case.toml:2:1: geometry.ball_diameter = inf m is not a finite number");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\n[contact]\nmodel = \"wet\"\n"),
              "case.toml:3:1: contact.model = \"wet\" is not one of: dry ehl-fit ehl-table");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\n[sweeps]\nspeeds = [1]\n"),
              "case.toml:2:2: unknown section 'sweeps' (did you mean 'sweep'?)");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\nsweep.speeds = [1, -2]\n"),
              "case.toml:2:7: sweep.speeds = [1, -2] rpm has entry -2 that is out of range (must be >= 0 and "
              "<= 1e+05)");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\ngeometry.balls = 2.5\n"),
              "case.toml:2:10: geometry.balls: expected an integer, got a number");
    const std::string syntax = message(s, "[geometry\nball_diameter = 1e-3\n");
    EXPECT_EQ(syntax.rfind("case.toml:1:", 0), 0u) << syntax;
    EXPECT_NE(syntax.find("TOML syntax error"), std::string::npos) << syntax;
}

TEST(Config, Overrides) {
    const ConfigSchema s = schema();
    const Config c = parse_config_string(s, "geometry.ball_diameter = 1e-3\n", "x",
                                         {"geometry.ball_diameter=2e-3", "contact.model=ehl-fit",
                                          "sweep.speeds=[10, 20, 30]", "options.centrifugal=false"});
    EXPECT_DOUBLE_EQ(c.real("geometry.ball_diameter"), 2e-3);
    EXPECT_EQ(c.where("geometry.ball_diameter"), "--set");
    EXPECT_EQ(c.string("contact.model"), "ehl-fit");
    EXPECT_EQ(c.real_list("sweep.speeds").size(), 3u);
    EXPECT_FALSE(c.boolean("options.centrifugal"));
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\n", {"geometry.bals=3"}),
              "--set geometry.bals: unknown key 'geometry.bals' (did you mean 'geometry.balls'?)");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\n", {"geometry.balls"}),
              "--set geometry.balls: expected key=value");
    EXPECT_EQ(message(s, "geometry.ball_diameter = 1e-3\n", {"contact.model=wet"}),
              "--set: contact.model = \"wet\" is not one of: dry ehl-fit ehl-table");
}

TEST(Config, EffectiveTomlRoundTrip) {
    const ConfigSchema s = schema();
    const Config c =
        parse_config_string(s, "geometry.ball_diameter = 1e-3\n", "x", {"sweep.speeds=[0, 5.5]"});
    const std::string text = c.to_toml();
    const Config d = parse_config_string(s, text, "effective");
    EXPECT_DOUBLE_EQ(d.real("geometry.ball_diameter"), 1e-3);
    EXPECT_EQ(d.real_list("sweep.speeds"), (std::vector<double>{0.0, 5.5}));
    EXPECT_EQ(d.string("name"), "test");
    EXPECT_NE(text.find("[geometry]"), std::string::npos);
    EXPECT_NE(s.describe().find("geometry.ball_diameter (number, m) REQUIRED, > 0 and <= 1"),
              std::string::npos);
}

TEST(Config, DefaultSchemaValuesAreValidated) {
    ConfigSchema s;
    EXPECT_THROW(s.real("x", -1.0, "m", "bad default", 0.0), Error);
    s.real("y", 1.0, "m", "ok");
    EXPECT_THROW(s.real("y", 1.0, "m", "duplicate"), Error);
}
