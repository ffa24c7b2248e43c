#include "ehl_tables/impedance/linear_impedance.hpp"

#include "common/core/error.hpp"
#include "ehl_tables/impedance/gmres.hpp"
#include "ehl_tables/steady/solver_timing.hpp"
#include "ehl_tables/transient/transient_solver.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace ehl {

LinearBase::LinearBase(const Grid& g, const Physics& ph, const Field& P0, double delta0)
    : phys(ph), lv(g, ph) {
    lv.P = P0;
    lv.delta = delta0;
    compute_film(lv);
    compute_coefficients(lv, phys);
    const int n = g.size();
    dmob.setZero(g.ny, g.nx);
    for (int c = 0; c < n; ++c) {
        const double p = lv.P.data()[c];
        const double rho = lv.rho.data()[c];
        dmob.data()[c] = lv.mob.data()[c] * (lv.drho.data()[c] / rho - phys.lub.dln_eta_dP(p));
    }
    index.assign(n, -1);
    for (int j = 1; j < g.ny - 1; ++j)
        for (int i = 1; i < g.nx - 1; ++i) {
            const int c = j * g.nx + i;
            if (lv.P.data()[c] > 0.0) {
                index[c] = static_cast<int>(nodes.size());
                nodes.push_back(c);
            }
        }
    for (Field* a : {&pm, &h1, &e1, &qr, &qi})
        a->setZero(g.ny, g.nx);
}

namespace {

/// pm = p1 at the unknowns, 0 elsewhere; h1 = -A + D[pm]; e1 = d eps = dmob pm H0^3 + 3 mob H0^2 h1
/// (0 where H0 <= 0: eps = mob max(H, 0)^3); q1 = drho pm H0 + rho0 h1, all nodes.
void perturb_film(LinearBase& b, const Field& p1, double A, Field& q1) {
    const int n = b.lv.g.size();
    double* pm = b.pm.data();
    for (int c = 0; c < n; ++c)
        pm[c] = b.index[c] >= 0 ? p1.data()[c] : 0.0;
    b.lv.def.apply(pm, b.h1.data());
    const double* H = b.lv.H.data();
    const double* mob = b.lv.mob.data();
    const double* rho = b.lv.rho.data();
    const double* drho = b.lv.drho.data();
    const double* dmob = b.dmob.data();
    double* h1 = b.h1.data();
    double* e1 = b.e1.data();
    double* q = q1.data();
    for (int c = 0; c < n; ++c) {
        h1[c] -= A;
        const double h = H[c];
        e1[c] = h > 0.0 ? dmob[c] * pm[c] * h * h * h + 3.0 * mob[c] * h * h * h1[c] : 0.0;
        q[c] = drho[c] * pm[c] * h + rho[c] * h1[c];
    }
}

/// dL at interior node c = j nx + i: Poiseuille faces with eps0 and the face perturbations
/// (e1_c + e1_nb)/2, minus the upwind wedge of q1 (reynolds_operator of discretization.hpp linearised).
double linear_operator_at(const LinearBase& b, const Field& q1, int i, int c) {
    const int nx = b.lv.g.nx;
    const double* P = b.lv.P.data();
    const double* eps = b.lv.eps.data();
    const double* p = b.pm.data();
    const double* e = b.e1.data();
    const double ihx2 = 1.0 / (b.lv.g.hx * b.lv.g.hx);
    const double ihy2 = b.phys.kappa2 / (b.lv.g.hy * b.lv.g.hy);
    // one face towards neighbour c + o: eps0_f (p1_nb - p1_c) + eps1_f (P0_nb - P0_c)
    auto face = [&](int o) {
        return 0.5 * (eps[c] + eps[c + o]) * (p[c + o] - p[c]) + 0.5 * (e[c] + e[c + o]) * (P[c + o] - P[c]);
    };
    double l = ihx2 * (face(1) + face(-1)) + ihy2 * (face(nx) + face(-nx));
    const auto w = wedge_weights(i);
    const double* q = q1.data();
    double wq = w[0] * q[c] + w[1] * q[c - 1];
    if (w[2] != 0.0) wq += w[2] * q[c - 2];
    return l - wq / b.lv.g.hx;
}

} // namespace

void linear_reynolds(LinearBase& b, const Field& p1, double A, Field& l1, Field& q1) {
    perturb_film(b, p1, A, q1);
    const int nx = b.lv.g.nx;
    l1.setZero();
    for (int c : b.nodes)
        l1.data()[c] = linear_operator_at(b, q1, c % nx, c);
}

