#pragma once
/// The `bearing_sim contact` analysis: the ball-raceway contacts of a bearing under pure axial load with
/// rigid rings (Harris), their Hertzian quantities, and over a speed range the lubricated quantities
/// (u_s, M, L, Delta_inf, dry and EHL stiffness, eq 11 damping and the configured law's damping) plus the
/// rigid-ring EHL equilibrium.

#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/contact/rigid_ring_statics.hpp"
#include "common/io/output.hpp"

#include <string>
#include <vector>

namespace bearing {

/// Hertzian state of one contact at the dry equilibrium.
struct ContactState {
    std::string race; ///< "inner" or "outer"
    double Rx, Ry;    ///< [m]
    double kappa;     ///< [-]
    double a, b;      ///< semi-axes [m]
    double p_h;       ///< [Pa]
    double approach;  ///< [m]
    double stiffness; ///< dry contact stiffness [N/m]
};

/// One contact at one speed, at the dry equilibrium load and angle.
struct ContactSpeedRow {
    double speed_rpm;
    std::string race;
    double u_s;           ///< sum velocity [m/s]
    double M, L;          ///< Moes parameters [-]
    double delta_inf;     ///< fitted Delta_inf [-]
    double approach_ehl;  ///< EHL approach at the dry-equilibrium load [m]
    double stiffness_dry; ///< [N/m]
    double stiffness_ehl; ///< [N/m]
    double C_eq11;        ///< dimensionless damping of eq 11 [-]
    double C;             ///< dimensionless damping of the configured law (table where valid, else eq 11) [-]
    double c;             ///< its damping constant, eq 9 [N s/m]
    double alpha_ehl;     ///< rigid-ring contact angle with EHL contacts [rad]
    double load_ehl;      ///< rigid-ring ball load with EHL contacts [N]
    unsigned flags;       ///< common::ContactFlag bits of the EHL law
};

struct ContactAnalysis {
    HarrisAxialEquilibrium dry;         ///< dry rigid-ring equilibrium
    std::vector<ContactState> contacts; ///< inner, outer
    std::vector<ContactSpeedRow> rows;  ///< per positive sweep speed, inner then outer
    std::vector<double> skipped_speeds; ///< sweep speeds <= 0 (dry: no lubricated quantities)
};

/// One point of a contact stiffness curve (Figure 5).
struct StiffnessPoint {
    double speed_rpm;
    double approach;      ///< [m]
    double force_ehl;     ///< [N]
    double stiffness_ehl; ///< [N/m]
    double force_dry;     ///< [N]
    double stiffness_dry; ///< [N/m]
    double L;             ///< Moes L of the curve (constant along it) [-]
};

/// Stiffness of the inner contact vs approach at a speed, EHL (the configured law; the fits for dry
/// configs) and dry Hertz, at loads log-spaced from 1 % of Q to 3 Q (paper Figure 5).
std::vector<StiffnessPoint> stiffness_curve(const BearingConfig& cfg, double alpha, double Q, double rpm,
                                            int points);

/// Runs the analysis for a configuration (uses geometry, materials, lubricant, operating.axial_load,
/// the sweep; the EHL quantities use the configured law - the paper's fits when contact.model = dry).
ContactAnalysis run_contact_analysis(const BearingConfig& cfg);

/// Tables of the analysis (static contacts; speed rows).
common::Table static_table(const ContactAnalysis& a);
common::Table speed_table(const ContactAnalysis& a);

} // namespace bearing
