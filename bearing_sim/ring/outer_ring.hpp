#pragma once
/// The outer ring as the bearing model sees it: generalised coordinates q with reduced mass and stiffness,
/// the analytic raceway displacement map (u_r, u_z) = Psi(theta, z) q at any raceway point, and the content
/// of a vector per circumferential harmonic (for mode labels). Two implementations: the flexible CMS ring
/// (the paper's model) and a rigid ring (five rigid-body DOFs; the rigid-ring limit used for validation).

#include "bearing_sim/ring/cms.hpp"
#include "bearing_sim/ring/ring_section.hpp"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace bearing {

/// Outer-ring model interface (coordinates q; all displacements [m]).
class OuterRing {
public:
    virtual ~OuterRing() = default;
    /// Number of generalised coordinates.
    virtual int size() const = 0;
    /// Reduced mass matrix [kg].
    virtual const Eigen::MatrixXd& mass() const = 0;
    /// Reduced stiffness matrix [N/m] (free-free: singular).
    virtual const Eigen::MatrixXd& stiffness() const = 0;
    /// Raceway map at angle theta [rad] and axial raceway position z [m]: (u_r, u_z)^T = out q.
    virtual void raceway_map(double theta, double z,
                             Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const = 0;
    /// Coordinates of the unit rigid motions (columns: x, y, z translation [1 m], rotations about x, y [1
    /// rad]).
    virtual Eigen::Matrix<double, Eigen::Dynamic, 5> rigid_motions() const = 0;
    /// Per-harmonic, per-component (r, theta, z) mass-weighted content of q (harmonics 0 .. N).
    virtual std::vector<HarmonicEnergy> harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const = 0;
    /// The cross-section (groove geometry).
    virtual const RingSection& section() const = 0;
    /// "flexible (CMS ...)" or "rigid".
    virtual std::string description() const = 0;

    /// Generalised force of a resultant (F_x, F_z) [N] applied as line loads around the groove bottom
    /// (radial p(theta) = F_x cos(theta)/pi, axial F_z/(2 pi) per radian).
    Eigen::VectorXd external_force(double Fx, double Fz) const;
};

/// The flexible outer ring reduced by CMS.
class CmsOuterRing final : public OuterRing {
public:
    explicit CmsOuterRing(CmsRing cms) : cms_(std::move(cms)) {}
    int size() const override { return cms_.size(); }
    const Eigen::MatrixXd& mass() const override { return cms_.mass(); }
    const Eigen::MatrixXd& stiffness() const override { return cms_.stiffness(); }
    void raceway_map(double theta, double z,
                     Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const override {
        cms_.raceway_map(theta, z, out);
    }
    Eigen::Matrix<double, Eigen::Dynamic, 5> rigid_motions() const override;
    std::vector<HarmonicEnergy> harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const override {
        return cms_.harmonic_energy(q);
    }
    const RingSection& section() const override { return cms_.section(); }
    std::string description() const override;
    const CmsRing& cms() const { return cms_; }

private:
    CmsRing cms_;
};

/// A rigid outer ring of the bearing model (ring.model = rigid; Harris' closed-form rigid-ring statics are
/// harris_axial_equilibrium, contact/rigid_ring_statics.hpp): q = (x, y, z, phi_x, phi_y), translations [m]
/// and small rotations [rad] about the ring centre; u_r = x cos + y sin + z_p (phi_y cos - phi_x sin),
/// u_z = z + r(z_p) (phi_x sin - phi_y cos).
class RigidOuterRing final : public OuterRing {
public:
    /// Mass and diametral inertia of the annulus between the shoulder diameter and the OD [kg, kg m^2].
    RigidOuterRing(const RingSection& section, double density);
    int size() const override { return 5; }
    const Eigen::MatrixXd& mass() const override { return mass_; }
    const Eigen::MatrixXd& stiffness() const override { return stiffness_; }
    void raceway_map(double theta, double z,
                     Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const override;
    Eigen::Matrix<double, Eigen::Dynamic, 5> rigid_motions() const override;
    std::vector<HarmonicEnergy> harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const override;
    const RingSection& section() const override { return section_; }
    std::string description() const override { return "rigid"; }

private:
    RingSection section_;
    Eigen::MatrixXd mass_, stiffness_;
};

} // namespace bearing
