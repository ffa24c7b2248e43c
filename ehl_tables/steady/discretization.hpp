#pragma once
/// Second-order discretization of the steady (and, through hooks, transient) EHL point-contact
/// equations in Hertzian scaling on one grid level:
///   Reynolds (eq 1):  d/dX(eps dP/dX) + kappa^2 d/dY(eps dP/dY) - d(rho H)/dX - [squeeze] = f,
///                     eps = rho H^3/(eta lambda), central differences with face values
///                     eps_(i+1/2) = (eps_i + eps_(i+1))/2, second-order upwind wedge
///                     (1.5 q_i - 2 q_(i-1) + 0.5 q_(i-2))/hx with q = rho H (first-order at i = 1);
///   film (eq 3):      H = -Delta + Cx X^2 + Cy Y^2 + D[P] (deformation.hpp);
///   load (eq 4):      delta_coef Delta + (3/(2 pi)) hx hy sum P = force_rhs (steady: 0 Delta + ... = 1).
/// The squeeze hook: the Reynolds operator subtracts squeeze_coef * (rho H)_ij + squeeze_src_ij, which
/// is the BDF2 term d(rho H)/dT = (1.5 (rho H)^n - 2 (rho H)^(n-1) + 0.5 (rho H)^(n-2))/dT with
/// squeeze_coef = 1.5/dT and squeeze_src = the history part. delta_coef carries the equation of motion.
/// f is zero on the finest grid and the FAS right-hand side on coarser ones.

#include "common/physics/lubricant.hpp"
#include "ehl_tables/multigrid/deformation.hpp"
#include "ehl_tables/multigrid/grid.hpp"

#include <array>

namespace ehl {

/// Dimensionless constants of the problem (shared by all levels).
struct Physics {
    double kappa = 1.0;          ///< ellipticity a/b [-]
    double kappa2 = 1.0;         ///< kappa^2 [-]
    double lambda = 1.0;         ///< speed parameter of eq 2 [-]
    double cx = 0.5;             ///< geometry coefficient of X^2 in eq 3: E/((1 + D) K) [-]
    double cy = 0.5;             ///< geometry coefficient of Y^2 in eq 3: D E/((1 + D) kappa^2 K) [-]
    common::ScaledLubricant lub; ///< eta_bar(P), rho_bar(P)
};

/// Builds the constants for (M, kappa) and a scaled lubricant.
Physics make_physics(double M, double kappa, const common::ScaledLubricant& lub);

/// Radius of the local influence-coefficient stencil kept for relaxation.
inline constexpr int stencil_radius = 6;

/// All arrays of one grid level (allocated once; the kernels below never allocate).
struct Level {
    Grid g;
    Deformation def;
    Field P;     ///< pressure P = p/p_h [-]
    Field H;     ///< film H = h/c [-]
    Field D;     ///< deformation D[P] [-]
    Field hgeo;  ///< Cx X^2 + Cy Y^2 [-]
    Field rho;   ///< rho_bar [-]
    Field drho;  ///< d rho_bar/dP [-]
    Field eps;   ///< rho H^3/(eta lambda) at the nodes [-]
    Field mob;   ///< rho/(eta lambda) at the nodes (eps = mob max(H, 0)^3) [-]
    Field f;     ///< FAS right-hand side of Reynolds (0 on the finest grid) [-]
    Field res;   ///< residual f - L(P) [-]
    Field phat;  ///< pressure injected from the finer grid at the start of a coarse-grid correction [-]
    Field pend;  ///< pending (Jacobi) changes during a relaxation sweep; coarse-grid correction [-]
    Field psave; ///< pressure before the coarse-grid correction (for its line search) [-]
    Field htau;  ///< FAS correction of the film equation on coarse grids: H = -Delta + hgeo + D + htau [-]
    Field squeeze_src;         ///< transient hook: history part of d(rho H)/dT (empty when steady) [-]
    double squeeze_coef = 0.0; ///< transient hook: coefficient of (rho H)_ij in d(rho H)/dT [-]
    double delta = 0.0;        ///< approach Delta [-]
    double delta_hat = 0.0;    ///< Delta injected from the finer grid [-]
    double delta_coef = 0.0;   ///< coefficient of Delta in the load equation (0 when steady) [-]
    double force_rhs = 1.0;    ///< right-hand side of the load equation (1 on the finest grid, steady) [-]
    /// K_(di, dj) for |di| <= stencil_radius, dj in {0, 1} (K_(di,-1) = K_(di,1)) [-]
    std::array<std::array<double, 2 * stencil_radius + 1>, 2> kloc{};

