// Outer-ring study program (not a CTest test): prints the numbers quoted in docs/bearing_model.md.
//   1. slender ring vs thin-ring theory, 2. 6202 free-mode mesh convergence, 3. CMS vs full FE modes for
//   several reduction sizes, 4. static point load CMS vs full, 5. build and raceway-map timings.
// Usage: ring_study [--quick]
#include "bearing_sim/ring/cms.hpp"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <vector>

using namespace bearing;

namespace {

constexpr double pi = std::numbers::pi;
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

double z_fraction(const Eigen::SparseMatrix<double>& M, const Eigen::VectorXd& u) {
    Eigen::VectorXd uz = Eigen::VectorXd::Zero(u.size());
    for (Eigen::Index i = 2; i < u.size(); i += 3)
        uz(i) = u(i);
    return uz.dot(M * uz) / u.dot(M * u);
}

double torsion_constant(double a, double b) {
    double s = 0.0;
    for (int n = 1; n < 200; n += 2)
        s += std::tanh(n * pi * a / (2.0 * b)) / std::pow(n, 5);
    return a * b * b * b / 3.0 * (1.0 - 192.0 / std::pow(pi, 5) * (b / a) * s);
}

void thin_ring() {
    std::printf("\n## 1. Slender ring (R = 50 mm, h = 2 mm radial, b = 3 mm axial) vs thin-ring theory\n");
    const double R = 0.05, h = 2e-3, b = 3e-3;
    const RingMaterial st;
    const double E = st.youngs_modulus, G = E / (2 * (1 + st.poisson_ratio)), rho = st.density;
    const double A = b * h, Ii = b * h * h * h / 12, Io = h * b * b * b / 12, J = torsion_constant(b, h);
    std::printf("| mesh | n | in-plane FE [Hz] | Hoppe [Hz] | err | out-of-plane FE [Hz] | theory [Hz] | err "
                "|\n|---|---|---|---|---|---|---|---|\n");
    for (int ne : {1, 2, 4}) {
        const RingFe fe(mesh_rectangular_section(R - h / 2, R + h / 2, -b / 2, b / 2, ne, ne), st);
        for (int n = 2; n <= 3; ++n) {
            const double nn = n * n;
            const double fi =
                std::sqrt(E * Ii * nn * (nn - 1) * (nn - 1) / (rho * A * std::pow(R, 4) * (nn + 1))) /
                (2 * pi);
            const double fo = std::sqrt(E * Io * nn * (nn - 1) * (nn - 1) /
                                        (rho * A * std::pow(R, 4) * (nn + E * Io / (G * J)))) /
                              (2 * pi);
            const ModeSet ms = fe.free_modes(n, 2);
            const HarmonicMatrices m = fe.matrices(n);
            const int io = z_fraction(m.mass, ms.shapes.col(0)) > 0.5 ? 0 : 1;
            const Eigen::VectorXd f = ms.frequencies_hz();
            std::printf("| %dx%d Q9 | %d | %.2f | %.2f | %+.3f %% | %.2f | %.2f | %+.3f %% |\n", ne, ne, n,
                        f(1 - io), fi, 100 * (f(1 - io) / fi - 1), f(io), fo, 100 * (f(io) / fo - 1));
        }
    }
}

struct Level {
    MeshOptions mo;
    const char* name;
};

void convergence(bool quick) {
    std::printf("\n## 2. DGBB 6202 outer ring, free-free modes [Hz] vs mesh\n");
    const RingSection s = RingSection::reference_6202();
    std::vector<Level> levels{{{2, 4, 3, 1.5}, "2/4/3"},
                              {{4, 8, 5, 1.5}, "4/8/5 (default)"},
                              {{6, 12, 8, 1.5}, "6/12/8"},
                              {{8, 16, 10, 1.5}, "8/16/10"}};
    if (!quick) levels.push_back({{12, 24, 15, 1.5}, "12/24/15"});
    // Mode picks: (harmonic, index in free_modes incl. rigid), label.
    struct Pick {
        int n, i;
        const char* label;
    };
    const std::vector<Pick> picks{
        {2, 0, "n=2 in-plane"},     {2, 1, "n=2 out-of-plane"}, {3, 0, "n=3 in-plane"},
        {3, 1, "n=3 out-of-plane"}, {4, 0, "n=4 in-plane"},     {4, 1, "n=4 out-of-plane"},
        {0, 2, "n=0 1st elastic"},  {0, 3, "n=0 2nd elastic"},  {1, 2, "n=1 1st elastic"}};
    std::vector<std::vector<double>> f(levels.size());
    std::vector<int> dofs;
    std::vector<double> times;
    for (std::size_t l = 0; l < levels.size(); ++l) {
        const auto t0 = Clock::now();
        const RingFe fe(mesh_ring_section(s, levels[l].mo), RingMaterial{});
        for (const Pick& p : picks)
            f[l].push_back(fe.free_modes(p.n, p.i + 1).frequencies_hz()(p.i));
        dofs.push_back(fe.dof_count());
        times.push_back(seconds_since(t0));
    }
    std::printf("| mode |");
    for (const auto& lv : levels)
        std::printf(" %s |", lv.name);
    std::printf("\n|---|");
    for (std::size_t l = 0; l < levels.size(); ++l)
        std::printf("---|");
    std::printf("\n| DOF per harmonic |");
    for (int d : dofs)
        std::printf(" %d |", d);
    std::printf("\n");
    const std::size_t ref = levels.size() - 1;
    for (std::size_t k = 0; k < picks.size(); ++k) {
        std::printf("| %s |", picks[k].label);
        for (std::size_t l = 0; l < levels.size(); ++l)
            if (l == ref)
                std::printf(" %.1f |", f[l][k]);
            else
                std::printf(" %.1f (%+.3f %%) |", f[l][k], 100 * (f[l][k] / f[ref][k] - 1));
        std::printf("\n");
    }
    std::printf("| time (9 eigen-solves) [s] |");
    for (double t : times)
        std::printf(" %.2f |", t);
    std::printf("\n(mesh = radial/groove/land elements; %% relative to the finest)\n");
}

void cms_vs_full() {
    std::printf(
        "\n## 3. CMS vs full FE (default mesh), free modes below 20 kHz (and the rest up to 60 kHz)\n");
    const RingSection s = RingSection::reference_6202();
    const RingFe fe(mesh_ring_section(s, MeshOptions{}), RingMaterial{});
    struct Case {
        int nf, nc, modes;
    };
    const std::vector<Case> cases{{8, 1, 2}, {8, 1, 0}, {8, 2, 0}, {8, 2, 1},
                                  {8, 2, 2}, {8, 3, 2}, {6, 2, 2}};
    std::vector<std::vector<double>> full(9);
    for (int n = 0; n <= 8; ++n) {
        const Eigen::VectorXd f = fe.free_modes(n, 6).frequencies_hz();
        for (Eigen::Index i = 0; i < f.size(); ++i)
            if (!(n == 0 && i == 1)) full[n].push_back(f(i));
    }
    std::printf(
        "| N_f | N_c | modes/harm. | size | build [s] | n=2 in (%.1f Hz) | n=2 out (%.1f Hz) | n=3 in (%.1f "
        "Hz) | worst < 20 kHz | worst 20-60 kHz |\n|---|---|---|---|---|---|---|---|---|---|\n",
        full[2][0], full[2][1], full[3][0]);
    for (const Case& c : cases) {
        CmsOptions o;
        o.n_fourier = c.nf;
        o.n_chebyshev = c.nc;
        o.modes_per_harmonic = c.modes;
        const auto t0 = Clock::now();
        const CmsRing cms(fe, s, o);
        const double tb = seconds_since(t0);
        double worst20 = 0.0, worst60 = 0.0, e[3] = {0, 0, 0};
        for (int n = 0; n <= c.nf; ++n) {
            const CmsBlock& b = cms.block(n, FourierType::cos);
            Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(
                cms.stiffness().block(b.offset, b.offset, b.size, b.size),
                cms.mass().block(b.offset, b.offset, b.size, b.size));
            for (std::size_t i = 0; i < full[n].size() && i < static_cast<std::size_t>(b.size); ++i) {
                if (full[n][i] < 1.0) continue;
                const double fr = std::sqrt(std::max(es.eigenvalues()(i), 0.0)) / (2 * pi);
                const double err = fr / full[n][i] - 1.0;
                if (full[n][i] < 20e3)
                    worst20 = std::max(worst20, std::abs(err));
                else if (full[n][i] < 60e3)
                    worst60 = std::max(worst60, std::abs(err));
                if (n == 2 && i < 2) e[i] = err;
                if (n == 3 && i == 0) e[2] = err;
            }
        }
        std::printf("| %d | %d | %d | %d | %.3f | %+.3f %% | %+.3f %% | %+.3f %% | %.3f %% | %.2f %% |\n",
                    c.nf, c.nc, c.modes, cms.size(), tb, 100 * e[0], 100 * e[1], 100 * e[2], 100 * worst20,
                    100 * worst60);
    }
    const CmsRing cms(fe, s, CmsOptions{});
    std::printf("fixed-interface frequencies kept (default) [Hz]:");
    for (int n = 0; n <= 8; ++n) {
        const Eigen::VectorXd& f = cms.fixed_interface_frequencies_hz(n);
        std::printf(" n=%d:", n);
        for (Eigen::Index i = 0; i < f.size(); ++i)
            std::printf(" %.0f", f(i));
    }
    std::printf("\n");
}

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
        const double big = 1e6 * K.coeff(0, 0);
        const int b = fe.node_count() - 1;
        K.coeffRef(RingFe::dof(0, Component::z), RingFe::dof(0, Component::z)) += big;
        const int second = n == 0 ? RingFe::dof(b, Component::theta) : RingFe::dof(b, Component::r);
        K.coeffRef(second, second) += big;
    }
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
    Eigen::VectorXd u = solver.solve(rhs);
    if (R.cols() > 0) u -= R * G.ldlt().solve(MR.transpose() * u);
    return u;
}

