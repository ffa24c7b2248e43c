#pragma once
/// The EHL spring: the approach of a lubricated contact at load f is delta = Delta_inf(M(f), L) c(f)
/// (eq 7; dimensionless eq 10). Only the load -> approach direction is explicit; this header inverts it
/// for any source of Delta_inf (the paper's fits or an interpolated table).

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace common {

/// Delta_inf and d Delta_inf/d ln M returned by a source at one M.
struct DeltaInfSample {
    double value; ///< Delta_inf [-]
    double dlnM;  ///< d Delta_inf / d ln M [-]
};

/// Result of inverting the spring at one approach.
struct SpringSolution {
    double force;     ///< load f with delta(f) = target [N] (or [-] in the dimensionless form)
    double stiffness; ///< df/d delta [N/m] (or [-])
    double M;         ///< load parameter at the solution [-]
    int iterations;   ///< Newton iterations used
};

/// Solves delta(f) = Delta_inf(m_coef f) (f/k_hertz)^(2/3) = target for f > 0 by Newton in ln f,
/// safeguarded by a bracket. `source(M)` returns DeltaInfSample. Requires, and relies on, the spring
/// being monotone: d delta/d ln f = c (2/3 Delta_inf + dDelta_inf/dlnM) > 0.
/// m_coef = M/f [1/N], k_hertz [N/m^1.5]. Dimensionless eq 10: m_coef = M, k_hertz = 1, f = I.
template <class Source>
SpringSolution solve_ehl_spring(double target, double m_coef, double k_hertz, const Source& source) {
    require_finite("approach", target);
    auto residual = [&](double s, double& slope, double& M) {
        const double f = std::exp(s);
        M = m_coef * f;
        const DeltaInfSample d = source(M);
        const double c = std::cbrt((f / k_hertz) * (f / k_hertz));
        slope = c * (2.0 / 3.0 * d.value + d.dlnM);
        return d.value * c - target;
    };
    // Start: dry Hertz for a positive approach (the EHL contact is stiffer at equal approach, so the
    // root lies above it); otherwise the load where the Hertzian approach equals |target|. Newton in ln f
    // from there; until the root is bracketed a step is limited to +-step (growing 1.5x per step, so a
    // far root is bracketed geometrically), afterwards a step leaving the bracket is a bisection.
    const double dry = k_hertz * std::pow(std::fabs(target) > 0.0 ? std::fabs(target) : 1e-30, 1.5);
    double s = std::log(dry);
    double slope = 0.0;
    double M = 0.0;
    double g = residual(s, slope, M);
    double lo = -INFINITY;
    double hi = INFINITY;
    double step = 1.0;
    int iterations = 0;
    bool converged = g == 0.0;
    for (; iterations < 200 && !converged; ++iterations) {
        if (g < 0.0)
            lo = s;
        else
            hi = s;
        const bool bracketed = lo > -INFINITY && hi < INFINITY;
        double sn = (slope > 0.0 && std::isfinite(slope)) ? s - g / slope : NAN;
        // converged when the Newton step is below 1e-14 in ln f: s is then the root to rounding (taking the
        // step could round back onto the bracket end s and bisect away from the root)
        if (std::fabs(sn - s) < 1e-14) {
            converged = true;
            break;
        }
        if (bracketed) {
            if (!(sn > lo && sn < hi)) sn = 0.5 * (lo + hi);
        } else {
            // the residual rises with s: the root is above s where g < 0
            const double dir = g < 0.0 ? 1.0 : -1.0;
            if (!((sn - s) * dir > 0.0)) sn = s + dir * step;
            sn = std::clamp(sn, s - step, s + step);
            step *= 1.5;
        }
        s = sn;
        g = residual(s, slope, M);
        converged = g == 0.0 || (bracketed && hi - lo < 1e-14);
    }
    if (!converged) throw Error("EHL spring: no load found for approach " + format_value(target));
    const double f = std::exp(s);
    if (!(slope > 0.0) || !std::isfinite(f))
        throw Error("EHL spring: non-monotone Delta_inf at M = " + format_value(M));
    return {f, f / slope, M, iterations};
}

} // namespace common