    Level(const Grid& grid, const Physics& phys);
    double k(int di, int dj) const { return kloc[dj < 0 ? -dj : dj][di + stencil_radius]; }
};

/// D = D[P] and H = -Delta + hgeo + D (+ htau on coarse grids) on all nodes (one FFT convolution).
void compute_film(Level& lv);

/// H = -Delta + hgeo + D (+ htau) from the stored D, without a convolution: valid while P is unchanged
/// since the last compute_film (after a change of Delta or htau only).
void update_film(Level& lv);

/// rho, d rho/dP, mob and eps at all nodes from the current P and H (eps uses max(H, 0)).
void compute_coefficients(Level& lv, const Physics& phys);

/// eps = mob max(H, 0)^3 from the stored mob: valid while P is unchanged since the last
/// compute_coefficients (after a change of H through Delta or htau only).
void update_eps(Level& lv);

/// Wedge upwind weights (c0, c1, c2) of node i: second order for i >= 2, first order at i = 1.
inline std::array<double, 3> wedge_weights(int i) {
    if (i >= 2) return {1.5, -2.0, 0.5};
    return {1.0, -1.0, 0.0};
}

/// L(P) at interior node (i, j) from the current P, H, rho, eps (Reynolds operator, no f); inline: it is
/// evaluated at every node of every residual and relaxation sweep.
inline double reynolds_operator(const Level& lv, const Physics& phys, int i, int j) {
    const int nx = lv.g.nx;
    const int c = j * nx + i;
    const double* P = lv.P.data();
    const double* eps = lv.eps.data();
    const double* H = lv.H.data();
    const double* rho = lv.rho.data();
    const double ihx2 = 1.0 / (lv.g.hx * lv.g.hx);
    const double ihy2 = phys.kappa2 / (lv.g.hy * lv.g.hy);
    const double ee = 0.5 * (eps[c] + eps[c + 1]);
    const double ew = 0.5 * (eps[c] + eps[c - 1]);
    const double en = 0.5 * (eps[c] + eps[c + nx]);
    const double es = 0.5 * (eps[c] + eps[c - nx]);
    const double pc = P[c];
    double L = ihx2 * (ee * (P[c + 1] - pc) - ew * (pc - P[c - 1])) +
               ihy2 * (en * (P[c + nx] - pc) - es * (pc - P[c - nx]));
    const auto w = wedge_weights(i);
    double q = w[0] * rho[c] * H[c] + w[1] * rho[c - 1] * H[c - 1];
    if (w[2] != 0.0) q += w[2] * rho[c - 2] * H[c - 2];
    L -= q / lv.g.hx;
    if (lv.squeeze_coef != 0.0 || lv.squeeze_src.size() != 0) {
        L -= lv.squeeze_coef * rho[c] * H[c];
        if (lv.squeeze_src.size() != 0) L -= lv.squeeze_src.data()[c];
    }
    return L;
}

/// res = f - L(P) at all interior nodes (0 on the boundary). With complementarity = true, nodes with
/// P <= 0 whose residual would lower P further get res = 0 (cavitation, P >= 0).
void compute_residual(Level& lv, const Physics& phys, bool complementarity = true);

/// (3/(2 pi)) hx hy sum of P over the interior nodes: the dimensionless load (eq 4) [-].
double load_integral(const Level& lv);

/// Residual of the load equation: force_rhs - delta_coef Delta - load_integral [-].
double load_residual(const Level& lv);

/// Mean |res| over the interior nodes (call compute_residual first) [-].
double mean_abs_residual(const Level& lv);

} // namespace ehl
