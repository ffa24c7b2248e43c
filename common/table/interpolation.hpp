#pragma once
/// One-dimensional interpolation kernels on strictly increasing, non-uniform nodes:
/// - cubic Hermite with finite-difference (three-point) slopes: C1, linear in the data (weights);
/// - monotone piecewise-cubic Hermite (PCHIP, Fritsch-Carlson/Butland slopes): C1 and monotone-preserving.

#include <span>

namespace common {

/// Index j of the interval [x_j, x_j+1] containing t (clamped to [0, n-2]); n >= 2.
int find_interval(std::span<const double> x, double t);

/// Weights of the C1 cubic Hermite interpolant with three-point slopes: value(t) = sum_k w[k] y[first + k],
/// k = 0..3 (unused weights are 0). `first` is the first node index used. n = 1 gives w = {1}.
struct HermiteWeights {
    int first = 0;
    int count = 0;
    double w[4] = {0, 0, 0, 0};
};
HermiteWeights hermite_weights(std::span<const double> x, double t);

/// Slopes of the PCHIP interpolant at every node (Fritsch-Butland harmonic mean in the interior,
/// shape-preserving three-point ends). y and slope have the size of x (>= 2).
void pchip_slopes(std::span<const double> x, std::span<const double> y, std::span<double> slope);

/// Value and derivative of the cubic Hermite segment on [x0, x1] with end values/slopes at t.
struct HermiteSample {
    double value;
    double derivative;
};
HermiteSample hermite_segment(double x0, double x1, double y0, double y1, double d0, double d1, double t);

} // namespace common
