// Outer ring CMS (paper eqs 14-18): reduced modes and statics against the full FE model, rigid-body
// exactness, the raceway map and its smoothness under a moving load.
#include "bearing_sim/ring/cms.hpp"
#include "common/core/error.hpp"
#include "ring_test_support.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <numbers>
#include <string>

using namespace bearing;
using bearing::test::expect_error;

namespace {

constexpr double pi = std::numbers::pi;

/// Shared 6202 model: default mesh, default CMS sizes.
struct Model {
    RingSection section = RingSection::reference_6202();
    RingFe fe{mesh_ring_section(section, MeshOptions{}), RingMaterial{}};
    CmsRing cms{fe, section, CmsOptions{}};
    double build_seconds = 0.0;
};

const Model& model() {
    static const std::unique_ptr<Model> m = [] {
        const auto t0 = std::chrono::steady_clock::now();
        auto p = std::make_unique<Model>();
        p->build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return p;
    }();
    return *m;
}

/// Static response of one full FE harmonic to the load f with inertia relief: the load is made
/// self-equilibrated (f - M R (R^T M R)^-1 R^T f) and the displacement M-orthogonal to the rigid modes R.
Eigen::VectorXd full_static(const RingFe& fe, int n, const Eigen::VectorXd& f) {
    const HarmonicMatrices m = fe.matrices(n);
    const Eigen::MatrixXd R = fe.rigid_modes(n);
    Eigen::SparseMatrix<double> K = m.stiffness;
    Eigen::VectorXd rhs = f;
    Eigen::MatrixXd MR, G;
    if (R.cols() > 0) {
        MR = m.mass * R;
        G = R.transpose() * MR;
        rhs -= MR * G.ldlt().solve(R.transpose() * f);
        // A statically determinate support removes the rigid modes; its reactions vanish (rhs equilibrated).
        const double big = 1e6 * K.coeff(0, 0);
        const int a = 0, b = fe.node_count() - 1;
        K.coeffRef(RingFe::dof(a, Component::z), RingFe::dof(a, Component::z)) += big;
        const int second = n == 0 ? RingFe::dof(b, Component::theta) : RingFe::dof(b, Component::r);
        K.coeffRef(second, second) += big;
    }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
    Eigen::VectorXd u = solver.solve(rhs);
    if (R.cols() > 0) u -= R * G.ldlt().solve(MR.transpose() * u);
    return u;
}

/// Same for the reduced model (rigid coordinates from rigid_body_coordinates, z-rotation excluded).
Eigen::VectorXd reduced_static(const CmsRing& cms, const Eigen::VectorXd& Q) {
    const Eigen::MatrixXd R = cms.rigid_body_coordinates().leftCols(5);
    const Eigen::MatrixXd MR = cms.mass() * R, G = R.transpose() * MR;
    const Eigen::VectorXd rhs = Q - MR * G.ldlt().solve(R.transpose() * Q);
    const Eigen::MatrixXd Kreg = cms.stiffness() + MR * G.inverse() * MR.transpose();
    Eigen::VectorXd q = Kreg.ldlt().solve(rhs);
    q -= R * G.ldlt().solve(MR.transpose() * q);
    return q;
}

/// Physical displacement of a node at theta from full harmonic solutions (cos and sin amplitudes per n).
Eigen::Vector3d full_displacement(const std::vector<Eigen::VectorXd>& uc,
                                  const std::vector<Eigen::VectorXd>& us, int node, double theta) {
    Eigen::Vector3d u = uc[0].segment<3>(3 * node);
    for (std::size_t n = 1; n < uc.size(); ++n) {
        const Eigen::Vector3d a = uc[n].segment<3>(3 * node), b = us[n].segment<3>(3 * node);
        const double c = std::cos(n * theta), s = std::sin(n * theta);
        u += Eigen::Vector3d(a(0) * c + b(0) * s, a(1) * s - b(1) * c, a(2) * c + b(2) * s);
    }
    return u;
}

/// Raceway interface functions of eqs 17-18 at axial raceway position z [m], from the section alone
/// (independent of CmsRing): T_0..T_nc of zeta = z/z0 (u_r) followed by T_0..T_nc of rho (u_z), with
/// rho = (r(z) - r_m)/r_h as documented in cms.hpp.
Eigen::VectorXd interface_functions(const RingSection& s, int nc, double z) {
    const double r_mid = 0.5 * (s.shoulder_radius() + s.groove_bottom_radius());
    const double args[2] = {z / s.groove_half_width(),
                            (s.raceway_radius(z) - r_mid) / (0.5 * s.groove_depth())};
    Eigen::VectorXd t(2 * (nc + 1));
    for (int c = 0; c < 2; ++c) {
        const double x = std::clamp(args[c], -1.0, 1.0);
        double* tc = t.data() + c * (nc + 1);
        tc[0] = 1.0;
        tc[1] = x;
        for (int m = 2; m <= nc; ++m)
            tc[m] = 2.0 * x * tc[m - 1] - tc[m - 2];
    }
    return t;
}

/// The point force F = (f_r, f_z) [N] at raceway position zc [m] expressed through the interface functions
/// phi_k of interface_functions: the FE load vector of the raceway line load p(s) = sum_k lambda_k phi_k(s)
/// (s the arc length across the groove, lambda_k [N/m]) whose work on every interface function, as the FE
/// interpolates it from its raceway nodal values, equals the point force's, phi_k(zc) . F. With the harmonic
/// loads f cos(n theta0), f sin(n theta0) for n = 0..N_f it is the truncated Fourier x Chebyshev
/// distribution through which the CMS sees a point force at (theta0, zc): a smooth load, so the full model
/// has no point-load singularity under it.
Eigen::VectorXd interface_projected_load(const RingFe& fe, const RingSection& s, int nc, double zc,
                                         const Eigen::Vector2d& F) {
    const int nk = 2 * (nc + 1);
    const RingMesh& mesh = fe.mesh();
    const double rg = s.groove_radius;
    // b_k = int N^T phi_k ds over the raceway: 6-point Gauss-Legendre in the arc angle on every edge.
    constexpr std::array<double, 6> xg{-0.9324695142031521, -0.6612093864662645, -0.2386191860831969,
                                       0.2386191860831969,  0.6612093864662645,  0.9324695142031521};
    constexpr std::array<double, 6> wg{0.1713244923791704, 0.3607615730481386, 0.4679139345726910,
                                       0.4679139345726910, 0.3607615730481386, 0.1713244923791704};
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(fe.dof_count(), nk);
    for (const auto& e : mesh.raceway_edges) {
        const double a0 = std::asin(mesh.nodes[e[0]].y() / rg), a1 = std::asin(mesh.nodes[e[2]].y() / rg);
        for (std::size_t g = 0; g < xg.size(); ++g) {
            const double z = rg * std::sin(0.5 * (a0 + a1) + 0.5 * (a1 - a0) * xg[g]);
            const double w = 0.5 * (a1 - a0) * rg * wg[g];
            const Eigen::VectorXd phi = interface_functions(s, nc, z);
            const Eigen::VectorXd nr = fe.raceway_load(z, 1.0, 0.0), nz = fe.raceway_load(z, 0.0, 1.0);
            for (int k = 0; k < nk; ++k)
                B.col(k) += w * phi(k) * (k <= nc ? nr : nz);
        }
    }
    // Raceway nodal values of the interface functions (the CMS constraint modes' interface displacements).
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(fe.dof_count(), nk);
    for (int node : mesh.raceway_nodes) {
        const Eigen::VectorXd phi = interface_functions(s, nc, mesh.nodes[node].y());
        for (int k = 0; k < nk; ++k)
            C(RingFe::dof(node, k <= nc ? Component::r : Component::z), k) = phi(k);
    }
    const Eigen::VectorXd phic = interface_functions(s, nc, zc);
    Eigen::VectorXd g(nk);
    for (int k = 0; k < nk; ++k)
        g(k) = phic(k) * (k <= nc ? F.x() : F.y());
    return B * (C.transpose() * B).partialPivLu().solve(g);
}

/// Load-point displacement and compliance (u_r, u_z, f^T u) of the full model for the load f at (theta0,
/// z_c), from harmonics 0..nf: the harmonic loads f cos(n theta0), f sin(n theta0) give u_n cos, u_n sin,
/// whose sum at theta0 is u_n.
Eigen::Vector3d full_load_point_response(const RingFe& fe, int nf, const Eigen::VectorXd& f, double zc) {
    const Eigen::VectorXd nr = fe.raceway_load(zc, 1.0, 0.0), nz = fe.raceway_load(zc, 0.0, 1.0);
    Eigen::Vector3d out = Eigen::Vector3d::Zero();
    for (int n = 0; n <= nf; ++n) {
        const Eigen::VectorXd u = full_static(fe, n, f);
        out += Eigen::Vector3d(nr.dot(u), nz.dot(u), f.dot(u));
    }
    return out;
}

} // namespace

