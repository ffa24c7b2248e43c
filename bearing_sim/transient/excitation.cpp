#include "bearing_sim/transient/excitation.hpp"

#include "common/core/error.hpp"

#include <cmath>
#include <complex>
#include <fftw3.h>
#include <memory>
#include <numbers>
#include <random>
#include <type_traits>

namespace bearing {

namespace {

/// Uniform double in (0, 1) from the 53 high bits of a 64-bit word (never 0: log(0) avoided).
double uniform_open(std::mt19937_64& g) {
    return (static_cast<double>(g() >> 11) + 0.5) * 0x1.0p-53;
}

/// A pair of independent standard normal numbers (Box-Muller).
std::complex<double> gaussian_pair(std::mt19937_64& g) {
    const double u1 = uniform_open(g), u2 = uniform_open(g);
    const double r = std::sqrt(-2.0 * std::log(u1));
    return std::polar(r, 2.0 * std::numbers::pi * u2);
}

struct PlanDeleter {
    void operator()(fftw_plan p) const { fftw_destroy_plan(p); }
};

} // namespace

std::vector<double> band_limited_random(const RandomSignalOptions& o) {
    common::require_positive("sample rate", o.sample_rate_hz, "Hz");
    if (o.samples < 4 || o.samples > 2147483647LL)
        throw common::Error("random signal: record of " + std::to_string(o.samples) +
                            " samples is out of range [4, 2^31 - 1]");
    common::require_non_negative("band_min", o.band_min_hz, "Hz");
    common::require_range("band_max", o.band_max_hz, o.band_min_hz, 0.5 * o.sample_rate_hz, "Hz");
    common::require_positive("RMS amplitude", o.rms);
    const long long n = o.samples;
    const long long bins = n / 2 + 1;
    const double df = o.sample_rate_hz / static_cast<double>(n);
    std::vector<std::complex<double>> spectrum(static_cast<std::size_t>(bins), 0.0);
    std::mt19937_64 rng(o.seed);
    long long lines = 0;
    // Draw for every line (in or out of the band) so that the sequence per line does not depend on the band.
    for (long long k = 0; k < bins; ++k) {
        const std::complex<double> z = gaussian_pair(rng);
        const double f = k * df;
        if (k == 0 || f < o.band_min_hz || f > o.band_max_hz) continue;
        // The Nyquist line of an even record is real.
        spectrum[static_cast<std::size_t>(k)] = (2 * k == n) ? std::complex<double>(z.real(), 0.0) : z;
        ++lines;
    }
    if (lines == 0)
        throw common::Error("random signal: no frequency line k f_s/N (spacing " + common::format_value(df) +
                            " Hz) lies in the band [" + common::format_value(o.band_min_hz) + ", " +
                            common::format_value(o.band_max_hz) + "] Hz");
    std::vector<double> u(static_cast<std::size_t>(n));
    {
        std::unique_ptr<std::remove_pointer_t<fftw_plan>, PlanDeleter> plan(fftw_plan_dft_c2r_1d(
            static_cast<int>(n), reinterpret_cast<fftw_complex*>(spectrum.data()), u.data(), FFTW_ESTIMATE));
        if (!plan)
            throw common::Error("random signal: FFTW could not plan a transform of " + std::to_string(n) +
                                " samples");
        fftw_execute(plan.get());
    }
    double sum2 = 0.0, mean = 0.0;
    for (double v : u)
        mean += v;
    mean /= static_cast<double>(n);
    for (double& v : u) {
        v -= mean; // zero already (no DC line); removes rounding
        sum2 += v * v;
    }
    const double scale = o.rms / std::sqrt(sum2 / static_cast<double>(n));
    for (double& v : u)
        v *= scale;
    return u;
}

SampledSignal::SampledSignal(std::vector<double> samples, double sample_rate_hz)
    : u_(std::move(samples)), fs_(sample_rate_hz) {
    common::require_positive("sample rate", fs_, "Hz");
    if (u_.empty()) throw common::Error("sampled signal: no samples");
}

double SampledSignal::at(double t) const {
    const double p = t * fs_;
    if (!(p > 0.0)) return u_.front();
    const double last = static_cast<double>(u_.size() - 1);
    if (p >= last) return u_.back();
    const auto i = static_cast<std::size_t>(p);
    const double w = p - static_cast<double>(i);
    return (1.0 - w) * u_[i] + w * u_[i + 1];
}

Eigen::VectorXd ball_force_vector(const BearingModel& model, int ball, double angle) {
    if (ball < 0 || ball >= model.balls())
        throw common::Error("excited ball " + std::to_string(ball + 1) + " is out of range [1, " +
                            std::to_string(model.balls()) + "]");
    Eigen::VectorXd b = Eigen::VectorXd::Zero(model.size());
    b(model.ball_index(ball)) = std::cos(angle);
    b(model.ball_index(ball) + 1) = std::sin(angle);
    return b;
}

Eigen::VectorXd ring_force_vector(const BearingModel& model, double theta, double angle) {
    Eigen::Matrix<double, 2, Eigen::Dynamic> psi(2, model.ring_size());
    model.ring().raceway_map(theta, 0.0, psi);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(model.size());
    b.head(model.ring_size()) = psi.transpose() * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    return b;
}

} // namespace bearing
