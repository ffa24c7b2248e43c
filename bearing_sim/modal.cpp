#include "bearing_sim/modal.hpp"

#include "common/error.hpp"

#include <Eigen/Eigenvalues>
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

/// Generalized eigen-decomposition of the stiffness at x (dynamic contact stiffness at f_hz > 0).
Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd>
eigen_at(const BearingModel& model, const Eigen::VectorXd& x, double f_hz, unsigned* flags) {
    const int n = model.size();
    Eigen::MatrixXd K(n, n);
    EvalRequest req{nullptr, &K, nullptr, nullptr};
    req.dynamic_frequency_hz = f_hz;
    req.dynamic_flags = flags;
    model.evaluate(x, Eigen::VectorXd::Zero(n), req);
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, model.mass());
    if (es.info() != Eigen::Success)
        throw common::Error("bearing eigen-analysis failed (mass matrix not positive definite?)");
    return es;
}

double frequency_of(double lambda) {
    return lambda > 0 ? std::sqrt(lambda) / (2.0 * std::numbers::pi) : 0.0;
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
    const Eigen::MatrixXd& M = model.mass();
    for (BearingMode& m : modes) {
        if (!(m.f_hz > 0.0)) continue; // a rigid-body mode stays static
        const double f_static = m.f_hz;
        Eigen::VectorXd shape = m.shape;
        double f = f_static;
        unsigned flags = 0;
        int it = 0;
        for (bool settled = false; !settled; ++it) {
            if (it == 30)
                throw common::Error("dynamic contact stiffness: the mode at " +
                                    common::format_value(f_static) +
                                    " Hz (static) did not settle on its frequency in 30 iterations");
            const auto ed = eigen_at(model, x, f, &flags);
            const Eigen::VectorXd proj = ed.eigenvectors().transpose() * (M * shape);
            Eigen::Index best = 0;
            proj.cwiseAbs().maxCoeff(&best);
            const double f_new = frequency_of(ed.eigenvalues()(best));
            settled = std::fabs(f_new - f) <= 1e-8 * f;
            f = f_new;
            shape = ed.eigenvectors().col(best);
        }
        BearingMode d = label_mode(model, shape, f);
        d.dynamic_iterations = it;
        d.static_f_hz = f_static;
        d.dynamic_flags = flags;
        m = std::move(d);
    }
    std::stable_sort(modes.begin(), modes.end(),
                     [](const BearingMode& a, const BearingMode& b) { return a.f_hz < b.f_hz; });
    return modes;
}

} // namespace bearing
