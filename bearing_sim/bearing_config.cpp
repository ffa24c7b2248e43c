#include "bearing_sim/bearing_config.hpp"

#include "common/error.hpp"

#include <cmath>

namespace bearing {

using common::Error;

double BearingGeometry::free_contact_angle() const {
    const double c = 1.0 - radial_clearance / (2.0 * centre_distance());
    return std::acos(c);
}

std::vector<double> SpeedSweep::speeds() const {
    std::vector<double> s;
    if (points == 1) return {min_rpm};
    for (int i = 0; i < points; ++i) s.push_back(min_rpm + (max_rpm - min_rpm) * i / (points - 1));
    return s;
}

const common::ConfigSchema& bearing_schema() {
    static const common::ConfigSchema schema = [] {
        common::ConfigSchema s;
        constexpr double inf = INFINITY;
        s.string("name", "bearing", "name of the case, recorded in outputs");

        s.integer("geometry.balls", std::nullopt, "number of balls Z", 3, 100);
        s.real("geometry.ball_diameter", std::nullopt, "m", "ball diameter D", 0.0, 1.0, true);
        s.real("geometry.pitch_diameter", std::nullopt, "m", "pitch diameter d_m", 0.0, 10.0, true);
        s.real("geometry.inner_conformity", std::nullopt, "", "inner groove radius / ball diameter f_i (> 0.5)",
               0.5, 1.0, true);
        s.real("geometry.outer_conformity", std::nullopt, "", "outer groove radius / ball diameter f_o (> 0.5)",
               0.5, 1.0, true);
        s.real("geometry.radial_clearance", std::nullopt, "m",
               "radial internal clearance P_d (total radial play, = diametral clearance)", 0.0, 1e-3, true);
        s.real("geometry.bore", std::nullopt, "m", "inner-ring bore diameter", 0.0, 10.0, true);
        s.real("geometry.outer_diameter", std::nullopt, "m", "outer-ring outside diameter", 0.0, 10.0, true);
        s.real("geometry.width", std::nullopt, "m", "ring width", 0.0, 10.0, true);
        s.real("geometry.outer_shoulder_diameter", std::nullopt, "m", "outer-ring land (shoulder) diameter", 0.0,
               10.0, true);

        s.real("materials.ball_youngs_modulus", 206e9, "Pa", "ball Young's modulus", 0.0, inf, true);
        s.real("materials.ball_poisson", 0.3, "", "ball Poisson ratio", 0.0, 0.5);
        s.real("materials.ball_density", 7800.0, "kg/m^3", "ball density", 0.0, inf, true);
        s.real("materials.ring_youngs_modulus", 206e9, "Pa", "ring Young's modulus", 0.0, inf, true);
        s.real("materials.ring_poisson", 0.3, "", "ring Poisson ratio", 0.0, 0.5);
        s.real("materials.ring_density", 7800.0, "kg/m^3", "ring density", 0.0, inf, true);

        s.real("lubricant.eta0", 0.1, "Pa s", "viscosity at ambient pressure eta0", 0.0, inf, true);
        s.real("lubricant.alpha", 1e-8, "1/Pa", "pressure-viscosity coefficient alpha", 0.0, 1e-6);
        s.string("lubricant.viscosity", "roelands", "viscosity-pressure law", {"roelands", "barus"});
        s.string("lubricant.density", "dowson-higginson", "density-pressure law",
                 {"dowson-higginson", "incompressible"});
        s.real("lubricant.z", common::roelands_z_default, "", "Roelands pressure-viscosity index z", 0.0, 2.0, true);
        s.real("lubricant.p0", common::roelands_p0_default, "Pa", "Roelands reference pressure p0", 0.0, inf, true);

        s.real("operating.shaft_speed", 0.0, "rpm", "inner-ring (shaft) speed; the outer ring does not rotate", 0.0,
               1e5);
        s.real("operating.axial_load", std::nullopt, "N", "axial load F_z on the outer ring", 0.0, 1e6, true);
        s.real("operating.radial_load", 0.0, "N", "radial load F_x on the outer ring", 0.0, 1e6);
        s.boolean("operating.centrifugal", true, "include the centrifugal force of the balls");

        s.string("contact.model", "ehl-fit",
                 "contact law: dry (Hertz), ehl-fit (paper's corrected fits), ehl-table (HDF5 table)",
                 {"dry", "ehl-fit", "ehl-table"});
        s.string("contact.table", "", "path of the ehl_tables HDF5 table (contact.model = ehl-table)");
        s.string("contact.damping", "eq11",
                 "contact damping: none, eq11 (paper's fit), table (from the table), fixed (contact.damping_value)",
                 {"none", "eq11", "table", "fixed"});
        s.real("contact.damping_value", 100.0, "N s/m", "viscous damping per contact for contact.damping = fixed",
               0.0, 1e7);

        s.real("sweep.speed_min", 0.0, "rpm", "lowest shaft speed of speed sweeps", 0.0, 1e5);
        s.real("sweep.speed_max", 12000.0, "rpm", "highest shaft speed of speed sweeps", 0.0, 1e5);
        s.integer("sweep.points", 13, "number of speeds in sweeps (evenly spaced)", 1, 10000);

        s.string("ring.model", "flexible", "outer ring: flexible (FE + CMS, the paper's model) or rigid",
                 {"flexible", "rigid"});
        s.integer("ring.radial_elements", 4, "Q9 elements through the ring wall", 1, 64);
        s.integer("ring.groove_elements", 8, "Q9 elements across the raceway arc", 1, 128);
        s.integer("ring.land_elements", 5, "Q9 elements along each shoulder", 1, 64);
        s.real("ring.land_grading", 1.5, "", "element length ratio side face / groove edge on the shoulders", 0.0,
               100.0, true);
        s.integer("cms.n_fourier", 8, "circumferential harmonics 0..N_f of the raceway interface functions (eqs 17-18)",
                  1, 64);
        s.integer("cms.n_chebyshev", 1, "Chebyshev orders 0..N_c across the groove (eqs 17-18)", 1, 16);
        s.integer("cms.modes_per_harmonic", 2, "fixed-interface normal modes kept per harmonic and type", 0, 200);
        s.real("cms.f_cut", 0.0, "Hz", "also keep every fixed-interface mode below this frequency (0: none)", 0.0,
               1e7);

        s.boolean("analysis.static", true, "bearing_sim run: static equilibrium");
        s.boolean("analysis.modes", true, "bearing_sim run: eigenfrequencies at operating.shaft_speed");
        s.boolean("analysis.sweep", true, "bearing_sim run: speed sweep (Figures 10-12)");
        s.real("analysis.max_frequency", 20000.0, "Hz", "highest natural frequency reported", 0.0, 1e7, true);

        s.string("output.directory", "results/bearing", "directory for result files (created if missing)");
        return s;
    }();
    return schema;
}

std::string to_string(ContactModel m) {
    switch (m) {
    case ContactModel::dry: return "dry";
    case ContactModel::ehl_fit: return "ehl-fit";
    case ContactModel::ehl_table: return "ehl-table";
    }
    return "?";
}

std::string to_string(ContactDamping d) {
    switch (d) {
    case ContactDamping::none: return "none";
    case ContactDamping::eq11: return "eq11";
    case ContactDamping::table: return "table";
    case ContactDamping::fixed: return "fixed";
    }
    return "?";
}

namespace {

BearingConfig build(common::Config cfg) {
    BearingConfig b;
    b.name = cfg.string("name");
    BearingGeometry& g = b.geometry;
    g.balls = static_cast<int>(cfg.integer("geometry.balls"));
    g.ball_diameter = cfg.real("geometry.ball_diameter");
    g.pitch_diameter = cfg.real("geometry.pitch_diameter");
    g.inner_conformity = cfg.real("geometry.inner_conformity");
    g.outer_conformity = cfg.real("geometry.outer_conformity");
    g.radial_clearance = cfg.real("geometry.radial_clearance");
    g.bore = cfg.real("geometry.bore");
    g.outer_diameter = cfg.real("geometry.outer_diameter");
    g.width = cfg.real("geometry.width");
    g.outer_shoulder_diameter = cfg.real("geometry.outer_shoulder_diameter");

    // Impossible geometry.
    if (g.ball_diameter >= 0.5 * g.pitch_diameter)
        cfg.fail("geometry.ball_diameter", "must be smaller than half the pitch diameter");
    if (g.bore >= g.inner_groove_diameter())
        cfg.fail("geometry.bore", "must be smaller than the inner groove diameter d_m - D - P_d/2 = " +
                                      common::format_value(g.inner_groove_diameter()) + " m");
    if (g.outer_diameter <= g.outer_groove_diameter())
        cfg.fail("geometry.outer_diameter", "must exceed the outer groove diameter d_m + D + P_d/2 = " +
                                                common::format_value(g.outer_groove_diameter()) + " m");
    if (g.outer_shoulder_diameter >= g.outer_groove_diameter() || g.outer_shoulder_diameter <= g.pitch_diameter)
        cfg.fail("geometry.outer_shoulder_diameter",
                 "must lie between the pitch diameter and the outer groove diameter " +
                     common::format_value(g.outer_groove_diameter()) + " m");
    const double rg = g.outer_conformity * g.ball_diameter;
    const double depth = 0.5 * (g.outer_groove_diameter() - g.outer_shoulder_diameter);
    if (depth >= rg)
        cfg.fail("geometry.outer_shoulder_diameter", "makes the groove deeper than its radius f_o D");
    const double half_groove = std::sqrt(rg * rg - (rg - depth) * (rg - depth));
    if (2.0 * half_groove >= g.width)
        cfg.fail("geometry.width", "is narrower than the outer raceway groove (" +
                                       common::format_value(2.0 * half_groove) + " m)");
    if (g.radial_clearance >= 2.0 * g.centre_distance())
        cfg.fail("geometry.radial_clearance", "exceeds 2 (f_i + f_o - 1) D: the balls can never touch both grooves");

    Materials& m = b.materials;
    m.ball_youngs_modulus = cfg.real("materials.ball_youngs_modulus");
    m.ball_poisson = cfg.real("materials.ball_poisson");
    m.ball_density = cfg.real("materials.ball_density");
    m.ring_youngs_modulus = cfg.real("materials.ring_youngs_modulus");
    m.ring_poisson = cfg.real("materials.ring_poisson");
    m.ring_density = cfg.real("materials.ring_density");

    common::Lubricant& l = b.lubricant;
    l.eta0 = cfg.real("lubricant.eta0");
    l.alpha = cfg.real("lubricant.alpha");
    l.viscosity = common::parse_viscosity_model(cfg.string("lubricant.viscosity"), "lubricant.viscosity");
    l.density = common::parse_density_model(cfg.string("lubricant.density"), "lubricant.density");
    l.z = cfg.real("lubricant.z");
    l.p0 = cfg.real("lubricant.p0");

    OperatingPoint& o = b.operating;
    o.shaft_speed_rpm = cfg.real("operating.shaft_speed");
    o.axial_load = cfg.real("operating.axial_load");
    o.radial_load = cfg.real("operating.radial_load");
    o.centrifugal = cfg.boolean("operating.centrifugal");

    ContactSettings& c = b.contact;
    const std::string model = cfg.string("contact.model");
    c.model = model == "dry" ? ContactModel::dry : model == "ehl-fit" ? ContactModel::ehl_fit : ContactModel::ehl_table;
    c.table_path = cfg.string("contact.table");
    const std::string damping = cfg.string("contact.damping");
    c.damping = damping == "none"   ? ContactDamping::none
                : damping == "eq11" ? ContactDamping::eq11
                : damping == "table" ? ContactDamping::table
                                     : ContactDamping::fixed;
    c.fixed_damping = cfg.real("contact.damping_value");
    if (c.model == ContactModel::ehl_table) {
        if (c.table_path.empty()) cfg.fail("contact.table", "is required when contact.model = ehl-table");
        std::filesystem::path p = c.table_path;
        if (p.is_relative() && !cfg.source().empty() && !std::filesystem::exists(p)) {
            const auto beside = std::filesystem::path(cfg.source()).parent_path() / p;
            if (std::filesystem::exists(beside)) p = beside;
        }
        if (!std::filesystem::exists(p)) cfg.fail("contact.table", "file does not exist");
        c.table_path = p.string();
    }
    if (c.damping == ContactDamping::table && c.model != ContactModel::ehl_table)
        cfg.fail("contact.damping", "= table needs contact.model = ehl-table");

    SpeedSweep& s = b.sweep;
    s.min_rpm = cfg.real("sweep.speed_min");
    s.max_rpm = cfg.real("sweep.speed_max");
    s.points = static_cast<int>(cfg.integer("sweep.points"));
    if (s.max_rpm < s.min_rpm) cfg.fail("sweep.speed_max", "must be >= sweep.speed_min");

    RingSettings& r = b.ring;
    r.model = cfg.string("ring.model") == "rigid" ? RingModel::rigid : RingModel::flexible;
    r.mesh.radial_elements = static_cast<int>(cfg.integer("ring.radial_elements"));
    r.mesh.groove_elements = static_cast<int>(cfg.integer("ring.groove_elements"));
    r.mesh.land_elements = static_cast<int>(cfg.integer("ring.land_elements"));
    r.mesh.land_grading = cfg.real("ring.land_grading");
    r.cms.n_fourier = static_cast<int>(cfg.integer("cms.n_fourier"));
    r.cms.n_chebyshev = static_cast<int>(cfg.integer("cms.n_chebyshev"));
    r.cms.modes_per_harmonic = static_cast<int>(cfg.integer("cms.modes_per_harmonic"));
    r.cms.f_cut_hz = cfg.real("cms.f_cut");

    AnalysisSettings& an = b.analysis;
    an.statics = cfg.boolean("analysis.static");
    an.modes = cfg.boolean("analysis.modes");
    an.sweep = cfg.boolean("analysis.sweep");
    an.max_frequency_hz = cfg.real("analysis.max_frequency");

    b.output_directory = cfg.string("output.directory");
    if (b.output_directory.empty()) cfg.fail("output.directory", "must not be empty");
    b.effective_toml = cfg.to_toml();
    b.raw = std::move(cfg);
    return b;
}

} // namespace

BearingConfig load_bearing_config(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    return build(common::parse_config_file(bearing_schema(), path, overrides));
}

BearingConfig parse_bearing_config(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& overrides) {
    return build(common::parse_config_string(bearing_schema(), text, source_name, overrides));
}

} // namespace bearing
