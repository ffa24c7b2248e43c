#pragma once
/// Component mode synthesis of the flexible outer ring with analytic raceway interface functions
/// (paper section 5, eqs 14-18).
///
/// Every raceway node is an interface node. The interface displacements are analytic: per circumferential
/// harmonic n = 0 .. N_f (cos and, for n >= 1, sin) and Chebyshev order m = 0 .. N_c
///   u_r(theta, z) = sum (a_r cos n theta + b_r sin n theta) T_m(zeta),  zeta = z / z0            (eq 17)
///   u_z(theta, z) = sum (a_z cos n theta + b_z sin n theta) T_m(rho),   rho = (r(z) - r_m) / r_h  (eq 18)
/// with z the axial raceway position (z = 0 the groove centre plane), z0 the groove half-width (the arc meets
/// the shoulders at z = +-z0, so zeta is in [-1, 1] on the whole raceway), r(z) the raceway radius at z,
/// r_m = (R_s + d_o/2)/2 and r_h = (d_o/2 - R_s)/2 (rho = +1 at the groove bottom, -1 at the shoulders).
/// The T_m(rho) span the same functions as the paper's T_m(r/r0) (polynomials of degree N_c in r); the affine
/// argument only keeps them well conditioned. u_r linear in z and u_z linear in r make every rigid motion of
/// the ring (translations, tilts) and every rigid motion of the cross-section (twist) exact with N_c >= 1.
///
/// Tangential raceway displacement: contacts are frictionless, so u_theta on the raceway is not prescribed;
/// it is an interior DOF, free in the constraint modes (zero tangential interface force). The fixed-interface
/// problem (u_r = u_z = 0 on the raceway) is then non-singular for every n >= 1; for n = 0 the torsion
/// U_theta decouples exactly from (U_r, U_z) and is unrestrained (rotation about the axis), so the n = 0
/// problem is reduced on (U_r, U_z) only. Its rigid rotation can be added as one extra coordinate
/// (CmsOptions::axial_rotation, default off: frictionless contacts cannot load it and it would add an
/// uncoupled zero-frequency mode and a singular static stiffness to the bearing model). Elastic n = 0 torsion
/// modes (hundreds of kHz, not excitable by normal contact forces) are left out.
///
/// Basis (eq 14): for each harmonic, Craig-Bampton-like: constraint modes (static response to each interface
/// function, all other DOFs force-free) and fixed-interface normal modes. Since the ring is axisymmetric each
/// harmonic and type is an independent block; reduced mass and stiffness (eqs 15-16) are block diagonal.
///
/// Reduced DOF layout (generalised coordinates q, all displacements [m]): blocks in the order
///   n = 0 (cos), n = 1 cos, n = 1 sin, n = 2 cos, n = 2 sin, ..., n = N_f sin;
/// inside a block: [a_r m = 0..N_c | a_z m = 0..N_c | fixed-interface modal coordinates | (n = 0 only,
/// optional) axial rotation]. Constraint coordinates are exactly the amplitudes a, b of eqs 17-18 (the modes
/// vanish on the raceway). Modal coordinates are scaled so that the largest nodal displacement component of
/// the mode is 1 m per unit coordinate. The rotation coordinate is the tangential displacement at the groove
/// bottom radius: u_theta = q r / (d_o/2).

#include "bearing_sim/ring/ring_fe.hpp"
#include "bearing_sim/ring/ring_section.hpp"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace bearing {

/// Sizes of the CMS reduction. The defaults give 17 blocks x (2 (N_c + 1) + 2) = 102 coordinates; for the
/// 6202 they reproduce the free modes below 20 kHz to 0.2 % (raising N_c to 2 changes them by < 0.02 %).
struct CmsOptions {
    int n_fourier = 8;           ///< N_f: harmonics 0 .. N_f [-], >= 1
    int n_chebyshev = 1;         ///< N_c: Chebyshev orders 0 .. N_c per component [-], >= 1
    int modes_per_harmonic = 2;  ///< fixed-interface modes kept per harmonic and type [-], >= 0
    double f_cut_hz = 0.0;       ///< also keep every fixed-interface mode below this frequency [Hz] (0: none)
    bool axial_rotation = false; ///< add the rigid rotation about the bearing axis as a coordinate

    /// Throws common::Error naming the option and value when out of range.
    void validate() const;
};

/// Fourier type of a harmonic block: cos(n theta) or sin(n theta) for u_r, u_z (see ring_fe.hpp for u_theta).
enum class FourierType : int { cos = 0, sin = 1 };

/// One diagonal block of the reduced model.
struct CmsBlock {
    int harmonic = 0; ///< n
    FourierType type = FourierType::cos;
    int offset = 0;              ///< index of the block's first coordinate in q
    int size = 0;                ///< number of coordinates
    int n_modes = 0;             ///< fixed-interface modes in the block
    bool axial_rotation = false; ///< last coordinate is the rigid rotation about the axis
};

/// Mode-labelling content of a reduced vector in one harmonic (cos and sin types summed).
struct HarmonicEnergy {
    int harmonic = 0;                                    ///< n
    Eigen::Vector3d mass_norm = Eigen::Vector3d::Zero(); ///< u_c^T M u_c per component (r, theta, z) [kg m^2]
    double strain_energy = 0.0;                          ///< q^T k q / 2 of the harmonic [J]
};

/// Reduced outer-ring model.
class CmsRing {
public:
    /// Builds the reduction from the FE model of the section (the mesh must come from mesh_ring_section of
    /// the same section). Throws common::Error on invalid options.
    CmsRing(const RingFe& fe, const RingSection& section, const CmsOptions& options);