void static_load() {
    std::printf("\n## 4. Static 100 N contact force (theta0 = 0.7 rad, contact angle 15 deg), CMS vs full FE "
                "in harmonics 0..8\n");
    const RingSection s = RingSection::reference_6202();
    for (int refine : {1, 2}) {
        MeshOptions mo;
        mo.radial_elements *= refine;
        mo.groove_elements *= refine;
        mo.land_elements *= refine;
        const RingFe fe(mesh_ring_section(s, mo), RingMaterial{});
        const CmsRing cms(fe, s, CmsOptions{});
        const double th0 = 0.7, zc = s.raceway_z_at_angle(15.0 * pi / 180.0);
        const Eigen::Vector2d F = -100.0 * s.raceway_normal(zc);
        std::vector<Eigen::VectorXd> uc(9), us(9);
        const Eigen::VectorXd f1 = fe.raceway_load(zc, F.x(), F.y());
        for (int n = 0; n <= 8; ++n) {
            const Eigen::VectorXd u = full_static(fe, n, f1);
            uc[n] = u * std::cos(n * th0);
            us[n] = u * std::sin(n * th0);
        }
        auto full_disp = [&](int node, double th) {
            Eigen::Vector3d u = uc[0].segment<3>(3 * node);
            for (int n = 1; n <= 8; ++n) {
                const Eigen::Vector3d a = uc[n].segment<3>(3 * node), b = us[n].segment<3>(3 * node);
                u += Eigen::Vector3d(a(0) * std::cos(n * th) + b(0) * std::sin(n * th),
                                     a(1) * std::sin(n * th) - b(1) * std::cos(n * th),
                                     a(2) * std::cos(n * th) + b(2) * std::sin(n * th));
            }
            return u;
        };
        Eigen::VectorXd Q = Eigen::VectorXd::Zero(cms.size());
        cms.add_raceway_force(th0, zc, F, Q);
        const Eigen::MatrixXd R = cms.rigid_body_coordinates().leftCols(5);
        const Eigen::MatrixXd MR = cms.mass() * R, G = R.transpose() * MR;
        const Eigen::VectorXd rhs = Q - MR * G.ldlt().solve(R.transpose() * Q);
        Eigen::VectorXd q = (cms.stiffness() + MR * G.inverse() * MR.transpose()).ldlt().solve(rhs);
        q -= R * G.ldlt().solve(MR.transpose() * q);
        std::printf("mesh x%d (%d DOF/harmonic):\n", refine, fe.dof_count());
        for (double dth : {0.0, pi / 4, pi / 2, pi}) {
            double umax = 0.0, emax = 0.0;
            for (int i = 0; i < fe.node_count(); ++i) {
                if (dth == 0.0 && (fe.mesh().nodes[i] - s.raceway_point(zc)).norm() < 1e-3) continue;
                const Eigen::Vector3d uf = full_disp(i, th0 + dth);
                umax = std::max(umax, uf.norm());
                emax = std::max(emax, (uf - cms.node_displacement(q, i, th0 + dth)).norm());
            }
            std::printf("  theta-theta0 = %.3f: max|u_full| %.4f um, max|u_cms - u_full| %.4f um (%.2f %%)\n",
                        dth, 1e6 * umax, 1e6 * emax, 100 * emax / umax);
        }
        const int od = fe.mesh().outer_nodes[fe.mesh().outer_nodes.size() / 2];
        const int mid = fe.mesh().raceway_nodes[fe.mesh().raceway_nodes.size() / 2];
        std::printf("  OD mid-plane u_r under the load: full %.4f um, CMS %.4f um; raceway bottom u_r "
                    "opposite: full %.4f, CMS %.4f um\n",
                    1e6 * full_disp(od, th0)(0), 1e6 * cms.node_displacement(q, od, th0)(0),
                    1e6 * full_disp(mid, th0 + pi)(0), 1e6 * cms.raceway_displacement(q, th0 + pi, 0.0)(0));
        std::printf(
            "  CMS load-point displacement along the force: %.4f um (full model: singular at a point load)\n",
            1e6 * cms.raceway_displacement(q, th0, zc).dot(F.normalized()));
    }
}

