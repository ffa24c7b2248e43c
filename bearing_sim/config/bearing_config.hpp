#pragma once
/// The bearing simulator's configuration: one schema (every key with unit, default, range and doc) and
/// the validated, typed struct built from it, including the cross-key checks of impossible geometry.

#include "bearing_sim/ring/cms.hpp"
#include "bearing_sim/ring/ring_mesh.hpp"
#include "common/io/config.hpp"
#include "common/physics/lubricant.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace bearing {

/// Deep-groove ball bearing geometry.
struct BearingGeometry {
    int balls = 0;                        ///< number of rolling elements Z [-]
    double ball_diameter = 0.0;           ///< ball diameter D [m]
    double pitch_diameter = 0.0;          ///< pitch diameter d_m [m]
    double inner_conformity = 0.0;        ///< inner groove radius / ball diameter f_i [-]
    double outer_conformity = 0.0;        ///< outer groove radius / ball diameter f_o [-]
    double radial_clearance = 0.0;        ///< radial internal clearance P_d (diametral play) [m]
    double bore = 0.0;                    ///< inner-ring bore [m]
    double outer_diameter = 0.0;          ///< outer-ring outside diameter [m]
    double width = 0.0;                   ///< ring width [m]
    double outer_shoulder_diameter = 0.0; ///< outer-ring land (shoulder) diameter [m]

    /// Inner groove bottom diameter d_i = d_m - D - P_d/2 [m].
    double inner_groove_diameter() const { return pitch_diameter - ball_diameter - 0.5 * radial_clearance; }
    /// Outer groove bottom diameter d_o = d_m + D + P_d/2 [m] (docs/physics_conventions.md, Reference bearing
    /// 6202).
    double outer_groove_diameter() const { return pitch_diameter + ball_diameter + 0.5 * radial_clearance; }
    /// Distance of the groove curvature centres at zero load, A0 = (f_i + f_o - 1) D [m].
    double centre_distance() const { return (inner_conformity + outer_conformity - 1.0) * ball_diameter; }
    /// Free contact angle with the rings pushed axially until contact, cos a0 = 1 - P_d/(2 A0) [rad].
    double free_contact_angle() const;
};

/// Elastic and inertial material data.
struct Materials {
    double ball_youngs_modulus = 0.0; ///< [Pa]
    double ball_poisson = 0.0;        ///< [-]
    double ball_density = 0.0;        ///< [kg/m^3]
    double ring_youngs_modulus = 0.0; ///< [Pa]
    double ring_poisson = 0.0;        ///< [-]
    double ring_density = 0.0;        ///< [kg/m^3]
};

/// Operating point.
struct OperatingPoint {
    double shaft_speed_rpm = 0.0; ///< inner-ring (shaft) speed [rpm]; outer ring not rotating
    double axial_load = 0.0;      ///< axial load on the outer ring F_z [N]
    double radial_load = 0.0;     ///< radial load on the outer ring F_x [N]
    bool centrifugal = true;      ///< include the balls' centrifugal force
};

/// Contact law selection.
enum class ContactModel { dry, ehl_fit, ehl_table };

/// Contact damping selection.
enum class ContactDamping { none, eq11, table, fixed };

struct ContactSettings {
    ContactModel model = ContactModel::dry;
    std::string table_path; ///< HDF5 table of ehl_tables (for ehl-table) [path]
    ContactDamping damping = ContactDamping::eq11;
    double fixed_damping = 0.0;     ///< viscous damping per contact for damping = fixed [N s/m]
    bool dynamic_stiffness = false; ///< eigen-analyses with the contacts' k(w) at each mode's frequency
};

/// Speed sweep: `points` speeds evenly spaced in [min, max].
struct SpeedSweep {
    double min_rpm = 0.0;
    double max_rpm = 0.0;
    int points = 0;
    /// The sweep's speeds [rpm].
    std::vector<double> speeds() const;
};

/// Outer-ring model selection and sizes.
enum class RingModel { flexible, rigid };

struct RingSettings {
    RingModel model = RingModel::flexible;
    MeshOptions mesh; ///< cross-section mesh of the FE model
    CmsOptions cms;   ///< CMS reduction sizes
};