TEST(Cms, DefaultSizeAndLayout) {
    const CmsRing& cms = model().cms;
    const CmsOptions o;
    // 17 blocks (n = 0 cos, n = 1..8 cos and sin) of 2 (N_c + 1) constraint + modes_per_harmonic modes.
    EXPECT_EQ(cms.size(), (2 * o.n_fourier + 1) * (2 * (o.n_chebyshev + 1) + o.modes_per_harmonic));
    EXPECT_EQ(cms.size(), 102);
    int offset = 0;
    for (const CmsBlock& b : cms.blocks()) {
        EXPECT_EQ(b.offset, offset);
        offset += b.size;
    }
    EXPECT_EQ(offset, cms.size());
    EXPECT_EQ(cms.constraint_index(0, FourierType::cos, Component::r, 0), 0);
    EXPECT_EQ(cms.constraint_index(0, FourierType::cos, Component::z, 1), o.n_chebyshev + 2);
    EXPECT_EQ(cms.block(2, FourierType::sin).offset, 4 * cms.block(0, FourierType::cos).size);
    EXPECT_EQ(cms.axial_rotation_index(), -1);
    // Block diagonal, symmetric, mass positive definite.
    const Eigen::MatrixXd& M = cms.mass();
    const Eigen::MatrixXd& K = cms.stiffness();
    EXPECT_LT((M - M.transpose()).norm(), 1e-14 * M.norm());
    EXPECT_LT((K - K.transpose()).norm(), 1e-14 * K.norm());
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
    const auto& b1 = cms.block(1, FourierType::cos);
    EXPECT_EQ(M.block(b1.offset, 0, b1.size, b1.offset).norm(), 0.0);
    std::printf("CMS 6202 default: %d coordinates, FE %d DOF per harmonic, build %.3f s (mesh + FE + CMS)\n",
                cms.size(), model().fe.dof_count(), model().build_seconds);
    EXPECT_LT(model().build_seconds, 10.0);
}

