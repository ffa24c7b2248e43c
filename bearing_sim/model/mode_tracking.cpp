#include "bearing_sim/model/mode_tracking.hpp"

#include "common/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace bearing {

namespace {

void require_sizes(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& mass) {
    if (mass.rows() != mass.cols() || a.rows() != mass.rows() || b.rows() != mass.rows())
        throw common::Error("mode tracking: shapes of " + std::to_string(a.rows()) + " and " +
                            std::to_string(b.rows()) + " coordinates do not match the " +
                            std::to_string(mass.rows()) + "x" + std::to_string(mass.cols()) + " mass matrix");
}

/// M-norms squared of the columns; throws on a zero column.
Eigen::VectorXd norms2(const Eigen::MatrixXd& a, const Eigen::MatrixXd& mass) {
    const Eigen::VectorXd n = (a.transpose() * mass * a).diagonal();
    for (Eigen::Index i = 0; i < n.size(); ++i)
        if (!(n(i) > 0.0))
            throw common::Error("mode tracking: shape " + std::to_string(i) + " has M-norm^2 " +
                                common::format_value(n(i)) + " (must be > 0)");
    return n;
}

} // namespace

Eigen::MatrixXd mac_matrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& mass) {
    require_sizes(a, b, mass);
    const Eigen::VectorXd na = norms2(a, mass), nb = norms2(b, mass);
    const Eigen::MatrixXd c = a.transpose() * mass * b;
    Eigen::MatrixXd mac(c.rows(), c.cols());
    for (Eigen::Index i = 0; i < c.rows(); ++i)
        for (Eigen::Index j = 0; j < c.cols(); ++j)
            mac(i, j) = c(i, j) * c(i, j) / (na(i) * nb(j));
    return mac;
}

std::vector<int> assign_max_score(const Eigen::MatrixXd& score) {
    const int rows = static_cast<int>(score.rows()), cols = static_cast<int>(score.cols());
    if (rows > cols) {
        // Assign the columns to rows instead; the rows left over get -1.
        const std::vector<int> by_col = assign_max_score(score.transpose());
        std::vector<int> out(rows, -1);
        for (int j = 0; j < cols; ++j)
            if (by_col[j] >= 0) out[by_col[j]] = j;
        return out;
    }
    // Shortest augmenting paths with potentials on the cost -score (1-based; column 0 is the virtual start).
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> u(rows + 1, 0.0), v(cols + 1, 0.0);
    std::vector<int> row_of(cols + 1, 0), way(cols + 1, 0);
    for (int i = 1; i <= rows; ++i) {
        row_of[0] = i;
        int j0 = 0;
        std::vector<double> min_v(cols + 1, inf);
        std::vector<char> used(cols + 1, 0);
        do {
            used[j0] = 1;
            const int i0 = row_of[j0];
            double delta = inf;
            int j1 = 0;
            for (int j = 1; j <= cols; ++j) {
                if (used[j]) continue;
                const double cur = -score(i0 - 1, j - 1) - u[i0] - v[j];
                if (cur < min_v[j]) {
                    min_v[j] = cur;
                    way[j] = j0;
                }
                if (min_v[j] < delta) {
                    delta = min_v[j];
                    j1 = j;
                }
            }
            for (int j = 0; j <= cols; ++j)
                if (used[j]) {
                    u[row_of[j]] += delta;
                    v[j] -= delta;
                } else {
                    min_v[j] -= delta;
                }
            j0 = j1;
        } while (row_of[j0] != 0);
        do {
            const int j1 = way[j0];
            row_of[j0] = row_of[j1];
            j0 = j1;
        } while (j0 != 0);
    }
    std::vector<int> out(rows, -1);
    for (int j = 1; j <= cols; ++j)
        if (row_of[j] > 0) out[row_of[j] - 1] = j - 1;
    return out;
}

std::vector<std::vector<int>> degenerate_groups(const std::vector<double>& f_hz, double rel_tol) {
    std::vector<int> order(f_hz.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f_hz[a] < f_hz[b]; });
    std::vector<std::vector<int>> groups;
    for (int j : order) {
        if (!groups.empty() &&
            f_hz[j] - f_hz[groups.back().front()] <= rel_tol * std::abs(f_hz[groups.back().front()]))
            groups.back().push_back(j);
        else
            groups.push_back({j});
    }
    return groups;
}