void linear_residual(LinearBase& b, const Field& pr, const Field& pi, double A, std::complex<double> s,
                     Field& rr, Field& ri) {
    linear_reynolds(b, pr, A, rr, b.qr);
    linear_reynolds(b, pi, 0.0, ri, b.qi);
    for (int c : b.nodes) {
        const double qr = b.qr.data()[c], qi = b.qi.data()[c];
        rr.data()[c] -= s.real() * qr - s.imag() * qi;
        ri.data()[c] -= s.real() * qi + s.imag() * qr;
    }
}

void validate(const LinearImpedanceProblem& p) {
    validate(p.steady);
    if (p.steady.grid > linear_impedance_max_grid)
        throw common::Error("grid = " + std::to_string(p.steady.grid) +
                            ": the linear method's dense solve is limited to grid <= " +
                            std::to_string(linear_impedance_max_grid));
    common::require_positive("tol_residual", p.tol_residual);
    common::require_positive("tol_force", p.tol_force);
    common::require_positive("tol_delta", p.tol_delta);
    common::require_range("bdf2_dt", p.bdf2_dt, 0.0, 10.0);
    if (p.w.empty()) throw common::Error("w: at least one frequency needed");
    for (double w : p.w)
        common::require_range("w", w, 0.0, 1e4);
    if (p.gmres_restart < 1 || p.gmres_max_iterations < 1)
        throw common::Error("gmres_restart = " + std::to_string(p.gmres_restart) +
                            ", gmres_max_iterations = " + std::to_string(p.gmres_max_iterations) +
                            ": both must be >= 1");
}