TEST(Cms, ReducedModesMatchFullModelBelow20kHz) {
    const Model& md = model();
    const double f_max = 20e3;
    int compared_elastic = 0;
    double worst = 0.0;
    for (int n = 0; n <= md.cms.options().n_fourier; ++n) {
        const CmsBlock& b = md.cms.block(n, FourierType::cos);
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
            md.cms.stiffness().block(b.offset, b.offset, b.size, b.size),
            md.cms.mass().block(b.offset, b.offset, b.size, b.size));
        std::vector<double> reduced;
        for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
            reduced.push_back(std::sqrt(std::max(es.eigenvalues()(i), 0.0)) / (2 * pi));
        const Eigen::VectorXd full_all = md.fe.free_modes(n, 6).frequencies_hz();
        std::vector<double> full;
        for (Eigen::Index i = 0; i < full_all.size(); ++i)
            if (!(n == 0 && i == 1))
                full.push_back(full_all(i)); // n = 0 rotation about the axis: not in the CMS
        ASSERT_GT(full.back(), f_max) << n;  // enough full modes computed to cover the band
        for (std::size_t i = 0; i < full.size() && full[i] < f_max; ++i) {
            if (full[i] < 1.0) { // rigid
                EXPECT_LT(reduced[i], 1.0) << "n = " << n << " rigid mode " << i;
                continue;
            }
            ++compared_elastic;
            const double err = reduced[i] / full[i] - 1.0;
            worst = std::max(worst, std::abs(err));
            EXPECT_LT(std::abs(err), 0.01)
                << "n = " << n << " mode " << i << ": full " << full[i] << " Hz, CMS " << reduced[i];
            std::printf("n=%d mode %zu: full %.1f Hz, CMS %.1f Hz (%+.3f %%)\n", n, i, full[i], reduced[i],
                        100 * err);
        }
    }
    EXPECT_GE(compared_elastic, 3); // in-plane n = 2, 3 and out-of-plane n = 2
    std::printf("worst CMS frequency error below 20 kHz: %.3f %%\n", 100 * worst);
}

