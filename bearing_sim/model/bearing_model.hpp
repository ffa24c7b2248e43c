#pragma once
/// The structural bearing model of section 5: a rigid, fixed inner ring rotating at the shaft speed, Z balls
/// as point masses with a radial (v) and an axial (w) DOF at prescribed angles theta_s = omega_m t +
/// (s-1) 2 pi/Z (eqs 12-13), and the outer ring (flexible CMS or rigid) carrying the external load.
///
/// Contact geometry (in the plane of ball s; r radial, z axial): inner groove centre c_i = (d_i/2 + f_i D,
/// 0), fixed; outer groove centre c_o = (d_o/2 - f_o D, 0) + (u_r, u_z), with the raceway displacement (u_r,
/// u_z) = Psi(theta_s, z_s) q of the ring at the ball's contact point z_s; ball centre b = (d_m/2 + v, w).
/// Approach delta = |b - c| - (f - 1/2) D, normal n = (b - c)/|b - c|. The contact forces act along n:
/// generalised internal forces F d(delta)/dx (eqs 19-21 as corrected in docs/physics_conventions.md,
/// Corrected equations), tangent k J^T J + F G^T (I - n n^T)/l G. The contact point z_s and the contact laws'
/// curvature (Rx depends on the contact angle) are frozen at a reference state that the statics solver
/// updates until consistent. Sign: with the outer ring pushed to +z the outer normals point to -z; reported
/// angles are |alpha|.

#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/contact/contact_interpolant.hpp"
#include "bearing_sim/model/block_diagonal.hpp"
#include "bearing_sim/ring/outer_ring.hpp"
#include "common/physics/contact_law.hpp"

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace bearing {

/// State of one ball-raceway contact.
struct ContactEval {
    double approach = 0.0;      ///< delta [m]
    double approach_rate = 0.0; ///< d(delta)/dt [m/s]
    double force = 0.0;         ///< spring force f(delta) [N]
    double stiffness = 0.0;     ///< df/d(delta) [N/m]
    double damping = 0.0;       ///< contact damping c [N s/m]
    double angle = 0.0;         ///< contact angle |alpha| [rad]
    double sum_velocity = 0.0;  ///< u_s [m/s]
    double M = 0.0, L = 0.0;    ///< Moes parameters of the EHL laws (0 for dry)
    unsigned flags = 0;         ///< common::ContactFlag bits
};

/// Both contacts of one ball.
struct BallEval {
    double theta = 0.0; ///< ball angle [rad]
    ContactEval inner, outer;
};

/// Evaluation options.
struct EvalRequest {
    Eigen::VectorXd* internal_force = nullptr; ///< f_int(x, xdot) (spring + damping + ring elastic) [N]
    Eigen::MatrixXd* stiffness = nullptr;      ///< d f_int / dx [N/m]
    Eigen::MatrixXd* damping = nullptr;        ///< d f_int / d xdot [N s/m]
    std::vector<BallEval>* balls = nullptr;    ///< per-ball contact states
    /// > 0: the contacts' normal stiffness in `stiffness` is their dynamic stiffness at this frequency [Hz]:
    /// the static df/d(delta) times k(w)/k(0) of the contact law's frequency response at w = 2 pi f 2a/u_s
    /// (a: Hertzian semi-axis in the rolling direction at the contact force); contacts without one keep
    /// the static stiffness (flagged contact_flag_impedance_static in dynamic_flags)
    double dynamic_frequency_hz = 0.0;
    unsigned* dynamic_flags = nullptr; ///< or of the frequency responses' flags (with dynamic_frequency_hz)
    /// With dynamic_frequency_hz: every contact damper (in `damping`, and in `internal_force` and `balls`) is
    /// c(w) of the contact law's C(w) at that frequency (eq 9 inverse), in place of contact.damping; loaded
    /// lubricated contacts without C(w) keep their damper (flagged contact_flag_impedance_damping_constant),
    /// dry or unloaded ones (u_s = 0 or no force) keep theirs unflagged; dynamic_flags gets the C(w) flags
    bool dynamic_damping = false;
};

class BearingModel {
public:
    BearingModel(const BearingConfig& cfg, std::shared_ptr<const OuterRing> ring);

    const BearingConfig& config() const { return cfg_; }
    const OuterRing& ring() const { return *ring_; }
    int size() const { return n_ring_ + 2 * balls_; }
    int ring_size() const { return n_ring_; }
    int balls() const { return balls_; }
    /// Index of ball s's radial DOF v_s (w_s follows).
    int ball_index(int s) const { return n_ring_ + 2 * s; }
    /// Full mass matrix: ring block and ball masses [kg].
    const Eigen::MatrixXd& mass() const { return mass_; }

    /// Shaft speed [rpm] (kinematics of the contact laws and the centrifugal force).
    void set_speed(double rpm);
    double speed_rpm() const { return speed_rpm_; }
    /// Ball positions at time t [s]: theta_s = omega_m t + s 2 pi/Z.
    void set_time(double t);
    /// Switches the centrifugal force on or off (default: the config's operating.centrifugal).
    void set_centrifugal(bool on) { centrifugal_ = on; }
    bool centrifugal() const { return centrifugal_; }

    /// Freezes the contact points and the contact laws' curvature at state x; returns the largest change of
    /// a reference contact angle [rad].
    double set_reference(const Eigen::VectorXd& x);

    /// Evaluates the model at (x, xdot).
    void evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, const EvalRequest& req) const;

    /// Internal force f_int(x, xdot) only: the residual path of the time integration. No tangent
    /// assembly, no allocation once f has the right size, the ring stiffness applied block by block
    /// and, when enabled, the tabulated contact laws. Equals evaluate()'s internal force to rounding (and
    /// to the interpolants' tolerances) [N]. Uses the model's scratch buffers: not for concurrent calls on
    /// one model.
    void internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, Eigen::VectorXd& f) const;
    /// Approaches delta [m] of the inner and outer contact of every ball at x, with the cancellation-free
    /// geometry of internal_force() (diagnostics of the time integration: approach changes, energy).
    void contact_approaches(const Eigen::VectorXd& x, Eigen::VectorXd& inner, Eigen::VectorXd& outer) const;
    /// For internal_force() only ("fast contacts"): replaces each lubricated contact law (u_s > 0, not dry)
    /// by a verified ContactInterpolant around the contact's approach at state x, and evaluates dry Hertz
    /// contacts (the dry law, or any law at u_s = 0) in closed form inline. Rebuilt automatically by
    /// set_reference() and set_speed(). evaluate() always uses the exact laws.
    void enable_contact_interpolation(const Eigen::VectorXd& x,
                                      const ContactInterpolantOptions& options = {});
    /// Number of contacts currently tabulated (0 when disabled; dry contacts are not tabulated).
    int interpolated_contacts() const;
    /// Largest verified midpoint force error of the tables (relative) [-].
    double interpolation_force_error() const;

    /// External force: the operating loads on the ring and the balls' centrifugal force [N].
    Eigen::VectorXd external_force() const;
    /// Generalised force of a unit axial ring load (its dot product with x is the mean axial raceway
    /// displacement) [-].
    const Eigen::VectorXd& unit_axial_load() const { return unit_axial_; }
    /// Start for the statics: the dry rigid-ring (Harris) equilibrium under load_fraction [-] times the
    /// axial load (the first step of a load continuation uses a fraction < 1).
    Eigen::VectorXd initial_guess(double load_fraction = 1.0) const;

