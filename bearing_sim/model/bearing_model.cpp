#include "bearing_sim/model/bearing_model.hpp"

#include "bearing_sim/contact/contact_law_builder.hpp"
#include "bearing_sim/contact/kinematics.hpp"
#include "bearing_sim/contact/rigid_ring_statics.hpp"
#include "common/core/error.hpp"
#include "common/physics/moes.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace bearing {

namespace {
constexpr double pi = std::numbers::pi;
/// Tangent regularisation of ball DOFs whose contacts are both open (dry laws) [N/m].
constexpr double ball_regularisation = 1.0;
} // namespace

BearingModel::BearingModel(const BearingConfig& cfg, std::shared_ptr<const OuterRing> ring)
    : cfg_(cfg), ring_(std::move(ring)) {
    const BearingGeometry& g = cfg_.geometry;
    n_ring_ = ring_->size();
    balls_ = g.balls;
    ball_mass_ = bearing::ball_mass(g, cfg_.materials);
    mass_ = Eigen::MatrixXd::Zero(size(), size());
    mass_.topLeftCorner(n_ring_, n_ring_) = ring_->mass();
    for (int i = n_ring_; i < size(); ++i)
        mass_(i, i) = ball_mass_;
    r_ci_ = 0.5 * g.inner_groove_diameter() + g.inner_conformity * g.ball_diameter;
    r_co_ = ring_->section().groove_centre_radius();
    li0_ = (g.inner_conformity - 0.5) * g.ball_diameter;
    lo0_ = (g.outer_conformity - 0.5) * g.ball_diameter;
    z0_ = ring_->section().groove_half_width();
    unit_axial_ = Eigen::VectorXd::Zero(size());
    unit_axial_.head(n_ring_) = ring_->external_force(0.0, 1.0);
    ring_load_ = Eigen::VectorXd::Zero(size());
    ring_load_.head(n_ring_) = ring_->external_force(cfg_.operating.radial_load, cfg_.operating.axial_load);
    centrifugal_ = cfg_.operating.centrifugal;
    z_ref_.assign(balls_, 0.0);
    alpha_i_.assign(balls_, g.free_contact_angle());
    alpha_o_.assign(balls_, g.free_contact_angle());
    theta_.assign(balls_, 0.0);
    law_i_.resize(balls_);
    law_o_.resize(balls_);
    psi_.assign(balls_, Eigen::Matrix<double, 2, Eigen::Dynamic>(2, n_ring_));
    mean_alpha_ = g.free_contact_angle();
    {
        // The CMS ring matrices are block diagonal (one block per harmonic and type): internal_force applies
        // the stiffness block by block.
        ring_k_blocks_ = BlockDiagonal::from_dense(ring_->stiffness(), 32);
    }
    set_speed(cfg_.operating.shaft_speed_rpm);
    set_time(0.0);
    set_reference(initial_guess());
    set_reference(initial_guess());
}

void BearingModel::set_speed(double rpm) {
    common::require_range("shaft speed", rpm, 0.0, 1e5, "rpm");
    speed_rpm_ = rpm;
    cage_speed_ = bearing::cage_speed(cfg_.geometry, rpm_to_rad_s(rpm), mean_alpha_);
    set_time(time_);
    if (interpolation_) build_interpolants();
}

void BearingModel::set_time(double t) {
    time_ = t;
    bool changed = !maps_valid_;
    for (int s = 0; s < balls_; ++s) {
        const double th = cage_speed_ * t + 2.0 * pi * s / balls_;
        changed = changed || th != theta_[s];
        theta_[s] = th;
    }
    if (changed) update_maps(); // non-rotating bearings: the raceway maps stay valid
}

void BearingModel::update_maps() {
    for (int s = 0; s < balls_; ++s)
        ring_->raceway_map(theta_[s], z_ref_[s], psi_[s]);
    maps_valid_ = true;
    compact_maps();
}

