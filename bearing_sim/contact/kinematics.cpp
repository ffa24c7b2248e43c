#include "bearing_sim/contact/kinematics.hpp"

#include "common/physics/hertz.hpp"

#include <cmath>
#include <numbers>

namespace bearing {

double gamma_ratio(const BearingGeometry& g, double alpha) {
    return g.ball_diameter * std::cos(alpha) / g.pitch_diameter;
}

RaceCurvature race_curvature(const BearingGeometry& g, Race race, double alpha) {
    const double gam = gamma_ratio(g, alpha);
    const double D = g.ball_diameter;
    if (race == Race::inner) {
        const double f = g.inner_conformity;
        return {0.5 * D * (1.0 - gam), f * D / (2.0 * f - 1.0)};
    }
    const double f = g.outer_conformity;
    return {0.5 * D * (1.0 + gam), f * D / (2.0 * f - 1.0)};
}

double ball_ring_modulus(const Materials& m) {
    return common::reduced_modulus(m.ball_youngs_modulus, m.ball_poisson, m.ring_youngs_modulus,
                                   m.ring_poisson);
}

double rpm_to_rad_s(double rpm) {
    return rpm * 2.0 * std::numbers::pi / 60.0;
}

double cage_speed(const BearingGeometry& g, double shaft_speed, double alpha) {
    return 0.5 * shaft_speed * (1.0 - gamma_ratio(g, alpha));
}

double sum_velocity(const BearingGeometry& g, double shaft_speed, double alpha) {
    const double gam = gamma_ratio(g, alpha);
    return 0.5 * std::fabs(shaft_speed) * g.pitch_diameter * (1.0 - gam * gam);
}

double ball_mass(const BearingGeometry& g, const Materials& m) {
    const double D = g.ball_diameter;
    return m.ball_density * std::numbers::pi * D * D * D / 6.0;
}

double centrifugal_force(const BearingGeometry& g, const Materials& m, double shaft_speed, double alpha) {
    const double wm = cage_speed(g, shaft_speed, alpha);
    return ball_mass(g, m) * wm * wm * 0.5 * g.pitch_diameter;
}

} // namespace bearing
