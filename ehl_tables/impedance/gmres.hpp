#pragma once
/// Restarted GMRES(m) in complex arithmetic (Saad and Schultz 1986): modified Gram-Schmidt Arnoldi,
/// complex Givens rotations, the true residual recomputed after every restart cycle.

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace ehl {

/// Outcome of one GMRES solve.
struct GmresResult {
    Eigen::VectorXcd x;     ///< the approximate solution
    int iterations = 0;     ///< operator applications inside the Arnoldi cycles [-]
    double residual = 1.0;  ///< |b - A x| / |b| of the returned x [-]
    bool converged = false; ///< residual <= tol
};

/// Solves A x = b from x = 0, apply(v) = A v; restart: Krylov dimension per cycle (>= 1),
/// max_iterations: limit on operator applications, tol: relative residual |b - A x| / |b|.
template <class Apply>
GmresResult gmres(const Apply& apply, const Eigen::VectorXcd& b, int restart, int max_iterations,
                  double tol) {
    using C = std::complex<double>;
    const Eigen::Index n = b.size();
    GmresResult r;
    r.x = Eigen::VectorXcd::Zero(n);
    const double bnorm = b.norm();
    if (bnorm == 0.0) {
        r.residual = 0.0;
        r.converged = true;
        return r;
    }
    const int m = restart;
    Eigen::MatrixXcd V(n, m + 1), H = Eigen::MatrixXcd::Zero(m + 1, m);
    Eigen::VectorXd cs(m);
    Eigen::VectorXcd sn(m), g(m + 1);
    Eigen::VectorXcd res = b;
    for (;;) {
        const double beta = res.norm();
        r.residual = beta / bnorm;
        r.converged = r.residual <= tol;
        if (r.converged || r.iterations >= max_iterations) return r;
        V.col(0) = res / beta;
        g.setZero();
        g(0) = beta;
        int k = 0;
        while (k < m && r.iterations < max_iterations) {
            Eigen::VectorXcd w = apply(V.col(k));
            ++r.iterations;
            for (int i = 0; i <= k; ++i) {
                H(i, k) = V.col(i).dot(w); // v_i^H w
                w -= H(i, k) * V.col(i);
            }
            const double hn = w.norm();
            if (hn > 0.0) V.col(k + 1) = w / hn;
            H(k + 1, k) = hn;
            for (int i = 0; i < k; ++i) { // the earlier rotations
                const C t = cs(i) * H(i, k) + sn(i) * H(i + 1, k);
                H(i + 1, k) = -std::conj(sn(i)) * H(i, k) + cs(i) * H(i + 1, k);
                H(i, k) = t;
            }
            // the rotation zeroing H(k + 1, k): c = |a|/n, s = (a/|a|) conj(b)/n, n = |(a, b)|
            const C a = H(k, k);
            const double nr = std::hypot(std::abs(a), hn);
            if (std::abs(a) == 0.0) {
                cs(k) = 0.0;
                sn(k) = 1.0;
            } else {
                cs(k) = std::abs(a) / nr;
                sn(k) = a / std::abs(a) * hn / nr;
            }
            H(k, k) = cs(k) * a + sn(k) * hn;
            H(k + 1, k) = 0.0;
            g(k + 1) = -std::conj(sn(k)) * g(k);
            g(k) = cs(k) * g(k);
            ++k;
            if (std::abs(g(k)) <= tol * bnorm || hn == 0.0) break;
        }
        const Eigen::VectorXcd y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
        r.x += V.leftCols(k) * y;
        res = b - apply(r.x);
    }
}

} // namespace ehl