void BearingModel::compact_maps() {
    // Pattern: the union of the nonzero entries seen at a few generic angles; if a map has a nonzero outside
    // it, all ring coordinates are used from then on, so the compact maps are always exact.
    if (map_cols_r_.empty() && map_cols_z_.empty()) {
        std::vector<char> used_r(n_ring_, 0), used_z(n_ring_, 0);
        Eigen::Matrix<double, 2, Eigen::Dynamic> probe(2, n_ring_);
        for (const double th : {0.1234567, 1.2345678, 2.3456789, 4.0123457}) {
            ring_->raceway_map(th, 0.37 * z0_, probe);
            for (int j = 0; j < n_ring_; ++j) {
                used_r[j] |= probe(0, j) != 0.0;
                used_z[j] |= probe(1, j) != 0.0;
            }
        }
        for (int j = 0; j < n_ring_; ++j) {
            if (used_r[j]) map_cols_r_.push_back(j);
            if (used_z[j]) map_cols_z_.push_back(j);
        }
    }
    auto covered = [&](const std::vector<int>& cols, int row, int s) {
        std::size_t k = 0;
        for (int j = 0; j < n_ring_; ++j) {
            if (k < cols.size() && cols[k] == j) {
                ++k;
                continue;
            }
            if (psi_[s](row, j) != 0.0) return false;
        }
        return true;
    };
    for (int s = 0; s < balls_; ++s)
        if (!covered(map_cols_r_, 0, s) || !covered(map_cols_z_, 1, s)) {
            map_cols_r_.clear();
            map_cols_z_.clear();
            for (int j = 0; j < n_ring_; ++j) {
                map_cols_r_.push_back(j);
                map_cols_z_.push_back(j);
            }
            break;
        }
    const int cr = static_cast<int>(map_cols_r_.size()), cz = static_cast<int>(map_cols_z_.size());
    map_r_.resize(balls_, cr);
    map_z_.resize(balls_, cz);
    for (int s = 0; s < balls_; ++s) {
        for (int k = 0; k < cr; ++k)
            map_r_(s, k) = psi_[s](0, map_cols_r_[k]);
        for (int k = 0; k < cz; ++k)
            map_z_(s, k) = psi_[s](1, map_cols_z_[k]);
    }
    map_r_cols_ = map_r_;
    map_z_cols_ = map_z_;
    gather_r_.resize(cr, 2);
    gather_z_.resize(cz, 2);
    motion_r_.resize(balls_, 2);
    motion_z_.resize(balls_, 2);
    push_r_.resize(balls_);
    push_z_.resize(balls_);
    scatter_r_.resize(cr);
    scatter_z_.resize(cz);
}

double BearingModel::set_reference(const Eigen::VectorXd& x) {
    const BearingGeometry& g = cfg_.geometry;
    double change = 0.0;
    double sum_alpha = 0.0;
    for (int s = 0; s < balls_; ++s) {
        const int j = ball_index(s);
        const Eigen::Vector2d b(0.5 * g.pitch_diameter + x(j), x(j + 1));
        const Eigen::Vector2d ni = (b - Eigen::Vector2d(r_ci_, 0.0)).normalized();
        const Eigen::Vector2d co = Eigen::Vector2d(r_co_, 0.0) + psi_[s] * x.head(n_ring_);
        const Eigen::Vector2d no = (b - co).normalized();
        const double ai = std::atan2(std::fabs(ni.y()), -ni.x());
        const double ao = std::atan2(std::fabs(no.y()), no.x());
        const double z = ring_->section().groove_radius * no.y();
        if (std::fabs(z) > z0_)
            throw common::Error("ball " + std::to_string(s + 1) + ": outer contact at axial position " +
                                common::format_value(z) + " m lies beyond the groove edge +-" +
                                common::format_value(z0_) + " m (contact angle " +
                                common::format_value(ao * 180 / pi) + " deg): edge loading");
        if (!law_i_[s] || std::fabs(ai - alpha_i_[s]) > 1e-12 || std::fabs(ao - alpha_o_[s]) > 1e-12) {
            change = std::max({change, std::fabs(ai - alpha_i_[s]), std::fabs(ao - alpha_o_[s])});
            alpha_i_[s] = ai;
            alpha_o_[s] = ao;
            law_i_[s] = make_contact_law(cfg_, contact_hertz_geometry(g, cfg_.materials, true, ai));
            law_o_[s] = make_contact_law(cfg_, contact_hertz_geometry(g, cfg_.materials, false, ao));
        }
        z_ref_[s] = z;
        sum_alpha += 0.5 * (ai + ao);
    }
    mean_alpha_ = sum_alpha / balls_;
    cage_speed_ = bearing::cage_speed(g, rpm_to_rad_s(speed_rpm_), mean_alpha_);
    maps_valid_ = false;
    set_time(time_);
    if (interpolation_) enable_contact_interpolation(x, interpolation_options_);
    return change;
}

