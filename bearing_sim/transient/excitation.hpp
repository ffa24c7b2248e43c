#pragma once
/// Excitation of the transient analysis (paper section 6.2: "a random force ... applied at one rolling
/// element"): a seeded band-limited random force signal and the generalised force vector it acts
/// through (one ball, or a point on the outer raceway).
///
/// The signal is synthesised in the frequency domain (FFTW, complex-to-real inverse transform of one record
/// of N samples): every DFT line k with f_k = k f_s/N inside [band_min, band_max] gets an independent
/// complex Gaussian coefficient, every other line (and DC) is zero. The force is therefore exactly
/// band-limited, Gaussian in amplitude, with a flat expected spectrum in the band, periodic over the record,
/// and scaled so that its RMS is exactly the requested amplitude. The Gaussian numbers come from
/// std::mt19937_64 (whose sequence the C++ standard fixes) through Box-Muller, so a seed gives the same
/// force on every platform.

#include "bearing_sim/model/bearing_model.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace bearing {

/// Settings of the random signal.
struct RandomSignalOptions {
    double sample_rate_hz = 0.0; ///< f_s [Hz]
    long long samples = 0;       ///< record length N [-]
    double band_min_hz = 0.0;    ///< lower band edge [Hz] (DC is always excluded)
    double band_max_hz = 0.0;    ///< upper band edge [Hz], <= f_s/2
    double rms = 1.0;            ///< RMS of the signal [signal unit, N for forces]
    std::uint64_t seed = 1;      ///< seed [-]
};

/// The band-limited random record (N samples at t_i = i / f_s). Throws common::Error on invalid options
/// or an empty band (no DFT line inside it).
std::vector<double> band_limited_random(const RandomSignalOptions& options);

/// A sampled signal u_i at t_i = i / f_s with linear interpolation in between; constant beyond the ends.
class SampledSignal {
public:
    SampledSignal(std::vector<double> samples, double sample_rate_hz);
    /// Value at time t [s].
    double at(double t) const;
    const std::vector<double>& samples() const { return u_; }
    double sample_rate_hz() const { return fs_; }

private:
    std::vector<double> u_;
    double fs_ = 0.0;
};

/// Generalised force of a unit force [1 N] on ball `ball` (0-based) in the ball's (radial, axial) plane at
/// angle `angle` [rad] from radially outward towards +z: entries (cos, sin) at the ball's (v, w) [-].
Eigen::VectorXd ball_force_vector(const BearingModel& model, int ball, double angle);

/// Generalised force of a unit point force [1 N] on the outer raceway at the groove bottom (z = 0), at
/// circumferential angle theta [rad] and direction `angle` [rad] in the (radial, axial) plane (0 =
/// radially outward, pi/2 = +z): Psi(theta, 0)^T (cos, sin) on the ring coordinates [-].
Eigen::VectorXd ring_force_vector(const BearingModel& model, double theta, double angle);

} // namespace bearing