private:
    BearingConfig cfg_;
    std::shared_ptr<const OuterRing> ring_;
    int n_ring_ = 0;
    int balls_ = 0;
    double ball_mass_ = 0.0;
    Eigen::MatrixXd mass_;
    Eigen::VectorXd unit_axial_, ring_load_;
    double speed_rpm_ = 0.0;
    double time_ = 0.0;
    double cage_speed_ = 0.0;
    bool centrifugal_ = true;
    // geometry
    double r_ci_ = 0.0, r_co_ = 0.0, li0_ = 0.0, lo0_ = 0.0, z0_ = 0.0;
    // reference state per ball
    std::vector<double> z_ref_, alpha_i_, alpha_o_, theta_;
    std::vector<std::unique_ptr<common::ContactLaw>> law_i_, law_o_;
    std::vector<Eigen::Matrix<double, 2, Eigen::Dynamic>> psi_;
    double mean_alpha_ = 0.0;
    bool maps_valid_ = false;
    // fast residual path (internal_force)
    BlockDiagonal ring_k_blocks_; ///< ring stiffness by diagonal blocks (CMS harmonics) when block diagonal
    bool interpolation_ = false;
    ContactInterpolantOptions interpolation_options_;
    std::vector<double> delta_ref_i_, delta_ref_o_;
    std::vector<std::unique_ptr<ContactInterpolant>> interp_i_, interp_o_;
    std::vector<double> hertz_i_,
        hertz_o_; ///< k_hertz of contacts evaluated in closed form (0: not) [N/m^1.5]
    // Compact raceway maps for internal_force: the ring coordinates that can enter u_r (row 0) and u_z
    // (row 1) of a map (the CMS maps are sparse: constraint coordinates only), and each ball's values there.
    std::vector<int> map_cols_r_, map_cols_z_;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> map_r_, map_z_; ///< balls x cols
    Eigen::MatrixXd map_r_cols_, map_z_cols_; ///< the same, column-major (balls contiguous)
    // internal_force scratch: gathered [q qd] at the map columns, raceway motion [u ud] per ball, and the
    // outer contact force components per ball and their ring generalised forces at the map columns
    mutable Eigen::Matrix<double, Eigen::Dynamic, 2> gather_r_, gather_z_;
    mutable Eigen::Matrix<double, Eigen::Dynamic, 2> motion_r_, motion_z_;
    mutable Eigen::VectorXd push_r_, push_z_, scatter_r_, scatter_z_;
    void compact_maps();
    void update_maps();
    void build_interpolants();
};

} // namespace bearing