    /// Convenience: meshes the section, builds the FE model and reduces it.
    static CmsRing build(const RingSection& section, const RingMaterial& material, const MeshOptions& mesh,
                         const CmsOptions& options);

    const CmsOptions& options() const { return options_; }
    const RingSection& section() const { return section_; }
    /// Number of generalised coordinates.
    int size() const { return size_; }
    /// Reduced mass matrix [kg] (eq 15), dense, block diagonal.
    const Eigen::MatrixXd& mass() const { return mass_; }
    /// Reduced stiffness matrix [N/m] (eq 16), dense, block diagonal, singular (free-free).
    const Eigen::MatrixXd& stiffness() const { return stiffness_; }
    /// Blocks in layout order.
    const std::vector<CmsBlock>& blocks() const { return blocks_; }
    /// Block of harmonic n and type (n = 0 only has FourierType::cos).
    const CmsBlock& block(int n, FourierType type) const;
    /// Index of the constraint coordinate of component c (Component::r or Component::z), order m.
    int constraint_index(int n, FourierType type, Component c, int m) const;
    /// Index of the rotation-about-the-axis coordinate, -1 when not included.
    int axial_rotation_index() const;
    /// Fixed-interface natural frequencies kept in harmonic n [Hz].
    const Eigen::VectorXd& fixed_interface_frequencies_hz(int n) const { return harmonics_.at(n).fixed_hz; }

    /// Raceway displacement map at angle theta [rad] and axial raceway position z [m] (|z| <= z0):
    /// (u_r, u_z)^T = map q. Its transpose maps a raceway force (f_r, f_z) [N] to generalised forces.
    Eigen::Matrix<double, 2, Eigen::Dynamic> raceway_map(double theta, double z) const;
    /// Same, into a preallocated 2 x size() matrix (no allocation).
    void raceway_map(double theta, double z, Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const;
    /// Derivative of raceway_map with respect to z [1/m] (for contact points sliding along the groove).
    void raceway_map_dz(double theta, double z,
                        Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const;
    /// Raceway displacement (u_r, u_z) [m] for coordinates q (no allocation).
    Eigen::Vector2d raceway_displacement(const Eigen::Ref<const Eigen::VectorXd>& q, double theta,
                                         double z) const;
    /// Adds map^T (f_r, f_z) to the generalised force vector Q (no allocation).
    void add_raceway_force(double theta, double z, const Eigen::Vector2d& force,
                           Eigen::Ref<Eigen::VectorXd> Q) const;

    /// Coordinates of the six unit rigid motions as columns: translations x, y, z [1 m] and rotations about
    /// x, y, z [1 rad] about the ring centre (origin on the axis in the mid-plane). The z-rotation column is
    /// zero unless CmsOptions::axial_rotation. Exact: zero strain energy.
    Eigen::Matrix<double, Eigen::Dynamic, 6> rigid_body_coordinates() const;

    /// Physical displacement (u_r, u_theta, u_z) [m] of mesh node `node` at angle theta [rad] for q.
    Eigen::Vector3d node_displacement(const Eigen::Ref<const Eigen::VectorXd>& q, int node,
                                      double theta) const;
    /// Per-harmonic, per-component content of q (for mode labels), harmonics 0 .. N_f.
    std::vector<HarmonicEnergy> harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const;
    /// Basis of harmonic n: columns are the FE harmonic vectors of the block's coordinates (same for
    /// cos/sin).
    const Eigen::MatrixXd& basis(int n) const { return harmonics_.at(n).psi; }
    /// Mesh node count of the underlying FE model.
    int node_count() const { return node_count_; }

    /// Chebyshev arguments at axial raceway position z [m]: zeta = z/z0 (for u_r) and rho (for u_z).
    double zeta(double z) const { return z * inv_z0_; }
    double rho(double z) const;

private:
    /// Per-harmonic reduced data (shared by the cos and sin blocks).
    struct Harmonic {
        Eigen::MatrixXd psi;                ///< 3 nodes x b basis
        Eigen::MatrixXd k, m;               ///< b x b reduced stiffness and mass
        std::array<Eigen::MatrixXd, 3> m_c; ///< b x b reduced mass of each component (r, theta, z)
        Eigen::VectorXd fixed_hz;           ///< kept fixed-interface frequencies [Hz]
        int n_modes = 0;
        bool rotation = false;
    };
    /// Reduced data of harmonic n from the FE model and the raceway interface (interface_row: per FE DOF its
    /// row of G, -1 off the interface; G: the interface functions at the interface DOFs).
    Harmonic reduce_harmonic(const RingFe& fe, const std::vector<int>& interface_row,
                             const Eigen::MatrixXd& G, int n) const;
    /// Block layout of the harmonics and the block-diagonal reduced mass and stiffness.
    void assemble_blocks();
    void check_z(double z) const;
    /// Fills cos/sin(n theta) for n = 0..N_f and T_m(zeta), T_m(rho) (and derivatives if requested).
    void evaluate(double theta, double z, double* c, double* s, double* tz, double* tr) const;

    CmsOptions options_;
    RingSection section_;
    int node_count_ = 0;
    int size_ = 0;
    std::vector<Harmonic> harmonics_;
    std::vector<CmsBlock> blocks_;
    Eigen::MatrixXd mass_, stiffness_;
    double z0_ = 0.0, inv_z0_ = 0.0, r_mid_ = 0.0, r_half_ = 0.0;
};

} // namespace bearing