TEST(Cms, RigidBodyMotionsAreExact) {
    const Model& md = model();
    CmsOptions o;
    o.axial_rotation = true;
    const CmsRing cms(md.fe, md.section, o);
    EXPECT_EQ(cms.size(), 103);
    EXPECT_EQ(cms.axial_rotation_index(), cms.block(0, FourierType::cos).size - 1);
    const auto R = cms.rigid_body_coordinates();
    const auto& nodes = md.fe.mesh().nodes;
    for (int c = 0; c < 6; ++c) {
        const Eigen::VectorXd q = R.col(c);
        // Zero strain energy up to round-off: Rayleigh frequency below 0.1 Hz (first elastic mode: 5.3 kHz).
        const double f_rayleigh =
            std::sqrt(std::abs(q.dot(cms.stiffness() * q)) / q.dot(cms.mass() * q)) / (2 * pi);
        EXPECT_LT(f_rayleigh, 0.1) << "motion " << c;
        // Translations carry the ring mass.
        if (c < 3) {
            EXPECT_NEAR(q.dot(cms.mass() * q), md.fe.mass(), 1e-10 * md.fe.mass());
        }
        double err = 0.0;
        for (double th : {0.0, 0.4, 2.1, 4.0}) {
            const double ct = std::cos(th), st = std::sin(th);
            for (int i = 0; i < md.fe.node_count(); ++i) {
                const double r = nodes[i].x(), z = nodes[i].y();
                Eigen::Vector3d exact; // (u_r, u_theta, u_z)
                switch (c) {
                case 0:
                    exact = {ct, -st, 0.0};
                    break;
                case 1:
                    exact = {st, ct, 0.0};
                    break;
                case 2:
                    exact = {0.0, 0.0, 1.0};
                    break;
                case 3:
                    exact = {-z * st, -z * ct, r * st};
                    break;
                case 4:
                    exact = {z * ct, -z * st, -r * ct};
                    break;
                default:
                    exact = {0.0, r, 0.0};
                    break;
                }
                err =
                    std::max(err, (cms.node_displacement(q, i, th) - exact).norm() / (c < 3 ? 1.0 : 0.0175));
            }
            // Raceway map: u_r, u_z of the analytic interface functions.
            for (double z : {-1.2e-3, 0.0, 0.9e-3}) {
                const double r = md.section.raceway_radius(z);
                const Eigen::Vector2d u = cms.raceway_displacement(q, th, z);
                Eigen::Vector2d exact;
                switch (c) {
                case 0:
                    exact = {ct, 0.0};
                    break;
                case 1:
                    exact = {st, 0.0};
                    break;
                case 2:
                    exact = {0.0, 1.0};
                    break;
                case 3:
                    exact = {-z * st, r * st};
                    break;
                case 4:
                    exact = {z * ct, -r * ct};
                    break;
                default:
                    exact = {0.0, 0.0};
                    break;
                }
                EXPECT_LT((u - exact).norm(), 1e-12) << c;
            }
        }
        EXPECT_LT(err, 1e-9) << "rigid motion " << c;
    }
}

