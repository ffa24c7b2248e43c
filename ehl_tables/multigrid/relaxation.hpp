#pragma once
/// Line relaxation of the discrete Reynolds equation (Venner & Lubrecht): lines along X (the strongly
/// coupled direction for kappa <= 1), each solved as a banded system for the Newton changes of the
/// whole line. Per node the type is chosen from the ratio of the Poiseuille diagonal to the elastic
/// wedge coefficient: Gauss-Seidel where eps/h^2 dominates (inlet, outlet), Jacobi distributive
/// (change d at the node, -d/4 at its four neighbours, applied after the sweep) in the high-pressure zone.
/// The H response to a change uses the local influence coefficients K_(di, dj) (|di| <= 6, |dj| <= 1).
/// Cavitation: P >= 0 by projection, and cavitated nodes that would stay cavitated are frozen.

#include "ehl_tables/steady/discretization.hpp"

#include <vector>

namespace ehl {

/// Tuning of the relaxation.
struct RelaxParams {
    double omega_gs = 0.6; ///< under-relaxation of Gauss-Seidel changes [-]
    double omega_jd = 0.5; ///< under-relaxation of Jacobi distributive changes [-]
    double xi_threshold =
        3.0; ///< Gauss-Seidel where Poiseuille diagonal >= (xi_threshold/kappa) rho K00/hx [-]
    bool distribute_to_gs_only_jd = true; ///< Jacobi distributive changes are distributed only onto
                                          ///< Jacobi distributive neighbours (false: all four)
    bool first_order_jacobian = false;    ///< line Jacobian of the wedge from first-order upwind (the
                                          ///< residual stays second order: a defect-correction smoother)
    bool update_next_line_film = true;    ///< add the local film response of a line's Gauss-Seidel changes
                                          ///< to the next line before relaxing it
    bool gs_next_to_cavitation = true;    ///< Gauss-Seidel at nodes with a cavitated neighbour (the thin
                                          ///< outlet film of high loads would otherwise be Jacobi
                                          ///< distributive, and its pattern cut by the projection)
    double max_change = 0.5;        ///< safeguard: |Newton change| per node and sweep limited to this [-]
    double jd_diagonal_boost = 0.0; ///< Jacobi distributive rows: diagonal *= 1 + boost (regularises the
                                    ///< nearly singular smooth mode of the pure-wedge line system) [-]
};

/// The relaxation of the last fallbacks (steady strategies 4-6, the transient's last step repeat):
/// Gauss-Seidel 0.3 and Jacobi distributive 0.2, or the given factors where those are already lower.
inline RelaxParams heavily_damped(RelaxParams r) {
    r.omega_gs = r.omega_gs < 0.3 ? r.omega_gs : 0.3;
    r.omega_jd = r.omega_jd < 0.2 ? r.omega_jd : 0.2;
    return r;
}

/// Work space of the line solver (sized once for the widest line).
class LineRelaxer {
public:
    LineRelaxer(int max_nx, int max_ny);
    /// One relaxation sweep over all interior lines of the level; afterwards H and the coefficients
    /// (rho, eps) are recomputed from the new P. Returns the number of Jacobi distributive nodes.
    /// Compiled for x86-64-v3 too (see solve_band).
    int sweep(Level& lv, const Physics& phys, const RelaxParams& prm);

private:
    std::vector<unsigned char> types_; ///< node type of the level: 1 Jacobi distributive, 0 Gauss-Seidel
    std::vector<double> gs_change_;    ///< Gauss-Seidel pressure changes of the current line
    std::vector<double> band_;         ///< 7 entries per row (columns r-2 .. r+4)
    std::vector<double> rhs_;
    std::vector<double> res_;
    std::vector<unsigned char> jd_;     ///< node is Jacobi distributive
    std::vector<unsigned char> active_; ///< node takes part in the line solve
};

/// Solves the banded system (lower bandwidth 2, upper bandwidth 2, partial pivoting) in place;
/// row r of `band` holds columns r-2 .. r+4 (the last two are fill space, set to zero on entry).
/// Returns false if a pivot is zero. No allocation. Like LineRelaxer::sweep, also compiled for
/// x86-64-v3 with GCC (EHLB_CLONES_X86_64_V3: AVX2 + FMA, chosen at run time; results differ at rounding
/// level, 5-8 % faster solves).
bool solve_band(double* band, double* rhs, int m);

} // namespace ehl