/// What `bearing_sim run` does and the frequency range of the modal analyses.
/// Modal damping ratios reported with the eigen-analysis (modal.hpp, modal_damping()).
enum class ModalDamping {
    none,     ///< not computed
    constant, ///< phi^T C phi / (2 omega) with the contacts' contact.damping dampers
    dynamic   ///< the same with each contact's C(w) at the mode's own frequency (table impedance section)
};

struct AnalysisSettings {
    bool statics = true;
    bool modes = true;
    bool sweep = true;
    double max_frequency_hz = 20000.0; ///< modes up to this frequency [Hz]
    ModalDamping modal_damping = ModalDamping::none;
};

/// Where the random force of the transient analysis acts.
enum class ExcitationSite { ball, ring };

/// Window of the Welch transfer-function estimate.
enum class WelchWindow { hann, rectangular };

/// Time series written by `bearing_sim transient`.
enum class TransientStore { all, modal, none };

/// Transient analysis (paper section 6.2): Newmark integration of the nonlinear bearing under a
/// seeded band-limited random force, Welch H1 transfer functions and modal damping.
struct TransientSettings {
    double sample_rate_hz = 200000.0; ///< output sampling rate f_s [Hz]
    double duration_s = 0.5;          ///< simulated bearing time [s]
    int substeps = 4;                 ///< Newmark steps per output sample: dt = 1/(f_s substeps) [-]
    double discard_s = 0.0;           ///< start-up time left out of the transfer functions [s]
    ExcitationSite site = ExcitationSite::ball;
    int ball = 1; ///< excited ball, 1..Z (site = ball) [-]
    double direction_deg =
        45.0; ///< force direction in the (radial, axial) plane, 0 = radial outward, 90 = +z [deg]
    double ring_angle_deg = 0.0;  ///< circumferential position of the ring force (site = ring) [deg]
    double band_min_hz = 100.0;   ///< lower edge of the force spectrum [Hz]
    double band_max_hz = 20000.0; ///< upper edge of the force spectrum [Hz]
    double amplitude_n = 1e-5;    ///< RMS of the random force [N] (small: see the schema doc)
    std::uint64_t seed = 1;       ///< random seed [-]
    int segment = 32768;          ///< Welch segment length [samples] (resolution f_s/segment)
    double overlap = 0.5;         ///< Welch segment overlap fraction [-]
    WelchWindow window = WelchWindow::hann;
    TransientStore store = TransientStore::all;
    double residual_tolerance = 1e-4;  ///< Newton residual inf-norm over the RMS of the random force [-]
    double increment_tolerance = 1e-6; ///< next Newton correction over the step's displacement increment [-]
    int max_iterations = 30;           ///< Newton iterations per step before failing [-]
    double refresh_ratio =
        0.25; ///< refresh the tangent when the residual falls by less than this per iteration [-]
    bool contact_interpolation = true; ///< tabulate lubricated contact laws for the integration
    double search_width = 0.3;         ///< half-width of the frequency window around each mode, relative [-]
};

/// Validated configuration of one bearing run.
struct BearingConfig {
    std::string name;
    BearingGeometry geometry;
    Materials materials;
    common::Lubricant lubricant;
    OperatingPoint operating;
    ContactSettings contact;
    SpeedSweep sweep;
    RingSettings ring;
    AnalysisSettings analysis;
    TransientSettings transient;
    std::string output_directory;
    /// The effective configuration (every key) as TOML, recorded in every output.
    std::string effective_toml;
    /// The --set overrides as given ("key=value"), recorded beside the config path in every output.
    std::vector<std::string> overrides;
    /// The validated generic config (for the position of keys in messages).
    common::Config raw;
};

/// The schema of bearing_sim config files (defaults, units, ranges, one-line docs).
const common::ConfigSchema& bearing_schema();

/// Reads, validates and cross-checks a config file with --set overrides; throws common::Error naming
/// the key and its position.
BearingConfig load_bearing_config(const std::filesystem::path& path,
                                  const std::vector<std::string>& overrides = {});

/// As load_bearing_config, from TOML text (tests).
BearingConfig parse_bearing_config(const std::string& text, const std::string& source_name,
                                   const std::vector<std::string>& overrides = {});

std::string to_string(ContactModel m);
std::string to_string(ContactDamping d);
std::string to_string(ModalDamping d);

} // namespace bearing