TEST(Cms, StaticPointLoadMatchesFullModelAwayFromTheLoad) {
    // 100 N normal contact force at theta0 = 0.7 rad and contact angle 15 deg. Full model: the same point
    // load expanded in the same harmonics 0..N_f (edge shape functions), solved per harmonic; both models use
    // inertia relief for the rigid modes. Compared: displacement of every mesh node (at theta0 and 3 other
    // angles), except within 1 mm of the load point where the full model has the line-load (log) singularity
    // the smooth interface functions cannot represent. Measure: max |u_cms - u_full| / max |u_full| at that
    // angle.
    const Model& md = model();
    const RingSection& s = md.section;
    const double th0 = 0.7, zc = s.raceway_z_at_angle(15.0 * pi / 180.0);
    const Eigen::Vector2d F = -100.0 * s.raceway_normal(zc);
    const int nf = md.cms.options().n_fourier;
    std::vector<Eigen::VectorXd> uc(nf + 1), us(nf + 1);
    const Eigen::VectorXd f1 = md.fe.raceway_load(zc, F.x(), F.y());
    for (int n = 0; n <= nf; ++n) {
        const Eigen::VectorXd u = full_static(md.fe, n, f1);
        uc[n] = u * std::cos(n * th0);
        us[n] = u * std::sin(n * th0);
    }
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(md.cms.size());
    md.cms.add_raceway_force(th0, zc, F, Q);
    const Eigen::VectorXd q = reduced_static(md.cms, Q);
    const auto& nodes = md.fe.mesh().nodes;
    for (double dth : {0.0, pi / 4, pi / 2, pi}) {
        double umax = 0.0, emax = 0.0;
        for (int i = 0; i < md.fe.node_count(); ++i) {
            if (dth == 0.0 && (nodes[i] - s.raceway_point(zc)).norm() < 1e-3) continue;
            const Eigen::Vector3d uf = full_displacement(uc, us, i, th0 + dth);
            const Eigen::Vector3d ur = md.cms.node_displacement(q, i, th0 + dth);
            umax = std::max(umax, uf.norm());
            emax = std::max(emax, (uf - ur).norm());
        }
        std::printf("static 100 N: theta - theta0 = %.3f rad: max |u_full| = %.4f um, max error = %.4f um "
                    "(%.2f %%)\n",
                    dth, 1e6 * umax, 1e6 * emax, 100 * emax / umax);
        EXPECT_LT(emax, 0.03 * umax) << "dtheta = " << dth;
    }
    // Raceway point opposite the load, radial component.
    const int mid = md.fe.mesh().raceway_nodes[md.fe.mesh().raceway_nodes.size() / 2];
    const double ur_full = full_displacement(uc, us, mid, th0 + pi)(0);
    const double ur_cms = md.cms.raceway_displacement(q, th0 + pi, 0.0)(0);
    EXPECT_NEAR(ur_cms / ur_full, 1.0, 0.03);
}

