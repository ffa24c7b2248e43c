#include "bearing_sim/transient/frf.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <fftw3.h>
#include <numbers>

namespace bearing {

void WelchOptions::validate() const {
    common::require_positive("Welch sample rate", sample_rate_hz, "Hz");
    common::require_range("Welch segment length", segment, 8, 1 << 28, "samples");
    common::require_range("Welch overlap", overlap, 0.0, 0.95);
}

/// FFTW plan and aligned buffers of one real-to-complex transform of length L.
struct WelchEstimator::Fft {
    int n = 0;
    double* in = nullptr;
    fftw_complex* out = nullptr;
    fftw_plan plan = nullptr;
    explicit Fft(int length) : n(length) {
        in = static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(n)));
        out = static_cast<fftw_complex*>(
            fftw_malloc(sizeof(fftw_complex) * static_cast<std::size_t>(n / 2 + 1)));
        if (!in || !out)
            throw common::Error("Welch: cannot allocate FFT buffers of " + std::to_string(n) + " samples");
        plan = fftw_plan_dft_r2c_1d(n, in, out, FFTW_ESTIMATE);
        if (!plan)
            throw common::Error("Welch: FFTW could not plan a transform of " + std::to_string(n) +
                                " samples");
    }
    ~Fft() {
        if (plan) fftw_destroy_plan(plan);
        fftw_free(in);
        fftw_free(out);
    }
    Fft(const Fft&) = delete;
    Fft& operator=(const Fft&) = delete;
    std::complex<double> bin(int k) const { return {out[k][0], out[k][1]}; }
};

WelchEstimator::WelchEstimator(int channels, const WelchOptions& options)
    : channels_(channels), opt_(options) {
    opt_.validate();
    if (channels < 1) throw common::Error("Welch: at least one output channel is needed");
    const int L = opt_.segment;
    hop_ = std::max(1, static_cast<int>(std::lround(L * (1.0 - opt_.overlap))));
    window_.resize(static_cast<std::size_t>(L));
    window_power_ = 0.0;
    for (int i = 0; i < L; ++i) {
        const double s = std::sin(std::numbers::pi * i / L);
        window_[static_cast<std::size_t>(i)] = opt_.window == SpectralWindow::hann ? s * s : 1.0;
        window_power_ += window_[static_cast<std::size_t>(i)] * window_[static_cast<std::size_t>(i)];
    }
    buffer_.assign(static_cast<std::size_t>(channels_ + 1) * static_cast<std::size_t>(L), 0.0);
    const int bins = L / 2 + 1;
    acc_uu_ = Eigen::VectorXd::Zero(bins);
    acc_yy_ = Eigen::MatrixXd::Zero(bins, channels_);
    acc_uy_ = Eigen::MatrixXcd::Zero(bins, channels_);
    fft_ = std::make_unique<Fft>(L);
}

WelchEstimator::~WelchEstimator() = default;

void WelchEstimator::push(double u, const double* y) {
    const std::size_t L = static_cast<std::size_t>(opt_.segment);
    const std::size_t i = static_cast<std::size_t>(fill_);
    buffer_[i] = u;
    for (int c = 0; c < channels_; ++c)
        buffer_[static_cast<std::size_t>(c + 1) * L + i] = y[c];
    if (++fill_ == opt_.segment) {
        process_segment();
        // Keep the overlapping tail.
        const std::size_t keep = L - static_cast<std::size_t>(std::min(hop_, opt_.segment));
        for (int c = 0; c <= channels_; ++c) {
            double* row = buffer_.data() + static_cast<std::size_t>(c) * L;
            std::memmove(row, row + (L - keep), keep * sizeof(double));
        }
        fill_ = static_cast<int>(keep);
    }
}

void WelchEstimator::process_segment() {
    const int L = opt_.segment;
    const int bins = L / 2 + 1;
    Fft& f = *fft_;
    for (int i = 0; i < L; ++i)
        f.in[i] = window_[static_cast<std::size_t>(i)] * buffer_[static_cast<std::size_t>(i)];
    fftw_execute(f.plan);
    std::vector<std::complex<double>> U(static_cast<std::size_t>(bins));
    for (int k = 0; k < bins; ++k) {
        U[static_cast<std::size_t>(k)] = f.bin(k);
        acc_uu_(k) += std::norm(U[static_cast<std::size_t>(k)]);
    }
    for (int c = 0; c < channels_; ++c) {
        const double* row = buffer_.data() + static_cast<std::size_t>(c + 1) * static_cast<std::size_t>(L);
        for (int i = 0; i < L; ++i)
            f.in[i] = window_[static_cast<std::size_t>(i)] * row[i];
        fftw_execute(f.plan);
        for (int k = 0; k < bins; ++k) {
            const std::complex<double> Y = f.bin(k);
            acc_yy_(k, c) += std::norm(Y);
            acc_uy_(k, c) += std::conj(U[static_cast<std::size_t>(k)]) * Y;
        }
    }
    ++averages_;
}

FrfEstimate WelchEstimator::estimate() const {
    if (averages_ == 0)
        throw common::Error("Welch: no complete segment of " + std::to_string(opt_.segment) +
                            " samples was pushed (record too short)");
    const int L = opt_.segment;
    const int bins = L / 2 + 1;
    FrfEstimate e;
    e.averages = averages_;
    e.resolution_hz = opt_.sample_rate_hz / L;
    e.frequency_hz = Eigen::VectorXd::LinSpaced(bins, 0.0, (bins - 1) * e.resolution_hz);
    Eigen::VectorXd scale =
        Eigen::VectorXd::Constant(bins, 2.0 / (opt_.sample_rate_hz * window_power_ * averages_));
    scale(0) *= 0.5;
    if (L % 2 == 0) scale(bins - 1) *= 0.5;
    e.suu = acc_uu_.cwiseProduct(scale);
    e.syy = scale.asDiagonal() * acc_yy_;
    e.suy = scale.cast<std::complex<double>>().asDiagonal() * acc_uy_;
    return e;
}

Eigen::MatrixXcd FrfEstimate::h1() const {
    Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(suy.rows(), suy.cols());
    for (Eigen::Index k = 0; k < suy.rows(); ++k)
        if (suu(k) > 0.0) h.row(k) = suy.row(k) / suu(k);
    return h;
}

Eigen::MatrixXd FrfEstimate::coherence() const {
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(suy.rows(), suy.cols());
    for (Eigen::Index k = 0; k < suy.rows(); ++k)
        for (Eigen::Index c = 0; c < suy.cols(); ++c) {
            const double d = suu(k) * syy(k, c);
            if (d > 0.0) g(k, c) = std::norm(suy(k, c)) / d;
        }
    return g;
}

FrfEstimate welch_frf(const std::vector<double>& u, const Eigen::MatrixXd& y, const WelchOptions& options) {
    if (static_cast<Eigen::Index>(u.size()) != y.rows())
        throw common::Error("Welch: input has " + std::to_string(u.size()) + " samples, outputs " +
                            std::to_string(y.rows()));
    WelchEstimator w(static_cast<int>(y.cols()), options);
    std::vector<double> row(static_cast<std::size_t>(y.cols()));
    for (std::size_t i = 0; i < u.size(); ++i) {
        for (Eigen::Index c = 0; c < y.cols(); ++c)
            row[static_cast<std::size_t>(c)] = y(static_cast<Eigen::Index>(i), c);
        w.push(u[i], row.data());
    }
    return w.estimate();
}

} // namespace bearing
