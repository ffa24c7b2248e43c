#pragma once
/// Finite element model of an axisymmetric ring: Fourier (semi-analytical) axisymmetric solid elements,
/// 9-node Lagrange quadrilaterals (Q9) in the (r, z) section, consistent mass, 3 x 3 Gauss integration
/// (paper section 5, Figure 9).
///
/// Each circumferential harmonic n >= 0 is an independent 2-D problem with 3 DOF per node, the amplitudes
/// (U_r, U_theta, U_z) [m] (DOF index 3 node + {0, 1, 2}). Physical displacement of harmonic n:
///   cos type (n >= 1): u_r = U_r cos(n theta), u_theta =  U_theta sin(n theta), u_z = U_z cos(n theta)
///   sin type (n >= 1): u_r = U_r sin(n theta), u_theta = -U_theta cos(n theta), u_z = U_z sin(n theta)
///   n = 0           : u_r = U_r, u_theta = U_theta, u_z = U_z (axisymmetric + torsion, decoupled)
/// The sin type is the cos type rotated by pi/(2n), so both share the same matrices. u_r is positive
/// outwards, u_theta positive in the direction of increasing theta, u_z along +z; (r, theta, z) is
/// right-handed, theta = 0 on the x axis. The matrices include the circumferential integral (pi for n >= 1,
/// 2 pi for n = 0), so U^T K U / 2 is the physical strain energy of the harmonic and a point force P at
/// angle theta0 has the harmonic load P N cos(n theta0) (cos type) or P N sin(n theta0) (sin type).

#include "bearing_sim/ring/ring_mesh.hpp"
#include "bearing_sim/ring/subspace_eigen.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

namespace bearing {

/// Isotropic linear-elastic material of the ring.
struct RingMaterial {
    double youngs_modulus = 206e9; ///< E [Pa]
    double poisson_ratio = 0.3;    ///< nu [-], in (-1, 0.5)
    double density = 7800.0;       ///< rho [kg/m^3]

    /// Throws common::Error naming the property for non-physical values.
    void validate() const;
};

/// Displacement component index within a node's 3 DOF.
enum class Component : int { r = 0, theta = 1, z = 2 };

/// Assembled matrices of one harmonic (dimension 3 x nodes).
struct HarmonicMatrices {
    Eigen::SparseMatrix<double> stiffness; ///< K_n [N/m]
    Eigen::SparseMatrix<double> mass;      ///< M_n [kg]
};

/// FE model of an axisymmetric ring: geometry, material and harmonic matrices.
class RingFe {
public:
    /// Precomputes shape-function data at every Gauss point. Throws common::Error for an invalid material
    /// or a mesh with a non-positive Jacobian or a node at r <= 0.
    RingFe(RingMesh mesh, RingMaterial material);

    const RingMesh& mesh() const { return mesh_; }
    int node_count() const { return mesh_.node_count(); }
    int dof_count() const { return 3 * node_count(); }
    /// DOF index of component c of a node.
    static int dof(int node, Component c) { return 3 * node + static_cast<int>(c); }

    /// Stiffness and consistent mass of harmonic n >= 0 (eq 15-16's [k_j], [m_j] restricted to harmonic n).
    HarmonicMatrices matrices(int n) const;
    /// Section integral over the mesh: area [m^2].
    double area() const;
    /// Ring mass 2 pi rho int r dA [kg].
    double mass() const;

    /// Exact rigid-body modes of harmonic n as columns (cos type): n = 0: axial translation U_z = 1 and
    /// rotation about the axis U_theta = r [m per rad]; n = 1: translation along x (U_r = 1, U_theta = -1)
    /// and rotation about y (U_r = z, U_theta = -z, U_z = -r); n >= 2: none (zero columns).
    Eigen::MatrixXd rigid_modes(int n) const;

    /// The `count` lowest free-free modes of harmonic n (rigid modes included, eigenvalue = their Rayleigh
    /// quotient, numerically zero), M_n-orthonormal, ascending.
    ModeSet free_modes(int n, int count) const;

    /// Work-equivalent harmonic load vector of a unit-amplitude line force (f_r, f_z) [N] applied at the
    /// raceway point of axial position z [m] (interpolated with the quadratic shape functions of the raceway
    /// edge containing z). Throws common::Error if the mesh has no raceway or z is outside it.
    Eigen::VectorXd raceway_load(double z, double f_r, double f_z) const;

    /// Shift used to factorise singular free-free matrices [rad^2/s^2] (tiny, relative to diag K / diag M).
    double singular_shift(const HarmonicMatrices& m) const;

private:
    /// Shape data at one Gauss point.
    struct GaussPoint {
        Eigen::Matrix<double, 9, 1> N;    ///< shape functions
        Eigen::Matrix<double, 9, 1> dNdr; ///< dN/dr [1/m]
        Eigen::Matrix<double, 9, 1> dNdz; ///< dN/dz [1/m]
        double r;                         ///< radius [m]
        double weight;                    ///< Gauss weight x |det J| [m^2]
    };
    RingMesh mesh_;
    RingMaterial material_;
    std::vector<GaussPoint> gauss_; ///< 9 per element, element-major
};

} // namespace bearing