TrackStep track_modes(const Eigen::MatrixXd& tracked, const Eigen::MatrixXd& shapes,
                      const std::vector<double>& f_hz, const Eigen::MatrixXd& mass, double degenerate_tol) {
    require_sizes(tracked, shapes, mass);
    if (static_cast<Eigen::Index>(f_hz.size()) != shapes.cols())
        throw common::Error("mode tracking: " + std::to_string(f_hz.size()) + " frequencies for " +
                            std::to_string(shapes.cols()) + " shapes");
    const Eigen::Index nt = tracked.cols(), nb = shapes.cols();
    // Tracked shapes M-normalised, the new modes M-orthonormalised within each degenerate group.
    Eigen::MatrixXd a = tracked;
    const Eigen::VectorXd na = norms2(tracked, mass);
    for (Eigen::Index i = 0; i < nt; ++i)
        a.col(i) /= std::sqrt(na(i));
    Eigen::MatrixXd b = shapes;
    const std::vector<std::vector<int>> groups = degenerate_groups(f_hz, degenerate_tol);
    for (const auto& g : groups) {
        Eigen::MatrixXd bg(b.rows(), static_cast<Eigen::Index>(g.size()));
        for (std::size_t p = 0; p < g.size(); ++p)
            bg.col(static_cast<Eigen::Index>(p)) = b.col(g[p]);
        const Eigen::MatrixXd gram = bg.transpose() * mass * bg;
        const Eigen::LLT<Eigen::MatrixXd> llt(gram);
        if (llt.info() != Eigen::Success)
            throw common::Error("mode tracking: the modes of a degenerate group near " +
                                common::format_value(f_hz[g.front()]) + " Hz are linearly dependent");
        // bg L^-T has M-orthonormal columns.
        const Eigen::MatrixXd q = llt.matrixU().solve<Eigen::OnTheRight>(bg);
        for (std::size_t p = 0; p < g.size(); ++p)
            b.col(g[p]) = q.col(static_cast<Eigen::Index>(p));
    }
    // Score: the tracked shape's energy fraction in the new mode's group (the plain MAC for a single mode).
    const Eigen::MatrixXd c = a.transpose() * mass * b;
    Eigen::MatrixXd score(nt, nb);
    for (const auto& g : groups)
        for (Eigen::Index i = 0; i < nt; ++i) {
            double s = 0.0;
            for (int j : g)
                s += c(i, j) * c(i, j);
            for (int j : g)
                score(i, j) = s;
        }
    TrackStep out;
    out.index = assign_max_score(score);
    out.mac.assign(static_cast<std::size_t>(nt), 0.0);
    out.shapes = a; // a tracked mode left without a continuation keeps its shape
    // Rotate each group's basis onto the tracked shapes assigned to it: maximise sum_p t_p^T M (B Q)_p over
    // orthogonal Q (T: the assigned tracked shape per group position, 0 where none) -> Q = V U^T from
    // the SVD of H = T^T M B = U S V^T.
    std::vector<int> tracked_of(static_cast<std::size_t>(nb), -1);
    for (Eigen::Index i = 0; i < nt; ++i)
        if (out.index[i] >= 0) tracked_of[out.index[i]] = static_cast<int>(i);
    for (const auto& g : groups) {
        const auto m = static_cast<Eigen::Index>(g.size());
        Eigen::MatrixXd bg(b.rows(), m), h = Eigen::MatrixXd::Zero(m, m);
        for (Eigen::Index p = 0; p < m; ++p) {
            bg.col(p) = b.col(g[p]);
            if (tracked_of[g[p]] >= 0)
                for (Eigen::Index r = 0; r < m; ++r)
                    h(p, r) = c(tracked_of[g[p]], g[r]);
        }
        Eigen::MatrixXd rotated = bg;
        if (m > 1) {
            const Eigen::JacobiSVD<Eigen::MatrixXd> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
            rotated = bg * (svd.matrixV() * svd.matrixU().transpose());
        }
        for (Eigen::Index p = 0; p < m; ++p) {
            const int i = tracked_of[g[p]];
            if (i < 0) continue;
            const double d = a.col(i).dot(mass * rotated.col(p));
            out.mac[i] = d * d;
            out.shapes.col(i) = d < 0 ? Eigen::VectorXd(-rotated.col(p)) : Eigen::VectorXd(rotated.col(p));
        }
    }
    return out;
}

} // namespace bearing
