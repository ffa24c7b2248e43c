#include "bearing_sim/transient/newmark.hpp"

#include "bearing_sim/transient/dense_matvec.hpp"
#include "common/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

namespace bearing {

using common::Error;
using common::format_value;

LinearDynamicSystem::LinearDynamicSystem(Eigen::MatrixXd M, Eigen::MatrixXd C, Eigen::MatrixXd K,
                                         std::function<void(double, Eigen::VectorXd&)> force)
    : M_(std::move(M)), C_(std::move(C)), K_(std::move(K)), force_(std::move(force)) {
    const auto n = M_.rows();
    if (M_.cols() != n || C_.rows() != n || C_.cols() != n || K_.rows() != n || K_.cols() != n)
        throw Error("linear system: M, C and K must be square and of equal size");
}

void LinearDynamicSystem::internal_force(const Eigen::VectorXd& x, const Eigen::VectorXd& v,
                                         Eigen::VectorXd& f) {
    f.noalias() = K_ * x;
    f.noalias() += C_ * v;
}

void LinearDynamicSystem::external_force(double t, Eigen::VectorXd& f) {
    f.setZero(size());
    if (force_) force_(t, f);
}

void LinearDynamicSystem::tangent(const Eigen::VectorXd&, const Eigen::VectorXd&, Eigen::MatrixXd& K,
                                  Eigen::MatrixXd& C) {
    K = K_;
    C = C_;
}

double LinearDynamicSystem::energy(const Eigen::VectorXd& x, const Eigen::VectorXd& v) const {
    return 0.5 * v.dot(M_ * v) + 0.5 * x.dot(K_ * x);
}

void NewmarkOptions::validate() const {
    common::require_positive("Newmark dt", dt, "s");
    common::require_range("Newmark beta", beta, 1e-6, 0.5);
    common::require_range("Newmark gamma", gamma, 0.0, 1.0);
    common::require_non_negative("Newmark residual tolerance", residual_tolerance);
    common::require_non_negative("Newmark absolute residual tolerance", residual_absolute, "N");
    if (residual_tolerance == 0.0 && residual_absolute == 0.0)
        throw Error("Newmark: the residual tolerance needs a relative or an absolute part > 0");
    common::require_positive("Newmark increment tolerance", increment_tolerance);
    common::require_non_negative("Newmark absolute increment tolerance", increment_absolute, "m");
    common::require_range("Newmark max iterations", max_iterations, 1, 100000);
    common::require_range("Newmark refresh ratio", refresh_ratio, 0.0, 1.0);
    common::require_range("Newmark refresh_after", refresh_after, 1, 100000);
    common::require_range("Newmark refreshes per step", max_refreshes_per_step, 0, 1000);
    common::require_range("Newmark predictor order", predictor_order, 0, 2);
}

NewmarkIntegrator::NewmarkIntegrator(DynamicSystem& system, const NewmarkOptions& options)
    : sys_(system), opt_(options) {
    opt_.validate();
    n_ = sys_.size();
    const Eigen::MatrixXd& M = sys_.mass();
    if (M.rows() != n_ || M.cols() != n_)
        throw Error("Newmark: mass matrix size does not match the system size");
    mass_blocks_ = BlockDiagonal::from_dense(M, 32);
    for (Eigen::VectorXd* v : {&x1_, &v1_, &a1_, &fint_, &fext_, &ma_, &r_, &d_, &a_prev_, &a_prev2_})
        v->setZero(n_);
}

void NewmarkIntegrator::apply_mass(const Eigen::VectorXd& a, Eigen::VectorXd& out) const {
    if (mass_blocks_.valid())
        mass_blocks_.apply(a.data(), out.data());
    else
        out.noalias() = sys_.mass() * a;
}

void NewmarkIntegrator::refresh(const Eigen::VectorXd& x, const Eigen::VectorXd& v) {
    sys_.tangent(x, v, K_, C_);
    const double dt = opt_.dt;
    Eigen::MatrixXd keff = K_;
    keff.noalias() += (opt_.gamma / (opt_.beta * dt)) * C_;
    keff.noalias() += (1.0 / (opt_.beta * dt * dt)) * sys_.mass();
    const double scale = keff.cwiseAbs().maxCoeff();
    const double asym = (keff - keff.transpose()).cwiseAbs().maxCoeff();
    bool done = false;
    if (asym <= 1e-12 * scale) {
        Eigen::LLT<Eigen::MatrixXd> llt(keff);
        if (llt.info() == Eigen::Success) {
            keff_inv_ = llt.solve(Eigen::MatrixXd::Identity(n_, n_));
            done = true;
        }
    }
    if (!done) keff_inv_ = Eigen::PartialPivLU<Eigen::MatrixXd>(keff).inverse();
    if (!keff_inv_.allFinite())
        throw Error("Newmark: effective matrix K + gamma/(beta dt) C + M/(beta dt^2) is singular at t = " +
                    format_value(state_.t) + " s");
    inv_norm_ = keff_inv_.cwiseAbs().rowwise().sum().maxCoeff();
    ++stats_.tangent_updates;
}

double NewmarkIntegrator::residual() {
    sys_.internal_force(x1_, v1_, fint_);
    ++stats_.residual_evaluations;
    apply_mass(a1_, ma_);
    r_ = fext_ - ma_ - fint_;
    return std::max(
        {fext_.lpNorm<Eigen::Infinity>(), fint_.lpNorm<Eigen::Infinity>(), ma_.lpNorm<Eigen::Infinity>()});
}

void NewmarkIntegrator::initialize(double t0, const Eigen::VectorXd& x0, const Eigen::VectorXd& v0) {
    if (x0.size() != n_ || v0.size() != n_)
        throw Error("Newmark: initial state size does not match the system");
    if (!x0.allFinite() || !v0.allFinite()) throw Error("Newmark: non-finite initial state");
    state_.t = t0;
    state_.x = x0;
    state_.v = v0;
    sys_.set_time(t0);
    sys_.external_force(t0, fext_);
    sys_.internal_force(x0, v0, fint_);
    ++stats_.residual_evaluations;
    Eigen::LLT<Eigen::MatrixXd> llt(sys_.mass());
    if (llt.info() != Eigen::Success) throw Error("Newmark: mass matrix is not positive definite");
    state_.a = llt.solve(fext_ - fint_);
    history_ = 0;
    refresh(state_.x, state_.v);
    initialized_ = true;
}

void NewmarkIntegrator::step() {
    if (!initialized_) throw Error("Newmark: step() before initialize()");
    const double dt = opt_.dt, beta = opt_.beta, gamma = opt_.gamma;
    const double t1 = state_.t + dt;
    const long long index = stats_.steps + 1;
    sys_.set_time(t1);
    sys_.external_force(t1, fext_);
    predict();
    const double ca = 1.0 / (beta * dt * dt), cv = gamma / (beta * dt);
    constexpr double eps = std::numeric_limits<double>::epsilon();
    double previous = 0.0, contraction_max = 0.0;
    int refreshes = 0;
    for (int k = 0;; ++k) {
        const double f_ref = residual();
        const double rn = r_.lpNorm<Eigen::Infinity>();
        if (!std::isfinite(rn))
            throw Error("Newmark step " + std::to_string(index) + " (t = " + format_value(t1) +
                        " s): non-finite residual after " + std::to_string(k) +
                        " iterations - the state diverged (last finite residual " + format_value(previous) +
                        " N)");
        const double r_tol = opt_.residual_tolerance * f_ref + opt_.residual_absolute + 256.0 * eps * f_ref;
        const double d_tol = opt_.increment_tolerance * (x1_ - state_.x).lpNorm<Eigen::Infinity>() +
                             64.0 * eps * x1_.lpNorm<Eigen::Infinity>() + opt_.increment_absolute;
        // Next correction d = K_eff^-1 r; |d| <= |K_eff^-1|_inf |r| spares the product when that bound
        // passes.
        double dn = inv_norm_ * rn;
        const bool bound_passes = rn <= r_tol && dn <= d_tol;
        if (!bound_passes) {
            dense_matvec(n_, keff_inv_.data(), r_.data(), d_.data());
            ++stats_.solves;
            dn = d_.lpNorm<Eigen::Infinity>();
        }
        if (rn <= r_tol && dn <= d_tol) {
            stats_.max_step_iterations = std::max(stats_.max_step_iterations, k);
            stats_.max_contraction = std::max(stats_.max_contraction, contraction_max);
            break;
        }
        if (k >= opt_.max_iterations)
            throw Error("Newmark step " + std::to_string(index) + " (t = " + format_value(t1) +
                        " s) did not converge in " + std::to_string(opt_.max_iterations) +
                        " iterations: residual " + format_value(rn) + " N (tolerance " + format_value(r_tol) +
                        " N), next correction " + format_value(dn) + " (tolerance " + format_value(d_tol) +
                        "), " + std::to_string(refreshes) + " tangent refreshes in this step");
        const double contraction = k > 0 ? rn / previous : 0.0;
        if (k > 0 && (contraction > opt_.refresh_ratio || k >= opt_.refresh_after) &&
            refreshes < opt_.max_refreshes_per_step) {
            refresh(x1_, v1_);
            ++refreshes;
            dense_matvec(n_, keff_inv_.data(), r_.data(), d_.data());
            ++stats_.solves;
            dn = d_.lpNorm<Eigen::Infinity>();
        } else if (k > 0) {
            contraction_max = std::max(contraction_max, contraction);
        }
        if (!std::isfinite(dn))
            throw Error("Newmark step " + std::to_string(index) + " (t = " + format_value(t1) +
                        " s): non-finite Newton correction (residual " + format_value(rn) + " N)");
        x1_ += d_;
        a1_ += ca * d_;
        v1_ += cv * d_;
        previous = rn;
        ++stats_.iterations;
    }
    accept(t1);
}

void NewmarkIntegrator::predict() {
    const double dt = opt_.dt, beta = opt_.beta, gamma = opt_.gamma;
    const int order = std::min(opt_.predictor_order, history_);
    if (order == 0)
        a1_ = state_.a;
    else if (order == 1)
        a1_ = 2.0 * state_.a - a_prev_;
    else
        a1_ = 3.0 * state_.a - 3.0 * a_prev_ + a_prev2_;
    x1_ = state_.x + dt * state_.v + (dt * dt * (0.5 - beta)) * state_.a + (dt * dt * beta) * a1_;
    v1_ = state_.v + (dt * (1.0 - gamma)) * state_.a + (dt * gamma) * a1_;
}

void NewmarkIntegrator::accept(double t1) {
    state_.t = t1;
    a_prev2_.swap(a_prev_);
    a_prev_.swap(state_.a); // a_prev_ = a0 (a_prev2_ = the one before)
    state_.x.swap(x1_);
    state_.v.swap(v1_);
    state_.a.swap(a1_);
    history_ = std::min(history_ + 1, 2);
    ++stats_.steps;
}

void NewmarkIntegrator::advance(long long n) {
    for (long long i = 0; i < n; ++i)
        step();
}

} // namespace bearing