void BearingModel::enable_contact_interpolation(const Eigen::VectorXd& x,
                                                const ContactInterpolantOptions& options) {
    std::vector<BallEval> balls;
    evaluate(x, Eigen::VectorXd::Zero(size()), {nullptr, nullptr, nullptr, &balls});
    delta_ref_i_.resize(balls_);
    delta_ref_o_.resize(balls_);
    for (int s = 0; s < balls_; ++s) {
        delta_ref_i_[s] = balls[s].inner.approach;
        delta_ref_o_[s] = balls[s].outer.approach;
    }
    interpolation_options_ = options;
    interpolation_ = true;
    build_interpolants();
}

int BearingModel::interpolated_contacts() const {
    int n = 0;
    if (!interpolation_) return 0;
    for (const auto& p : interp_i_)
        n += p != nullptr;
    for (const auto& p : interp_o_)
        n += p != nullptr;
    return n;
}

double BearingModel::interpolation_force_error() const {
    double e = 0.0;
    for (const auto* v : {&interp_i_, &interp_o_})
        for (const auto& p : *v)
            if (p) e = std::max(e, p->force_error());
    return e;
}

void BearingModel::build_interpolants() {
    const BearingGeometry& g = cfg_.geometry;
    const double omega = rpm_to_rad_s(speed_rpm_);
    interp_i_.clear();
    interp_o_.clear();
    interp_i_.resize(balls_);
    interp_o_.resize(balls_);
    hertz_i_.assign(balls_, 0.0);
    hertz_o_.assign(balls_, 0.0);
    // Per contact: closed-form dry Hertz (the dry law, and every law without entrainment: u_s = 0, flagged
    // dry_no_speed), a table (lubricated, closed at the reference) or the exact law (open at the reference).
    auto make = [&](const common::ContactLaw& law, double alpha, double delta,
                    double& k_hertz) -> std::unique_ptr<ContactInterpolant> {
        const double us = sum_velocity(g, omega, alpha);
        const bool dry =
            law.name() == "dry" || (us == 0.0 && (law.evaluate(std::max(delta, 1e-9), 0.0, us).flags &
                                                  common::contact_flag_dry_no_speed) != 0);
        if (dry) {
            k_hertz = law.geometry().k_hertz;
            return nullptr;
        }
        if (!(delta > 0.0)) return nullptr;
        return std::make_unique<ContactInterpolant>(law, us, delta, interpolation_options_);
    };
    for (int s = 0; s < balls_; ++s) {
        interp_i_[s] = make(*law_i_[s], alpha_i_[s], delta_ref_i_[s], hertz_i_[s]);
        interp_o_[s] = make(*law_o_[s], alpha_o_[s], delta_ref_o_[s], hertz_o_[s]);
    }
}

