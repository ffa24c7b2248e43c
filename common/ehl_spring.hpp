#pragma once
/// The EHL spring: the approach of a lubricated contact at load f is delta = Delta_inf(M(f), L) c(f)
/// (eq 7; dimensionless eq 10). Only the load -> approach direction is explicit; this header inverts it
/// for any source of Delta_inf (the paper's fits or an interpolated table).

#include "common/error.hpp"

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
    // root lies above it); otherwise the load where the Hertzian approach equals |target|.
    const double dry = k_hertz * std::pow(std::fabs(target) > 0.0 ? std::fabs(target) : 1e-30, 1.5);
    double s = std::log(dry);
    double slope = 0.0;
    double M = 0.0;
    double g = residual(s, slope, M);
    double lo = -INFINITY;
    double hi = INFINITY;
    // Bracket the root by geometric expansion.
    double step = 1.0;
    for (int it = 0; it < 200 && g != 0.0; ++it) {
        if (g < 0.0) {
            lo = s;
            if (hi < INFINITY) break;
            s += step;
        } else {
            hi = s;
            if (lo > -INFINITY) break;
            s -= step;
        }
        step *= 1.5;
        g = residual(s, slope, M);
    }
    if (!(lo > -INFINITY && hi < INFINITY) && g != 0.0)
        throw Error("EHL spring: no load found for approach " + format_value(target));
    int iterations = 0;
    for (; iterations < 100 && g != 0.0; ++iterations) {
        if (g < 0.0)
            lo = s;
        else
            hi = s;
        double sn = (slope > 0.0) ? s - g / slope : 0.5 * (lo + hi);
        if (!(sn > lo && sn < hi)) sn = 0.5 * (lo + hi);
        const double ds = sn - s;
        s = sn;
        g = residual(s, slope, M);
        if (std::fabs(ds) < 1e-14 || hi - lo < 1e-14) break;
    }
    const double f = std::exp(s);
    if (!(slope > 0.0) || !std::isfinite(f))
        throw Error("EHL spring: non-monotone Delta_inf at M = " + format_value(M));
    return {f, f / slope, M, iterations};
}

} // namespace common
