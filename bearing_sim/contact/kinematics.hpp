#pragma once
/// Ball-raceway contact curvature and rolling kinematics of a deep-groove ball bearing at contact angle
/// alpha, inner ring rotating at the shaft speed, outer ring fixed, pure rolling (eq 13).

#include "bearing_sim/config/bearing_config.hpp"

namespace bearing {

/// Which raceway a contact is on.
enum class Race { inner, outer };

/// Reduced radii of curvature of a ball-raceway contact.
struct RaceCurvature {
    double Rx; ///< in the rolling direction [m]
    double Ry; ///< across the rolling direction (groove) [m]
};

/// gamma = D cos(alpha)/d_m [-].
double gamma_ratio(const BearingGeometry& g, double alpha);

/// Curvature of the inner (Rx = D(1 - gamma)/2, Ry = f_i D/(2 f_i - 1)) or outer contact
/// (Rx = D(1 + gamma)/2, Ry = f_o D/(2 f_o - 1)) at contact angle alpha [rad].
RaceCurvature race_curvature(const BearingGeometry& g, Race race, double alpha);

/// E' of the ball-ring pair, 2/E' = (1 - nu_b^2)/E_b + (1 - nu_r^2)/E_r [Pa].
double ball_ring_modulus(const Materials& m);

/// Angular speed [rad/s] from [rpm].
double rpm_to_rad_s(double rpm);

/// Cage (ball orbital) speed omega_m = omega_i/2 (1 - D cos(alpha)/d_m) (eq 13) [rad/s].
double cage_speed(const BearingGeometry& g, double shaft_speed, double alpha);

/// Sum velocity u_s = u1 + u2 of both contacts under pure rolling, omega_i d_m (1 - gamma^2)/2 [m/s]
/// (shaft_speed in [rad/s]).
double sum_velocity(const BearingGeometry& g, double shaft_speed, double alpha);

/// Ball mass rho pi D^3/6 [kg].
double ball_mass(const BearingGeometry& g, const Materials& m);

/// Centrifugal force of one ball, m omega_m^2 d_m/2 [N].
double centrifugal_force(const BearingGeometry& g, const Materials& m, double shaft_speed, double alpha);

} // namespace bearing