namespace {
/// g(k, 0) = q[cols_k], g(k, 1) = qd[cols_k] (the ring coordinates a compact raceway map uses).
inline void gather(const std::vector<int>& cols, const double* q, const double* qd,
                   Eigen::Matrix<double, Eigen::Dynamic, 2>& g) {
    const int n = static_cast<int>(cols.size());
    for (int k = 0; k < n; ++k) {
        g(k, 0) = q[cols[k]];
        g(k, 1) = qd[cols[k]];
    }
}
/// m(s, c) = sum_k w(s, k) g(k, c) for c = 0, 1 with w column-major (balls contiguous), so that the loop
/// over the balls vectorises (a few balls x a few dozen columns, where Eigen's general product spends more
/// time packing than multiplying).
inline void map_motion(const Eigen::MatrixXd& w, const Eigen::Matrix<double, Eigen::Dynamic, 2>& g,
                       Eigen::Matrix<double, Eigen::Dynamic, 2>& m) {
    const Eigen::Index nb = w.rows(), nc = w.cols();
    const double* g0 = g.col(0).data();
    const double* g1 = g.col(1).data();
    double* m0 = m.col(0).data();
    double* m1 = m.col(1).data();
    for (Eigen::Index s = 0; s < nb; ++s)
        m0[s] = m1[s] = 0.0;
    for (Eigen::Index k = 0; k < nc; ++k) {
        const double* col = w.col(k).data();
        const double a = g0[k], b = g1[k];
        for (Eigen::Index s = 0; s < nb; ++s) {
            m0[s] += col[s] * a;
            m1[s] += col[s] * b;
        }
    }
}
/// f[cols_k] -= sum_s w(s, k) p(s): the ring generalised forces of the outer contacts (h: scratch).
inline void map_push(const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>& w,
                     const Eigen::VectorXd& p, const std::vector<int>& cols, Eigen::VectorXd& h, double* f) {
    const Eigen::Index nb = w.rows(), nc = w.cols();
    double* hp = h.data();
    for (Eigen::Index k = 0; k < nc; ++k)
        hp[k] = 0.0;
    for (Eigen::Index s = 0; s < nb; ++s) {
        const double* row = w.row(s).data();
        const double ps = p(s);
        for (Eigen::Index k = 0; k < nc; ++k)
            hp[k] += row[k] * ps;
    }
    for (Eigen::Index k = 0; k < nc; ++k)
        f[cols[static_cast<std::size_t>(k)]] -= hp[k];
}
/// Dry Hertz f = k delta^1.5, df/ddelta = 1.5 k delta^0.5 (zero when open), as common::DryHertzLaw.
inline common::ContactResponse hertz(double k, double delta) {
    common::ContactResponse r;
    if (delta > 0.0) {
        const double sq = std::sqrt(delta);
        r.force = k * delta * sq;
        r.stiffness = 1.5 * k * sq;
    }
    return r;
}
} // namespace

