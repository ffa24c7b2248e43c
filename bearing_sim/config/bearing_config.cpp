#include "bearing_sim/config/bearing_config.hpp"

#include "common/core/error.hpp"

#include <cmath>
#include <numbers>

namespace bearing {

using common::Error;

double BearingGeometry::free_contact_angle() const {
    const double c = 1.0 - radial_clearance / (2.0 * centre_distance());
    return std::acos(c);
}

std::vector<double> SpeedSweep::speeds() const {
    std::vector<double> s;
    if (points == 1) return {min_rpm};
    for (int i = 0; i < points; ++i)
        s.push_back(min_rpm + (max_rpm - min_rpm) * i / (points - 1));
    return s;
}

namespace {

constexpr double inf = INFINITY;

/// [geometry]: dimensions of the bearing (required).
void add_geometry_keys(common::ConfigSchema& s) {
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
}

/// [materials]: elastic and inertial data of balls and rings.
void add_material_keys(common::ConfigSchema& s) {
    s.real("materials.ball_youngs_modulus", 206e9, "Pa", "ball Young's modulus", 0.0, inf, true);
    s.real("materials.ball_poisson", 0.3, "", "ball Poisson ratio", 0.0, 0.5);
    s.real("materials.ball_density", 7800.0, "kg/m^3", "ball density", 0.0, inf, true);
    s.real("materials.ring_youngs_modulus", 206e9, "Pa", "ring Young's modulus", 0.0, inf, true);
    s.real("materials.ring_poisson", 0.3, "", "ring Poisson ratio", 0.0, 0.5);
    s.real("materials.ring_density", 7800.0, "kg/m^3", "ring density", 0.0, inf, true);
}

/// [lubricant]: viscosity and density laws.
void add_lubricant_keys(common::ConfigSchema& s) {
    s.real("lubricant.eta0", 0.1, "Pa s", "viscosity at ambient pressure eta0", 0.0, inf, true);
    s.real("lubricant.alpha", 1e-8, "1/Pa", "pressure-viscosity coefficient alpha", 0.0, 1e-6);
    s.string("lubricant.viscosity", "roelands", "viscosity-pressure law", {"roelands", "barus"});
    s.string("lubricant.density", "dowson-higginson", "density-pressure law",
             {"dowson-higginson", "incompressible"});
    s.real("lubricant.z", common::roelands_z_default, "", "Roelands pressure-viscosity index z", 0.0, 2.0,
           true);
    s.real("lubricant.p0", common::roelands_p0_default, "Pa", "Roelands reference pressure p0", 0.0, inf,
           true);
}

/// [operating]: shaft speed and loads.
void add_operating_keys(common::ConfigSchema& s) {
    s.real("operating.shaft_speed", 0.0, "rpm", "inner-ring (shaft) speed; the outer ring does not rotate",
           0.0, 1e5);
    s.real("operating.axial_load", std::nullopt, "N", "axial load F_z on the outer ring", 0.0, 1e6, true);
    s.real("operating.radial_load", 0.0, "N", "radial load F_x on the outer ring", 0.0, 1e6);
    s.boolean("operating.centrifugal", true, "include the centrifugal force of the balls");
}

/// [contact]: contact law, damping and stiffness of the eigen-analyses.
void add_contact_keys(common::ConfigSchema& s) {
    s.string("contact.model", "ehl-fit",
             "contact law: dry (Hertz), ehl-fit (paper's corrected fits), ehl-table (HDF5 table)",
             {"dry", "ehl-fit", "ehl-table"});
    s.string("contact.table", "", "path of the ehl_tables HDF5 table (contact.model = ehl-table)");
    s.string("contact.damping", "eq11",
             "contact damping: none, eq11 (paper's fit), table (from the table), fixed "
             "(contact.damping_value)",
             {"none", "eq11", "table", "fixed"});
    s.real("contact.damping_value", 100.0, "N s/m", "viscous damping per contact for contact.damping = fixed",
           0.0, 1e7);
    s.string("contact.stiffness", "static",
             "contact stiffness of the eigen-analyses: static (df/d(delta) of the spring, as the paper) or "
             "dynamic (each mode at its own frequency with the contacts' k(w) from the table's "
             "impedance section; needs contact.model = ehl-table)",
             {"static", "dynamic"});
}

/// [sweep]: speeds of the speed sweeps.
void add_sweep_keys(common::ConfigSchema& s) {
    s.real("sweep.speed_min", 0.0, "rpm", "lowest shaft speed of speed sweeps", 0.0, 1e5);
    s.real("sweep.speed_max", 12000.0, "rpm", "highest shaft speed of speed sweeps", 0.0, 1e5);
    s.integer("sweep.points", 13, "number of speeds in sweeps (evenly spaced)", 1, 10000);
}

/// [ring] and [cms]: outer-ring model, mesh and CMS reduction sizes.
void add_ring_keys(common::ConfigSchema& s) {
    s.string("ring.model", "flexible", "outer ring: flexible (FE + CMS, the paper's model) or rigid",
             {"flexible", "rigid"});
    s.integer("ring.radial_elements", 4, "Q9 elements through the ring wall", 1, 64);
    s.integer("ring.groove_elements", 8, "Q9 elements across the raceway arc", 1, 128);
    s.integer("ring.land_elements", 5, "Q9 elements along each shoulder", 1, 64);
    s.real("ring.land_grading", 1.5, "", "element length ratio side face / groove edge on the shoulders", 0.0,
           100.0, true);
    s.integer("cms.n_fourier", 8,
              "circumferential harmonics 0..N_f of the raceway interface functions (eqs 17-18)", 1, 64);
    s.integer("cms.n_chebyshev", 1, "Chebyshev orders 0..N_c across the groove (eqs 17-18)", 1, 16);
    s.integer("cms.modes_per_harmonic", 2, "fixed-interface normal modes kept per harmonic and type", 0, 200);
    s.real("cms.f_cut", 0.0, "Hz", "also keep every fixed-interface mode below this frequency (0: none)", 0.0,
           1e7);
}

/// [analysis]: what `bearing_sim run` does, frequency range, modal damping.
void add_analysis_keys(common::ConfigSchema& s) {
    s.boolean("analysis.static", true, "bearing_sim run: static equilibrium");
    s.boolean("analysis.modes", true, "bearing_sim run: eigenfrequencies at operating.shaft_speed");
    s.boolean("analysis.sweep", true, "bearing_sim run: speed sweep (Figures 10-12)");
    s.real("analysis.max_frequency", 20000.0, "Hz", "highest natural frequency reported", 0.0, 1e7, true);
    s.string("analysis.modal_damping", "none",
             "modal damping ratios of the eigen-analysis (bearing_sim modes, run): none, constant (phi^T C "
             "phi / (2 omega) with the contact.damping dampers) or dynamic (the same with each contact's "
             "C(w) at the mode's own frequency from the table's impedance section; needs contact.model = "
             "ehl-table)",
             {"none", "constant", "dynamic"});
}

/// [transient]: bearing_sim transient (paper section 6.2).
void add_transient_keys(common::ConfigSchema& s) {
    s.real("transient.sample_rate", 200000.0, "Hz",
           "output sampling rate f_s of the time series and transfer functions", 0.0, 1e9, true);
    s.real("transient.duration", 0.5, "s", "simulated bearing time", 0.0, 1e4, true);
    s.integer("transient.substeps", 4,
              "Newmark steps per output sample, dt = 1/(f_s substeps) (period error ~ (2 pi f dt)^2/12; "
              "4 keeps "
              "the FRFs of the 6202 within ~1 % up to 20 kHz at f_s = 200 kHz)",
              1, 1000);
    s.real("transient.discard", 0.0, "s", "start-up time left out of the transfer functions", 0.0, 1e4);
    s.string("transient.excitation", "ball",
             "where the random force acts: ball (one rolling element, the paper) or "
             "ring (point force on the outer raceway)",
             {"ball", "ring"});
    s.integer("transient.ball", 1, "excited ball 1..Z (transient.excitation = ball)", 1, 100);
    s.real("transient.direction", 45.0, "deg",
           "force direction in the (radial, axial) plane: 0 = radially outward, 90 = axial (+z)", -180.0,
           180.0);
    s.real("transient.ring_angle", 0.0, "deg",
           "circumferential position of the ring force at the groove bottom (transient.excitation = ring)",
           -360.0, 360.0);
    s.real("transient.band_min", 100.0, "Hz", "lower edge of the random force spectrum", 0.0, 1e9);
    s.real("transient.band_max", 20000.0, "Hz", "upper edge of the random force spectrum (<= f_s/2)", 0.0,
           1e9, true);
    s.real("transient.amplitude", 1e-5, "N",
           "RMS of the random force; keep it small: the undamped ball rocking modes store energy ~ "
           "amplitude^2 x "
           "duration and feed the ring modes at twice their frequency through the second-order contact "
           "approach",
           0.0, 1e6, true);
    s.integer("transient.seed", 1, "seed of the random force (same seed, same force on every platform)", 0,
              9.0e15);
    s.integer("transient.segment", 32768,
              "Welch segment length in samples (resolution f_s/segment; a noise-free simulation needs "
              "resolution "
              "more than averages)",
              16, 1 << 26);
    s.real("transient.overlap", 0.5, "", "Welch segment overlap fraction", 0.0, 0.95);
    s.string("transient.window", "hann", "Welch window", {"hann", "rectangular"});
    s.string("transient.store", "all",
             "time series written to transient.h5: all (generalised and modal coordinates), modal, none",
             {"all", "modal", "none"});
    s.real("transient.residual_tolerance", 1e-4, "",
           "Newton convergence: residual inf-norm over the RMS of the random force (transient.amplitude)",
           0.0, 1.0, true);
    s.real("transient.increment_tolerance", 1e-6, "",
           "Newton convergence: next correction over the step's displacement increment", 0.0, 1e-2, true);
    s.integer("transient.max_iterations", 30, "Newton iterations per step before the run fails", 1, 1000);
    s.real("transient.refresh_ratio", 0.25, "",
           "modified Newton-Raphson: refresh the tangent when an iteration reduces the residual by less "
           "than this",
           0.0, 1.0, true);
    s.boolean("transient.contact_interpolation", true,
              "integrate with tabulated (cubic Hermite, accuracy-checked) copies of the lubricated "
              "contact laws");
    s.real("transient.search_width", 0.3, "",
           "half-width of the frequency window searched around each mode, relative to its frequency", 0.0,
           0.9, true);
}

} // namespace

const common::ConfigSchema& bearing_schema() {
    static const common::ConfigSchema schema = [] {
        common::ConfigSchema s;
        s.string("name", "bearing", "name of the case, recorded in outputs");
        add_geometry_keys(s);
        add_material_keys(s);
        add_lubricant_keys(s);
        add_operating_keys(s);
        add_contact_keys(s);
        add_sweep_keys(s);
        add_ring_keys(s);
        add_analysis_keys(s);
        s.string("output.directory", "results/bearing", "directory for result files (created if missing)");
        add_transient_keys(s);
        return s;
    }();
    return schema;
}

std::string to_string(ContactModel m) {
    switch (m) {
    case ContactModel::dry:
        return "dry";
    case ContactModel::ehl_fit:
        return "ehl-fit";
    case ContactModel::ehl_table:
        return "ehl-table";
    }
    return "?";
}

std::string to_string(ContactDamping d) {
    switch (d) {
    case ContactDamping::none:
        return "none";
    case ContactDamping::eq11:
        return "eq11";
    case ContactDamping::table:
        return "table";
    case ContactDamping::fixed:
        return "fixed";
    }
    return "?";
}

std::string to_string(ModalDamping d) {
    switch (d) {
    case ModalDamping::none:
        return "none";
    case ModalDamping::constant:
        return "constant";
    case ModalDamping::dynamic:
        return "dynamic";
    }
    return "?";
}

namespace {

/// Largest number of balls of diameter D [m] that fit on the pitch circle d_m [m] without overlapping
/// (d_m sin(pi/Z) > D) [-].
int max_balls(double ball_diameter, double pitch_diameter) {
    int z = 3;
    while (pitch_diameter * std::sin(std::numbers::pi / (z + 1)) > ball_diameter)
        ++z;
    return z;
}

/// Angle of the outer groove edge seen from the groove curvature centre, asin(z0 / (f_o D)) with z0 the
/// groove half-width at the shoulders [rad]; the caller has checked 0 < groove depth < f_o D.
double groove_edge_angle(const BearingGeometry& g) {
    const double rg = g.outer_conformity * g.ball_diameter;
    const double depth = 0.5 * (g.outer_groove_diameter() - g.outer_shoulder_diameter);
    return std::asin(std::sqrt(rg * rg - (rg - depth) * (rg - depth)) / rg);
}

/// Largest radial clearance whose free contact angle stays below the groove edge angle [m] (bisection:
/// the clearance raises the free angle and, through the groove bottom diameter, the edge angle).
double max_clearance_on_groove(BearingGeometry g) {
    double lo = 0.0, hi = 2.0 * g.centre_distance();
    for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        g.radial_clearance = 0.5 * (lo + hi);
        (g.free_contact_angle() < groove_edge_angle(g) ? lo : hi) = g.radial_clearance;
    }
    return lo;
}

/// [geometry] as read (checked by check_geometry).
BearingGeometry read_geometry(const common::Config& cfg) {
    BearingGeometry g;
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
    return g;
}

/// Rejects impossible geometry: conformity, ball and ring sizes, groove depth and width, clearance, balls
/// overlapping on the pitch circle, the unloaded contact beyond the groove edge.
void check_geometry(const common::Config& cfg, const BearingGeometry& g) {
    if (g.outer_conformity >= 1.0)
        cfg.fail("geometry.outer_conformity",
                 "must be < 1 (the outer ring section supports f_o in (0.5, 1): groove radius between the "
                 "ball radius and the ball diameter)");
    if (g.ball_diameter >= 0.5 * g.pitch_diameter)
        cfg.fail("geometry.ball_diameter", "must be smaller than half the pitch diameter");
    if (g.bore >= g.inner_groove_diameter())
        cfg.fail("geometry.bore", "must be smaller than the inner groove diameter d_m - D - P_d/2 = " +
                                      common::format_value(g.inner_groove_diameter()) + " m");
    if (g.outer_diameter <= g.outer_groove_diameter())
        cfg.fail("geometry.outer_diameter", "must exceed the outer groove diameter d_m + D + P_d/2 = " +
                                                common::format_value(g.outer_groove_diameter()) + " m");
    if (g.outer_shoulder_diameter >= g.outer_groove_diameter() ||
        g.outer_shoulder_diameter <= g.pitch_diameter)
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
        cfg.fail("geometry.radial_clearance",
                 "exceeds 2 (f_i + f_o - 1) D: the balls can never touch both grooves");
    // Z balls of diameter D fit on the pitch circle when neighbours do not overlap: chord d_m sin(pi/Z) > D.
    if (!(g.pitch_diameter * std::sin(std::numbers::pi / g.balls) > g.ball_diameter))
        cfg.fail("geometry.balls",
                 "balls of D = " + common::format_value(g.ball_diameter) +
                     " m overlap on the pitch circle d_m = " + common::format_value(g.pitch_diameter) +
                     " m (the chord d_m sin(pi/Z) must exceed D): at most " +
                     std::to_string(max_balls(g.ball_diameter, g.pitch_diameter)) + " balls fit");
    // The unloaded contact (free contact angle) must lie on the outer raceway, not beyond its edge.
    if (!(g.free_contact_angle() < groove_edge_angle(g)))
        cfg.fail("geometry.radial_clearance",
                 "puts the unloaded outer contact beyond the groove edge (free contact angle " +
                     common::format_value(g.free_contact_angle() * 180.0 / std::numbers::pi) +
                     " deg >= groove edge angle " +
                     common::format_value(groove_edge_angle(g) * 180.0 / std::numbers::pi) +
                     " deg): must be below " + common::format_value(max_clearance_on_groove(g)) +
                     " m for this groove (or lower geometry.outer_shoulder_diameter)");
}

Materials read_materials(const common::Config& cfg) {
    Materials m;
    m.ball_youngs_modulus = cfg.real("materials.ball_youngs_modulus");
    m.ball_poisson = cfg.real("materials.ball_poisson");
    m.ball_density = cfg.real("materials.ball_density");
    m.ring_youngs_modulus = cfg.real("materials.ring_youngs_modulus");
    m.ring_poisson = cfg.real("materials.ring_poisson");
    m.ring_density = cfg.real("materials.ring_density");
    return m;
}

common::Lubricant read_lubricant(const common::Config& cfg) {
    common::Lubricant l;
    l.eta0 = cfg.real("lubricant.eta0");
    l.alpha = cfg.real("lubricant.alpha");
    l.viscosity = common::parse_viscosity_model(cfg.string("lubricant.viscosity"), "lubricant.viscosity");
    l.density = common::parse_density_model(cfg.string("lubricant.density"), "lubricant.density");
    l.z = cfg.real("lubricant.z");
    l.p0 = cfg.real("lubricant.p0");
    return l;
}

OperatingPoint read_operating(const common::Config& cfg) {
    OperatingPoint o;
    o.shaft_speed_rpm = cfg.real("operating.shaft_speed");
    o.axial_load = cfg.real("operating.axial_load");
    o.radial_load = cfg.real("operating.radial_load");
    o.centrifugal = cfg.boolean("operating.centrifugal");
    return o;
}

/// [contact] with its cross-key checks; contact.table is resolved (beside the config file when not found
/// relative to the working directory) and recorded absolutely in cfg.
ContactSettings read_contact(common::Config& cfg) {
    ContactSettings c;
    const std::string model = cfg.string("contact.model");
    c.model = model == "dry"       ? ContactModel::dry
              : model == "ehl-fit" ? ContactModel::ehl_fit
                                   : ContactModel::ehl_table;
    c.table_path = cfg.string("contact.table");
    const std::string damping = cfg.string("contact.damping");
    c.damping = damping == "none"    ? ContactDamping::none
                : damping == "eq11"  ? ContactDamping::eq11
                : damping == "table" ? ContactDamping::table
                                     : ContactDamping::fixed;
    c.fixed_damping = cfg.real("contact.damping_value");
    c.dynamic_stiffness = cfg.string("contact.stiffness") == "dynamic";
    if (c.dynamic_stiffness && c.model != ContactModel::ehl_table)
        cfg.fail("contact.stiffness", "= dynamic needs contact.model = ehl-table (a table with /impedance)");
    if (c.model == ContactModel::ehl_table) {
        if (c.table_path.empty()) cfg.fail("contact.table", "is required when contact.model = ehl-table");
        std::filesystem::path p = c.table_path;
        if (p.is_relative() && !cfg.source().empty() && !std::filesystem::exists(p)) {
            const auto beside = std::filesystem::path(cfg.source()).parent_path() / p;
            if (std::filesystem::exists(beside)) p = beside;
        }
        if (!std::filesystem::exists(p)) cfg.fail("contact.table", "file does not exist");
        c.table_path = p.string();
        // the effective config names the table absolutely, so that it can be run from anywhere
        const std::string resolved = std::filesystem::absolute(p).lexically_normal().string();
        if (resolved != cfg.string("contact.table"))
            cfg.set("contact.table", resolved, cfg.where("contact.table"));
    }
    if (c.damping == ContactDamping::table && c.model != ContactModel::ehl_table)
        cfg.fail("contact.damping", "= table needs contact.model = ehl-table");
    return c;
}

SpeedSweep read_sweep(const common::Config& cfg) {
    SpeedSweep s;
    s.min_rpm = cfg.real("sweep.speed_min");
    s.max_rpm = cfg.real("sweep.speed_max");
    s.points = static_cast<int>(cfg.integer("sweep.points"));
    if (s.max_rpm < s.min_rpm) cfg.fail("sweep.speed_max", "must be >= sweep.speed_min");
    return s;
}

/// [ring] and [cms].
RingSettings read_ring(const common::Config& cfg) {
    RingSettings r;
    r.model = cfg.string("ring.model") == "rigid" ? RingModel::rigid : RingModel::flexible;
    r.mesh.radial_elements = static_cast<int>(cfg.integer("ring.radial_elements"));
    r.mesh.groove_elements = static_cast<int>(cfg.integer("ring.groove_elements"));
    r.mesh.land_elements = static_cast<int>(cfg.integer("ring.land_elements"));
    r.mesh.land_grading = cfg.real("ring.land_grading");
    r.cms.n_fourier = static_cast<int>(cfg.integer("cms.n_fourier"));
    r.cms.n_chebyshev = static_cast<int>(cfg.integer("cms.n_chebyshev"));
    r.cms.modes_per_harmonic = static_cast<int>(cfg.integer("cms.modes_per_harmonic"));
    r.cms.f_cut_hz = cfg.real("cms.f_cut");
    return r;
}

/// [analysis]; modal_damping = dynamic needs the contact model c of an ehl-table.
AnalysisSettings read_analysis(const common::Config& cfg, const ContactSettings& c) {
    AnalysisSettings an;
    an.statics = cfg.boolean("analysis.static");
    an.modes = cfg.boolean("analysis.modes");
    an.sweep = cfg.boolean("analysis.sweep");
    an.max_frequency_hz = cfg.real("analysis.max_frequency");
    const std::string md = cfg.string("analysis.modal_damping");
    an.modal_damping = md == "none"       ? ModalDamping::none
                       : md == "constant" ? ModalDamping::constant
                                          : ModalDamping::dynamic;
    if (an.modal_damping == ModalDamping::dynamic && c.model != ContactModel::ehl_table)
        cfg.fail("analysis.modal_damping",
                 "= dynamic needs contact.model = ehl-table (a table with /impedance)");
    return an;
}

/// [transient] as read (checked by check_transient).
TransientSettings read_transient(const common::Config& cfg) {
    TransientSettings tr;
    tr.sample_rate_hz = cfg.real("transient.sample_rate");
    tr.duration_s = cfg.real("transient.duration");
    tr.substeps = static_cast<int>(cfg.integer("transient.substeps"));
    tr.discard_s = cfg.real("transient.discard");
    tr.site = cfg.string("transient.excitation") == "ring" ? ExcitationSite::ring : ExcitationSite::ball;
    tr.ball = static_cast<int>(cfg.integer("transient.ball"));
    tr.direction_deg = cfg.real("transient.direction");
    tr.ring_angle_deg = cfg.real("transient.ring_angle");
    tr.band_min_hz = cfg.real("transient.band_min");
    tr.band_max_hz = cfg.real("transient.band_max");
    tr.amplitude_n = cfg.real("transient.amplitude");
    tr.seed = static_cast<std::uint64_t>(cfg.integer("transient.seed"));
    tr.segment = static_cast<int>(cfg.integer("transient.segment"));
    tr.overlap = cfg.real("transient.overlap");
    tr.window =
        cfg.string("transient.window") == "rectangular" ? WelchWindow::rectangular : WelchWindow::hann;
    const std::string store = cfg.string("transient.store");
    tr.store = store == "all"     ? TransientStore::all
               : store == "modal" ? TransientStore::modal
                                  : TransientStore::none;
    tr.residual_tolerance = cfg.real("transient.residual_tolerance");
    tr.increment_tolerance = cfg.real("transient.increment_tolerance");
    tr.max_iterations = static_cast<int>(cfg.integer("transient.max_iterations"));
    tr.refresh_ratio = cfg.real("transient.refresh_ratio");
    tr.contact_interpolation = cfg.boolean("transient.contact_interpolation");
    tr.search_width = cfg.real("transient.search_width");
    return tr;
}

/// Cross-key checks of [transient]: the excited ball among the geometry's `balls`, the force band below
/// Nyquist, the analysed record longer than a Welch segment with a line inside the band.
void check_transient(const common::Config& cfg, const TransientSettings& tr, int balls) {
    if (tr.ball > balls)
        cfg.fail("transient.ball", "exceeds the number of balls geometry.balls = " + std::to_string(balls));
    if (tr.band_max_hz > 0.5 * tr.sample_rate_hz)
        cfg.fail("transient.band_max", "exceeds the Nyquist frequency f_s/2 = " +
                                           common::format_value(0.5 * tr.sample_rate_hz) + " Hz");
    if (tr.band_min_hz >= tr.band_max_hz) cfg.fail("transient.band_min", "must be below transient.band_max");
    if (tr.discard_s >= tr.duration_s)
        cfg.fail("transient.discard", "must be shorter than transient.duration");
    const double analysed = static_cast<double>(std::llround(tr.duration_s * tr.sample_rate_hz) -
                                                std::llround(tr.discard_s * tr.sample_rate_hz));
    if (tr.segment > analysed)
        cfg.fail("transient.segment", "is longer than the analysed record (" +
                                          common::format_value(analysed) +
                                          " samples = (duration - discard) f_s)");
    const double band_bins = (tr.band_max_hz - tr.band_min_hz) * tr.segment / tr.sample_rate_hz;
    if (band_bins < 1.0)
        cfg.fail("transient.band_max",
                 "leaves no frequency line of the Welch segments inside the force band");
}

/// The typed config of a validated generic one, section by section with the cross-key checks (the first
/// failing check throws, naming its key).
BearingConfig build(common::Config cfg) {
    BearingConfig b;
    b.name = cfg.string("name");
    b.geometry = read_geometry(cfg);
    check_geometry(cfg, b.geometry);
    b.materials = read_materials(cfg);
    b.lubricant = read_lubricant(cfg);
    b.operating = read_operating(cfg);
    b.contact = read_contact(cfg);
    b.sweep = read_sweep(cfg);
    b.ring = read_ring(cfg);
    b.analysis = read_analysis(cfg, b.contact);
    b.transient = read_transient(cfg);
    check_transient(cfg, b.transient, b.geometry.balls);

    b.output_directory = cfg.string("output.directory");
    if (b.output_directory.empty()) cfg.fail("output.directory", "must not be empty");
    b.effective_toml = cfg.to_toml();
    b.raw = std::move(cfg);
    return b;
}

} // namespace

BearingConfig load_bearing_config(const std::filesystem::path& path,
                                  const std::vector<std::string>& overrides) {
    BearingConfig b = build(common::parse_config_file(bearing_schema(), path, overrides));
    b.overrides = overrides;
    return b;
}

BearingConfig parse_bearing_config(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& overrides) {
    BearingConfig b = build(common::parse_config_string(bearing_schema(), text, source_name, overrides));
    b.overrides = overrides;
    return b;
}

} // namespace bearing
