#pragma once
/// Modal damping of the bearing (paper section 6.2, Table 2): three independent estimates per mode.
///
/// 1. Real part (eq 22 as corrected in docs/physics_conventions.md, Corrected equations): for a viscously
/// damped mode the receptance
///    R = 1/(w_n^2 - w^2 + 2 i zeta w_n w) has Re R extremes exactly at w1^2 = w_n^2 (1 - 2 zeta) (maximum)
///    and w2^2 = w_n^2 (1 + 2 zeta) (minimum), so 2 zeta = ((w2/w1)^2 - 1)/((w2/w1)^2 + 1), w1 < w2. The
///    measured transfer function is the mobility Y = i w R (force to velocity); its receptance R = Y/(i w)
///    is used (Re R = Im Y / w). The extremes are located on the FRF lines and refined by a least-squares
///    cubic over +-50 % of their distance from the peak (at least the three lines around each: the
///    extremes are ~zeta f wide, so the fit averages the line-to-line estimation noise, and a cubic follows
///    the asymmetric shape that would bias a parabola by ~3 %); they are searched
///    within twice the half-power distances from the peak when those are found (the extremes sit near the
///    half-power points; this keeps narrow spikes of neighbouring, lightly damped modes out), else in the
///    whole search window.
/// 2. Half-power bandwidth on |Y|: for viscous damping |Y| peaks at w_n and |Y|^2 = peak^2/2 at w_a, w_b
///    with w_b - w_a = 2 zeta w_n exactly; zeta = (f_b - f_a)/(2 f_peak). The peak is refined by a
///    least-squares cubic in |Y|^2 over +-15 % of the bandwidth, the crossings interpolated linearly between
///    the two lines around each (a wider line fit would be biased by the curvature of |Y|^2).
/// 3. Complex eigenvalues of the linearised damped system M x'' + C x' + K x = 0 (first-order state space
///    [0 I; -M^-1 K  -M^-1 C]): zeta = -Re(lambda)/|lambda|, f_n = |lambda|/(2 pi), each matched to an
///    undamped mode by the largest mass-weighted correlation of the displacement parts.
/// Robust location: the discrete peak is located on running medians over ~0.2 % of the nominal frequency, the
/// half-power crossings and real-part extremes on running medians no wider than 1/16 of the mode's own raw
/// bandwidth (values then from the raw lines nearest to them), so that the narrow resonance/anti-resonance
/// pairs that lightly damped neighbours leak into a modal coordinate (through the non-proportional damping,
/// or at twice the frequency of the undamped ball modes) are not mistaken for the mode.
/// Estimates 1 and 2 are limited by the FRF resolution: with a Hann window the peak is smeared over about
/// two lines each side, so a mode is reported as resolved only when its half-power bandwidth spans at least
/// `min_bandwidth_lines` lines.

#include "bearing_sim/model/modal.hpp"

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace bearing {

/// zeta from the frequencies of the real-part extremes, eq 22 corrected: 2 zeta = (r^2 - 1)/(r^2 + 1),
/// r = f2/f1, f1 < f2 [-]. Throws common::Error unless 0 < f1 < f2.
double zeta_from_real_part(double f1_hz, double f2_hz);

/// Frequency-domain damping estimates of one mode from its mobility.
struct FrfDampingEstimate {
    static constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    double f_peak_hz = nan;          ///< peak of |Y| [Hz]
    double zeta_real_part = nan;     ///< estimate 1 [-]
    double f1_hz = nan, f2_hz = nan; ///< maximum and minimum of Re(Y/(i w)) [Hz]
    double zeta_half_power = nan;    ///< estimate 2 [-]
    double fa_hz = nan, fb_hz = nan; ///< half-power frequencies [Hz]
    double coherence = nan;          ///< coherence at the peak line [-]
    double bandwidth_lines = nan;    ///< (f_b - f_a) / resolution [-]
    bool resolved = false;           ///< bandwidth_lines >= min_bandwidth_lines and both estimates found
    std::string note;                ///< why an estimate is missing or unresolved (empty when resolved)
};

/// Options of the frequency-domain estimates.
struct FrfDampingOptions {
    double search_width = 0.3; ///< window [f_n (1 - w), f_n (1 + w)] searched for the peak and extremes [-]
    double min_bandwidth_lines = 4.0; ///< resolution criterion [-]
    double band_min_hz = 0.0;         ///< lines below the excitation band are ignored [Hz]
    double band_max_hz = INFINITY;    ///< lines above it too [Hz]
    double low_coherence = 0.9;       ///< a note is added when the coherence at the peak is below this [-]
};

/// Estimates 1 and 2 for a mode of nominal frequency f_nominal [Hz] from the mobility Y(f) on the lines
/// f [Hz] (and its coherence, for reporting).
FrfDampingEstimate estimate_frf_damping(const Eigen::VectorXd& f_hz, const Eigen::VectorXcd& mobility,
                                        const Eigen::VectorXd& coherence, double f_nominal_hz,
                                        const FrfDampingOptions& options = {});

/// One eigenpair of the damped linear system (Im lambda > 0 of each conjugate pair).
struct ComplexMode {
    std::complex<double> lambda; ///< eigenvalue [1/s]
    double f_hz = 0.0;           ///< |lambda| / (2 pi) [Hz]
    double f_damped_hz = 0.0;    ///< Im(lambda) / (2 pi) [Hz]
    double zeta = 0.0;           ///< -Re(lambda) / |lambda| [-]
    Eigen::VectorXcd shape;      ///< displacement part of the eigenvector [-]
};

/// Oscillatory complex modes of M x'' + C x' + K x = 0 (M symmetric positive definite), ascending in f_hz.
/// Overdamped (real) eigenvalues are left out.
std::vector<ComplexMode> complex_modes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C,
                                       const Eigen::MatrixXd& K);

/// For each real mass-normalised shape phi_k, the index of the complex mode psi with the largest
/// |phi_k^T M psi|^2 / (psi^H M psi) (the share of psi along phi_k), and that share [-].
struct ModeMatch {
    int index = -1;
    double correlation = 0.0;
};
std::vector<ModeMatch> match_complex_modes(const Eigen::MatrixXd& M, const std::vector<BearingMode>& modes,
                                           const std::vector<ComplexMode>& complex);

/// zeta of each real mode from the modal projection of C: phi^T C phi / (2 omega) (exact for proportional
/// damping; a cross-check of the state-space value) [-].
double projected_zeta(const Eigen::MatrixXd& C, const BearingMode& mode);

/// Rotates each group of degenerate modes (relative frequency spread below rel_tol) inside its eigenspace
/// so that its first member carries the whole participation p = phi^T b of the force vector b and the others
/// none (the eigen-solver's basis of a pair is arbitrary); the rotation keeps the shapes mass-orthonormal.
/// Returns the participations p_k [1/sqrt(kg)] of the rotated modes.
Eigen::VectorXd align_degenerate_modes(std::vector<BearingMode>& modes, const Eigen::VectorXd& b,
                                       double rel_tol = 1e-6);

} // namespace bearing