void BearingModel::internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                                  Eigen::VectorXd& f) const {
    const BearingGeometry& g = cfg_.geometry;
    const int n = size();
    const int nr = n_ring_;
    if (f.size() != n) f.resize(n);
    const double* q = x.data();
    const double* qd = xdot.data();
    double* fr = f.data();
    if (ring_k_blocks_.valid())
        ring_k_blocks_.apply(q, fr);
    else
        f.head(nr).noalias() = ring_->stiffness() * x.head(nr);
    f.tail(n - nr).setZero();
    const double omega = rpm_to_rad_s(speed_rpm_);
    const bool fixed_damping = cfg_.contact.damping == ContactDamping::fixed;
    const bool fast = interpolation_ && !interp_i_.empty();
    // raceway displacement and velocity at every outer contact: one product per component
    gather(map_cols_r_, q, qd, gather_r_);
    gather(map_cols_z_, q, qd, gather_z_);
    map_motion(map_r_cols_, gather_r_, motion_r_);
    map_motion(map_z_cols_, gather_z_, motion_z_);
    for (int s = 0; s < balls_; ++s) {
        const int j = ball_index(s);
        // Ball centre relative to the groove centres from the small offsets d_m/2 - r_c (no cancellation of
        // the pitch radius: the approach keeps ~2 more digits than b - c from absolute positions).
        const double v = x(j), bz = x(j + 1);
        const double bdx = xdot(j), bdz = xdot(j + 1);

        // Inner contact: fixed groove centre.
        const double gix = (0.5 * g.pitch_diameter - r_ci_) + v, giz = bz;
        const double li = std::sqrt(gix * gix + giz * giz);
        const double nix = gix / li, niz = giz / li;
        const double di = li - li0_;
        const double di_dot = nix * bdx + niz * bdz;
        common::ContactResponse ri;
        if (fast && hertz_i_[s] > 0.0)
            ri = hertz(hertz_i_[s], di);
        else if (fast && interp_i_[s])
            ri = interp_i_[s]->evaluate(di, di_dot);
        else
            ri = law_i_[s]->evaluate(di, di_dot, sum_velocity(g, omega, alpha_i_[s]));
        const double ci = fixed_damping ? cfg_.contact.fixed_damping : ri.damping;

        // Outer contact: groove centre moves with the raceway displacement at the contact point.
        const double ur = motion_r_(s, 0), udr = motion_r_(s, 1);
        const double uz = motion_z_(s, 0), udz = motion_z_(s, 1);
        const double gox = ((0.5 * g.pitch_diameter - r_co_) + v) - ur, goz = bz - uz;
        const double lo = std::sqrt(gox * gox + goz * goz);
        const double nox = gox / lo, noz = goz / lo;
        const double dd = lo - lo0_;
        const double do_dot = nox * (bdx - udr) + noz * (bdz - udz);
        common::ContactResponse ro;
        if (fast && hertz_o_[s] > 0.0)
            ro = hertz(hertz_o_[s], dd);
        else if (fast && interp_o_[s])
            ro = interp_o_[s]->evaluate(dd, do_dot);
        else
            ro = law_o_[s]->evaluate(dd, do_dot, sum_velocity(g, omega, alpha_o_[s]));
        const double co = fixed_damping ? cfg_.contact.fixed_damping : ro.damping;

        const double Fi = ri.force + ci * di_dot;
        const double Fo = ro.force + co * do_dot;
        fr[j] += Fi * nix + Fo * nox;
        fr[j + 1] += Fi * niz + Fo * noz;
        push_r_(s) = Fo * nox;
        push_z_(s) = Fo * noz;
    }
    // ring generalised forces of the outer contacts: -psi^T (F_o n_o), summed over the balls
    map_push(map_r_, push_r_, map_cols_r_, scatter_r_, fr);
    map_push(map_z_, push_z_, map_cols_z_, scatter_z_, fr);
}

void BearingModel::contact_approaches(const Eigen::VectorXd& x, Eigen::VectorXd& inner,
                                      Eigen::VectorXd& outer) const {
    const BearingGeometry& g = cfg_.geometry;
    inner.resize(balls_);
    outer.resize(balls_);
    const double* q = x.data();
    for (int s = 0; s < balls_; ++s) {
        const int j = ball_index(s);
        const double v = x(j), bz = x(j + 1);
        const double gix = (0.5 * g.pitch_diameter - r_ci_) + v;
        inner(s) = std::sqrt(gix * gix + bz * bz) - li0_;
        double ur = 0.0, uz = 0.0;
        for (std::size_t k = 0; k < map_cols_r_.size(); ++k)
            ur += map_r_(s, static_cast<Eigen::Index>(k)) * q[map_cols_r_[k]];
        for (std::size_t k = 0; k < map_cols_z_.size(); ++k)
            uz += map_z_(s, static_cast<Eigen::Index>(k)) * q[map_cols_z_[k]];
        const double gox = ((0.5 * g.pitch_diameter - r_co_) + v) - ur, goz = bz - uz;
        outer(s) = std::sqrt(gox * gox + goz * goz) - lo0_;
    }
}

