#pragma once
/// Cross-section of the outer ring of a deep-groove ball bearing (paper section 5, Figure 9).
///
/// Coordinates: cylindrical (r, theta, z) with z along the bearing axis and z = 0 the mid-plane of the
/// ring (the raceway groove is centred axially, so the section is symmetric in z). The section is the
/// region R_s <= r <= R_o, |z| <= W/2 minus the groove: a circular arc of radius r_g whose centre of
/// curvature lies at (r_c, 0), r_c = d_o/2 - r_g, cut into the bore (shoulder/land cylinder r = R_s).
/// The arc meets the shoulders at z = +-z0 (groove half-width). The raceway is that arc:
/// r(z) = r_c + sqrt(r_g^2 - z^2) for |z| <= z0. Edge chamfers are not modelled.

#include <Eigen/Core>

namespace bearing {

/// Geometry of the outer-ring cross-section. All lengths [m].
struct RingSection {
    double outer_diameter = 0.0;         ///< OD, 2 R_o [m]
    double width = 0.0;                  ///< axial width W [m]
    double shoulder_diameter = 0.0;      ///< land/shoulder (bore) diameter 2 R_s [m]
    double groove_bottom_diameter = 0.0; ///< raceway groove bottom diameter d_o [m]
    double groove_radius = 0.0;          ///< groove curvature radius r_g [m]

    /// Outer ring of a deep-groove ball bearing: r_g = f_o D, d_o = d_m + D + clearance/2
    /// (docs/physics_conventions.md, Reference bearing 6202). od, width, shoulder_d, pitch_d d_m, ball_d D,
    /// radial clearance [m]; f_o [-] must be in (0.5, 1). The result is validated.
    static RingSection deep_groove_outer(double od, double width, double shoulder_d, double pitch_d,
                                         double ball_d, double f_o, double radial_clearance);

    /// The reference DGBB 6202 outer ring (docs/physics_conventions.md, Reference bearing 6202: OD 35, W 11,
    /// shoulder 30.4, d_m 25, D 5.953 mm, f_o 0.53, clearance 10 um).
    static RingSection reference_6202();

    /// Throws common::Error naming the quantity and its value for impossible geometry: non-positive or
    /// non-finite sizes, shoulder >= OD, groove bottom <= shoulder (no groove), groove bottom >= OD
    /// (groove deeper than the ring), groove depth >= r_g (arc beyond a half circle: undercut), or a groove
    /// wider than the ring (no lands left).
    void validate() const;

    double outer_radius() const { return 0.5 * outer_diameter; }                 ///< R_o [m]
    double shoulder_radius() const { return 0.5 * shoulder_diameter; }           ///< R_s [m]
    double groove_bottom_radius() const { return 0.5 * groove_bottom_diameter; } ///< d_o/2 [m]
    /// Radius of the groove's centre of curvature r_c = d_o/2 - r_g [m].
    double groove_centre_radius() const { return groove_bottom_radius() - groove_radius; }
    /// Groove depth d_o/2 - R_s [m].
    double groove_depth() const { return groove_bottom_radius() - shoulder_radius(); }
    /// Axial half-width z0 of the groove: the arc meets the shoulder at z = +-z0 [m].
    double groove_half_width() const;
    /// Half opening angle of the arc seen from its centre of curvature, asin(z0/r_g) [rad].
    double groove_half_angle() const;
    /// Raceway radius r(z) = r_c + sqrt(r_g^2 - z^2) at axial position z [m]; |z| <= z0 is not checked.
    double raceway_radius(double z) const;
    /// Raceway point (r, z) [m] at axial position z [m] (|z| <= z0 is not checked).
    Eigen::Vector2d raceway_point(double z) const { return {raceway_radius(z), z}; }
    /// Axial position of the raceway point at contact angle alpha [rad], measured at the groove centre of
    /// curvature from the groove bottom (positive alpha = positive z): z = r_g sin(alpha) [m].
    double raceway_z_at_angle(double alpha) const;
    /// Outward unit normal of the raceway surface (pointing out of the ring material, towards the groove
    /// centre of curvature) at axial position z, as (n_r, n_z) [-].
    Eigen::Vector2d raceway_normal(double z) const;
    /// Exact cross-section area [m^2].
    double area() const;
};

} // namespace bearing