void timings() {
    std::printf("\n## 5. Timings\n");
    const RingSection s = RingSection::reference_6202();
    auto t0 = Clock::now();
    const CmsRing cms = CmsRing::build(s, RingMaterial{}, MeshOptions{}, CmsOptions{});
    std::printf("build 6202 CMS (mesh + FE + reduction, default sizes, %d coordinates): %.3f s\n", cms.size(),
                seconds_since(t0));
    Eigen::Matrix<double, 2, Eigen::Dynamic> map(2, cms.size());
    Eigen::VectorXd q = Eigen::VectorXd::Random(cms.size()), Q = Eigen::VectorXd::Zero(cms.size());
    const int calls = 2000000;
    double sink = 0.0;
    t0 = Clock::now();
    for (int i = 0; i < calls; ++i) {
        cms.raceway_map(1e-6 * i, 1e-3 * std::sin(1e-3 * i), map);
        sink += map(0, 5);
    }
    const double t_map = seconds_since(t0) / calls;
    t0 = Clock::now();
    for (int i = 0; i < calls; ++i)
        sink += cms.raceway_displacement(q, 1e-6 * i, 1e-3 * std::sin(1e-3 * i))(0);
    const double t_disp = seconds_since(t0) / calls;
    t0 = Clock::now();
    for (int i = 0; i < calls; ++i)
        cms.add_raceway_force(1e-6 * i, 1e-3 * std::sin(1e-3 * i), {1.0, 0.5}, Q);
    const double t_force = seconds_since(t0) / calls;
    std::printf("raceway_map (2 x %d, into preallocated): %.0f ns; raceway_displacement: %.0f ns; "
                "add_raceway_force: %.0f ns per call\n",
                cms.size(), 1e9 * t_map, 1e9 * t_disp, 1e9 * t_force);
    std::printf("16 contacts x (displacement + force) per step: %.2f us -> %.0f steps/s for the ring "
                "interface alone (sink %g)\n",
                16e6 * (t_disp + t_force), 1.0 / (16 * (t_disp + t_force)), sink + Q(0));
}

} // namespace

int main(int argc, char** argv) {
    if (argc > 1 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::printf("usage: ring_study [--quick]\n"
                    "  prints 1. a slender ring against thin-ring theory, 2. the 6202 free-mode mesh\n"
                    "  convergence, 3. CMS against full FE modes for several reduction sizes, 4. a static\n"
                    "  point load CMS against full, 5. build and raceway-map timings; --quick: without the "
                    "finest mesh of step 2\n");
        return 0;
    }
    if (argc > 1 && std::strcmp(argv[1], "--quick") != 0) {
        std::fprintf(stderr, "ring_study: unknown argument '%s' (usage: ring_study [--quick])\n", argv[1]);
        return 2;
    }
    const bool quick = argc > 1;
    thin_ring();
    convergence(quick);
    cms_vs_full();
    static_load();
    timings();
    return 0;
}
