#include "bearing_sim/contact/contact_interpolant.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace bearing {

namespace {
/// Relative step in s = ln(delta) of the central difference for dc/ds [-].
constexpr double damping_fd_step = 1e-4;
} // namespace

ContactInterpolant::Node ContactInterpolant::node_at(double s) const {
    const double d = std::exp(s);
    const common::ContactResponse r = law_->evaluate(d, 0.0, u_s_);
    Node n{r.force, d * r.stiffness, r.damping, 0.0};
    if (r.damping != 0.0) {
        const double cp = law_->evaluate(std::exp(s + damping_fd_step), 0.0, u_s_).damping;
        const double cm = law_->evaluate(std::exp(s - damping_fd_step), 0.0, u_s_).damping;
        n.gc = (cp - cm) / (2.0 * damping_fd_step);
    }
    return n;
}

ContactInterpolant::ContactInterpolant(const common::ContactLaw& law, double u_s, double delta_ref,
                                       const ContactInterpolantOptions& o)
    : law_(&law), u_s_(u_s) {
    common::require_positive("reference approach", delta_ref, "m");
    common::require_non_negative("u_s", u_s, "m/s");
    if (!(o.range > 1.0))
        throw common::Error("contact interpolant: range = " + common::format_value(o.range) +
                            " must exceed 1");
    delta_min_ = delta_ref / o.range;
    delta_max_ = delta_ref * o.range;
    s0_ = std::log(delta_min_);
    const double span = std::log(delta_max_) - s0_;
    const common::ContactResponse ref = law.evaluate(delta_ref, 0.0, u_s);
    M_ = ref.M;
    L_ = ref.L;
    flags_ = ref.flags;
    for (int n = std::max(2, o.initial_intervals);; n *= 2) {
        if (n > o.max_intervals)
            throw common::Error("contact interpolant: tolerances not met with " +
                                std::to_string(o.max_intervals) + " intervals (force error " +
                                common::format_value(force_error_) + ", stiffness error " +
                                common::format_value(stiffness_error_) + ", damping error " +
                                common::format_value(damping_error_) + ")");
        intervals_ = n;
        h_ = span / n;
        inv_h_ = 1.0 / h_;
        nodes_.resize(n + 1);
        double c_max = 0.0;
        for (int i = 0; i <= n; ++i) {
            nodes_[i] = node_at(s0_ + i * h_);
            c_max = std::max(c_max, std::fabs(nodes_[i].c));
        }
        force_error_ = stiffness_error_ = damping_error_ = 0.0;
        for (int i = 0; i < n; ++i) {
            const double s = s0_ + (i + 0.5) * h_;
            const double d = std::exp(s);
            const common::ContactResponse exact = law.evaluate(d, 0.0, u_s);
            const common::ContactResponse approx = interpolate(s);
            if (exact.force > 0.0)
                force_error_ = std::max(force_error_, std::fabs(approx.force - exact.force) / exact.force);
            if (exact.stiffness > 0.0)
                stiffness_error_ = std::max(stiffness_error_,
                                            std::fabs(approx.stiffness - exact.stiffness) / exact.stiffness);
            if (c_max > 0.0)
                damping_error_ = std::max(damping_error_, std::fabs(approx.damping - exact.damping) / c_max);
        }
        if (force_error_ <= o.force_tolerance && stiffness_error_ <= o.stiffness_tolerance &&
            damping_error_ <= o.damping_tolerance)
            break;
    }
}

common::ContactResponse ContactInterpolant::interpolate(double s) const {
    const double u = (s - s0_) * inv_h_;
    const int i = std::clamp(static_cast<int>(u), 0, intervals_ - 1);
    const double t = u - i;
    const Node& a = nodes_[i];
    const Node& b = nodes_[i + 1];
    const double t2 = t * t, t3 = t2 * t;
    const double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t, h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    const double d00 = 6 * t2 - 6 * t, d10 = 3 * t2 - 4 * t + 1, d01 = -d00, d11 = 3 * t2 - 2 * t;
    common::ContactResponse r;
    r.force = h00 * a.f + h10 * h_ * a.gf + h01 * b.f + h11 * h_ * b.gf;
    const double df_ds = (d00 * a.f + d01 * b.f) * inv_h_ + d10 * a.gf + d11 * b.gf;
    r.stiffness = df_ds * std::exp(-s);
    r.damping = h00 * a.c + h10 * h_ * a.gc + h01 * b.c + h11 * h_ * b.gc;
    r.M = M_;
    r.L = L_;
    r.flags = flags_;
    return r;
}

common::ContactResponse ContactInterpolant::evaluate(double delta, double delta_rate) const {
    if (!(delta >= delta_min_ && delta <= delta_max_)) return law_->evaluate(delta, delta_rate, u_s_);
    return interpolate(std::log(delta));
}

} // namespace bearing
