#pragma once
/// Dynamic stiffness and damping of the lubricated contact by forced oscillation: the approach is
/// prescribed, Delta(T) = Delta_inf + A sin(w T), the transient EHL solver (transient_solver.hpp) gives
/// the contact force I(T), and once the start transient has left the domain the force's first harmonic
/// defines, in the notation of eq 8 (C multiplies dDelta/dT, the spring force I(Delta)),
///   I(T) - I_mean = A (k(w) sin(w T) + w C(w) cos(w T)) + higher harmonics,
/// i.e. k(w) = dI/dDelta in phase with the motion and C(w) the damping at that frequency. For the
/// spring-damper model eq 8 with constant C this gives k = dI/dDelta of eq 10 and C at every w; the
/// measured k(w), C(w) show how far the EHL contact is from that model. A free oscillation of eq 8 at
/// Omega has the angular frequency about Omega sqrt(k), so the forced point at w stands for
/// Omega_equiv = w/sqrt(k(w)). MPI-free, no I/O.

#include "ehl_tables/transient/transient_solver.hpp"

#include <span>
#include <string>

namespace ehl {

/// Least-squares fit y(T) ~ mean + s1 sin(w T) + c1 cos(w T) + s2 sin(2 w T) + c2 cos(2 w T) over the
/// samples with T >= t_from.
struct HarmonicFit {
    double mean = 0.0; ///< constant part
    double s1 = 0.0;   ///< first harmonic, in phase with sin(w T)
    double c1 = 0.0;   ///< first harmonic, in phase with cos(w T)
    double s2 = 0.0;   ///< second harmonic sin(2 w T)
    double c2 = 0.0;   ///< second harmonic cos(2 w T)
    double rms = 0.0;  ///< rms of the residual of the fit
    int samples = 0;   ///< samples used
};

/// Throws common::Error if fewer than 6 samples have T >= t_from or w <= 0.
HarmonicFit fit_harmonics(std::span<const double> T, std::span<const double> y, double w, double t_from);

/// Per-step tolerances of the forced runs: force change per cycle and mean Reynolds residual [-]. With the
/// transient defaults (1e-5, 1e-3; 2e-6 for the force) C(w) is biased low as dT shrinks: 65^2, M 200, L 10,
/// w = 3 at dT = dX, dX/2, dX/4: 0.007693 / 0.007088 / 0.006790 (2e-6, 1e-3) against 0.007724 / 0.007144 /
/// 0.006985 (2e-7, 1e-4, observed order 1.9).
inline constexpr double impedance_tol_force = 2e-7;
inline constexpr double impedance_tol_residual = 1e-4;

/// Settings of one forced-oscillation measurement.
struct ImpedanceSettings {
    TransientProblem run;    ///< contact, grid, dt (0 = dX), tolerances, squeeze; lift, velocity 0. The
                             ///< per-step tolerances must be tight (impedance_tol_force): the iteration
                             ///< error of rho H re-enters the BDF2 history divided by dT
    double w = 1.0;          ///< angular frequency of the motion [1/unit T]
    double amplitude = 0.02; ///< A of Delta(T) = Delta_inf + A sin(w T) [-]
    int fit_periods = 2;     ///< whole periods in the fit window, after the settling time [-]
    double settle = 0.0;     ///< settling time before the window [-]; 0 = the domain's length
                             ///< x_out - x_in (a film disturbance crosses it at speed 1) plus one period
};

/// Result of one forced-oscillation measurement (Hertzian units).
struct ImpedancePoint {
    double w = 0.0;               ///< angular frequency [1/unit T]
    double amplitude = 0.0;       ///< A [-]
    double k = 0.0;               ///< dynamic stiffness: in-phase force / A [-]
    double C = 0.0;               ///< damping: quadrature force / (w A) (eq 8 convention) [-]
    double omega_equiv = 0.0;     ///< w/sqrt(k): Omega of a free oscillation at this frequency [-]
    double mean_force = 0.0;      ///< mean contact force over the window [-]
    double second_harmonic = 0.0; ///< |second harmonic| / |first harmonic| of the force (nonlinearity) [-]
    double fit_rms = 0.0;         ///< rms of the harmonic fit / |first harmonic| [-]
    double delta_inf = 0.0;       ///< equilibrium approach of this discretization [-]
    double t_from = 0.0;          ///< start of the fit window [-]
    double t_end = 0.0;           ///< end of the run [-]
    int steps = 0;                ///< time steps [-]
    double cycles_per_step = 0.0; ///< FAS cycles per step [-]
    bool converged = false;       ///< steady start and every step met the tolerances
    std::string reason;           ///< why not
    double wall_s = 0.0;          ///< [s]
};

/// Throws common::Error naming the first invalid setting (amplitude, w, fit_periods, settle, the run's
/// fields, fewer than 8 time steps per period).
void validate(const ImpedanceSettings& settings);

/// Runs the forced oscillation and fits the force (never throws for numerical failure: converged =
/// false with the reason, and k, C are NaN if the run stopped before its end; throws common::Error for
/// invalid input).
ImpedancePoint measure_impedance(const ImpedanceSettings& settings);

} // namespace ehl
