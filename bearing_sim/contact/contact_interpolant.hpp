#pragma once
/// A tabulated copy of one contact law at a fixed sum velocity u_s, for the time integration:
/// the EHL laws invert the spring of eq 7 by a bracketed Newton search on every call (~5 us), which would
/// dominate a Newmark step. The contact geometry and u_s are frozen during a transient (BearingModel's
/// reference state), so the law is a function of the approach delta alone; it is replaced by piecewise
/// cubic Hermite interpolation on a grid uniform in s = ln(delta):
///   - spring force f(delta): Hermite on (f, df/ds = delta k), exact at the nodes; the stiffness is the
///     derivative of the interpolant (consistent with the force);
///   - damping c(delta) (eq 11 via eq 9 depends on the load): Hermite on (c, dc/ds), dc/ds by central
///     differences of the law.
/// The grid is refined until the midpoint errors against the exact law are below the tolerances (force
/// relative to the force, stiffness relative to the stiffness, damping relative to the damping). Outside
/// [delta_min, delta_max] (and for delta <= 0) the exact law is called.

#include "common/physics/contact_law.hpp"

#include <vector>

namespace bearing {

/// Accuracy and range of a ContactInterpolant.
struct ContactInterpolantOptions {
    double range = 4.0;                ///< grid covers [delta_ref / range, delta_ref range] [-], > 1
    int initial_intervals = 64;        ///< first grid size before refinement [-]
    int max_intervals = 16384;         ///< refinement limit; beyond it the build fails [-]
    double force_tolerance = 1e-10;    ///< max midpoint |f - f_law| / f_law [-]
    double stiffness_tolerance = 1e-6; ///< max midpoint |k - k_law| / k_law [-]
    double damping_tolerance = 1e-8;   ///< max midpoint |c - c_law| / max(c_law) [-]
};

/// Piecewise cubic Hermite copy of `law` at sum velocity u_s around the approach delta_ref.
class ContactInterpolant {
public:
    /// Builds and verifies the table. delta_ref [m] > 0, u_s [m/s] >= 0. Throws common::Error if the
    /// tolerances cannot be met within max_intervals (the law is then not smooth enough to tabulate).
    ContactInterpolant(const common::ContactLaw& law, double u_s, double delta_ref,
                       const ContactInterpolantOptions& options = {});

    /// Spring force, stiffness and damping at approach delta [m] (delta_rate [m/s] is only passed on to the
    /// exact law outside the grid). Inside the grid M, L and flags are those of the law at delta_ref.
    common::ContactResponse evaluate(double delta, double delta_rate) const;

    double delta_min() const { return delta_min_; } ///< grid start [m]
    double delta_max() const { return delta_max_; } ///< grid end [m]
    /// Largest midpoint force error found by the verification (relative, as in the options) [-].
    double force_error() const { return force_error_; }

private:
    struct Node {
        double f, gf; ///< force [N] and df/ds [N]
        double c, gc; ///< damping [N s/m] and dc/ds [N s/m]
    };
    const common::ContactLaw* law_;
    double u_s_ = 0.0;
    double delta_min_ = 0.0, delta_max_ = 0.0;
    double s0_ = 0.0, h_ = 0.0, inv_h_ = 0.0;
    int intervals_ = 0;
    double M_ = 0.0, L_ = 0.0;
    unsigned flags_ = 0;
    std::vector<Node> nodes_;
    /// Largest midpoint errors of force, stiffness and damping found by the verification [-].
    double force_error_ = 0.0, stiffness_error_ = 0.0, damping_error_ = 0.0;

    Node node_at(double s) const;
    common::ContactResponse interpolate(double s) const;
};

} // namespace bearing