TEST(Cms, StaticLoadPointDeflectionMatchesFullModel) {
    // Static deflection under a point load at an arbitrary angle vs the full model, at the load
    // point. A true point load on the full (Fourier x Q9) model is singular under the load, so the full model
    // gets the load the CMS sees: the 100 N normal point force expressed through the CMS interface functions
    // (interface_projected_load, harmonics 0..N_f, Chebyshev 0..N_c; its generalised forces equal the CMS's
    // to round-off). Compared at the load point (theta0, z_c), z_c between FE raceway nodes: the raceway
    // displacement (u_r, u_z) and the work-conjugate compliance f^T u (CMS: Q^T q = F . u(theta0, z_c)).
    // Both models use inertia relief for the rigid modes.
    const Model& md = model();
    const RingSection& s = md.section;
    const RingMesh& mesh = md.fe.mesh();
    const int nf = md.cms.options().n_fourier, nc = md.cms.options().n_chebyshev;
    const double spacing =
        (mesh.nodes[mesh.raceway_nodes.back()].y() - mesh.nodes[mesh.raceway_nodes[0]].y()) /
        static_cast<double>(mesh.raceway_nodes.size() - 1);
    struct LoadCase {
        double theta0;    ///< [rad]
        double alpha_deg; ///< contact angle of the load point [deg]
    };
    double worst_u = 0.0, worst_c = 0.0;
    for (const LoadCase lc : {LoadCase{0.7, 17.3}, LoadCase{2.345, -7.6}}) {
        const double zc = s.raceway_z_at_angle(lc.alpha_deg * pi / 180.0);
        double gap = INFINITY;
        for (int node : mesh.raceway_nodes)
            gap = std::min(gap, std::abs(mesh.nodes[node].y() - zc));
        ASSERT_GT(gap, 0.2 * spacing) << "load point too close to a raceway node";
        const Eigen::Vector2d F = -100.0 * s.raceway_normal(zc);
        const Eigen::VectorXd f = interface_projected_load(md.fe, s, nc, zc, F);
        Eigen::VectorXd Q = Eigen::VectorXd::Zero(md.cms.size());
        md.cms.add_raceway_force(lc.theta0, zc, F, Q);
        // The CMS sees the point force and the distributed load f alike.
        Eigen::VectorXd Qf(md.cms.size());
        for (const CmsBlock& b : md.cms.blocks()) {
            const double a = b.harmonic * lc.theta0;
            Qf.segment(b.offset, b.size) = (b.type == FourierType::cos ? std::cos(a) : std::sin(a)) *
                                           (md.cms.basis(b.harmonic).transpose() * f);
        }
        EXPECT_LT((Qf - Q).norm(), 1e-9 * Q.norm());
        const Eigen::VectorXd q = reduced_static(md.cms, Q);
        const Eigen::Vector2d u_cms = md.cms.raceway_displacement(q, lc.theta0, zc);
        const double c_cms = Q.dot(q);
        const Eigen::Vector3d fu = full_load_point_response(md.fe, nf, f, zc);
        const Eigen::Vector2d u_full = fu.head<2>();
        const double e_u = (u_cms - u_full).norm() / u_full.norm(), e_c = c_cms / fu(2) - 1.0;
        worst_u = std::max(worst_u, e_u);
        worst_c = std::max(worst_c, std::abs(e_c));
        std::printf("load point theta0 = %.3f rad, alpha = %.1f deg (%.2f node spacings off a node): u full "
                    "(%.5f, %.5f) um, CMS (%.5f, %.5f) um, |error| %.2f %%; compliance full %.5g m/N, CMS "
                    "%+.2f %%\n",
                    lc.theta0, lc.alpha_deg, gap / spacing, 1e6 * u_full(0), 1e6 * u_full(1), 1e6 * u_cms(0),
                    1e6 * u_cms(1), 100 * e_u, fu(2) / F.squaredNorm(), 100 * e_c);
        EXPECT_LT(e_u, 0.03);
        EXPECT_LT(std::abs(e_c), 0.03);

        if (lc.theta0 != 0.7) continue;
        // The comparison sees a reduction with too few constraint modes: N_f = 4 leaves out the interface
        // functions of harmonics 5..8 that the load (and the full model) has.
        CmsOptions coarse;
        coarse.n_fourier = 4;
        const CmsRing cms4(md.fe, s, coarse);
        Eigen::VectorXd Q4 = Eigen::VectorXd::Zero(cms4.size());
        cms4.add_raceway_force(lc.theta0, zc, F, Q4);
        const Eigen::VectorXd q4 = reduced_static(cms4, Q4);
        const double e4 = (cms4.raceway_displacement(q4, lc.theta0, zc) - u_full).norm() / u_full.norm();
        std::printf("  with N_f = %d constraint harmonics: |error| %.2f %%, compliance %+.2f %%\n",
                    coarse.n_fourier, 100 * e4, 100 * (Q4.dot(q4) / fu(2) - 1.0));
        EXPECT_GT(e4, 0.03);
    }
    std::printf("worst load-point error: displacement %.2f %%, compliance %.2f %% (limit 3 %%)\n",
                100 * worst_u, 100 * worst_c);
}

