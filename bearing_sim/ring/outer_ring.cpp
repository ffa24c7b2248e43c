#include "bearing_sim/ring/outer_ring.hpp"

#include <cmath>
#include <numbers>

namespace bearing {

namespace {
constexpr double pi = std::numbers::pi;
}

Eigen::VectorXd OuterRing::external_force(double Fx, double Fz) const {
    // Trapezoidal rule in theta is exact for the harmonics of the map (n < points/2).
    constexpr int points = 128;
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(size());
    Eigen::Matrix<double, 2, Eigen::Dynamic> map(2, size());
    for (int k = 0; k < points; ++k) {
        const double th = 2.0 * pi * k / points;
        raceway_map(th, 0.0, map);
        const double w = 2.0 * pi / points;
        const Eigen::Vector2d f(Fx * std::cos(th) / pi, Fz / (2.0 * pi));
        Q.noalias() += w * map.transpose() * f;
    }
    return Q;
}

Eigen::Matrix<double, Eigen::Dynamic, 5> CmsOuterRing::rigid_motions() const {
    const auto six = cms_.rigid_body_coordinates();
    return six.leftCols<5>();
}

std::string CmsOuterRing::description() const {
    const CmsOptions& o = cms_.options();
    return "flexible (CMS: " + std::to_string(cms_.size()) +
           " coordinates, N_f = " + std::to_string(o.n_fourier) + ", N_c = " + std::to_string(o.n_chebyshev) +
           ")";
}

RigidOuterRing::RigidOuterRing(const RingSection& section, double density) : section_(section) {
    section_.validate();
    const double Ro = section.outer_radius();
    const double Ri = section.shoulder_radius();
    const double W = section.width;
    const double m = density * pi * (Ro * Ro - Ri * Ri) * W;
    const double Id = m * ((Ro * Ro + Ri * Ri) / 4.0 + W * W / 12.0);
    mass_ = Eigen::MatrixXd::Zero(5, 5);
    mass_.diagonal() << m, m, m, Id, Id;
    stiffness_ = Eigen::MatrixXd::Zero(5, 5);
}

void RigidOuterRing::raceway_map(double theta, double z,
                                 Eigen::Ref<Eigen::Matrix<double, 2, Eigen::Dynamic>> out) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double r = section_.raceway_radius(z);
    out.setZero();
    out(0, 0) = c;
    out(0, 1) = s;
    out(0, 3) = -z * s;
    out(0, 4) = z * c;
    out(1, 2) = 1.0;
    out(1, 3) = r * s;
    out(1, 4) = -r * c;
}

Eigen::Matrix<double, Eigen::Dynamic, 5> RigidOuterRing::rigid_motions() const {
    return Eigen::Matrix<double, 5, 5>::Identity();
}

std::vector<HarmonicEnergy>
RigidOuterRing::harmonic_energy(const Eigen::Ref<const Eigen::VectorXd>& q) const {
    std::vector<HarmonicEnergy> e(2);
    e[0].harmonic = 0;
    e[1].harmonic = 1;
    const double m = mass_(0, 0);
    const double Id = mass_(3, 3);
    e[0].mass_norm(2) = m * q(2) * q(2);
    // Translations x, y: half radial, half tangential motion of the ring material.
    e[1].mass_norm(0) = 0.5 * m * (q(0) * q(0) + q(1) * q(1));
    e[1].mass_norm(1) = 0.5 * m * (q(0) * q(0) + q(1) * q(1));
    e[1].mass_norm(2) = Id * (q(3) * q(3) + q(4) * q(4));
    return e;
}

} // namespace bearing
