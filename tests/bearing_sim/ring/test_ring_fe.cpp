// Outer ring: section geometry, mesher and the Fourier-axisymmetric FE model.
#include "bearing_sim/ring/ring_fe.hpp"
#include "bearing_sim/ring/ring_mesh.hpp"
#include "bearing_sim/ring/ring_section.hpp"
#include "common/core/error.hpp"
#include "ring_test_support.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <gtest/gtest.h>
#include <numbers>
#include <string>

using namespace bearing;
using bearing::test::expect_error;

namespace {

constexpr double pi = std::numbers::pi;
const RingMaterial steel{206e9, 0.3, 7800.0};

/// Mass fraction of the z component of a harmonic vector.
double z_fraction(const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& u) {
    Eigen::VectorXd uz = Eigen::VectorXd::Zero(u.size());
    for (Eigen::Index i = 2; i < u.size(); i += 3)
        uz(i) = u(i);
    return uz.dot(M * uz) / u.dot(M * u);
}

/// Saint-Venant torsion constant of a rectangle a x b, a >= b (series solution) [m^4].
double torsion_constant(double a, double b) {
    double s = 0.0;
    for (int n = 1; n < 200; n += 2)
        s += std::tanh(n * pi * a / (2.0 * b)) / std::pow(n, 5);
    return a * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(pi, 5) * (b / a) * s);
}

} // namespace

TEST(RingSection, Reference6202DerivedGeometry) {
    const RingSection s = RingSection::reference_6202();
    EXPECT_NEAR(s.groove_radius, 0.53 * 5.953e-3, 1e-15);
    EXPECT_NEAR(s.groove_bottom_diameter, 25e-3 + 5.953e-3 + 5e-6, 1e-15);
    EXPECT_NEAR(s.groove_depth(), 0.5 * (30.958e-3 - 30.4e-3), 1e-12);
    // z0 = sqrt(r_g^2 - (R_s - r_c)^2)
    const double rc = s.groove_bottom_radius() - s.groove_radius;
    EXPECT_NEAR(s.groove_half_width(), std::sqrt(std::pow(s.groove_radius, 2) - std::pow(15.2e-3 - rc, 2)),
                1e-15);
    EXPECT_NEAR(s.raceway_radius(0.0), s.groove_bottom_radius(), 1e-15);
    EXPECT_NEAR(s.raceway_radius(s.groove_half_width()), s.shoulder_radius(), 1e-12);
    // Contact angle 15 deg: the point lies on the arc, the normal points at the centre of curvature.
    const double z = s.raceway_z_at_angle(15.0 * pi / 180.0);
    const Eigen::Vector2d p = s.raceway_point(z), n = s.raceway_normal(z);
    EXPECT_NEAR((p - Eigen::Vector2d(rc, 0.0)).norm(), s.groove_radius, 1e-15);
    EXPECT_NEAR(std::atan2(-n.y(), -n.x()), 15.0 * pi / 180.0, 1e-12);
}

TEST(RingSection, ImpossibleGeometryIsRejectedWithTheQuantity) {
    const RingSection ok = RingSection::reference_6202();
    RingSection s = ok;
    s.shoulder_diameter = 36e-3;
    expect_error([&] { s.validate(); }, "shoulder_diameter = 0.036 m must be < outer_diameter = 0.035 m");
    s = ok;
    s.groove_bottom_diameter = 35.5e-3;
    expect_error([&] { s.validate(); }, "groove_bottom_diameter = 0.0355 m must be < outer_diameter");
    s = ok;
    s.groove_bottom_diameter = 30e-3;
    expect_error([&] { s.validate(); }, "groove_bottom_diameter = 0.03 m must be > shoulder_diameter");
    s = ok;
    s.groove_radius = 0.2e-3; // shallower than the groove depth 0.279 mm: undercut
    expect_error([&] { s.validate(); }, "groove depth");
    s = ok;
    s.width = 2e-3;
    expect_error([&] { s.validate(); }, "must be < width = 0.002 m");
    s = ok;
    s.outer_diameter = -1.0;
    expect_error([&] { s.validate(); }, "outer_diameter = -1");
    expect_error([] { RingSection::deep_groove_outer(35e-3, 11e-3, 30.4e-3, 25e-3, 5.953e-3, 0.49, 10e-6); },
                 "f_o = 0.49");
    MeshOptions mo;
    mo.radial_elements = 0;
    expect_error([&] { mesh_ring_section(ok, mo); }, "radial_elements = 0");
    expect_error(
        [] {
            RingFe(mesh_rectangular_section(0.01, 0.012, 0, 0.002, 1, 1), RingMaterial{206e9, 0.5, 7800});
        },
        "poisson_ratio = 0.5");
}