TEST(Cms, MovingLoadGivesSmoothResponse) {
    const CmsRing& cms = model().cms;
    const RingSection& s = model().section;
    const Eigen::MatrixXd R = cms.rigid_body_coordinates().leftCols(5);
    const Eigen::MatrixXd MR = cms.mass() * R, G = R.transpose() * MR;
    const Eigen::LDLT<Eigen::MatrixXd> solver(cms.stiffness() + MR * G.inverse() * MR.transpose());
    const Eigen::LDLT<Eigen::MatrixXd> gsolve(G);
    // Load-point compliance along the contact normal for a unit normal force at (theta, z).
    auto compliance = [&](double theta, double z) {
        const Eigen::Vector2d n = -s.raceway_normal(z);
        Eigen::VectorXd Q = Eigen::VectorXd::Zero(cms.size());
        cms.add_raceway_force(theta, z, n, Q);
        Q -= MR * gsolve.solve(R.transpose() * Q);
        Eigen::VectorXd q = solver.solve(Q);
        q -= R * gsolve.solve(MR.transpose() * q);
        return cms.raceway_displacement(q, theta, z).dot(n);
    };
    // Around the circumference: the ring is axisymmetric, so the compliance must not depend on theta at all.
    const double zc = s.raceway_z_at_angle(0.25);
    const double c0 = compliance(0.0, zc);
    for (int k = 1; k <= 97; ++k)
        EXPECT_NEAR(compliance(2 * pi * k / 97.0, zc), c0, 1e-9 * c0);
    // Across the groove, through and between FE raceway nodes: smooth (no kinks or steps). Third differences
    // of a smooth function scale as h^3 (ratio 8 when h halves); a kink gives 2, a step 1.
    const double z0 = s.groove_half_width();
    auto max_third_difference = [&](int intervals) {
        std::vector<double> c;
        for (int i = 0; i <= intervals; ++i)
            c.push_back(compliance(0.3, z0 * (-0.9 + 1.8 * i / intervals)));
        double m = 0.0;
        for (std::size_t i = 3; i < c.size(); ++i)
            m = std::max(m, std::abs(c[i] - 3 * c[i - 1] + 3 * c[i - 2] - c[i - 3]));
        return m;
    };
    // 160 intervals: h = 15 um, about 1/10 of the FE raceway node spacing.
    const double ratio = max_third_difference(160) / max_third_difference(320);
    std::printf("moving load across the groove: compliance %.4g .. %.4g m/N, third-difference ratio %.2f "
                "(smooth -> 8)\n",
                compliance(0.3, 0.9 * z0), compliance(0.3, 0.0), ratio);
    EXPECT_GT(ratio, 6.5);
    EXPECT_LT(ratio, 10.0);
}

TEST(Cms, RacewayMapIsConsistent) {
    const Model& md = model();
    const CmsRing& cms = md.cms;
    Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(cms.size(), -1e-6, 2e-6);
    q(3) = 5e-7;
    const double theta = 1.234, z = 0.4321e-3;
    const Eigen::Matrix<double, 2, Eigen::Dynamic> A = cms.raceway_map(theta, z);
    EXPECT_LT((A * q - cms.raceway_displacement(q, theta, z)).norm(), 1e-18);
    Eigen::VectorXd Q = Eigen::VectorXd::Zero(cms.size());
    cms.add_raceway_force(theta, z, {3.0, -2.0}, Q);
    EXPECT_LT((A.transpose() * Eigen::Vector2d(3.0, -2.0) - Q).norm(), 1e-13);
    // Derivative in z against central differences.
    Eigen::Matrix<double, 2, Eigen::Dynamic> D(2, cms.size());
    cms.raceway_map_dz(theta, z, D);
    const double dz = 1e-7;
    const Eigen::MatrixXd fd = (cms.raceway_map(theta, z + dz) - cms.raceway_map(theta, z - dz)) / (2 * dz);
    EXPECT_LT((D - fd).norm(), 1e-6 * D.norm());
    // At FE raceway nodes the analytic interface field equals the FE nodal displacement (u_r, u_z).
    for (int node : md.fe.mesh().raceway_nodes) {
        const Eigen::Vector3d un = cms.node_displacement(q, node, theta);
        const Eigen::Vector2d ua = cms.raceway_displacement(q, theta, md.fe.mesh().nodes[node].y());
        EXPECT_NEAR(un(0), ua(0), 1e-12 * q.norm());
        EXPECT_NEAR(un(2), ua(1), 1e-12 * q.norm());
    }
    expect_error([&] { (void)cms.raceway_map(0.0, 1.5e-3); },
                 "raceway axial position z = 0.0015 m is outside the groove");
}

