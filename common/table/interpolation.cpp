#include "common/table/interpolation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace common {

int find_interval(std::span<const double> x, double t) {
    assert(x.size() >= 2);
    const auto it = std::upper_bound(x.begin(), x.end(), t);
    int j = static_cast<int>(it - x.begin()) - 1;
    return std::clamp(j, 0, static_cast<int>(x.size()) - 2);
}

HermiteSample hermite_segment(double x0, double x1, double y0, double y1, double d0, double d1, double t) {
    const double h = x1 - x0;
    const double s = (t - x0) / h;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    const double dh00 = (6 * s2 - 6 * s) / h, dh10 = 3 * s2 - 4 * s + 1, dh01 = (-6 * s2 + 6 * s) / h,
                 dh11 = 3 * s2 - 2 * s;
    return {h00 * y0 + h10 * h * d0 + h01 * y1 + h11 * h * d1, dh00 * y0 + dh10 * d0 + dh01 * y1 + dh11 * d1};
}

namespace {

/// Three-point slope weights at node i (interior: centred non-uniform; ends: one-sided second order).
/// slope_i = sum_k c[k] y[base + k].
void slope_weights(std::span<const double> x, int i, int& base, double c[3]) {
    const int n = static_cast<int>(x.size());
    if (n == 2) {
        base = 0;
        const double h = x[1] - x[0];
        c[0] = -1 / h;
        c[1] = 1 / h;
        c[2] = 0;
        return;
    }
    int a = std::clamp(i - 1, 0, n - 3);
    base = a;
    const double x0 = x[a], x1 = x[a + 1], x2 = x[a + 2], t = x[i];
    // derivative of the quadratic Lagrange interpolant through (x0, x1, x2) at t
    c[0] = (2 * t - x1 - x2) / ((x0 - x1) * (x0 - x2));
    c[1] = (2 * t - x0 - x2) / ((x1 - x0) * (x1 - x2));
    c[2] = (2 * t - x0 - x1) / ((x2 - x0) * (x2 - x1));
}

} // namespace

HermiteWeights hermite_weights(std::span<const double> x, double t) {
    HermiteWeights hw;
    const int n = static_cast<int>(x.size());
    if (n == 1) {
        hw.first = 0;
        hw.count = 1;
        hw.w[0] = 1.0;
        return hw;
    }
    const int j = find_interval(x, t);
    hw.first = std::max(0, j - 1);
    const int last = std::min(n - 1, j + 2);
    hw.count = last - hw.first + 1;
    // Value weights of y_j, y_j+1 and slope weights of d_j, d_j+1.
    const double x0 = x[j], x1 = x[j + 1];
    const double h = x1 - x0;
    const double s = (t - x0) / h;
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    hw.w[j - hw.first] += h00;
    hw.w[j + 1 - hw.first] += h01;
    int base;
    double c[3];
    slope_weights(x, j, base, c);
    for (int k = 0; k < 3; ++k)
        if (c[k] != 0.0) hw.w[base + k - hw.first] += h * h10 * c[k];
    slope_weights(x, j + 1, base, c);
    for (int k = 0; k < 3; ++k)
        if (c[k] != 0.0) hw.w[base + k - hw.first] += h * h11 * c[k];
    return hw;
}

void pchip_slopes(std::span<const double> x, std::span<const double> y, std::span<double> d) {
    const std::size_t n = x.size();
    assert(n >= 2 && y.size() == n && d.size() == n);
    if (n == 2) {
        d[0] = d[1] = (y[1] - y[0]) / (x[1] - x[0]);
        return;
    }
    auto delta = [&](std::size_t k) { return (y[k + 1] - y[k]) / (x[k + 1] - x[k]); };
    for (std::size_t k = 1; k + 1 < n; ++k) {
        const double d0 = delta(k - 1), d1 = delta(k);
        if (d0 * d1 <= 0.0) {
            d[k] = 0.0;
        } else {
            const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
            const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
            d[k] = (w1 + w2) / (w1 / d0 + w2 / d1);
        }
    }
    auto end_slope = [&](double h0, double h1, double d0, double d1) {
        double s = ((2 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if (s * d0 <= 0.0)
            s = 0.0;
        else if (d0 * d1 <= 0.0 && std::fabs(s) > std::fabs(3 * d0))
            s = 3 * d0;
        return s;
    };
    d[0] = end_slope(x[1] - x[0], x[2] - x[1], delta(0), delta(1));
    d[n - 1] = end_slope(x[n - 1] - x[n - 2], x[n - 2] - x[n - 3], delta(n - 2), delta(n - 3));
}

} // namespace common
