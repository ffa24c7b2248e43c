#pragma once
/// Dimensionless groups of the EHL point contact: Moes M, L (Appendix B), the Hertzian-scaling
/// parameters alpha-bar and lambda (eq 2 and footnote), Omega (eq 5) and the damping scaling (eq 9).
/// u_s is always the *sum* velocity u1 + u2 [m/s] (docs/physics_conventions.md, Conventions).

#include "common/physics/hertz.hpp"

namespace common {

/// Moes load and lubricant parameters.
struct MoesParameters {
    double M; ///< load parameter M = f/(E' Rx^2) (E' Rx/(eta0 u_s))^(3/4) [-]
    double L; ///< lubricant parameter L = alpha E' (eta0 u_s/(E' Rx))^(1/4) [-]
};

/// M, L from load f [N], E' [Pa], Rx [m], eta0 [Pa s], alpha [1/Pa], sum velocity u_s > 0 [m/s].
MoesParameters moes_parameters(double load, double e_prime, double Rx, double eta0, double alpha, double u_s);

/// Load f [N] giving load parameter M at sum velocity u_s [m/s] (inverse of M).
double load_from_moes_M(double M, double e_prime, double Rx, double eta0, double u_s);

/// Sum velocity u_s [m/s] giving lubricant parameter L > 0 (inverse of L).
double sum_velocity_from_moes_L(double L, double e_prime, double Rx, double eta0, double alpha);

/// alpha_bar = alpha p_h from (M, L, kappa) (footnote of section 3; D = Rx/Ry of kappa) [-].
double alpha_bar(double M, double L, double kappa);

/// lambda of eq 2 from (M, kappa) (footnote of section 3) [-].
double lambda_parameter(double M, double kappa);

/// lambda of eq 2 directly: 6 u_s eta0 (2R)^2/(a^3 p_h) (E/K)^2 [-].
double lambda_parameter(const HertzGeometry& g, const HertzContact& c, double eta0, double u_s);

/// Dimensionless frequency Omega of eq 5 (corrected): Omega^2 = 8 f R E/(m u_s^2 K), with the ball
/// (effective) mass m [kg], load f [N], sum velocity u_s [m/s].
double omega_parameter(const HertzGeometry& g, double load, double mass, double u_s);

/// Dimensionless damping C = c a u_s K/(4 f R E) of eq 9 from the damping constant c [N s/m].
double damping_dimensionless(const HertzGeometry& g, double load, double u_s, double c);

/// Damping constant c [N s/m] from the dimensionless C (inverse of eq 9).
double damping_dimensional(const HertzGeometry& g, double load, double u_s, double C);

/// Factor s(kappa, M) with H_hertz = s H_moes, converting a film thickness in Moes units
/// (h/Rx (E' Rx/(eta0 u_s))^(1/2)) to the Hertzian scaling h/c (docs/physics_conventions.md, Validation
/// formulas): s = (2/(1+D)) (E/K) (pi (1+D)/(6 kappa E M))^(2/3).
double moes_to_hertz_film_factor(double M, double kappa);

} // namespace common