TEST(Cms, HarmonicEnergyLabelsTheFlexuralModes) {
    const CmsRing& cms = model().cms;
    const CmsBlock& b = cms.block(2, FourierType::sin);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
        cms.stiffness().block(b.offset, b.offset, b.size, b.size),
        cms.mass().block(b.offset, b.offset, b.size, b.size));
    for (int k = 0; k < 2;
         ++k) { // lowest two n = 2 modes: in-plane, then out-of-plane flexure (5.3, 10.0 kHz)
        Eigen::VectorXd q = Eigen::VectorXd::Zero(cms.size());
        q.segment(b.offset, b.size) = es.eigenvectors().col(k);
        const auto e = cms.harmonic_energy(q);
        ASSERT_EQ(static_cast<int>(e.size()), cms.options().n_fourier + 1);
        double total_mass = 0.0, total_strain = 0.0;
        for (const auto& h : e) {
            total_mass += h.mass_norm.sum();
            total_strain += h.strain_energy;
            if (h.harmonic != 2) {
                EXPECT_EQ(h.mass_norm.sum(), 0.0);
            }
        }
        EXPECT_NEAR(total_mass, q.dot(cms.mass() * q), 1e-12 * total_mass);
        EXPECT_NEAR(total_strain, 0.5 * q.dot(cms.stiffness() * q), 1e-12 * total_strain);
        const Eigen::Vector3d frac = e[2].mass_norm / e[2].mass_norm.sum();
        if (k == 0) {
            EXPECT_GT(frac(0) + frac(1), 0.95) << frac.transpose(); // in-plane: u_r, u_theta
        } else {
            EXPECT_GT(frac(2), 0.5) << frac.transpose(); // out-of-plane: u_z
        }
    }
}

TEST(Cms, OptionsAreValidated) {
    const Model& md = model();
    CmsOptions o;
    o.n_chebyshev = 0;
    expect_error([&] { CmsRing(md.fe, md.section, o); }, "n_chebyshev = 0");
    o = {};
    o.n_fourier = 0;
    expect_error([&] { CmsRing(md.fe, md.section, o); }, "n_fourier = 0");
    o = {};
    o.f_cut_hz = -1.0;
    expect_error([&] { CmsRing(md.fe, md.section, o); }, "f_cut_hz = -1");
    // A mesh of a different section is refused.
    RingSection other = md.section;
    other.groove_radius *= 1.05;
    expect_error([&] { CmsRing(md.fe, other, CmsOptions{}); }, "is not on the raceway");
}

TEST(Cms, FixedInterfaceModesBelowCutOffAreKept) {
    const Model& md = model();
    CmsOptions o;
    o.n_fourier = 2;
    o.modes_per_harmonic = 0;
    o.f_cut_hz = 70e3;
    const CmsRing cms(md.fe, md.section, o);
    for (int n = 0; n <= 2; ++n) {
        const Eigen::VectorXd& f = cms.fixed_interface_frequencies_hz(n);
        for (Eigen::Index i = 0; i < f.size(); ++i)
            EXPECT_LT(f(i), 70e3);
        // The next fixed-interface mode lies above the cut-off: ask for one more and compare.
        CmsOptions more = o;
        more.f_cut_hz = 0.0;
        more.modes_per_harmonic = static_cast<int>(f.size()) + 1;
        const CmsRing c2(md.fe, md.section, more);
        EXPECT_GE(c2.fixed_interface_frequencies_hz(n)(f.size()), 70e3) << n;
    }
}
