#include "bearing_sim/model/block_diagonal.hpp"

#include "common/core/cpu_dispatch.hpp"

#include <algorithm>
#include <cassert>

namespace bearing {

namespace {

/// y_b = A_b x_b for `count` consecutive S x S blocks (values column-major, one block after the other):
/// y_b is accumulated column by column, which vectorises over the rows.
template <int S>
inline void apply_run(int count, const double* a, const double* x, double* y) {
    for (int b = 0; b < count; ++b, a += S * S, x += S, y += S) {
        double acc[S];
        for (int i = 0; i < S; ++i)
            acc[i] = a[i] * x[0];
        for (int j = 1; j < S; ++j)
            for (int i = 0; i < S; ++i)
                acc[i] += a[j * S + i] * x[j];
        for (int i = 0; i < S; ++i)
            y[i] = acc[i];
    }
}

inline void apply_run_any(int s, int count, const double* a, const double* x, double* y) {
    for (int b = 0; b < count; ++b, a += s * s, x += s, y += s) {
        for (int i = 0; i < s; ++i)
            y[i] = a[i] * x[0];
        for (int j = 1; j < s; ++j)
            for (int i = 0; i < s; ++i)
                y[i] += a[j * s + i] * x[j];
    }
}

} // namespace

BlockDiagonal BlockDiagonal::from_dense(const Eigen::MatrixXd& A, int max_block) {
    BlockDiagonal b;
    const int n = static_cast<int>(A.rows());
    if (n == 0 || A.cols() != n) return b;
    // reach[i]: the largest index coupled to i (row i or column i holds a nonzero there)
    std::vector<int> reach(n);
    for (int i = 0; i < n; ++i) {
        int r = i;
        for (int j = n - 1; j > r; --j)
            if (A(i, j) != 0.0 || A(j, i) != 0.0) {
                r = j;
                break;
            }
        reach[i] = r;
    }
    std::vector<int> offset{0};
    int end = 0; // last index of the current block
    for (int i = 0; i < n; ++i) {
        end = std::max(end, reach[i]);
        if (i == end) {
            if (i + 1 - offset.back() > max_block) return b;
            offset.push_back(i + 1);
            end = i + 1;
        }
    }
    b.offset_ = std::move(offset);
    for (std::size_t k = 0; k + 1 < b.offset_.size(); ++k) {
        const int o = b.offset_[k], s = b.offset_[k + 1] - o;
        if (b.runs_.empty() || b.runs_.back().size != s)
            b.runs_.push_back(Run{s, 0, o, static_cast<int>(b.values_.size())});
        ++b.runs_.back().count;
        for (int j = 0; j < s; ++j)
            for (int i = 0; i < s; ++i)
                b.values_.push_back(A(o + i, o + j));
    }
    b.n_ = n;
    return b;
}

int BlockDiagonal::largest_block() const {
    int m = 0;
    for (std::size_t k = 0; k + 1 < offset_.size(); ++k)
        m = std::max(m, offset_[k + 1] - offset_[k]);
    return m;
}

EHLB_CLONES_X86_64_V3 void BlockDiagonal::apply(const double* x, double* y) const {
    assert(valid());
    const double* v = values_.data();
    for (const Run& r : runs_) {
        const double* a = v + r.value;
        const double* xr = x + r.row;
        double* yr = y + r.row;
        switch (r.size) {
        case 1:
            apply_run<1>(r.count, a, xr, yr);
            break;
        case 2:
            apply_run<2>(r.count, a, xr, yr);
            break;
        case 4:
            apply_run<4>(r.count, a, xr, yr);
            break;
        case 6:
            apply_run<6>(r.count, a, xr, yr);
            break;
        case 8:
            apply_run<8>(r.count, a, xr, yr);
            break;
        default:
            apply_run_any(r.size, r.count, a, xr, yr);
            break;
        }
    }
}

} // namespace bearing
