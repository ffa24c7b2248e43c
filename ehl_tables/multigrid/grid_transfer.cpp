#include "ehl_tables/multigrid/grid_transfer.hpp"

#include <algorithm>
#include <cmath>

namespace ehl {

void inject(const Field& fine, Field& coarse) {
    for (Eigen::Index J = 0; J < coarse.rows(); ++J)
        for (Eigen::Index I = 0; I < coarse.cols(); ++I)
            coarse(J, I) = fine(2 * J, 2 * I);
}

void restrict_full_weighting(const Field& fine, Field& coarse) {
    const Eigen::Index ny = coarse.rows(), nx = coarse.cols();
    coarse.setZero();
    for (Eigen::Index J = 1; J < ny - 1; ++J)
        for (Eigen::Index I = 1; I < nx - 1; ++I) {
            const Eigen::Index j = 2 * J, i = 2 * I;
            coarse(J, I) =
                (4.0 * fine(j, i) +
                 2.0 * (fine(j, i - 1) + fine(j, i + 1) + fine(j - 1, i) + fine(j + 1, i)) +
                 fine(j - 1, i - 1) + fine(j - 1, i + 1) + fine(j + 1, i - 1) + fine(j + 1, i + 1)) /
                16.0;
        }
}

void interpolate_bilinear_add(const Field& coarse, Field& fine, double scale) {
    const Eigen::Index ny = fine.rows(), nx = fine.cols();
    for (Eigen::Index j = 0; j < ny; ++j) {
        const Eigen::Index J = j / 2;
        const bool jo = j % 2 != 0;
        for (Eigen::Index i = 0; i < nx; ++i) {
            const Eigen::Index I = i / 2;
            const bool io = i % 2 != 0;
            double v;
            if (!jo && !io)
                v = coarse(J, I);
            else if (!jo)
                v = 0.5 * (coarse(J, I) + coarse(J, I + 1));
            else if (!io)
                v = 0.5 * (coarse(J, I) + coarse(J + 1, I));
            else
                v = 0.25 * (coarse(J, I) + coarse(J, I + 1) + coarse(J + 1, I) + coarse(J + 1, I + 1));
            fine(j, i) += scale * v;
        }
    }
}

namespace {
/// Value midway between nodes k and k+1 of a 1-D array of n values (stride s).
double mid_cubic(const double* a, Eigen::Index k, Eigen::Index n, Eigen::Index s) {
    if (k >= 1 && k + 2 <= n - 1)
        return (-a[(k - 1) * s] + 9.0 * a[k * s] + 9.0 * a[(k + 1) * s] - a[(k + 2) * s]) / 16.0;
    if (n >= 3) {
        if (k == 0) return (3.0 * a[0] + 6.0 * a[s] - a[2 * s]) / 8.0;
        return (3.0 * a[(k + 1) * s] + 6.0 * a[k * s] - a[(k - 1) * s]) / 8.0;
    }
    return 0.5 * (a[k * s] + a[(k + 1) * s]);
}
} // namespace

void interpolate_cubic(const Field& coarse, Field& fine) {
    const Eigen::Index nyc = coarse.rows(), nxc = coarse.cols();
    const Eigen::Index nxf = fine.cols();
    // rows of the coarse grid, refined in X, placed on the even fine rows
    for (Eigen::Index J = 0; J < nyc; ++J) {
        const double* c = coarse.data() + J * nxc;
        double* fr = fine.data() + (2 * J) * nxf;
        for (Eigen::Index I = 0; I < nxc; ++I)
            fr[2 * I] = c[I];
        for (Eigen::Index I = 0; I + 1 < nxc; ++I)
            fr[2 * I + 1] = mid_cubic(c, I, nxc, 1);
    }
    // odd fine rows from the even ones, along Y
    for (Eigen::Index i = 0; i < nxf; ++i) {
        const double* col = fine.data() + i; // even rows: stride 2 nxf
        for (Eigen::Index J = 0; J + 1 < nyc; ++J)
            fine(2 * J + 1, i) = mid_cubic(col, J, nyc, 2 * nxf);
    }
}

void resample_bilinear(const Grid& from, const Field& src, const Grid& to, Field& dst) {
    dst.setZero(to.ny, to.nx);
    for (int j = 0; j < to.ny; ++j)
        for (int i = 0; i < to.nx; ++i) {
            const double u = (to.x(i) - from.x0) / from.hx, v = (to.y(j) - from.y0) / from.hy;
            if (u < 0.0 || v < 0.0 || u > from.nx - 1.0 || v > from.ny - 1.0) continue;
            const int I = std::min(static_cast<int>(u), from.nx - 2),
                      J = std::min(static_cast<int>(v), from.ny - 2);
            const double a = u - I, b = v - J;
            dst(j, i) = (1 - a) * (1 - b) * src(J, I) + a * (1 - b) * src(J, I + 1) +
                        (1 - a) * b * src(J + 1, I) + a * b * src(J + 1, I + 1);
        }
}

} // namespace ehl
