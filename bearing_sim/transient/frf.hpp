#pragma once
/// Welch-averaged H1 transfer functions and coherence (paper section 6.2: "transfer functions of the
/// bearing"), computed with FFTW, streaming: samples are pushed one at a time, so records of any
/// length can be analysed without storing them.
///
/// Segments of L samples, hop L (1 - overlap), window w (Hann w_i = sin^2(pi i / L), periodic, or
/// rectangular), no detrending (the inputs are zero-mean forces and velocities). Per segment the DFTs
/// U_k = sum w_i u_i e^(-2 pi i k i/L) and Y_k (FFTW's forward sign: a velocity is i omega times the
/// displacement). One-sided spectral densities, averaged over the segments:
///   S_uu = 2 <|U|^2> / (f_s sum w^2),  S_yy likewise,  S_uy = 2 <conj(U) Y> / (f_s sum w^2)
/// (factor 1 instead of 2 at DC and at the Nyquist line). H1 = S_uy / S_uu (unbiased by output noise),
/// coherence gamma^2 = |S_uy|^2 / (S_uu S_yy).

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace bearing {

/// Data window of the Welch segments.
enum class SpectralWindow { hann, rectangular };

struct WelchOptions {
    double sample_rate_hz = 0.0; ///< f_s [Hz]
    int segment = 4096;          ///< L [samples], >= 8
    double overlap = 0.5;        ///< fraction of L shared by consecutive segments [-], [0, 0.95]
    SpectralWindow window = SpectralWindow::hann;
    /// Throws common::Error naming the option when out of range.
    void validate() const;
};

/// Averaged spectra of one input and several output channels.
struct FrfEstimate {
    Eigen::VectorXd frequency_hz; ///< lines k f_s / L, k = 0 .. L/2 [Hz]
    Eigen::VectorXd suu;          ///< input auto-spectral density [u^2/Hz]
    Eigen::MatrixXd syy;          ///< output auto-spectral densities, lines x channels [y^2/Hz]
    Eigen::MatrixXcd suy;         ///< cross-spectral densities, lines x channels [u y/Hz]
    int averages = 0;             ///< segments averaged [-]
    double resolution_hz = 0.0;   ///< line spacing f_s / L [Hz]
    /// H1 = S_uy / S_uu, lines x channels [y/u] (0 where S_uu = 0).
    Eigen::MatrixXcd h1() const;
    /// gamma^2 = |S_uy|^2 / (S_uu S_yy), lines x channels [-] (0 where undefined).
    Eigen::MatrixXd coherence() const;
};

/// Streaming Welch estimator.
class WelchEstimator {
public:
    WelchEstimator(int channels, const WelchOptions& options);
    ~WelchEstimator();
    WelchEstimator(const WelchEstimator&) = delete;
    WelchEstimator& operator=(const WelchEstimator&) = delete;

    /// Adds one sample of the input u and of every output channel (y has `channels` entries).
    void push(double u, const double* y);
    /// The averaged spectra; throws common::Error if no segment is complete.
    FrfEstimate estimate() const;

private:
    struct Fft;
    int channels_ = 0;
    WelchOptions opt_;
    int hop_ = 0;
    int fill_ = 0;
    int averages_ = 0;
    std::vector<double> window_;
    double window_power_ = 0.0;  ///< sum w^2
    std::vector<double> buffer_; ///< (channels + 1) x L: input first
    Eigen::VectorXd acc_uu_;
    Eigen::MatrixXd acc_yy_;
    Eigen::MatrixXcd acc_uy_;
    std::unique_ptr<Fft> fft_;
    void process_segment();
};

/// Batch convenience: Welch H1 of the outputs y (samples x channels) to the input u.
FrfEstimate welch_frf(const std::vector<double>& u, const Eigen::MatrixXd& y, const WelchOptions& options);

} // namespace bearing
