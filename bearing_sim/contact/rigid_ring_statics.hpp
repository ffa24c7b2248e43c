#pragma once
/// Harris' rigid-ring statics of a ball bearing under pure axial load (Harris, "Rolling Bearing Analysis",
/// axial load-deflection with clearance): every ball carries Q = F_a/(Z sin alpha), and the inner and
/// outer contact approaches in series close the gap left by the axial shift of the groove centres,
/// delta_i(Q) + delta_o(Q) = A0 (cos alpha0/cos alpha - 1). No centrifugal force (both contact angles
/// equal). With dry Hertz laws this is Harris' closed form; with EHL laws the approaches include the film.
/// A closed-form reference outside the bearing model (BearingModel): its start and the contact report's
/// baseline. Not the rigid outer ring of the bearing model (RigidOuterRing, ring/outer_ring.hpp).

#include "bearing_sim/config/bearing_config.hpp"
#include "common/physics/hertz.hpp"

#include <functional>

namespace bearing {

/// Approach [m] of a contact with Hertz geometry `g` under load Q [N] at sum velocity u_s [m/s].
using ApproachFunction = std::function<double(const common::HertzGeometry& g, double Q, double u_s)>;

/// Dry Hertz approach (f/k)^(2/3).
double dry_approach(const common::HertzGeometry& g, double Q, double u_s);

/// Equilibrium of Harris' rigid-ring axial statics.
struct HarrisAxialEquilibrium {
    double contact_angle = 0.0;   ///< alpha [rad]
    double free_angle = 0.0;      ///< alpha0 [rad]
    double ball_load = 0.0;       ///< Q [N]
    double axial_shift = 0.0;     ///< axial displacement of the outer ring from first contact [m]
    double approach_inner = 0.0;  ///< [m]
    double approach_outer = 0.0;  ///< [m]
    double sum_velocity = 0.0;    ///< u_s [m/s]
    double axial_stiffness = 0.0; ///< dF_a/d(axial shift) [N/m]
    int iterations = 0;
};

/// Solves Harris' rigid-ring axial equilibrium at axial load Fa > 0 [N] and shaft speed [rad/s] with the
/// given approach law for both contacts; throws common::Error if no equilibrium exists.
HarrisAxialEquilibrium harris_axial_equilibrium(const BearingGeometry& geom, const Materials& mat, double Fa,
                                                double shaft_speed, const ApproachFunction& approach);

/// Hertz geometry of the inner or outer contact at contact angle alpha.
common::HertzGeometry contact_hertz_geometry(const BearingGeometry& geom, const Materials& mat, bool inner,
                                             double alpha);

} // namespace bearing