TEST(RingMesh, RacewayIsAMeshBoundaryWithNodesOnTheArc) {
    const RingSection s = RingSection::reference_6202();
    MeshOptions mo;
    const RingMesh m = mesh_ring_section(s, mo);
    ASSERT_EQ(static_cast<int>(m.raceway_nodes.size()), 2 * mo.groove_elements + 1);
    ASSERT_EQ(static_cast<int>(m.raceway_edges.size()), mo.groove_elements);
    EXPECT_NEAR(m.nodes[m.raceway_nodes.front()].y(), -s.groove_half_width(), 1e-15);
    EXPECT_NEAR(m.nodes[m.raceway_nodes.back()].y(), s.groove_half_width(), 1e-15);
    for (std::size_t i = 0; i < m.raceway_nodes.size(); ++i) {
        const Eigen::Vector2d& p = m.nodes[m.raceway_nodes[i]];
        EXPECT_NEAR(p.x(), s.raceway_radius(p.y()), 1e-15);
        if (i > 0) {
            EXPECT_GT(p.y(), m.nodes[m.raceway_nodes[i - 1]].y());
        }
    }
    for (int node : m.outer_nodes)
        EXPECT_NEAR(m.nodes[node].x(), s.outer_radius(), 1e-15);
    // Area by Gauss integration of the isoparametric mesh (quadratic edges approximate the arc).
    const RingFe fe(m, steel);
    EXPECT_NEAR(fe.area() / s.area(), 1.0, 1e-6);
    EXPECT_NEAR(fe.mass(),
                2.0 * pi * steel.density * fe.area() * 0.5 * (s.outer_radius() + s.shoulder_radius()),
                0.01 * fe.mass());
}

TEST(RingFe, MatricesSymmetricAndRigidModesInTheNullSpace) {
    const RingFe fe(mesh_ring_section(RingSection::reference_6202(), {2, 4, 3, 1.5}), steel);
    for (int n = 0; n <= 3; ++n) {
        const HarmonicMatrices m = fe.matrices(n);
        const Eigen::MatrixXd K = m.stiffness, M = m.mass;
        EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm()) << n;
        EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm()) << n;
        const Eigen::MatrixXd R = fe.rigid_modes(n);
        EXPECT_EQ(R.cols(), n <= 1 ? 2 : 0);
        for (Eigen::Index c = 0; c < R.cols(); ++c)
            EXPECT_LT((K * R.col(c)).norm(), 1e-12 * K.norm() * R.col(c).norm()) << n << " " << c;
    }
    // Translation along z carries the whole ring mass.
    const HarmonicMatrices m0 = fe.matrices(0);
    const Eigen::VectorXd tz = fe.rigid_modes(0).col(0);
    EXPECT_NEAR(tz.dot(m0.mass * tz), fe.mass(), 1e-12 * fe.mass());
}

TEST(RingFe, RigidBodyModesAtNumericalZeroDense) {
    // Independent dense eigen-analysis of a coarse 6202 mesh: n = 0 has 2 zero modes (axial translation,
    // rotation about the axis), n = 1 has 2 per type (translation, tilt), n >= 2 none.
    const RingFe fe(mesh_ring_section(RingSection::reference_6202(), {1, 2, 2, 1.0}), steel);
    for (int n = 0; n <= 2; ++n) {
        const HarmonicMatrices m = fe.matrices(n);
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(m.stiffness),
                                                                     Eigen::MatrixXd(m.mass));
        const Eigen::VectorXd& l = es.eigenvalues();
        const double l_ref = std::pow(2.0 * pi * 1000.0, 2); // 1 kHz
        int zeros = 0;
        for (Eigen::Index i = 0; i < l.size(); ++i)
            zeros += std::abs(l(i)) < 1e-6 * l_ref;
        EXPECT_EQ(zeros, n <= 1 ? 2 : 0) << "n = " << n;
        EXPECT_GT(l(n <= 1 ? 2 : 0), l_ref) << "first elastic mode of n = " << n << " below 1 kHz";
        // The sparse subspace solver agrees with the dense one.
        const ModeSet ms = fe.free_modes(n, 5);
        for (int i = 0; i < 5; ++i) {
            if (std::abs(l(i)) < 1e-6 * l_ref) {
                EXPECT_LT(std::abs(ms.eigenvalues(i)), 1e-6 * l_ref);
            } else {
                EXPECT_NEAR(ms.eigenvalues(i), l(i), 1e-8 * l(i)) << n << " " << i;
            }
        }
    }
}