namespace {

/// The contacts' frequency responses at the frequency an EvalRequest asks for (see EvalRequest).
class FrequencyResponse {
public:
    explicit FrequencyResponse(const EvalRequest& req)
        : req_(req), dynamic_(req.dynamic_frequency_hz > 0.0) {}

    /// Frequency response d of a contact with response r at u_s (false: none requested or none known; with a
    /// stiffness request flagged when the law has none here, the damping flags its own fallback).
    bool at(const common::ContactLaw& law, const common::ContactResponse& r, double u_s,
            common::DynamicResponse& d) const {
        if (!dynamic_ || !(r.force > 0.0) || !(u_s > 0.0)) return false;
        const double a = common::hertz_contact(law.geometry(), r.force).a;
        const double w = 2.0 * std::numbers::pi * req_.dynamic_frequency_hz * 2.0 * a / u_s;
        if (!law.dynamic_response(r.M, r.L, w, d)) {
            if (req_.dynamic_flags && req_.stiffness)
                *req_.dynamic_flags |= common::contact_flag_impedance_static;
            return false;
        }
        return true;
    }
    /// Normal stiffness at the requested frequency (static when none requested or none known; k(w) flags).
    double normal_stiffness(bool known, const common::DynamicResponse& d,
                            const common::ContactResponse& r) const {
        if (!known) return r.stiffness;
        if (req_.dynamic_flags) *req_.dynamic_flags |= d.flags;
        return r.stiffness * d.k_ratio;
    }
    /// Damping at the requested frequency with dynamic_damping (else, or where C(w) is unknown, c).
    double damping(bool known, const common::DynamicResponse& d, const common::ContactLaw& law,
                   const common::ContactResponse& r, double u_s, double c) const {
        if (!dynamic_ || !req_.dynamic_damping || !(r.force > 0.0) || !(u_s > 0.0)) return c;
        if (!known || !d.has_C) {
            if (req_.dynamic_flags) *req_.dynamic_flags |= common::contact_flag_impedance_damping_constant;
            return c;
        }
        if (req_.dynamic_flags) *req_.dynamic_flags |= d.C_flags;
        return common::damping_dimensional(law.geometry(), r.force, u_s, d.C);
    }

private:
    const EvalRequest& req_;
    bool dynamic_;
};

/// One ball-raceway contact at the evaluated state.
struct ContactLine {
    double l = 0.0;              ///< distance of the ball centre from the groove centre [m]
    Eigen::Vector2d n;           ///< unit normal, groove centre to ball centre
    double delta = 0.0;          ///< approach l - (f - 1/2) D [m]
    double delta_dot = 0.0;      ///< approach rate [m/s]
    double u_s = 0.0;            ///< sum velocity [m/s]
    common::ContactResponse r;   ///< the contact law's response
    common::DynamicResponse dyn; ///< its frequency response (when `known`)
    bool known = false;          ///< dyn holds the frequency response at the requested frequency
    double c = 0.0;              ///< contact damper [N s/m]
};

/// The contact whose groove centre lies at -gap from the ball centre (gap = ball - groove centre [m]), with
/// the zero-load length l0 [m], the relative velocity `rate` of the ball centre [m/s], the law at u_s and the
/// damper `c0` unless the request replaces it by c(w).
ContactLine evaluate_contact(const FrequencyResponse& fr, const EvalRequest& req,
                             const common::ContactLaw& law, const Eigen::Vector2d& gap, double l0,
                             const Eigen::Vector2d& rate, double u_s, bool fixed_damping,
                             double fixed_value) {
    ContactLine k;
    k.l = gap.norm();
    k.n = gap / k.l;
    k.delta = k.l - l0;
    k.delta_dot = k.n.dot(rate);
    k.u_s = u_s;
    k.r = law.evaluate(k.delta, k.delta_dot, u_s);
    k.known = (req.stiffness || req.dynamic_damping) && fr.at(law, k.r, u_s, k.dyn);
    k.c = fr.damping(k.known, k.dyn, law, k.r, u_s, fixed_damping ? fixed_value : k.r.damping);
    return k;
}

/// Adds the tangent blocks of ball s's outer contact with the 2 x 2 matrix A_o (stiffness or damping, in
/// the ball's plane) to A through G = [I (ball), -psi (ring)], ball DOFs at j: the ball block, the
/// ball-ring couplings -A_o psi, and A_o psi into rows 2s of a_psi (the ring block is formed from them).
void add_outer_contact(const Eigen::Matrix2d& Ao, const Eigen::Matrix<double, 2, Eigen::Dynamic>& psi, int j,
                       int s, Eigen::MatrixXd& A, Eigen::MatrixXd& a_psi) {
    const Eigen::Index nr = psi.cols();
    const Eigen::Matrix<double, 2, Eigen::Dynamic> Apsi = Ao * psi;
    A.block<2, 2>(j, j) += Ao;
    A.block(j, 0, 2, nr) -= Apsi;
    A.block(0, j, nr, 2) -= Apsi.transpose();
    a_psi.middleRows<2>(2 * s) = Apsi;
}

} // namespace

