#pragma once
/// Elastic deformation integral of the film equation (eq 3):
///   D(X, Y) = 1/(pi K) int P(X', Y') / sqrt(kappa^2 (X - X')^2 + (Y - Y')^2) dX' dY',
/// with P piecewise constant on the cells [X_i -+ hx/2] x [Y_j -+ hy/2] around the nodes and the exact
/// analytic cell integral of the kernel. The discrete convolution D_ij = sum K_(i-i', j-j') P_i'j' is
/// evaluated in O(N log N) by a zero-padded FFT (FFTW; plans created once per grid size and reused; row
/// passes pruned to the non-zero input rows and the needed output rows).

#include "ehl_tables/multigrid/grid.hpp"

#include <complex>
#include <vector>

namespace ehl {

/// Exact integral of 1/sqrt(kappa^2 X^2 + Y^2) over the rectangle [x1, x2] x [y1, y2] [-]
/// (closed form: with u = kappa X, F(u, v) = u asinh(v/|u|) + v asinh(u/|v|), divided by kappa).
double kernel_rectangle_integral(double kappa, double x1, double x2, double y1, double y2);

/// Influence coefficients and fast evaluation of the deformation on one grid.
class Deformation {
public:
    /// Kernel of grid g and ellipticity kappa in (0, 1]; K = K(1 - kappa^2) enters as 1/(pi K).
    Deformation(const Grid& g, double kappa);
    ~Deformation();
    Deformation(const Deformation&) = delete;
    Deformation& operator=(const Deformation&) = delete;
    Deformation(Deformation&&) noexcept;
    Deformation& operator=(Deformation&&) = delete;

    /// Influence of unit P on the cell at offset (-di, -dj) on node (0, 0): K_(di, dj) [-]
    /// (includes the factor 1/(pi K)); exact closed form, any offset.
    double coefficient(int di, int dj) const;

    /// D = sum_(i', j') K_(i - i', j - j') P_(i'j') on all nodes (Field layout of grid.hpp). The boundary
    /// nodes of P are ignored (treated as zero: the Reynolds boundary condition), which makes the
    /// 2(n-1)-periodic FFT convolution exact. P and D are nx * ny arrays; no allocation.
    void apply(const double* P, double* D);

    /// Same result by direct O(N^2) summation (tests only).
    void apply_direct(const double* P, double* D) const;

    const Grid& grid() const { return grid_; }

private:
    Grid grid_;
    double kappa_;
    double scale_; ///< 1/(pi K) [-]
    int s0_ = 0;   ///< padded size in Y (rows)
    int s1_ = 0;   ///< padded size in X (columns)
    double* real_in_ = nullptr;
    double* real_out_ = nullptr;
    std::complex<double>* spec_ = nullptr;
    std::vector<std::complex<double>> kernel_spec_; ///< FFT of the kernel, divided by s0 s1
    void* plan_row_fwd_ = nullptr; ///< r2c of the interior rows (FFTW plan, owned by the plan cache)
    void* plan_col_fwd_ = nullptr; ///< forward column transforms
    void* plan_col_bwd_ = nullptr; ///< backward column transforms
    void* plan_row_bwd_ = nullptr; ///< c2r of the ny output rows
};

} // namespace ehl
