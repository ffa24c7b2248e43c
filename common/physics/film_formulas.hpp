#pragma once
/// Published film-thickness formulas used as independent references (docs/physics_conventions.md,
/// Validation formulas).

namespace common {

/// Nijenbanning, Venner & Moes (1994) central film thickness in Moes units
/// Hc = hc/Rx (E' Rx/(eta0 u_s))^(1/2), for load parameter M, lubricant parameter L and D = Rx/Ry.
/// Fitted to Barus, incompressible solutions.
double nijenbanning_central_film(double M, double L, double D);

/// Hamrock-Dowson central and minimum film thickness [m].
struct HamrockDowsonFilm {
    double hc;   ///< central film thickness [m]
    double hmin; ///< minimum film thickness [m]
};

/// Hamrock-Dowson formulas with k = b/a = 1/kappa, U = eta0 u_mean/(E' Rx), u_mean = u_s/2,
/// G = alpha E', W = f/(E' Rx^2).
HamrockDowsonFilm hamrock_dowson_film(double load, double e_prime, double Rx, double kappa, double eta0,
                                      double alpha, double u_s);

} // namespace common
