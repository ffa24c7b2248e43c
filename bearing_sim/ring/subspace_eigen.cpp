#include "bearing_sim/ring/subspace_eigen.hpp"

#include "common/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

namespace bearing {

Eigen::VectorXd ModeSet::frequencies_hz() const {
    return eigenvalues.unaryExpr(
        [](double l) { return std::sqrt(std::max(l, 0.0)) / (2.0 * std::numbers::pi); });
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;

/// M-orthonormalises the columns of X in place (classical Gram-Schmidt, two passes). Columns that become
/// dependent are replaced by fresh random vectors, projected by `project`.
template <class Project>
void m_orthonormalise(Eigen::MatrixXd& X, const SpMat& M, std::mt19937& rng, const Project& project) {
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Eigen::MatrixXd MX(X.rows(), X.cols());
    for (Eigen::Index j = 0; j < X.cols(); ++j) {
        for (int attempt = 0; attempt < 4; ++attempt) {
            Eigen::VectorXd v = X.col(j);
            const double n0 = std::sqrt(std::max(v.dot(M * v), 0.0));
            for (int pass = 0; pass < 2; ++pass)
                if (j > 0) v -= X.leftCols(j) * (MX.leftCols(j).transpose() * v);
            const Eigen::VectorXd Mv = M * v;
            const double n1 = std::sqrt(std::max(v.dot(Mv), 0.0));
            if (n1 > 1e-10 * n0 && n1 > 0.0) {
                X.col(j) = v / n1;
                MX.col(j) = Mv / n1;
                break;
            }
            Eigen::MatrixXd r = Eigen::MatrixXd::NullaryExpr(X.rows(), 1, [&]() { return uni(rng); });
            project(r);
            X.col(j) = r;
            if (attempt == 3) throw common::Error("subspace iteration: cannot build an independent subspace");
        }
    }
}

} // namespace

ModeSet lowest_modes(const SpMat& K, const SpMat& M, int count, const Eigen::MatrixXd& deflation,
                     const SubspaceOptions& opt) {
    const Eigen::Index n = K.rows();
    const Eigen::Index d = deflation.cols();
    if (K.cols() != n || M.rows() != n || M.cols() != n || (d > 0 && deflation.rows() != n))
        throw common::Error("subspace iteration: matrix sizes do not match");
    if (count < 1 || count > n - d)
        throw common::Error("subspace iteration: count = " + std::to_string(count) + " is out of range [1, " +
                            std::to_string(n - d) + "]");
    common::require_non_negative("subspace iteration shift", opt.shift, "rad^2/s^2");

    // M-orthonormal deflation basis R (R^T M R = I) and the projector x -> x - R R^T M x.
    Eigen::MatrixXd R = deflation;
    if (d > 0) {
        const Eigen::MatrixXd G = R.transpose() * (M * R);
        Eigen::LLT<Eigen::MatrixXd> llt(G);
        if (llt.info() != Eigen::Success)
            throw common::Error("subspace iteration: dependent deflation vectors");
        R = llt.matrixU().solve<Eigen::OnTheRight>(R);
    }
    const Eigen::MatrixXd MR = d > 0 ? Eigen::MatrixXd(M * R) : Eigen::MatrixXd(n, 0);
    auto project = [&](Eigen::MatrixXd& X) {
        if (d == 0) return;
        X -= R * (MR.transpose() * X);
    };

    SpMat A = K + opt.shift * M;
    Eigen::SimplicialLDLT<SpMat> solver(A);
    if (solver.info() != Eigen::Success)
        throw common::Error("subspace iteration: factorisation of K + shift M failed (shift = " +
                            common::format_value(opt.shift) + ")");

    const Eigen::Index p =
        std::min<Eigen::Index>(n - d, std::max<Eigen::Index>(2 * count, count + opt.extra_vectors));
    std::mt19937 rng(12345u);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(n, p, [&]() { return uni(rng); });
    project(X);
    m_orthonormalise(X, M, rng, project);

    Eigen::VectorXd lambda_old = Eigen::VectorXd::Constant(p, std::numeric_limits<double>::infinity());
    ModeSet out;
    for (int it = 1; it <= opt.max_iterations; ++it) {
        Eigen::MatrixXd Y = solver.solve(M * X);
        project(Y);
        project(Y);
        m_orthonormalise(Y, M, rng, project);
        Eigen::MatrixXd Kr = Y.transpose() * (K * Y);
        Kr = 0.5 * (Kr + Kr.transpose()).eval();
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr);
        X = Y * es.eigenvectors();
        const Eigen::VectorXd& lambda = es.eigenvalues();
        const double floor = 1e-6 * std::abs(lambda(count - 1));
        bool converged = it >= 3;
        for (int i = 0; i < count && converged; ++i)
            converged =
                std::abs(lambda(i) - lambda_old(i)) <= opt.tolerance * std::max(std::abs(lambda(i)), floor);
        lambda_old = lambda;
        if (converged) {
            out.eigenvalues = lambda.head(count);
            out.shapes = X.leftCols(count);
            out.iterations = it;
            return out;
        }
    }
    throw common::Error("subspace iteration: not converged after " + std::to_string(opt.max_iterations) +
                        " iterations");
}

} // namespace bearing
