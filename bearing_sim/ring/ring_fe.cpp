#include "bearing_sim/ring/ring_fe.hpp"

#include "common/core/error.hpp"

#include <Eigen/Dense>
#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

namespace bearing {

namespace {

constexpr double pi = std::numbers::pi;

/// 1-D quadratic Lagrange shape functions on nodes -1, 0, 1 and their derivatives.
std::array<double, 3> lagrange2(double x) {
    return {0.5 * x * (x - 1.0), 1.0 - x * x, 0.5 * x * (x + 1.0)};
}
std::array<double, 3> lagrange2_d(double x) {
    return {x - 0.5, -2.0 * x, x + 0.5};
}

/// Circumferential integral weight of harmonic n: int cos^2(n theta) d theta.
double harmonic_weight(int n) {
    return n == 0 ? 2.0 * pi : pi;
}

} // namespace

void RingMaterial::validate() const {
    common::require_positive("ring material youngs_modulus", youngs_modulus, "Pa");
    common::require_positive("ring material density", density, "kg/m^3");
    common::require_finite("ring material poisson_ratio", poisson_ratio);
    if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
        throw common::Error("ring material poisson_ratio = " + common::format_value(poisson_ratio) +
                            " is out of range (-1, 0.5)");
}

RingFe::RingFe(RingMesh mesh, RingMaterial material) : mesh_(std::move(mesh)), material_(material) {
    material_.validate();
    if (mesh_.elements.empty()) throw common::Error("ring FE: the mesh has no elements");
    for (const auto& p : mesh_.nodes)
        if (!(p.x() > 0.0))
            throw common::Error("ring FE: node radius r = " + common::format_value(p.x()) + " m must be > 0");
    const double g = std::sqrt(0.6);
    const std::array<double, 3> xg{-g, 0.0, g};
    const std::array<double, 3> wg{5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    gauss_.reserve(mesh_.elements.size() * 9);
    double sign = 0.0;
    for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
        const auto& el = mesh_.elements[e];
        for (int gb = 0; gb < 3; ++gb)
            for (int ga = 0; ga < 3; ++ga) {
                const auto La = lagrange2(xg[ga]), Lb = lagrange2(xg[gb]);
                const auto dLa = lagrange2_d(xg[ga]), dLb = lagrange2_d(xg[gb]);
                GaussPoint gp;
                Eigen::Matrix<double, 9, 1> dxi, deta;
                for (int b = 0; b < 3; ++b)
                    for (int a = 0; a < 3; ++a) {
                        gp.N(a + 3 * b) = La[a] * Lb[b];
                        dxi(a + 3 * b) = dLa[a] * Lb[b];
                        deta(a + 3 * b) = La[a] * dLb[b];
                    }
                Eigen::Matrix2d J = Eigen::Matrix2d::Zero(); // [[r_xi, z_xi], [r_eta, z_eta]]
                double r = 0.0;
                for (int i = 0; i < 9; ++i) {
                    const Eigen::Vector2d& x = mesh_.nodes[el[i]];
                    J(0, 0) += dxi(i) * x.x();
                    J(0, 1) += dxi(i) * x.y();
                    J(1, 0) += deta(i) * x.x();
                    J(1, 1) += deta(i) * x.y();
                    r += gp.N(i) * x.x();
                }
                const double det = J.determinant();
                if (sign == 0.0) sign = det > 0 ? 1.0 : -1.0;
                if (!(det * sign > 0.0) || !(r > 0.0))
                    throw common::Error("ring FE: element " + std::to_string(e) +
                                        " is inverted or degenerate (det J = " + common::format_value(det) +
                                        ")");
                const Eigen::Matrix2d Ji = J.inverse();
                for (int i = 0; i < 9; ++i) {
                    gp.dNdr(i) = Ji(0, 0) * dxi(i) + Ji(0, 1) * deta(i);
                    gp.dNdz(i) = Ji(1, 0) * dxi(i) + Ji(1, 1) * deta(i);
                }
                gp.r = r;
                gp.weight = wg[ga] * wg[gb] * std::abs(det);
                gauss_.push_back(gp);
            }
    }
}

HarmonicMatrices RingFe::matrices(int n) const {
    if (n < 0) throw common::Error("ring FE: harmonic n = " + std::to_string(n) + " must be >= 0");
    const double E = material_.youngs_modulus, nu = material_.poisson_ratio;
    const double lam = E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    const double mu = E / (2.0 * (1.0 + nu));
    // Strain order: eps_r, eps_z, eps_theta, gamma_rz, gamma_rtheta, gamma_thetaz.
    Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
    D.topLeftCorner<3, 3>().setConstant(lam);
    D.topLeftCorner<3, 3>().diagonal().array() += 2.0 * mu;
    D(3, 3) = D(4, 4) = D(5, 5) = mu;
    const double c = harmonic_weight(n);
    const double dn = n;

    std::vector<Eigen::Triplet<double>> tk, tm;
    tk.reserve(mesh_.elements.size() * 27 * 27);
    tm.reserve(mesh_.elements.size() * 9 * 9 * 3);
    Eigen::Matrix<double, 6, 27> B;
    for (std::size_t e = 0; e < mesh_.elements.size(); ++e) {
        Eigen::Matrix<double, 27, 27> ke = Eigen::Matrix<double, 27, 27>::Zero();
        Eigen::Matrix<double, 9, 9> me = Eigen::Matrix<double, 9, 9>::Zero();
        for (int q = 0; q < 9; ++q) {
            const GaussPoint& gp = gauss_[e * 9 + q];
            const double ir = 1.0 / gp.r;
            B.setZero();
            for (int i = 0; i < 9; ++i) {
                const double N = gp.N(i), Nr = gp.dNdr(i), Nz = gp.dNdz(i);
                const int cr = 3 * i, ct = 3 * i + 1, cz = 3 * i + 2;
                B(0, cr) = Nr;
                B(1, cz) = Nz;
                B(2, cr) = N * ir;
                B(2, ct) = dn * N * ir;
                B(3, cr) = Nz;
                B(3, cz) = Nr;
                B(4, cr) = -dn * N * ir;
                B(4, ct) = Nr - N * ir;
                B(5, ct) = Nz;
                B(5, cz) = -dn * N * ir;
            }
            const double w = c * gp.weight * gp.r;
            ke.noalias() += w * (B.transpose() * D * B);
            me.noalias() += (w * material_.density) * (gp.N * gp.N.transpose());
        }
        const auto& el = mesh_.elements[e];
        for (int i = 0; i < 27; ++i)
            for (int j = 0; j < 27; ++j)
                tk.emplace_back(3 * el[i / 3] + i % 3, 3 * el[j / 3] + j % 3, ke(i, j));
        for (int i = 0; i < 9; ++i)
            for (int j = 0; j < 9; ++j)
                for (int k = 0; k < 3; ++k)
                    tm.emplace_back(3 * el[i] + k, 3 * el[j] + k, me(i, j));
    }
    HarmonicMatrices out;
    out.stiffness.resize(dof_count(), dof_count());
    out.mass.resize(dof_count(), dof_count());
    out.stiffness.setFromTriplets(tk.begin(), tk.end());
    out.mass.setFromTriplets(tm.begin(), tm.end());
    return out;
}

double RingFe::area() const {
    double a = 0.0;
    for (const auto& gp : gauss_)
        a += gp.weight;
    return a;
}

double RingFe::mass() const {
    double m = 0.0;
    for (const auto& gp : gauss_)
        m += gp.weight * gp.r;
    return 2.0 * pi * material_.density * m;
}

Eigen::MatrixXd RingFe::rigid_modes(int n) const {
    const int nn = node_count();
    if (n == 0 || n == 1) {
        Eigen::MatrixXd R = Eigen::MatrixXd::Zero(dof_count(), 2);
        for (int i = 0; i < nn; ++i) {
            const double r = mesh_.nodes[i].x(), z = mesh_.nodes[i].y();
            if (n == 0) {
                R(dof(i, Component::z), 0) = 1.0;
                R(dof(i, Component::theta), 1) = r;
            } else {
                R(dof(i, Component::r), 0) = 1.0;
                R(dof(i, Component::theta), 0) = -1.0;
                R(dof(i, Component::r), 1) = z;
                R(dof(i, Component::theta), 1) = -z;
                R(dof(i, Component::z), 1) = -r;
            }
        }
        return R;
    }
    return Eigen::MatrixXd(dof_count(), 0);
}

double RingFe::singular_shift(const HarmonicMatrices& m) const {
    double s = 0.0;
    for (int i = 0; i < dof_count(); ++i)
        s += m.stiffness.coeff(i, i) / m.mass.coeff(i, i);
    return 1e-10 * s / dof_count();
}

ModeSet RingFe::free_modes(int n, int count) const {
    const HarmonicMatrices m = matrices(n);
    const Eigen::MatrixXd R = rigid_modes(n);
    const int nr = static_cast<int>(R.cols());
    if (count < 1 || count > dof_count())
        throw common::Error("ring FE: mode count = " + std::to_string(count) + " is out of range [1, " +
                            std::to_string(dof_count()) + "]");
    ModeSet out;
    // M-orthonormal rigid modes (the two columns are M-orthogonal for a z-symmetric section; orthonormalise
    // anyway).
    Eigen::MatrixXd Rn = R;
    if (nr > 0) {
        const Eigen::MatrixXd G = R.transpose() * (m.mass * R);
        Rn = Eigen::LLT<Eigen::MatrixXd>(G).matrixU().solve<Eigen::OnTheRight>(R);
    }
    const int rigid = std::min(nr, count);
    ModeSet elastic;
    if (count > rigid) {
        SubspaceOptions opt;
        opt.shift = singular_shift(m);
        elastic = lowest_modes(m.stiffness, m.mass, count - rigid, R, opt);
    }
    out.eigenvalues.resize(count);
    out.shapes.resize(dof_count(), count);
    for (int i = 0; i < rigid; ++i) {
        out.shapes.col(i) = Rn.col(i);
        out.eigenvalues(i) = Rn.col(i).dot(m.stiffness * Rn.col(i));
    }
    for (int i = rigid; i < count; ++i) {
        out.shapes.col(i) = elastic.shapes.col(i - rigid);
        out.eigenvalues(i) = elastic.eigenvalues(i - rigid);
    }
    out.iterations = elastic.iterations;
    return out;
}

Eigen::VectorXd RingFe::raceway_load(double z, double f_r, double f_z) const {
    if (mesh_.raceway_edges.empty()) throw common::Error("ring FE: the mesh has no raceway");
    const auto& edges = mesh_.raceway_edges;
    const double z_lo = mesh_.nodes[edges.front()[0]].y(), z_hi = mesh_.nodes[edges.back()[2]].y();
    common::require_range("raceway axial position z", z, z_lo, z_hi, "m");
    std::size_t k = 0;
    while (k + 1 < edges.size() && z > mesh_.nodes[edges[k][2]].y())
        ++k;
    const double z0 = mesh_.nodes[edges[k][0]].y(), z1 = mesh_.nodes[edges[k][1]].y(),
                 z2 = mesh_.nodes[edges[k][2]].y();
    // Solve z(xi) = z on the edge (quadratic, monotone) by Newton from the linear guess.
    double xi = (2.0 * z - z0 - z2) / (z2 - z0);
    for (int it = 0; it < 30; ++it) {
        const auto L = lagrange2(xi), dL = lagrange2_d(xi);
        const double f = L[0] * z0 + L[1] * z1 + L[2] * z2 - z;
        const double df = dL[0] * z0 + dL[1] * z1 + dL[2] * z2;
        const double step = f / df;
        xi -= step;
        if (std::abs(step) < 1e-15) break;
    }
    xi = std::clamp(xi, -1.0, 1.0);
    const auto L = lagrange2(xi);
    Eigen::VectorXd f = Eigen::VectorXd::Zero(dof_count());
    for (int a = 0; a < 3; ++a) {
        f(dof(edges[k][a], Component::r)) += L[a] * f_r;
        f(dof(edges[k][a], Component::z)) += L[a] * f_z;
    }
    return f;
}

} // namespace bearing
