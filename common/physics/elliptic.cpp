#include "common/physics/elliptic.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace common {

EllipticKE elliptic_ke(double kappa) {
    require_range("kappa", kappa, 1e-12, 1.0);
    // AGM of (1, kappa): K = pi / (2 a_inf); E = K (1 - sum 2^(n-1) c_n^2), c_0^2 = m.
    double a = 1.0;
    double g = kappa;
    double m = (1.0 - kappa) * (1.0 + kappa);
    double sum = 0.5 * m;
    double pow2 = 0.5;
    for (int it = 0; it < 64; ++it) {
        const double c = 0.5 * (a - g);
        pow2 *= 2.0;
        sum += pow2 * c * c;
        const double an = 0.5 * (a + g);
        g = std::sqrt(a * g);
        a = an;
        if (std::fabs(c) <= 1e-17 * a) break;
    }
    const double K = std::numbers::pi / (2.0 * a);
    return {K, K * (1.0 - sum)};
}

double radii_ratio_from_ellipticity(double kappa) {
    require_range("kappa", kappa, 1e-12, 1.0);
    if (kappa == 1.0) return 1.0;
    const auto [K, E] = elliptic_ke(kappa);
    const double k2 = kappa * kappa;
    return k2 * (K - E) / (E - k2 * K);
}

namespace {

/// d ln D / d ln kappa by the analytic derivatives of K(m), E(m).
double dlnD_dlnkappa(double kappa) {
    const auto [K, E] = elliptic_ke(kappa);
    const double k2 = kappa * kappa;
    const double m = 1.0 - k2;
    const double dK_dm = (E - (1.0 - m) * K) / (2.0 * m * (1.0 - m));
    const double dE_dm = (E - K) / (2.0 * m);
    const double dm_dlnk = -2.0 * k2;
    const double dK = dK_dm * dm_dlnk;
    const double dE = dE_dm * dm_dlnk;
    // ln D = 2 ln kappa + ln(K - E) - ln(E - kappa^2 K)
    const double num = K - E;
    const double den = E - k2 * K;
    return 2.0 + (dK - dE) / num - (dE - 2.0 * k2 * K - k2 * dK) / den;
}

} // namespace

double ellipticity_from_radii_ratio(double D) {
    require_range("Rx/Ry", D, 1e-12, 1.0);
    if (D >= 1.0 - 1e-15) return 1.0;
    const double target = std::log(D);
    double lo = std::log(1e-9);
    double hi = 0.0;
    double x = -std::log(1.0339) + 0.636 * std::log(D); // Hamrock-Brewe: 1/kappa ~ 1.0339 D^-0.636
    if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
    for (int it = 0; it < 100; ++it) {
        const double kappa = std::exp(x);
        const double f = std::log(radii_ratio_from_ellipticity(kappa)) - target;
        if (f > 0.0)
            hi = x;
        else
            lo = x;
        double step = f / dlnD_dlnkappa(kappa);
        double xn = x - step;
        if (!(xn > lo && xn < hi) || !std::isfinite(xn)) {
            xn = 0.5 * (lo + hi);
            step = x - xn;
        }
        x = xn;
        if (std::fabs(step) < 1e-15 || hi - lo < 1e-15) break;
    }
    return std::min(1.0, std::exp(x));
}

} // namespace common