namespace {

using RealMatrix = Eigen::MatrixXd;
using ComplexMatrix = Eigen::MatrixXcd;

/// The linearised problem at the unknowns: (K0 - s Sm) p1 = -(bl - s bq) per unit A, K0 = dL/dp1 (real),
/// Sm = dq1/dp1, bl = dL/dA, bq = dq1/dA; assembled column by column from linear_reynolds.
struct DenseSystem {
    RealMatrix K0, Sm;
    Eigen::VectorXd bl, bq;
};

DenseSystem assemble(LinearBase& b) {
    const int n = static_cast<int>(b.nodes.size());
    const Grid& g = b.lv.g;
    DenseSystem d{RealMatrix(n, n), RealMatrix(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    Field e = Field::Zero(g.ny, g.nx), l1(g.ny, g.nx), q1(g.ny, g.nx);
    auto gather = [&](auto&& col_l, auto&& col_q) {
        for (int r = 0; r < n; ++r) {
            col_l(r) = l1.data()[b.nodes[r]];
            col_q(r) = q1.data()[b.nodes[r]];
        }
    };
    for (int k = 0; k < n; ++k) {
        e.data()[b.nodes[k]] = 1.0;
        linear_reynolds(b, e, 0.0, l1, q1);
        e.data()[b.nodes[k]] = 0.0;
        gather(d.K0.col(k), d.Sm.col(k));
    }
    linear_reynolds(b, e, 1.0, l1, q1);
    gather(d.bl, d.bq);
    return d;
}

/// The squeeze symbol at w: i w, the BDF2 symbol of step dt > 0, or 0 without squeeze term.
std::complex<double> squeeze_symbol(const LinearImpedanceProblem& p, double w) {
    if (!p.squeeze) return 0.0;
    if (p.bdf2_dt <= 0.0) return {0.0, w};
    const std::complex<double> zi = std::exp(std::complex<double>(0.0, -w * p.bdf2_dt));
    return (1.5 - 2.0 * zi + 0.5 * zi * zi) / p.bdf2_dt;
}

/// Load of an unknown vector: (3/(2 pi)) hx hy sum [-].
template <class V>
auto vector_load(const Grid& g, const V& v) {
    return 1.5 / std::numbers::pi * g.hx * g.hy * v.sum();
}

/// w = 0: k from K0 p0 = -bl; C = d Im(I1)/dw at w = 0 = load of p' with K0 p' = Sm p0 + bq (the
/// quasi-static squeezed mass of p0; both symbols have ds/dw = i at w = 0), 0 without squeeze term.
LinearImpedancePoint solve_static(const DenseSystem& d, const Eigen::PartialPivLU<RealMatrix>& lu,
                                  const Grid& g, bool squeeze) {
    const Eigen::VectorXd p0 = lu.solve(-d.bl);
    LinearImpedancePoint pt;
    pt.k = vector_load(g, p0);
    pt.C = squeeze ? vector_load(g, Eigen::VectorXd(lu.solve(d.Sm * p0 + d.bq))) : 0.0;
    return pt;
}

/// The right-hand side -(bl - s bq) of the complex system.
Eigen::VectorXcd complex_rhs(const DenseSystem& d, std::complex<double> s) {
    return -(d.bl.cast<std::complex<double>>() - s * d.bq.cast<std::complex<double>>());
}

/// K0^-1 v for complex v: the real LU applied to the real and imaginary parts.
Eigen::VectorXcd solve_k0(const Eigen::PartialPivLU<RealMatrix>& lu, const Eigen::VectorXcd& v) {
    Eigen::MatrixXd ri(v.size(), 2);
    ri.col(0) = v.real();
    ri.col(1) = v.imag();
    const Eigen::MatrixXd x = lu.solve(ri);
    Eigen::VectorXcd out(v.size());
    out.real() = x.col(0);
    out.imag() = x.col(1);
    return out;
}

/// Sm v for complex v (Sm real).
Eigen::VectorXcd apply_sm(const DenseSystem& d, const Eigen::VectorXcd& v) {
    Eigen::VectorXcd out(v.size());
    out.real() = d.Sm * v.real();
    out.imag() = d.Sm * v.imag();
    return out;
}

/// The dense complex LU of K0 - s Sm.
Eigen::VectorXcd solve_dense(const DenseSystem& d, std::complex<double> s) {
    const ComplexMatrix K = d.K0.cast<std::complex<double>>() - s * d.Sm.cast<std::complex<double>>();
    return Eigen::PartialPivLU<ComplexMatrix>(K).solve(complex_rhs(d, s));
}

/// w > 0: the complex solve, GMRES on (K0 - s Sm) K0^-1 y = rhs, p1 = K0^-1 y (the operator
/// y - s Sm K0^-1 y), the dense LU without GMRES or where it does not reach linear_gmres_tol.
LinearImpedancePoint solve_at(const DenseSystem& d, const Eigen::PartialPivLU<RealMatrix>& lu,
                              const LinearImpedanceProblem& pb, const Grid& g, double w) {
    const std::complex<double> s = squeeze_symbol(pb, w);
    LinearImpedancePoint pt;
    Eigen::VectorXcd p;
    if (pb.gmres) {
        auto op = [&](const Eigen::VectorXcd& y) -> Eigen::VectorXcd {
            return y - s * apply_sm(d, solve_k0(lu, y));
        };
        const GmresResult r =
            gmres(op, complex_rhs(d, s), pb.gmres_restart, pb.gmres_max_iterations, linear_gmres_tol);
        pt.iterations = r.iterations;
        if (r.converged) {
            p = solve_k0(lu, r.x);
        } else {
            pt.dense_fallback = true;
            pt.reason = "GMRES not converged in " + std::to_string(r.iterations) +
                        " iterations (relative residual " + common::format_value(r.residual) +
                        "): dense complex LU";
        }
    }
    if (!pb.gmres || pt.dense_fallback) p = solve_dense(d, s);
    const std::complex<double> I1 = vector_load(g, p);
    pt.k = I1.real();
    pt.C = I1.imag() / w;
    return pt;
}

} // namespace

LinearImpedanceResult solve_linear_impedance(const LinearImpedanceProblem& pb) {
    validate(pb);
    const auto t0 = Clock::now();
    LinearImpedanceResult out;
    out.steady = solve_steady_tight(pb.steady, pb.tol_residual, pb.tol_force, pb.tol_delta);
    out.steady_s = seconds_since(t0);
    if (!out.steady.converged) {
        out.reason = "steady base not converged: " + out.steady.reason;
        out.wall_s = seconds_since(t0);
        return out;
    }
    const Grid g = make_grid(out.steady.domain, out.steady.grid);
    LinearBase base(g, physics_at(pb.steady, pb.steady.M), out.steady.P, out.steady.delta_inf);
    out.unknowns = static_cast<int>(base.nodes.size());
    const auto ta = Clock::now();
    const DenseSystem d = assemble(base);
    const Eigen::PartialPivLU<RealMatrix> lu(d.K0); // w = 0 solves and the GMRES preconditioner
    out.assembly_s = seconds_since(ta);
    out.converged = true;
    for (double w : pb.w) {
        const auto t1 = Clock::now();
        LinearImpedancePoint pt = w == 0.0 ? solve_static(d, lu, g, pb.squeeze) : solve_at(d, lu, pb, g, w);
        pt.w = w;
        pt.converged = std::isfinite(pt.k) && std::isfinite(pt.C);
        if (!pt.converged)
            pt.reason =
                "non-finite solution of the linear system" + (pt.reason.empty() ? "" : "; " + pt.reason);
        out.converged = out.converged && pt.converged;
        if (!pt.converged && out.reason.empty())
            out.reason = "w = " + common::format_value(w) + ": " + pt.reason;
        pt.wall_s = seconds_since(t1);
        out.points.push_back(pt);
    }
    out.wall_s = seconds_since(t0);
    return out;
}

} // namespace ehl
