#pragma once
/// Complete elliptic integrals in the paper's convention (docs/physics_conventions.md, Conventions).
///
/// The paper writes K = K(1 - kappa^2), E = E(1 - kappa^2): the argument is the *parameter*
/// m = 1 - kappa^2, whereas std::comp_ellint_1/2 take the *modulus* k = sqrt(m).

namespace common {

/// K and E at parameter m = 1 - kappa^2 [-].
struct EllipticKE {
    double K; ///< complete elliptic integral of the first kind K(m) [-]
    double E; ///< complete elliptic integral of the second kind E(m) [-]
};

/// K(m), E(m) with m = 1 - kappa^2, by the arithmetic-geometric mean (relative error ~1e-16).
/// kappa in (0, 1]; kappa = 1 gives K = E = pi/2.
EllipticKE elliptic_ke(double kappa);

/// Radii ratio D = Rx/Ry of a Hertzian contact of ellipticity kappa = a/b:
/// D = kappa^2 (K - E) / (E - kappa^2 K) (exact Hertz relation; monotone increasing, D(1) = 1).
double radii_ratio_from_ellipticity(double kappa);

/// Inverse of radii_ratio_from_ellipticity: the exact ellipticity kappa in (0, 1] for D = Rx/Ry in
/// (0, 1], by safeguarded Newton in ln(kappa) from the Hamrock-Brewe start (to ~1e-14 relative).
double ellipticity_from_radii_ratio(double D);

} // namespace common
