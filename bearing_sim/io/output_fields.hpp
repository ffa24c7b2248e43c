#pragma once
/// The output fields of bearing_sim: one name, unit and description per quantity. The console tables, CSV
/// headers, JSON keys and HDF5 names of every command (run, static, modes, sweep, transient, contact) take
/// their names from here; `bearing_sim fields` lists the table.
///
/// Names: quantity, qualifiers, then the unit ("Q_inner_N", "alpha_outer_nocf_deg", "k_ehl_N_per_m"); inner
/// and outer spelled out; "nocf": without centrifugal force. Dimensionless numbers, text, and the HDF5
/// arrays of signals, spectra and matrices (named by their quantity, unit in their `unit` attribute) carry
/// no unit suffix. CSV, console and JSON show the values in `unit` (angles in degrees).
/// HDF5 rule: the HDF5 name is the field name and the value is in the field's unit, except angles, which
/// HDF5 holds in radians under the name without its "_deg" suffix (`h5`, `h5_unit`).
/// A name holding "<mode>" is a pattern: one column per mode, see per_mode().

#include <numbers>
#include <span>
#include <string>

namespace bearing {

/// Radians to degrees, the unit of every angle in CSV, console and JSON outputs.
inline double deg(double rad) {
    return rad * 180.0 / std::numbers::pi;
}

/// One output field.
struct OutputField {
    const char* name;              ///< CSV column, console column, JSON key and HDF5 attribute name
    const char* unit;              ///< unit of the values under `name` ("" for numbers without unit and text)
    const char* doc;               ///< what the value is
    const char* h5 = nullptr;      ///< name in HDF5 files where it differs from `name`
    const char* h5_unit = nullptr; ///< unit of the HDF5 values where it differs from `unit` (angles: rad)
    /// HDF5 name of the field.
    const char* h5_name() const { return h5 ? h5 : name; }
    /// HDF5 unit of the field.
    const char* h5_unit_name() const { return h5_unit ? h5_unit : unit; }
};

/// The name of a pattern field for one mode: "<mode>" replaced by `mode`.
std::string per_mode(const OutputField& field, const std::string& mode);

/// The CSV form of a mode key: spaces and dashes as underscores ("flexural in-plane 1" ->
/// "flexural_in_plane_1").
std::string column_key(const std::string& key);

/// Every field, in the order of the table below.
std::span<const OutputField* const> output_fields();

namespace field {

// --- per ball: static.csv, static.h5 /balls, the "balls" of the static JSON -------------------------------
inline constexpr OutputField ball{"ball", "", "ball number, 1 .. Z"};
inline constexpr OutputField theta{"theta_deg", "deg", "azimuth of the ball", "theta", "rad"};
inline constexpr OutputField alpha_inner{"alpha_inner_deg", "deg", "inner-race contact angle", "alpha_inner",
                                         "rad"};
inline constexpr OutputField alpha_outer{"alpha_outer_deg", "deg", "outer-race contact angle", "alpha_outer",
                                         "rad"};
inline constexpr OutputField Q_inner{"Q_inner_N", "N", "inner-race contact force"};
inline constexpr OutputField Q_outer{"Q_outer_N", "N", "outer-race contact force"};
inline constexpr OutputField approach_inner{
    "approach_inner_m", "m",
    "inner-race contact approach delta (negative: film thicker than the "
    "elastic approach)"};
inline constexpr OutputField approach_outer{"approach_outer_m", "m", "outer-race contact approach delta"};
inline constexpr OutputField k_inner{"k_inner_N_per_m", "N/m", "inner-race contact stiffness dQ/d(delta)"};
inline constexpr OutputField k_outer{"k_outer_N_per_m", "N/m", "outer-race contact stiffness dQ/d(delta)"};
inline constexpr OutputField u_s{"u_s_m_per_s", "m/s", "sum velocity of the contact surfaces (entrainment)"};
inline constexpr OutputField M_inner{"M_inner", "", "Moes load parameter M of the inner-race contact"};
inline constexpr OutputField L_inner{"L_inner", "", "Moes lubricant parameter L of the inner-race contact"};
inline constexpr OutputField M_outer{"M_outer", "", "Moes load parameter M of the outer-race contact"};
inline constexpr OutputField L_outer{"L_outer", "", "Moes lubricant parameter L of the outer-race contact"};
inline constexpr OutputField c_inner{"c_inner_Ns_per_m", "N s/m", "inner-race contact damping constant"};
inline constexpr OutputField c_outer{"c_outer_Ns_per_m", "N s/m", "outer-race contact damping constant"};
inline constexpr OutputField flags_inner{
    "flags_inner", "", "common::ContactFlag bits: how the inner-race contact law got its values"};
inline constexpr OutputField flags_outer{
    "flags_outer", "", "common::ContactFlag bits: how the outer-race contact law got its values"};

// --- the bearing at one speed: static, modes, sweep, transient -------------------------------------------
inline constexpr OutputField speed{"speed_rpm", "rpm", "shaft speed"};
inline constexpr OutputField axial_stiffness{
    "axial_stiffness_N_per_m", "N/m", "axial stiffness of the bearing dF_a/d(axial ring displacement)"};
inline constexpr OutputField axial_displacement{"axial_displacement_m", "m", "mean axial ring displacement"};
inline constexpr OutputField axial_load{"axial_load_N", "N", "axial load F_a (operating.axial_load)"};
inline constexpr OutputField newton_iterations{"newton_iterations", "", "Newton iterations of the statics"};
inline constexpr OutputField residual{"residual_N", "N", "force residual of the static equilibrium"};
inline constexpr OutputField ring{"ring", "", "outer-ring model (rigid, or flexible with its CMS sizes)"};
inline constexpr OutputField contact_model{"contact_model", "", "contact law (contact.model)"};
inline constexpr OutputField contact_damping{"contact_damping", "", "contact damping (contact.damping)"};
inline constexpr OutputField contact_notes{
    "contact_notes", "", "how the contact laws got their values, inner and outer, in words"};
inline constexpr OutputField contact_notes_inner{"contact_notes_inner", "",
                                                 "contact_notes of the inner-race contacts"};
inline constexpr OutputField contact_notes_outer{"contact_notes_outer", "",
                                                 "contact_notes of the outer-race contacts"};
inline constexpr OutputField state_x{
    "x", "m", "generalised coordinates: outer-ring coordinates, then (v, w) of each ball"};

// --- modes: modes.csv, modes.h5 /modes, the "modes" of the JSON ---------------------------------------
inline constexpr OutputField mode{"mode", "", "mode number, ascending frequency, 1 .. m"};
inline constexpr OutputField f{"f_hz", "Hz", "undamped natural frequency"};
inline constexpr OutputField label{"label", "", "mode family (tilting, axial, radial, flexural ..., ball)"};
inline constexpr OutputField harmonic{"harmonic", "", "circumferential harmonic of the ring motion"};
inline constexpr OutputField ball_energy_fraction{"ball_energy_fraction", "",
                                                  "share of the mode's kinetic energy in the balls"};
inline constexpr OutputField ring_axial_fraction{"ring_axial_fraction", "",
                                                 "share of the ring's kinetic energy in axial motion"};
inline constexpr OutputField f_static{"f_static_hz", "Hz",
                                      "frequency of each mode with the static contact stiffness (f_hz: with "
                                      "the contacts' dynamic stiffness at the mode's own frequency)"};
inline constexpr OutputField dynamic_iterations{
    "dynamic_iterations", "", "fixed-point iterations of the frequency with dynamic stiffness"};
inline constexpr OutputField dynamic_notes{"dynamic_notes", "",
                                           "where the dynamic contact stiffness was not possible, in words"};
inline constexpr OutputField dynamic_flags{"dynamic_flags", "",
                                           "common::ContactFlag bits of the contacts' frequency responses"};
inline constexpr OutputField zeta{"zeta", "", "modal damping ratio phi^T C phi / (2 omega)"};
inline constexpr OutputField damping_notes{"damping_notes", "",
                                           "where the contacts' C(w) was not possible, in words"};
inline constexpr OutputField damping_flags{"damping_flags", "",
                                           "common::ContactFlag bits of the contacts' C(w)"};
inline constexpr OutputField shapes{"shapes", "", "mode shapes, one row per mode (state layout of x)"};

// --- speed sweep: sweep.csv, sweep.h5, the "sweep" of the JSON ------------------------------------------
inline constexpr OutputField alpha_inner_nocf{"alpha_inner_nocf_deg", "deg",
                                              "mean inner-race contact angle without centrifugal force",
                                              "alpha_inner_nocf", "rad"};
inline constexpr OutputField alpha_outer_nocf{"alpha_outer_nocf_deg", "deg",
                                              "mean outer-race contact angle without centrifugal force",
                                              "alpha_outer_nocf", "rad"};
inline constexpr OutputField alpha_dry{"alpha_dry_deg", "deg", "inner-race contact angle with dry contacts",
                                       "alpha_dry", "rad"};
inline constexpr OutputField Q_inner_nocf{"Q_inner_nocf_N", "N",
                                          "mean inner-race contact force without centrifugal force"};
inline constexpr OutputField Q_outer_nocf{"Q_outer_nocf_N", "N",
                                          "mean outer-race contact force without centrifugal force"};
inline constexpr OutputField Q_dry{"Q_dry_N", "N", "inner-race contact force with dry (Hertz) contacts"};
inline constexpr OutputField f_mode{"f_<mode>_hz", "Hz", "frequency of a tracked mode, lubricated contacts"};
inline constexpr OutputField f_dry_mode{"f_dry_<mode>_hz", "Hz", "frequency of a tracked mode, dry contacts"};
inline constexpr OutputField ratio_mode{"ratio_<mode>", "", "frequency lubricated / dry of a tracked mode"};
inline constexpr OutputField mac_mode{
    "mac_<mode>", "", "smallest MAC of the tracking steps and of the lubricated vs dry shape"};
inline constexpr OutputField zeta_mode{"zeta_<mode>", "", "modal damping ratio of a tracked lubricated mode"};
inline constexpr OutputField keys{"keys", "", "tracked modes, named at the dry non-rotating reference"};
inline constexpr OutputField f_lubricated{"f_lubricated_hz", "Hz",
                                          "per tracked mode: frequency with the lubricated contacts"};
inline constexpr OutputField f_dry{"f_dry_hz", "Hz", "per tracked mode: frequency with dry contacts"};
inline constexpr OutputField mac_lubricated{"mac_lubricated", "",
                                            "per tracked mode: MAC with the previous speed, lubricated"};
inline constexpr OutputField mac_dry{"mac_dry", "", "per tracked mode: MAC with the previous speed, dry"};
inline constexpr OutputField mac_lub_dry{"mac_lub_dry", "",
                                         "per tracked mode: MAC of the lubricated and dry shapes"};
inline constexpr OutputField label_lubricated{"label_lubricated", "", "per tracked mode: label, lubricated"};
inline constexpr OutputField label_dry{"label_dry", "", "per tracked mode: label, dry"};
inline constexpr OutputField zeta_lubricated{"zeta_lubricated", "",
                                             "per tracked mode: modal damping ratio of the lubricated mode"};
inline constexpr OutputField uncertain_track_mac{"uncertain_track_mac", "",
                                                 "MAC below which a tracking step is reported uncertain"};
inline constexpr OutputField uncertain_tracks{"uncertain_tracks", "",
                                              "the uncertain tracking steps, in words"};
inline constexpr OutputField wall{"wall_s", "s", "wall-clock time"};

// --- contact report: contact_static.csv, contact_speed.csv, contact_stiffness.csv, the contact JSON -----
inline constexpr OutputField race{"race", "", "inner or outer"};
inline constexpr OutputField alpha{"alpha_deg", "deg", "contact angle of the dry rigid-ring equilibrium",
                                   "alpha", "rad"};
inline constexpr OutputField alpha_free{"alpha_free_deg", "deg", "free contact angle (no load)", "alpha_free",
                                        "rad"};
inline constexpr OutputField Q{"Q_N", "N", "ball load of the dry rigid-ring equilibrium"};
inline constexpr OutputField Rx{"Rx_m", "m", "reduced radius of curvature in the rolling direction"};
inline constexpr OutputField Ry{"Ry_m", "m", "reduced radius of curvature across the rolling direction"};
inline constexpr OutputField kappa{"kappa", "", "ellipticity a/b of the Hertzian contact"};
inline constexpr OutputField a{"a_m", "m", "Hertzian semi-axis in the rolling direction"};
inline constexpr OutputField b{"b_m", "m", "Hertzian semi-axis across the rolling direction"};
inline constexpr OutputField p_h{"p_h_Pa", "Pa", "maximum Hertzian pressure"};
inline constexpr OutputField approach{"approach_m", "m", "contact approach delta"};
inline constexpr OutputField k_dry{"k_dry_N_per_m", "N/m", "dry (Hertz) contact stiffness"};
inline constexpr OutputField M{"M", "", "Moes load parameter"};
inline constexpr OutputField L{"L", "", "Moes lubricant parameter"};
inline constexpr OutputField delta_inf{"delta_inf", "",
                                       "EHL approach over the dry approach at the same load"};
inline constexpr OutputField approach_ehl{"approach_ehl_m", "m", "EHL contact approach at the load"};
inline constexpr OutputField k_ehl{"k_ehl_N_per_m", "N/m", "EHL contact stiffness"};
inline constexpr OutputField C_eq11{"C_eq11", "", "dimensionless contact damping of the paper's eq 11"};
inline constexpr OutputField C{"C", "", "dimensionless contact damping of the configured law"};
inline constexpr OutputField c{"c_Ns_per_m", "N s/m",
                               "contact damping constant of the configured law (eq 9)"};
inline constexpr OutputField alpha_ehl{"alpha_ehl_deg", "deg",
                                       "contact angle of the rigid-ring equilibrium "
                                       "with EHL contacts",
                                       "alpha_ehl", "rad"};
inline constexpr OutputField Q_ehl{"Q_ehl_N", "N", "contact force with EHL contacts"};
inline constexpr OutputField force_ehl{"force_ehl_N", "N",
                                       "contact force at the approach of the curve, EHL contact"};
inline constexpr OutputField force_dry{"force_dry_N", "N",
                                       "contact force at the approach of the curve, dry (Hertz) contact"};
inline constexpr OutputField flags{"flags", "", "common::ContactFlag bits of the EHL contact law"};

// --- transient: modal_damping.csv, mobility.csv, transient.h5, the transient JSON ------------------------
inline constexpr OutputField participation{"participation", "1/sqrt(kg)",
                                           "modal participation phi^T b of the excitation"};
inline constexpr OutputField excited{"excited", "", "participation above 1e-6 of the largest"};
inline constexpr OutputField f_peak{"f_peak_hz", "Hz", "peak of the modal mobility |Y|"};
inline constexpr OutputField zeta_real_part{"zeta_real_part", "",
                                            "damping ratio from the real part of the mobility (eq 22)"};
inline constexpr OutputField f1{"f1_hz", "Hz", "maximum of Re(Y / (i w))"};
inline constexpr OutputField f2{"f2_hz", "Hz", "minimum of Re(Y / (i w))"};
inline constexpr OutputField zeta_half_power{"zeta_half_power", "", "half-power damping ratio"};
inline constexpr OutputField fa{"fa_hz", "Hz", "lower half-power frequency"};
inline constexpr OutputField fb{"fb_hz", "Hz", "upper half-power frequency"};
inline constexpr OutputField bandwidth_lines{"bandwidth_lines", "",
                                             "half-power bandwidth in FRF lines (< 4: unresolved)"};
inline constexpr OutputField resolved{"resolved", "", "both FRF estimates found and the bandwidth resolved"};
inline constexpr OutputField coherence_peak{"coherence_peak", "", "coherence at the peak line"};
inline constexpr OutputField zeta_eigen{"zeta_eigen", "", "damping ratio of the complex eigenvalue"};
inline constexpr OutputField f_eigen{"f_eigen_hz", "Hz", "|lambda| / (2 pi) of the complex eigenvalue"};
inline constexpr OutputField zeta_projection{"zeta_projection", "", "damping ratio phi^T C phi / (2 omega)"};
inline constexpr OutputField note{"note", "", "why an estimate is missing or unresolved"};
inline constexpr OutputField mobility_re{"<mode>_re_s", "s",
                                         "modal mobility H1 / participation of an excited mode, real part"};
inline constexpr OutputField mobility_im{"<mode>_im_s", "s", "the same, imaginary part"};
inline constexpr OutputField mobility_coherence{"<mode>_coherence", "", "coherence of the modal mobility"};
inline constexpr OutputField drive_point_re{"drive_point_re_m_per_Ns", "m/(N s)",
                                            "drive-point mobility H1(force -> b^T v), real part"};
inline constexpr OutputField drive_point_im{"drive_point_im_m_per_Ns", "m/(N s)",
                                            "drive-point mobility, imaginary part"};
inline constexpr OutputField drive_point_coherence{"drive_point_coherence", "",
                                                   "coherence of the drive point"};
inline constexpr OutputField excitation{"excitation", "", "where and along which direction the force acts"};
inline constexpr OutputField frf_resolution{"frf_resolution_hz", "Hz", "FRF line spacing"};
inline constexpr OutputField frf_averages{"frf_averages", "", "Welch averages of the FRFs"};
inline constexpr OutputField max_ball_excursion{"max_ball_excursion_m", "m",
                                                "largest ball displacement from the static state"};
inline constexpr OutputField max_relative_approach_change{"max_relative_approach_change", "",
                                                          "largest contact approach change over its static "
                                                          "value (small-amplitude analysis: << 1)"};
inline constexpr OutputField sample_rate{"sample_rate_hz", "Hz", "sampling rate of the stored signals"};
inline constexpr OutputField discarded_samples{"discarded_samples", "", "samples before the analysed part"};
inline constexpr OutputField newmark_dt{"dt_s", "s", "Newmark time step"};
inline constexpr OutputField steps{"steps", "", "Newmark steps"};
inline constexpr OutputField steps_per_s{"steps_per_s", "1/s", "Newmark steps per wall-clock second"};
inline constexpr OutputField iterations{"iterations", "", "Newton corrections over all steps"};
inline constexpr OutputField residual_evaluations{"residual_evaluations", "", "residual evaluations"};
inline constexpr OutputField tangent_updates{"tangent_updates", "", "tangent matrix refreshes"};
inline constexpr OutputField max_step_iterations{"max_step_iterations", "", "most corrections in one step"};
inline constexpr OutputField time{"time", "s", "sample times"};
inline constexpr OutputField force{"force", "N", "random force u(t) on the excited ball / raceway point"};
inline constexpr OutputField force_vector{
    "force_vector", "", "generalised force b of a unit excitation: f_ext = f_static + b u(t)"};
inline constexpr OutputField eta{"eta", "sqrt(kg) m",
                                 "natural coordinates eta = Phi^T M (x - x_static), Phi mass-normalised"};
inline constexpr OutputField eta_dot{"eta_dot", "sqrt(kg) m/s", "natural velocities d eta/dt"};
inline constexpr OutputField drive_velocity{"drive_velocity", "m/s",
                                            "b^T v: velocity of the excitation point along the force"};
inline constexpr OutputField frequency{"frequency_hz", "Hz",
                                       "frequency of the FRF lines inside the force band"};
inline constexpr OutputField suu{"suu", "N^2/Hz", "auto-spectral density of the force"};
inline constexpr OutputField h1_real{"h1_real", "", "H1 estimate per channel, real part"};
inline constexpr OutputField h1_imag{"h1_imag", "", "H1 estimate per channel, imaginary part"};
inline constexpr OutputField coherence{"coherence", "", "coherence per channel"};
inline constexpr OutputField syy{"syy", "", "auto-spectral density per channel"};
inline constexpr OutputField mass{"mass", "kg", "mass matrix of the model linearised at the static state"};
inline constexpr OutputField stiffness{"stiffness", "N/m", "stiffness matrix of the linearised model"};
inline constexpr OutputField damping{"damping", "N s/m", "damping matrix of the linearised model"};

} // namespace field

} // namespace bearing
