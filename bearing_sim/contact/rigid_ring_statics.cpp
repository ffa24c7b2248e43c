#include "bearing_sim/contact/rigid_ring_statics.hpp"

#include "bearing_sim/contact/kinematics.hpp"
#include "common/core/error.hpp"

#include <cmath>
#include <numbers>

namespace bearing {

double dry_approach(const common::HertzGeometry& g, double Q, double) {
    return common::hertz_approach_from_load(g, Q);
}

common::HertzGeometry contact_hertz_geometry(const BearingGeometry& geom, const Materials& mat, bool inner,
                                             double alpha) {
    const RaceCurvature c = race_curvature(geom, inner ? Race::inner : Race::outer, alpha);
    return common::hertz_geometry(c.Rx, c.Ry, ball_ring_modulus(mat));
}

namespace {

struct Residual {
    double value;
    double Q, di, do_, us;
};

Residual residual(const BearingGeometry& geom, const Materials& mat, double Fa, double shaft_speed,
                  const ApproachFunction& approach, double alpha) {
    const double A0 = geom.centre_distance();
    const double ca0 = std::cos(geom.free_contact_angle());
    Residual r{};
    r.Q = Fa / (geom.balls * std::sin(alpha));
    r.us = sum_velocity(geom, shaft_speed, alpha);
    r.di = approach(contact_hertz_geometry(geom, mat, true, alpha), r.Q, r.us);
    r.do_ = approach(contact_hertz_geometry(geom, mat, false, alpha), r.Q, r.us);
    r.value = r.di + r.do_ - A0 * (ca0 / std::cos(alpha) - 1.0);
    return r;
}

HarrisAxialEquilibrium solve(const BearingGeometry& geom, const Materials& mat, double Fa, double shaft_speed,
                             const ApproachFunction& approach) {
    // g(alpha) decreases monotonically: the ball load falls and the geometric closure grows with alpha.
    double lo = 1e-4;
    double hi = 0.5 * std::numbers::pi - 1e-4;
    Residual rlo = residual(geom, mat, Fa, shaft_speed, approach, lo);
    Residual rhi = residual(geom, mat, Fa, shaft_speed, approach, hi);
    if (!(rlo.value > 0.0 && rhi.value < 0.0))
        throw common::Error("rigid-ring axial equilibrium: no contact angle in (0, 90) deg for axial load " +
                            common::format_value(Fa) + " N");
    int it = 0;
    Residual r = rlo;
    double alpha = lo;
    // Illinois false position.
    int side = 0;
    for (; it < 200; ++it) {
        alpha = (lo * rhi.value - hi * rlo.value) / (rhi.value - rlo.value);
        r = residual(geom, mat, Fa, shaft_speed, approach, alpha);
        if (r.value > 0.0) {
            lo = alpha;
            rlo = r;
            if (side == +1) rhi.value *= 0.5;
            side = +1;
        } else {
            hi = alpha;
            rhi = r;
            if (side == -1) rlo.value *= 0.5;
            side = -1;
        }
        if (hi - lo < 1e-15 || std::fabs(r.value) < 1e-16 * geom.centre_distance()) break;
    }
    HarrisAxialEquilibrium e;
    e.contact_angle = alpha;
    e.free_angle = geom.free_contact_angle();
    e.ball_load = r.Q;
    e.approach_inner = r.di;
    e.approach_outer = r.do_;
    e.sum_velocity = r.us;
    const double A0 = geom.centre_distance();
    const double A = A0 * std::cos(e.free_angle) / std::cos(alpha);
    e.axial_shift = A * std::sin(alpha) - A0 * std::sin(e.free_angle);
    e.iterations = it;
    return e;
}

} // namespace

HarrisAxialEquilibrium harris_axial_equilibrium(const BearingGeometry& geom, const Materials& mat, double Fa,
                                                double shaft_speed, const ApproachFunction& approach) {
    common::require_positive("axial load", Fa, "N");
    HarrisAxialEquilibrium e = solve(geom, mat, Fa, shaft_speed, approach);
    const double h = 1e-4 * Fa;
    const HarrisAxialEquilibrium ep = solve(geom, mat, Fa + h, shaft_speed, approach);
    const HarrisAxialEquilibrium em = solve(geom, mat, Fa - h, shaft_speed, approach);
    e.axial_stiffness = 2.0 * h / (ep.axial_shift - em.axial_shift);
    return e;
}

} // namespace bearing
