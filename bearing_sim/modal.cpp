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

std::vector<BearingMode> solve_modes(const BearingModel& model, const Eigen::VectorXd& x, double f_max_hz,
                                     int max_modes) {
    const int n = model.size();
    Eigen::MatrixXd K(n, n);
    model.evaluate(x, Eigen::VectorXd::Zero(n), {nullptr, &K, nullptr, nullptr});
    const Eigen::MatrixXd Ks = 0.5 * (K + K.transpose());
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Ks, model.mass());
    if (es.info() != Eigen::Success)
        throw common::Error("bearing eigen-analysis failed (mass matrix not positive definite?)");
    std::vector<BearingMode> modes;
    for (int i = 0; i < n && static_cast<int>(modes.size()) < max_modes; ++i) {
        const double lam = es.eigenvalues()(i);
        const double f = lam > 0 ? std::sqrt(lam) / (2.0 * std::numbers::pi) : 0.0;
        if (f > f_max_hz) break;
        modes.push_back(label_mode(model, es.eigenvectors().col(i), f));
    }
    return modes;
}

} // namespace bearing
