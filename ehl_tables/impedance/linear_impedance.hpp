#pragma once
/// Dynamic stiffness k(w) and damping C(w) of the lubricated contact from the linearised discrete EHL
/// problem in the frequency domain (docs/contact_impedance.md, "Linearised problem in the frequency
/// domain"). Around a converged steady solution (P0, H0, Delta0) the approach is Delta0 + A exp(i w T),
/// the pressure P0 + p1 exp(i w T), the film H0 + h1 exp(i w T) with h1 = -A + D[p1]; the discrete
/// Reynolds operator L of discretization.hpp (Poiseuille faces, upwind wedge, same closure) linearised:
///   L1(p1, A) - s q1 = 0 at the pressurised nodes,  q1 = drho/dP p1 H0 + rho0 h1,  s = i w,
/// p1 = 0 at the boundary and at the cavitated base nodes (P0 = 0: frozen free boundary). The force
/// amplitude I1 = (3/(2 pi)) hx hy sum p1 = A (k + i w C) (eq 8 convention, contact_impedance.hpp).
/// MPI-free, no I/O.

#include "ehl_tables/multigrid/grid.hpp"
#include "ehl_tables/steady/discretization.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <complex>
#include <string>
#include <vector>

namespace ehl {

/// The base state of the linearisation on the finest grid: P0, H0 (and D0, rho0, eps0, mob0 in lv), the
/// mobility derivative and the pressurised (unknown) nodes.
struct LinearBase {
    Physics phys;
    Level lv;               ///< P = P0, H = H0, delta = Delta0, rho, drho, mob, eps of the base
    Field dmob;             ///< d mob/dP = mob (drho/rho - d ln eta/dP) [-]
    std::vector<int> nodes; ///< flat indices j nx + i of the unknowns: interior nodes with P0 > 0
    std::vector<int> index; ///< unknown number of each node, -1 where p1 = 0 (boundary, cavitated)
    Field pm, h1, e1;       ///< kernel scratch: masked p1, h1 = -A + D[p1], eps1 [-]
    Field qr, qi;           ///< kernel scratch: q1 of the real and imaginary parts [-]

    /// From a steady solution on grid g (P0, Delta0) and its physics; film and coefficients recomputed.
    LinearBase(const Grid& g, const Physics& phys, const Field& P0, double delta0);
};

/// Real-linear part of the linearised operator: for a real pressure perturbation p1 (zero outside the
/// unknowns; values there are ignored) and approach amplitude A [-], the perturbation of the Reynolds
/// operator without squeeze term, l1 = dL(P0 + p1, Delta0 + A) (0 off the unknowns), and of the
/// squeezed mass q1 = drho/dP p1 H0 + rho0 h1 on all nodes. l1, q1: grid-sized.
void linear_reynolds(LinearBase& b, const Field& p1, double A, Field& l1, Field& q1);

/// The complex residual r = l1(p1, A) - s q1(p1, A) at the unknowns (0 elsewhere), for complex p1 = pr +
/// i pi and real A: l1 and q1 are real-linear, the A term goes with pr. s: the squeeze symbol (i w for
/// d/dT; 0 without squeeze term).
void linear_residual(LinearBase& b, const Field& pr, const Field& pi, double A, std::complex<double> s,
                     Field& rr, Field& ri);

/// Largest grid of the dense solve (points per side) [-].
inline constexpr int linear_impedance_max_grid = 65;

/// GMRES tolerance of the complex solve at w > 0: relative residual |rhs - (K0 - s S) p1| / |rhs| [-]
/// (right preconditioning by K0^-1 makes the Krylov residual the true one).
inline constexpr double linear_gmres_tol = 1e-10;

/// Input of the frequency-domain solve.
struct LinearImpedanceProblem {
    SteadyProblem steady;       ///< contact, closure, grid (<= linear_impedance_max_grid), domain
    double tol_residual = 5e-5; ///< base state: mean |Reynolds residual| [-]
    double tol_force = 1e-5;    ///< base state: |1 - (3/(2 pi)) int P| [-]
    double tol_delta = 1e-7;    ///< base state: |Delta change| per cycle [-]
    bool squeeze = true;        ///< false: quasi-static (s = 0): C = 0, k = dI/dDelta at every w
    double bdf2_dt = 0.0;       ///< > 0: s = (1.5 - 2 z^-1 + 0.5 z^-2)/dT, z = exp(i w dT), the symbol
                                ///< of the time-domain BDF2 step, in place of i w [-]
    std::vector<double> w{1.0}; ///< angular frequencies [1/unit T], >= 0 (w = 0: the quasi-static limit)
    bool gmres = true;          ///< w > 0 by GMRES preconditioned by the LU of K0; false: dense complex LU
    int gmres_restart = 60;     ///< Krylov dimension per restart cycle [-], >= 1
    int gmres_max_iterations = 600; ///< beyond it the point falls back to the dense complex LU [-], >= 1
};

/// Throws common::Error naming the first invalid field (the steady part, grid above
/// linear_impedance_max_grid, negative or non-finite w, bdf2_dt < 0, GMRES restart or limit < 1).
void validate(const LinearImpedanceProblem& p);

/// k and C at one frequency.
struct LinearImpedancePoint {
    double w = 0.0;              ///< angular frequency [1/unit T]
    double k = 0.0;              ///< Re(I1)/A [-]
    double C = 0.0;              ///< Im(I1)/(w A); at w = 0 the limit d Im(I1)/dw / A [-]
    bool converged = false;      ///< base converged and the solve finite
    std::string reason;          ///< why not, or why the dense LU replaced GMRES
    double wall_s = 0.0;         ///< factorisation and solve [s]
    int iterations = 0;          ///< GMRES iterations (0 at w = 0 and with the dense LU alone) [-]
    bool dense_fallback = false; ///< GMRES did not reach linear_gmres_tol: the dense complex LU solved it
};

/// Result of one frequency-domain solve.
struct LinearImpedanceResult {
    std::vector<LinearImpedancePoint> points; ///< one per w, in the order given
    SteadySolution steady;                    ///< the base state
    int unknowns = 0;                         ///< pressurised interior nodes [-]
    bool converged = false;                   ///< base converged and every point finite
    std::string reason;                       ///< why not
    double steady_s = 0.0;                    ///< steady solve of the base state [s]
    double assembly_s = 0.0;                  ///< matrix assembly and the real LU of K0 [s]
    double wall_s = 0.0;                      ///< total, steady solve included [s]
};

/// One steady solve, then k(w), C(w) at every w of the list from the linearised problem (K0 - s S) p1 =
/// rhs: GMRES(gmres_restart) right-preconditioned by the real LU of K0, or a dense complex LU (Eigen
/// PartialPivLU) with gmres = false or where GMRES does not converge (never throws for numerical failure;
/// throws common::Error for invalid input).
LinearImpedanceResult solve_linear_impedance(const LinearImpedanceProblem& problem);

} // namespace ehl
