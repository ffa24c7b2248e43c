#pragma once
/// The paper's analytic curve fits, in their corrected form (docs/physics_conventions.md, Corrected
/// equations): Delta_inf(M, L) = 1 - p(L) M^q(L) for kappa = 1 (eq 6), 0.22 (eqs 23-24), 0.05 (eqs 25-26),
/// interpolated linearly in ln(kappa) in between, and the circular-contact damping C = r M^s (eq 11).

namespace common {

/// Validity box of the fits: roughly M in [5, 2000], L in [0, 25], kappa in [0.05, 1]
/// (docs/physics_conventions.md, Conventions).
struct FitDomain {
    double M_min = 5.0;
    double M_max = 2000.0;
    double L_min = 0.0;
    double L_max = 25.0;
    double kappa_min = 0.05;
    double kappa_max = 1.0;
};

/// The default validity box.
inline constexpr FitDomain fit_domain{};

/// What to do with M outside [M_min, M_max]. L and kappa outside their ranges are always errors:
/// there the fits turn complex, negative or non-monotone.
enum class MRange {
    strict,    ///< throw common::Error
    power_law, ///< continue the fitted power law 1 - p M^q (documented tail; tends to Hertz as M -> inf)
};

/// p(L), q(L) of one fitted ellipticity.
struct PowerLaw {
    double p; ///< coefficient [-]
    double q; ///< exponent (< -2/3 on the whole L range, which makes the EHL spring monotone) [-]
};

/// eq 6 (kappa = 1), corrected q(L) = -(0.6 + 0.6 (L+3)^(-1/2)).
PowerLaw delta_inf_fit_kappa_1(double L);
/// eqs 23-24 (kappa = 0.22), corrected q(L) = -(0.19 + (0.88 - 0.028 L)^5)^(1/5).
PowerLaw delta_inf_fit_kappa_022(double L);
/// eqs 25-26 (kappa = 0.05), corrected q(L) = -((0.752 - 0.04 L + 0.0005 L^2)^3 + (0.8 - 0.002 L)^3)^(1/3).
PowerLaw delta_inf_fit_kappa_005(double L);

/// Delta_inf and its derivative d Delta_inf / d ln M.
struct DeltaInf {
    double value;   ///< Delta_inf [-]
    double dlnM;    ///< d Delta_inf / d ln M [-]
    bool in_domain; ///< false when M was outside [M_min, M_max] and the power law was continued
};

/// Delta_inf(M, L, kappa) from the fits with ln(kappa) interpolation between 1, 0.22 and 0.05.
DeltaInf delta_inf_fit(double M, double L, double kappa, MRange policy = MRange::strict);

/// C(M, L) = r M^s with r = 0.98 - L/60, s = -0.83 - L/125 (eq 11; kappa = 1, Omega = 5.13).
struct Eq11Damping {
    double value;   ///< C [-]
    double dlnM;    ///< dC/d ln M [-]
    bool in_domain; ///< false when M was outside [M_min, M_max] and the power law was continued
};
Eq11Damping eq11_damping(double M, double L, MRange policy = MRange::strict);

} // namespace common
