#include "common/physics/ehl_fits.hpp"

#include "common/core/error.hpp"

#include <cmath>

namespace common {

namespace {

void check_L(double L) {
    require_range("L", L, fit_domain.L_min, fit_domain.L_max);
}

bool check_M(double M, MRange policy) {
    require_positive("M", M);
    const bool inside = M >= fit_domain.M_min && M <= fit_domain.M_max;
    if (!inside && policy == MRange::strict) require_range("M", M, fit_domain.M_min, fit_domain.M_max);
    return inside;
}

/// Real-valued odd root: sign(x) |x|^(1/n).
double odd_root(double x, double n) {
    return std::copysign(std::pow(std::fabs(x), 1.0 / n), x);
}

} // namespace

PowerLaw delta_inf_fit_kappa_1(double L) {
    check_L(L);
    const double p = odd_root(std::pow(4.0 - 0.2 * L, 7) + std::pow(3.5 + 0.1 * L, 7), 7.0);
    const double q = -(0.6 + 0.6 / std::sqrt(L + 3.0));
    return {p, q};
}

PowerLaw delta_inf_fit_kappa_022(double L) {
    check_L(L);
    const double p = odd_root(std::pow(13.6 - 0.6 * L, 5) + std::pow(10.0 + 0.14 * L, 5), 5.0);
    const double q = -odd_root(0.19 + std::pow(0.88 - 0.028 * L, 5), 5.0);
    return {p, q};
}

PowerLaw delta_inf_fit_kappa_005(double L) {
    check_L(L);
    const double p = 47.6 - 3.35 * L + 0.20 * L * L - 0.0036 * L * L * L;
    const double q =
        -odd_root(std::pow(0.752 - 0.04 * L + 0.0005 * L * L, 3) + std::pow(0.8 - 0.002 * L, 3), 3.0);
    return {p, q};
}

DeltaInf delta_inf_fit(double M, double L, double kappa, MRange policy) {
    const bool inside = check_M(M, policy);
    check_L(L);
    // kappa computed from geometry may miss the bound by rounding: accept 1e-9 relative and clamp.
    if (kappa < fit_domain.kappa_min && kappa >= fit_domain.kappa_min * (1.0 - 1e-9))
        kappa = fit_domain.kappa_min;
    require_range("kappa", kappa, fit_domain.kappa_min, fit_domain.kappa_max);
    const double lnM = std::log(M);
    auto eval = [&](PowerLaw pl) {
        const double pMq = pl.p * std::exp(pl.q * lnM);
        return DeltaInf{1.0 - pMq, -pl.q * pMq, inside};
    };
    constexpr double k_mid = 0.22;
    PowerLaw lo;
    PowerLaw hi;
    double w; // weight of `hi` in ln(kappa)
    if (kappa >= k_mid) {
        lo = delta_inf_fit_kappa_022(L);
        hi = delta_inf_fit_kappa_1(L);
        w = std::log(kappa / k_mid) / std::log(1.0 / k_mid);
    } else {
        lo = delta_inf_fit_kappa_005(L);
        hi = delta_inf_fit_kappa_022(L);
        w = std::log(kappa / fit_domain.kappa_min) / std::log(k_mid / fit_domain.kappa_min);
    }
    const DeltaInf a = eval(lo);
    const DeltaInf b = eval(hi);
    return {(1.0 - w) * a.value + w * b.value, (1.0 - w) * a.dlnM + w * b.dlnM, inside};
}

Eq11Damping eq11_damping(double M, double L, MRange policy) {
    const bool inside = check_M(M, policy);
    check_L(L);
    const double r = 0.98 - L / 60.0;
    const double s = -0.83 - L / 125.0;
    const double C = r * std::pow(M, s);
    return {C, s * C, inside};
}

} // namespace common
