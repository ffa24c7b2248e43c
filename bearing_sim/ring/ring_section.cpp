#include "bearing_sim/ring/ring_section.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace bearing {

namespace {

std::string mm(double v) {
    return common::format_value(v) + " m";
}

[[noreturn]] void geometry_error(const std::string& what) {
    throw common::Error("outer ring section: " + what);
}

} // namespace

RingSection RingSection::deep_groove_outer(double od, double width, double shoulder_d, double pitch_d,
                                           double ball_d, double f_o, double radial_clearance) {
    common::require_positive("outer ring pitch_diameter", pitch_d, "m");
    common::require_positive("outer ring ball_diameter", ball_d, "m");
    common::require_non_negative("outer ring radial_clearance", radial_clearance, "m");
    common::require_finite("outer ring groove conformity f_o", f_o);
    if (!(f_o > 0.5 && f_o < 1.0))
        geometry_error("groove conformity f_o = " + common::format_value(f_o) +
                       " is out of range (0.5, 1) (the groove radius must exceed the ball radius)");
    RingSection s;
    s.outer_diameter = od;
    s.width = width;
    s.shoulder_diameter = shoulder_d;
    s.groove_bottom_diameter = pitch_d + ball_d + 0.5 * radial_clearance;
    s.groove_radius = f_o * ball_d;
    s.validate();
    return s;
}

RingSection RingSection::reference_6202() {
    return deep_groove_outer(35e-3, 11e-3, 30.4e-3, 25e-3, 5.953e-3, 0.53, 10e-6);
}

void RingSection::validate() const {
    common::require_positive("outer ring outer_diameter", outer_diameter, "m");
    common::require_positive("outer ring width", width, "m");
    common::require_positive("outer ring shoulder_diameter", shoulder_diameter, "m");
    common::require_positive("outer ring groove_bottom_diameter", groove_bottom_diameter, "m");
    common::require_positive("outer ring groove_radius", groove_radius, "m");
    if (!(shoulder_diameter < outer_diameter))
        geometry_error("shoulder_diameter = " + mm(shoulder_diameter) +
                       " must be < outer_diameter = " + mm(outer_diameter));
    if (!(groove_bottom_diameter > shoulder_diameter))
        geometry_error("groove_bottom_diameter = " + mm(groove_bottom_diameter) +
                       " must be > shoulder_diameter = " + mm(shoulder_diameter) + " (no groove)");
    if (!(groove_bottom_diameter < outer_diameter))
        geometry_error("groove_bottom_diameter = " + mm(groove_bottom_diameter) +
                       " must be < outer_diameter = " + mm(outer_diameter) +
                       " (groove deeper than the ring)");
    if (!(groove_depth() < groove_radius))
        geometry_error("groove depth = " + mm(groove_depth()) + " must be < groove_radius = " +
                       mm(groove_radius) + " (the arc would exceed a half circle: undercut groove)");
    const double z0 = groove_half_width();
    if (!(z0 < 0.5 * width))
        geometry_error("groove width = " + mm(2.0 * z0) + " must be < width = " + mm(width) +
                       " (no shoulders left)");
}

double RingSection::groove_half_width() const {
    const double c = shoulder_radius() - groove_centre_radius();
    return std::sqrt(std::max(0.0, groove_radius * groove_radius - c * c));
}

double RingSection::groove_half_angle() const {
    return std::asin(groove_half_width() / groove_radius);
}

double RingSection::raceway_radius(double z) const {
    return groove_centre_radius() + std::sqrt(std::max(0.0, groove_radius * groove_radius - z * z));
}

double RingSection::raceway_z_at_angle(double alpha) const {
    return groove_radius * std::sin(alpha);
}

Eigen::Vector2d RingSection::raceway_normal(double z) const {
    const Eigen::Vector2d p = raceway_point(z);
    Eigen::Vector2d n(groove_centre_radius() - p.x(), -p.y());
    return n / n.norm();
}

double RingSection::area() const {
    const double psi0 = groove_half_angle();
    const double segment = groove_radius * groove_radius * (psi0 - std::sin(psi0) * std::cos(psi0));
    return (outer_radius() - shoulder_radius()) * width - segment;
}

} // namespace bearing
