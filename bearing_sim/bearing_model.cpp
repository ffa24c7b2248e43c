#include "bearing_sim/bearing_model.hpp"

#include "bearing_sim/contact_laws.hpp"
#include "bearing_sim/kinematics.hpp"
#include "bearing_sim/rigid_ring.hpp"
#include "common/error.hpp"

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
    for (int i = n_ring_; i < size(); ++i) mass_(i, i) = ball_mass_;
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
}

void BearingModel::set_time(double t) {
    time_ = t;
    for (int s = 0; s < balls_; ++s) theta_[s] = cage_speed_ * t + 2.0 * pi * s / balls_;
    update_maps();
}

void BearingModel::update_maps() {
    for (int s = 0; s < balls_; ++s) ring_->raceway_map(theta_[s], z_ref_[s], psi_[s]);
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
    set_time(time_);
    return change;
}

void BearingModel::evaluate(const Eigen::VectorXd& x, const Eigen::VectorXd& xdot, const EvalRequest& req) const {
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
    for (int s = 0; s < balls_; ++s) {
        const int j = ball_index(s);
        const Eigen::Vector2d b(0.5 * g.pitch_diameter + x(j), x(j + 1));
        const Eigen::Vector2d bd(xdot(j), xdot(j + 1));
        const auto& psi = psi_[s];

        // Inner contact: fixed groove centre.
        const Eigen::Vector2d gi = b - Eigen::Vector2d(r_ci_, 0.0);
        const double li = gi.norm();
        const Eigen::Vector2d ni = gi / li;
        const double di = li - li0_;
        const double di_dot = ni.dot(bd);
        const double us_i = sum_velocity(g, omega, alpha_i_[s]);
        const common::ContactResponse ri = law_i_[s]->evaluate(di, di_dot, us_i);
        const double ci = fixed_damping ? cfg_.contact.fixed_damping : ri.damping;

        // Outer contact: groove centre moves with the raceway displacement at the contact point.
        const Eigen::Vector2d u = psi * q;
        const Eigen::Vector2d go = b - Eigen::Vector2d(r_co_, 0.0) - u;
        const double lo = go.norm();
        const Eigen::Vector2d no = go / lo;
        const double dd = lo - lo0_;
        const Eigen::Vector2d ud = psi * qd;
        const double do_dot = no.dot(bd - ud);
        const double us_o = sum_velocity(g, omega, alpha_o_[s]);
        const common::ContactResponse ro = law_o_[s]->evaluate(dd, do_dot, us_o);
        const double co = fixed_damping ? cfg_.contact.fixed_damping : ro.damping;

        if (req.internal_force) {
            auto& f = *req.internal_force;
            const double Fi = ri.force + ci * di_dot;
            const double Fo = ro.force + co * do_dot;
            f.segment<2>(j) += Fi * ni + Fo * no;
            f.head(n_ring_).noalias() -= psi.transpose() * (Fo * no);
        }
        if (req.stiffness) {
            auto& K = *req.stiffness;
            const Eigen::Matrix2d Pi = Eigen::Matrix2d::Identity() - ni * ni.transpose();
            Eigen::Matrix2d Ki = ri.stiffness * ni * ni.transpose() + (ri.force / li) * Pi;
            Ki.diagonal().array() += ball_regularisation;
            K.block<2, 2>(j, j) += Ki;
            const Eigen::Matrix2d Po = Eigen::Matrix2d::Identity() - no * no.transpose();
            const Eigen::Matrix2d Ko = ro.stiffness * no * no.transpose() + (ro.force / lo) * Po;
            // G = [I (ball), -psi (ring)]
            const Eigen::Matrix<double, 2, Eigen::Dynamic> Kpsi = Ko * psi;
            K.block<2, 2>(j, j) += Ko;
            K.block(j, 0, 2, n_ring_) -= Kpsi;
            K.block(0, j, n_ring_, 2) -= Kpsi.transpose();
            K.topLeftCorner(n_ring_, n_ring_).noalias() += psi.transpose() * Kpsi;
        }
        if (req.damping) {
            auto& C = *req.damping;
            C.block<2, 2>(j, j) += ci * ni * ni.transpose();
            const Eigen::Matrix2d Co = co * no * no.transpose();
            const Eigen::Matrix<double, 2, Eigen::Dynamic> Cpsi = Co * psi;
            C.block<2, 2>(j, j) += Co;
            C.block(j, 0, 2, n_ring_) -= Cpsi;
            C.block(0, j, n_ring_, 2) -= Cpsi.transpose();
            C.topLeftCorner(n_ring_, n_ring_).noalias() += psi.transpose() * Cpsi;
        }
        if (req.balls) {
            BallEval& e = (*req.balls)[s];
            e.theta = theta_[s];
            e.inner = {di, di_dot, ri.force, ri.stiffness, ci, std::atan2(std::fabs(ni.y()), -ni.x()), us_i,
                       ri.M, ri.L, ri.flags};
            e.outer = {dd, do_dot, ro.force, ro.stiffness, co, std::atan2(std::fabs(no.y()), no.x()), us_o,
                       ro.M, ro.L, ro.flags};
        }
    }
}

Eigen::VectorXd BearingModel::external_force() const {
    Eigen::VectorXd f = ring_load_;
    if (centrifugal_) {
        const double Fc = ball_mass_ * cage_speed_ * cage_speed_ * 0.5 * cfg_.geometry.pitch_diameter;
        for (int s = 0; s < balls_; ++s) f(ball_index(s)) += Fc;
    }
    return f;
}

Eigen::VectorXd BearingModel::initial_guess() const {
    const BearingGeometry& g = cfg_.geometry;
    const RigidAxialEquilibrium e =
        rigid_axial_equilibrium(g, cfg_.materials, cfg_.operating.axial_load, 0.0, dry_approach);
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
