#include "bearing_sim/model/modal.hpp"

#include "common/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bearing {

BearingMode label_mode(const BearingModel& model, const Eigen::VectorXd& shape, double f_hz) {
    BearingMode m;
    m.f_hz = f_hz;
    m.shape = shape;
    const int nr = model.ring_size();
    const double total = shape.dot(model.mass() * shape);
    const double ring = shape.head(nr).dot(model.ring().mass() * shape.head(nr));
    m.ball_fraction = total > 0 ? std::max(0.0, 1.0 - ring / total) : 0.0;
    const auto energy = model.ring().harmonic_energy(shape.head(nr));
    int best = 0;
    double best_e = -1.0;
    double sum_z = 0.0, sum_all = 0.0;
    for (std::size_t i = 0; i < energy.size(); ++i) {
        const double e = energy[i].mass_norm.sum();
        sum_all += e;
        sum_z += energy[i].mass_norm(2);
        if (e > best_e) {
            best_e = e;
            best = static_cast<int>(i);
        }
    }
    m.harmonic = energy.empty() ? 0 : energy[best].harmonic;
    m.axial_fraction = sum_all > 0 ? sum_z / sum_all : 0.0;
    const bool axial = best_e > 0 && energy[best].mass_norm(2) > 0.5 * best_e;
    if (m.ball_fraction > 0.5)
        m.label = "ball";
    else if (m.harmonic == 0)
        m.label = axial ? "axial" : "radial expansion";
    else if (m.harmonic == 1)
        m.label = axial ? "tilting" : "radial";
    else
        m.label = axial ? "flexural out-of-plane" : "flexural in-plane";
    return m;
}

namespace {

/// Symmetric tangent stiffness at x (dynamic contact stiffness at f_hz > 0) [N/m].
Eigen::MatrixXd stiffness_at(const BearingModel& model, const Eigen::VectorXd& x, double f_hz,
                             unsigned* flags) {
    const int n = model.size();
    Eigen::MatrixXd K(n, n);
    EvalRequest req{nullptr, &K, nullptr, nullptr};
    req.dynamic_frequency_hz = f_hz;
    req.dynamic_flags = flags;
    model.evaluate(x, Eigen::VectorXd::Zero(n), req);
    return 0.5 * (K + K.transpose());
}

/// Generalized eigen-decomposition of the stiffness at x (dynamic contact stiffness at f_hz > 0).
Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>
eigen_at(const BearingModel& model, const Eigen::VectorXd& x, double f_hz, unsigned* flags) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(stiffness_at(model, x, f_hz, flags),
                                                                 model.mass());
    if (es.info() != Eigen::Success)
        throw common::Error("bearing eigen-analysis failed (mass matrix not positive definite?)");
    return es;
}

double frequency_of(double lambda) {
    return lambda > 0 ? std::sqrt(lambda) / (2.0 * std::numbers::pi) : 0.0;
}

/// Fallback of a cluster step: the full eigen-decomposition with the stiffness at f_stiffness and, as the
/// cluster's next span (ascending in frequency) and eigenvalues, its eigenvectors that project most onto
/// span.
void best_projecting_modes(const BearingModel& model, const Eigen::VectorXd& x, double f_stiffness,
                           const Eigen::MatrixXd& span, unsigned& flags, Eigen::MatrixXd& next,
                           Eigen::VectorXd& lambda) {
    const Eigen::MatrixXd& M = model.mass();
    const Eigen::Index m = span.cols();
    const auto ed = eigen_at(model, x, f_stiffness, &flags);
    const Eigen::MatrixXd proj = ed.eigenvectors().transpose() * (M * span); // n x m
    const Eigen::VectorXd score = proj.rowwise().squaredNorm();
    std::vector<Eigen::Index> pick(score.size());
    for (Eigen::Index i = 0; i < score.size(); ++i)
        pick[i] = i;
    std::partial_sort(pick.begin(), pick.begin() + m, pick.end(),
                      [&](Eigen::Index a, Eigen::Index b) { return score(a) > score(b); });
    std::sort(pick.begin(), pick.begin() + m); // ascending frequency
    next.resize(model.size(), m);
    lambda.resize(m);
    for (Eigen::Index k = 0; k < m; ++k) {
        next.col(k) = ed.eigenvectors().col(pick[k]);
        lambda(k) = ed.eigenvalues()(pick[k]);
    }
}

/// One step of a cluster's dynamic-stiffness iteration with the stiffness at f_stiffness: the next span
/// (M-orthonormal, ascending) and its eigenvalues [rad^2/s^2]; flags: the contacts' frequency-response flags.
void cluster_step(const BearingModel& model, const Eigen::VectorXd& x, double f_stiffness,
                  const Eigen::MatrixXd& span, unsigned& flags, Eigen::MatrixXd& next,
                  Eigen::VectorXd& lambda) {
    const Eigen::MatrixXd& M = model.mass();
    // One step of shifted subspace inverse iteration with Rayleigh-Ritz on the cluster's span: the shift is
    // the span's mean Rayleigh quotient with the new stiffness (error second order in the stiffness change),
    // so each step costs one LU instead of a full eigen-decomposition.
    const Eigen::MatrixXd K = stiffness_at(model, x, f_stiffness, &flags);
    const double sigma = (span.transpose() * K * span).diagonal().mean();
    const Eigen::MatrixXd Y = (K - sigma * M).partialPivLu().solve(M * span);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(Y.transpose() * K * Y,
                                                                   Y.transpose() * M * Y);
    bool ok = ritz.info() == Eigen::Success && Y.allFinite();
    if (ok) {
        next = Y * ritz.eigenvectors(); // M-orthonormal, ascending
        lambda = ritz.eigenvalues();
        // the step must stay in the cluster: each new vector mostly in the previous span
        const Eigen::VectorXd kept = (next.transpose() * M * span).rowwise().squaredNorm();
        ok = kept.minCoeff() > 0.5;
    }
    if (!ok) best_projecting_modes(model, x, f_stiffness, span, flags, next, lambda);
}