void BearingModel::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot,
                            const EvalRequest& req) const {
    const BearingGeometry& g = cfg_.geometry;
    const int n = size();
    if (req.internal_force) {
        req.internal_force->setZero(n);
        req.internal_force->head(n_ring_).noalias() = ring_->stiffness() * x.head(n_ring_);
    }
    if (req.stiffness) {
        req.stiffness->setZero(n, n);
        req.stiffness->topLeftCorner(n_ring_, n_ring_) = ring_->stiffness();
    }
    if (req.damping) req.damping->setZero(n, n);
    if (req.balls) req.balls->resize(balls_);
    const double omega = rpm_to_rad_s(speed_rpm_);
    const auto q = x.head(n_ring_);
    const auto qd = xdot.head(n_ring_);
    const bool fixed_damping = cfg_.contact.damping == ContactDamping::fixed;
    if (req.dynamic_flags) *req.dynamic_flags = 0;
    const FrequencyResponse fr(req);
    // ring-ring blocks of the outer contacts, sum_s psi_s^T (K_s psi_s), formed as one product of the
    // stacked 2 x n_ring blocks after the loop (8 rank-2 updates cost several times as much)
    Eigen::MatrixXd psi_all, kpsi_all, cpsi_all;
    if (req.stiffness || req.damping) psi_all.resize(2 * balls_, n_ring_);
    if (req.stiffness) kpsi_all.resize(2 * balls_, n_ring_);
    if (req.damping) cpsi_all.resize(2 * balls_, n_ring_);
    for (int s = 0; s < balls_; ++s) {
        const int j = ball_index(s);
        const Eigen::Vector2d b(0.5 * g.pitch_diameter + x(j), x(j + 1));
        const Eigen::Vector2d bd(xdot(j), xdot(j + 1));
        const auto& psi = psi_[s];
        if (psi_all.size() != 0) psi_all.middleRows<2>(2 * s) = psi;

        // Inner contact: fixed groove centre. Outer contact: the groove centre moves with the raceway
        // displacement u = psi q at the contact point.
        const ContactLine ci =
            evaluate_contact(fr, req, *law_i_[s], b - Eigen::Vector2d(r_ci_, 0.0), li0_, bd,
                             sum_velocity(g, omega, alpha_i_[s]), fixed_damping, cfg_.contact.fixed_damping);
        const Eigen::Vector2d u = psi * q;
        const Eigen::Vector2d ud = psi * qd;
        const ContactLine co =
            evaluate_contact(fr, req, *law_o_[s], b - Eigen::Vector2d(r_co_, 0.0) - u, lo0_, bd - ud,
                             sum_velocity(g, omega, alpha_o_[s]), fixed_damping, cfg_.contact.fixed_damping);
        const Eigen::Vector2d& ni = ci.n;
        const Eigen::Vector2d& no = co.n;

        if (req.internal_force) {
            auto& f = *req.internal_force;
            const double Fi = ci.r.force + ci.c * ci.delta_dot;
            const double Fo = co.r.force + co.c * co.delta_dot;
            f.segment<2>(j) += Fi * ni + Fo * no;
            f.head(n_ring_).noalias() -= psi.transpose() * (Fo * no);
        }
        if (req.stiffness) {
            auto& K = *req.stiffness;
            const Eigen::Matrix2d Pi = Eigen::Matrix2d::Identity() - ni * ni.transpose();
            Eigen::Matrix2d Ki =
                fr.normal_stiffness(ci.known, ci.dyn, ci.r) * ni * ni.transpose() + (ci.r.force / ci.l) * Pi;
            Ki.diagonal().array() += ball_regularisation;
            K.block<2, 2>(j, j) += Ki;
            const Eigen::Matrix2d Po = Eigen::Matrix2d::Identity() - no * no.transpose();
            const Eigen::Matrix2d Ko =
                fr.normal_stiffness(co.known, co.dyn, co.r) * no * no.transpose() + (co.r.force / co.l) * Po;
            add_outer_contact(Ko, psi, j, s, K, kpsi_all);
        }
        if (req.damping) {
            auto& C = *req.damping;
            C.block<2, 2>(j, j) += ci.c * ni * ni.transpose();
            add_outer_contact(co.c * no * no.transpose(), psi, j, s, C, cpsi_all);
        }
        if (req.balls) {
            BallEval& e = (*req.balls)[s];
            e.theta = theta_[s];
            e.inner = {ci.delta,       ci.delta_dot, ci.r.force,
                       ci.r.stiffness, ci.c,         std::atan2(std::fabs(ni.y()), -ni.x()),
                       ci.u_s,         ci.r.M,       ci.r.L,
                       ci.r.flags};
            e.outer = {co.delta,       co.delta_dot, co.r.force,
                       co.r.stiffness, co.c,         std::atan2(std::fabs(no.y()), no.x()),
                       co.u_s,         co.r.M,       co.r.L,
                       co.r.flags};
        }
    }
    if (req.stiffness)
        req.stiffness->topLeftCorner(n_ring_, n_ring_).noalias() += psi_all.transpose() * kpsi_all;
    if (req.damping) req.damping->topLeftCorner(n_ring_, n_ring_).noalias() += psi_all.transpose() * cpsi_all;
}

