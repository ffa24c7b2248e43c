#pragma once
/// The transient analysis of the bearing (paper section 6.2), without I/O:
///   1. static equilibrium and undamped modes at operating.shaft_speed (t = 0);
///   2. a seeded band-limited random force on one ball or on the outer raceway ([transient]);
///   3. Newmark integration (average acceleration, modified Newton-Raphson) of the full nonlinear model from
///      the static state: contact forces with their damping c d(delta)/dt, ball positions rotating with the
///      cage (BearingModel::set_time every step). Contact points and the laws' curvature stay frozen at the
///      static reference (small-amplitude analysis);
///   4. the response transformed to the natural coordinates of the bearing linearised at t = 0,
///      eta = Phi^T M (x - x_static) with mass-normalised Phi (degenerate pairs rotated so that one member
///      carries the whole participation of the force);
///   5. Welch H1 mobilities force -> modal velocity d(eta_k)/dt (and the drive-point velocity b^T v), and per
///      mode the damping from the real part (eq 22 corrected), the half-power bandwidth, the complex
///      eigenvalues of the linearised damped system and the modal projection of its damping matrix.

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/transient/excitation.hpp"
#include "bearing_sim/transient/frf.hpp"
#include "bearing_sim/transient/modal_damping.hpp"
#include "bearing_sim/transient/newmark.hpp"

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

namespace bearing {

/// The bearing model as a DynamicSystem: f_int from BearingModel::internal_force (residual path), tangent
/// from BearingModel::evaluate, ball positions from set_time, and f_ext(t) = external_force() (operating
/// loads, centrifugal force) + b u(t) with the force vector b and the signal u (optional).
class BearingDynamics final : public DynamicSystem {
public:
    /// The model (and the signal) must outlive this object.
    explicit BearingDynamics(BearingModel& model, Eigen::VectorXd force_vector = {},
                             const SampledSignal* signal = nullptr);
    int size() const override { return model_.size(); }
    const Eigen::MatrixXd& mass() const override { return model_.mass(); }
    void set_time(double t) override { model_.set_time(t); }
    void internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::VectorXd& f) override {
        model_.internal_force(x, v, f);
    }
    void external_force(double t, Eigen::VectorXd& f) override;
    void tangent(const Eigen::VectorXd& x, const Eigen::VectorXd& v, Eigen::MatrixXd& K,
                 Eigen::MatrixXd& C) override;
    /// The static part of f_ext [N].
    const Eigen::VectorXd& static_force() const { return f_static_; }

private:
    BearingModel& model_;
    Eigen::VectorXd f_static_, b_;
    const SampledSignal* signal_;
};

/// Change of the mechanical energy of the bearing from the reference state (x_ref, v = 0) to (x, v) when
/// every contact is elastic dry Hertz (contact.model = dry, or any model at 0 rpm; no contact may open):
///   v^T M v/2 + [U_ring(q) - U_ring(q_ref)] + sum [U_c(delta) - U_c(delta_ref)] - f_static^T (x - x_ref)
///   [J],
/// U_ring = q^T k q/2, U_c = 2/5 k_H delta^2.5. Each bracket is evaluated without cancellation
/// (U_ring difference as dq^T k (q + q_ref)/2, the Hertz one as 2/5 k_H delta_ref^2.5 expm1(2.5
/// log1p(ddelta/delta_ref)), approaches from BearingModel::contact_approaches), so that the tiny vibration
/// energy of a small-amplitude run is not lost against the static energy. Throws common::Error for lubricated
/// or open contacts.
double bearing_energy_change(const BearingModel& model, const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                             const Eigen::VectorXd& x_ref, const Eigen::VectorXd& f_static);

/// Newmark settings of the [transient] section (dt = 1/(f_s substeps)).
NewmarkOptions newmark_options(const TransientSettings& t);

/// Damping results of one mode.
struct TransientModeDamping {
    BearingMode mode;                            ///< undamped mode (shape rotated within degenerate pairs)
    double participation = 0.0;                  ///< phi^T b [1/sqrt(kg)]
    bool excited = false;                        ///< |participation| > 1e-6 of the largest
    FrfDampingEstimate frf;                      ///< real-part and half-power estimates
    double zeta_eigen = FrfDampingEstimate::nan; ///< complex eigenvalue [-]
    double f_eigen_hz = FrfDampingEstimate::nan; ///< |lambda| / (2 pi) [Hz]
    double eigen_correlation = 0.0;              ///< share of the matched complex mode along this mode [-]
    double zeta_projection = FrfDampingEstimate::nan; ///< phi^T C phi / (2 omega) [-]
};

/// Everything the transient command reports.
struct BearingTransientResult {
    StaticResult statics;
    std::vector<TransientModeDamping> modes; ///< modes below analysis.max_frequency, ascending
    Eigen::VectorXd force_vector;            ///< b: generalised force of a unit excitation [-]
    std::vector<double> force;               ///< sampled force u_i [N], t_i = i / f_s, i = 0 .. N-1
    double sample_rate_hz = 0.0;             ///< f_s [Hz]
    double dt = 0.0;                         ///< Newmark step [s]
    long long samples = 0;                   ///< N
    long long discarded = 0;                 ///< samples before the analysed part
    std::vector<double> x;                   ///< N x n generalised coordinates (row-major), store = all [m]
    std::vector<double> eta;                 ///< N x m modal coordinates eta_k (store != none) [sqrt(kg) m]
    std::vector<double> eta_dot;             ///< N x m modal velocities [sqrt(kg) m/s]
    std::vector<double> drive_velocity;      ///< b^T v at the samples [m/s]
    FrfEstimate frf;                         ///< channels: the m modes, then the drive point
    Eigen::MatrixXd mass, stiffness,
        damping; ///< linearisation at the static state: M [kg], K (symmetrised) [N/m], C [N s/m]
    double max_ball_excursion = 0.0;  ///< largest |x_ball - x_static| over the run [m]
    double max_approach_change = 0.0; ///< largest |delta - delta_static| / delta_static over the samples [-]
    NewmarkStats newmark;
    double integration_wall_s = 0.0; ///< wall time of the time integration [s]
    int interpolated_contacts = 0;   ///< contacts integrated with tabulated laws
    double max_force_error = 0.0;    ///< largest midpoint error of those tables (relative) [-]
};

/// Runs the analysis of the config. progress(fraction done in [0, 1]) is called about every 1 % (may be
/// empty). Throws common::Error when statics fail or the integration does not converge.
BearingTransientResult run_bearing_transient(const BearingConfig& cfg,
                                             const std::shared_ptr<const OuterRing>& ring,
                                             const std::function<void(double)>& progress = {});

} // namespace bearing