/// Solves the cluster modes[first, last) with the contacts' dynamic stiffness at the cluster's mean
/// frequency until every frequency settles (1e-8 relative; throws common::Error after 30 iterations).
void solve_cluster(const BearingModel& model, const Eigen::VectorXd& x, std::vector<BearingMode>& modes,
                   std::size_t first, std::size_t last) {
    const auto m = static_cast<Eigen::Index>(last - first);
    Eigen::MatrixXd span(model.size(), m);
    std::vector<double> f(m), f_static(m);
    for (Eigen::Index k = 0; k < m; ++k) {
        span.col(k) = modes[first + k].shape;
        f[k] = f_static[k] = modes[first + k].f_hz;
    }
    unsigned flags = 0;
    double f_stiffness = 0.0;
    int it = 0;
    for (bool settled = false; !settled; ++it) {
        if (it == 30)
            throw common::Error("dynamic contact stiffness: the mode(s) at " +
                                common::format_value(f_static[0]) +
                                " Hz (static) did not settle on their frequency in 30 iterations");
        f_stiffness = 0.0;
        for (double v : f)
            f_stiffness += v / static_cast<double>(m);
        Eigen::MatrixXd next;
        Eigen::VectorXd lambda;
        cluster_step(model, x, f_stiffness, span, flags, next, lambda);
        settled = true;
        for (Eigen::Index k = 0; k < m; ++k) {
            const double fn = frequency_of(lambda(k));
            settled = settled && std::fabs(fn - f[k]) <= 1e-8 * f[k];
            f[k] = fn;
        }
        span = next;
    }
    for (Eigen::Index k = 0; k < m; ++k) {
        BearingMode d = label_mode(model, span.col(k), f[k]);
        d.dynamic_iterations = it;
        d.static_f_hz = f_static[k];
        d.stiffness_f_hz = f_stiffness;
        d.dynamic_flags = flags;
        modes[first + k] = std::move(d);
    }
}

} // namespace

std::vector<BearingMode> solve_modes(const BearingModel& model, const Eigen::VectorXd& x, double f_max_hz,
                                     int max_modes, bool dynamic_stiffness) {
    const int n = model.size();
    const auto es = eigen_at(model, x, 0.0, nullptr);
    std::vector<BearingMode> modes;
    for (int i = 0; i < n && static_cast<int>(modes.size()) < max_modes; ++i) {
        const double f = frequency_of(es.eigenvalues()(i));
        if (f > f_max_hz) break;
        modes.push_back(label_mode(model, es.eigenvectors().col(i), f));
    }
    if (!dynamic_stiffness) return modes;
    // Clusters: runs of modes whose neighbouring frequencies differ by less than dynamic_cluster_gap (exact
    // degenerate pairs, the nearly equal ball modes). A small stiffness change mixes the modes of a cluster
    // arbitrarily, so a cluster is solved as one: the stiffness at the cluster's mean frequency, and as its
    // modes the eigenvectors that project most onto the cluster's previous span.
    std::size_t first = 0;
    while (first < modes.size() && !(modes[first].f_hz > 0.0))
        ++first; // rigid-body modes stay static
    while (first < modes.size()) {
        std::size_t last = first + 1;
        while (last < modes.size() && modes[last].f_hz < modes[last - 1].f_hz * (1.0 + dynamic_cluster_gap))
            ++last;
        solve_cluster(model, x, modes, first, last);
        first = last;
    }
    std::stable_sort(modes.begin(), modes.end(),
                     [](const BearingMode& a, const BearingMode& b) { return a.f_hz < b.f_hz; });
    while (!modes.empty() && modes.back().f_hz > f_max_hz) // "below f_max" holds for the dynamic frequencies
        modes.pop_back();
    return modes;
}

void modal_damping(const BearingModel& model, const Eigen::VectorXd& x, std::vector<BearingMode>& modes,
                   bool dynamic) {
    const int n = model.size();
    const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd C(n, n);
    auto damping_at = [&](double f_hz, unsigned* flags) {
        EvalRequest req{nullptr, nullptr, &C, nullptr};
        req.dynamic_frequency_hz = f_hz;
        req.dynamic_flags = flags;
        req.dynamic_damping = f_hz > 0.0;
        model.evaluate(x, v0, req);
    };
    if (!dynamic) damping_at(0.0, nullptr);
    for (BearingMode& m : modes) {
        m.damping_flags = 0;
        if (!(m.f_hz > 0.0)) {
            m.zeta = std::numeric_limits<double>::quiet_NaN();
            continue;
        }
        if (dynamic) damping_at(m.f_hz, &m.damping_flags);
        const double omega = 2.0 * std::numbers::pi * m.f_hz;
        m.zeta = m.shape.dot(C * m.shape) / (2.0 * omega * m.shape.dot(model.mass() * m.shape));
    }
}

} // namespace bearing