TEST(RingFe, SlenderRingAgainstThinRingTheory) {
    // R = 50 mm mean radius, radial thickness h = 2 mm, axial width b = 3 mm (R/h = 25).
    const double R = 0.05, h = 2e-3, b = 3e-3;
    const RingFe fe(mesh_rectangular_section(R - 0.5 * h, R + 0.5 * h, -0.5 * b, 0.5 * b, 2, 2), steel);
    const double E = steel.youngs_modulus, G = E / (2.0 * (1.0 + steel.poisson_ratio)), rho = steel.density;
    const double A = b * h, I_in = b * h * h * h / 12.0, I_out = h * b * b * b / 12.0,
                 J = torsion_constant(b, h);
    for (int n = 2; n <= 3; ++n) {
        const double nn = n * n;
        // Hoppe (in-plane flexure) and the flexural-torsional out-of-plane ring formula (Blevins).
        const double f_in =
            std::sqrt(E * I_in * nn * (nn - 1) * (nn - 1) / (rho * A * std::pow(R, 4) * (nn + 1))) / (2 * pi);
        const double f_out = std::sqrt(E * I_out * nn * (nn - 1) * (nn - 1) /
                                       (rho * A * std::pow(R, 4) * (nn + E * I_out / (G * J)))) /
                             (2 * pi);
        const ModeSet ms = fe.free_modes(n, 2);
        const HarmonicMatrices m = fe.matrices(n);
        const Eigen::VectorXd f = ms.frequencies_hz();
        // Identify in-plane / out-of-plane by the mass fraction of u_z.
        const int i_out = z_fraction(m.mass, ms.shapes.col(0)) > 0.5 ? 0 : 1;
        const int i_in = 1 - i_out;
        EXPECT_LT(z_fraction(m.mass, ms.shapes.col(i_in)), 0.05);
        EXPECT_GT(z_fraction(m.mass, ms.shapes.col(i_out)), 0.5);
        EXPECT_NEAR(f(i_in) / f_in, 1.0, 0.02)
            << "in-plane n = " << n << ": FE " << f(i_in) << " Hz, Hoppe " << f_in;
        EXPECT_NEAR(f(i_out) / f_out, 1.0, 0.02)
            << "out-of-plane n = " << n << ": FE " << f(i_out) << " Hz, theory " << f_out;
        std::printf("thin ring n=%d in-plane FE %.2f Hz theory %.2f Hz (%+.3f %%), out-of-plane FE %.2f Hz "
                    "theory %.2f Hz (%+.3f %%)\n",
                    n, f(i_in), f_in, 100 * (f(i_in) / f_in - 1), f(i_out), f_out,
                    100 * (f(i_out) / f_out - 1));
    }
    // n = 0: the breathing (extensional) mode, omega = sqrt(E / rho) / R.
    const ModeSet m0 = fe.free_modes(0, 6);
    const double f_breath = std::sqrt(E / rho) / R / (2 * pi);
    double best = 1e9;
    for (int i = 2; i < 6; ++i)
        best = std::min(best, std::abs(m0.frequencies_hz()(i) / f_breath - 1.0));
    EXPECT_LT(best, 0.005) << "no n = 0 mode near the breathing frequency " << f_breath << " Hz";
}

TEST(RingFe, RacewayLoadIsWorkEquivalent) {
    const RingSection s = RingSection::reference_6202();
    const RingFe fe(mesh_ring_section(s, {2, 4, 3, 1.5}), steel);
    // Resultant and moment of the nodal forces equal the point force at any z (partition of unity and
    // exact interpolation of the linear fields r and z along the edge up to the arc approximation).
    for (double z : {-s.groove_half_width(), -0.7e-3, 0.0, 0.3131e-3, s.groove_half_width()}) {
        const Eigen::VectorXd f = fe.raceway_load(z, 2.0, -3.0);
        double fr = 0.0, fz = 0.0, mz = 0.0;
        for (int i = 0; i < fe.node_count(); ++i) {
            fr += f(RingFe::dof(i, Component::r));
            fz += f(RingFe::dof(i, Component::z));
            mz += f(RingFe::dof(i, Component::r)) * fe.mesh().nodes[i].y();
        }
        EXPECT_NEAR(fr, 2.0, 1e-12);
        EXPECT_NEAR(fz, -3.0, 1e-12);
        EXPECT_NEAR(mz, 2.0 * z, 1e-12);
    }
    expect_error([&] { fe.raceway_load(2e-3, 1.0, 0.0); }, "raceway axial position z = 0.002");
}
