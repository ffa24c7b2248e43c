#pragma once
/// Hertz theory of the dry elliptical point contact in the paper's conventions (Appendix B;
/// docs/physics_conventions.md, Conventions).
///
/// x is the rolling (flow) direction, kappa = a/b <= 1, R = (1/Rx + 1/Ry)^-1 and
/// 2/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2.

namespace common {

/// Reduced modulus E' from 2/E' = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 [Pa].
double reduced_modulus(double E1, double nu1, double E2, double nu2);

/// Load-independent part of a Hertzian contact: geometry, ellipticity and the load-deflection constant.
struct HertzGeometry {
    double Rx;      ///< reduced radius in the rolling direction [m]
    double Ry;      ///< reduced radius across the rolling direction [m], Ry >= Rx
    double R;       ///< R = (1/Rx + 1/Ry)^-1 [m]
    double D;       ///< radii ratio Rx/Ry [-]
    double kappa;   ///< ellipticity a/b from the exact Hertz relation [-]
    double K;       ///< K(1 - kappa^2) [-]
    double E;       ///< E(1 - kappa^2) [-]
    double e_prime; ///< reduced modulus E' [Pa]
    double k_hertz; ///< load-deflection constant: f = k_hertz delta^(3/2) [N/m^1.5] (eq 7 with Delta = 1)
};

/// Builds the geometry of a contact; requires 0 < Rx <= Ry (finite), Rx/Ry >= 1e-12 and E' > 0.
HertzGeometry hertz_geometry(double Rx, double Ry, double e_prime);

/// Load-dependent Hertzian contact quantities.
struct HertzContact {
    double load;      ///< normal load f [N]
    double a;         ///< semi-axis in the rolling direction a [m]
    double b;         ///< semi-axis across, b = a/kappa [m]
    double p_h;       ///< maximum Hertzian pressure p_h = 3 f/(2 pi a b) [Pa]
    double approach;  ///< mutual approach c = a^2 K/(2 R E) [m]
    double stiffness; ///< df/d(delta) = 3 f/(2 c) [N/m]
};

/// Hertzian contact under load f >= 0 [N] (f = 0 gives all zeros).
HertzContact hertz_contact(const HertzGeometry& g, double load);

/// Semi-axis a [m] at load f [N]: a = (3 f R/E')^(1/3) (2 kappa E/pi)^(1/3).
double hertz_semi_axis_a(const HertzGeometry& g, double load);

/// Dry Hertzian load [N] at approach delta [m]: k_hertz delta^1.5 for delta > 0, else 0.
double hertz_load_from_approach(const HertzGeometry& g, double delta);

/// Dry Hertzian approach [m] at load f >= 0 [N]: (f/k_hertz)^(2/3).
double hertz_approach_from_load(const HertzGeometry& g, double load);

} // namespace common