Eigen::VectorXd BearingModel::external_force() const {
    Eigen::VectorXd f = ring_load_;
    if (centrifugal_) {
        const double Fc = ball_mass_ * cage_speed_ * cage_speed_ * 0.5 * cfg_.geometry.pitch_diameter;
        for (int s = 0; s < balls_; ++s)
            f(ball_index(s)) += Fc;
    }
    return f;
}

Eigen::VectorXd BearingModel::initial_guess(double load_fraction) const {
    const BearingGeometry& g = cfg_.geometry;
    const HarrisAxialEquilibrium e = harris_axial_equilibrium(
        g, cfg_.materials, load_fraction * cfg_.operating.axial_load, 0.0, dry_approach);
    const double A0 = g.centre_distance();
    const double A = A0 + e.approach_inner + e.approach_outer;
    const double dr = r_co_ - r_ci_;
    const double sz = std::sqrt(std::max(0.0, A * A - dr * dr));
    Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
    x.head(n_ring_) = sz * ring_->rigid_motions().col(2);
    const Eigen::Vector2d ci(r_ci_, 0.0);
    const Eigen::Vector2d co(r_co_, sz);
    const Eigen::Vector2d b = ci + (li0_ + e.approach_inner) * (co - ci).normalized();
    for (int s = 0; s < balls_; ++s) {
        x(ball_index(s)) = b.x() - 0.5 * g.pitch_diameter;
        x(ball_index(s) + 1) = b.y();
    }
    return x;
}

} // namespace bearing
