// Excitation, Welch H1 transfer functions and the modal damping estimators, including the
// end-to-end check: a single-DOF oscillator of known damping integrated by Newmark under the random force
// and identified by the FRF pipeline.
#include "bearing_sim/transient/excitation.hpp"
#include "bearing_sim/transient/frf.hpp"
#include "bearing_sim/transient/modal_damping.hpp"
#include "bearing_sim/transient/newmark.hpp"
#include "common/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>
#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace bearing;

namespace {
constexpr double pi = std::numbers::pi;
using cd = std::complex<double>;

/// Power of u in the DFT lines with f outside [f0, f1] over the total (direct DFT of a short record).
double out_of_band_fraction(const std::vector<double>& u, double fs, double f0, double f1) {
    const std::size_t n = u.size();
    double out = 0.0, all = 0.0;
    for (std::size_t k = 0; k <= n / 2; ++k) {
        cd s = 0.0;
        for (std::size_t i = 0; i < n; ++i)
            s += u[i] * std::polar(1.0, -2 * pi * double(k * i % n) / double(n));
        const double p = std::norm(s), f = k * fs / n;
        all += p;
        if (f < f0 || f > f1) out += p;
    }
    return out / all;
}
} // namespace

TEST(Excitation, SeededBandLimitedScaled) {
    RandomSignalOptions o{10000.0, 2000, 500.0, 1500.0, 0.3, 42};
    const std::vector<double> a = band_limited_random(o), b = band_limited_random(o);
    ASSERT_EQ(a.size(), 2000u);
    EXPECT_EQ(a, b); // same seed, same record
    o.seed = 43;
    const std::vector<double> c = band_limited_random(o);
    EXPECT_NE(a, c);
    double mean = 0.0, sq = 0.0;
    for (double v : a) {
        mean += v;
        sq += v * v;
    }
    EXPECT_NEAR(mean / a.size(), 0.0, 1e-14);
    EXPECT_NEAR(std::sqrt(sq / a.size()), 0.3, 1e-12);                 // RMS exactly the amplitude
    EXPECT_LT(out_of_band_fraction(a, 10000.0, 500.0, 1500.0), 1e-24); // nothing outside the band (rounding)
    // An empty band (lines every 5 Hz) is an error naming the band.
    o.band_min_hz = 1001.0;
    o.band_max_hz = 1004.0;
    try {
        band_limited_random(o);
        FAIL() << "empty band accepted";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("no frequency line"), std::string::npos) << e.what();
    }
}

TEST(Excitation, SampledSignalInterpolatesLinearly) {
    const SampledSignal s({0.0, 1.0, 3.0}, 10.0);
    EXPECT_DOUBLE_EQ(s.at(0.0), 0.0);
    EXPECT_DOUBLE_EQ(s.at(0.05), 0.5);
    EXPECT_DOUBLE_EQ(s.at(0.15), 2.0);
    EXPECT_DOUBLE_EQ(s.at(1.0), 3.0); // held beyond the end
}

TEST(Welch, H1OfAKnownFilterWithOutputNoise) {
    // y_i = 0.5 u_i + 0.25 u_(i-1) + noise: H1 = 0.5 + 0.25 e^(-i w / f_s) (unbiased by the output noise),
    // coherence |H|^2 S_uu / (|H|^2 S_uu + S_nn).
    const double fs = 1000.0;
    const std::size_t n = 1 << 17;
    std::mt19937_64 g(7);
    std::normal_distribution<double> N(0.0, 1.0);
    std::vector<double> u(n);
    for (double& v : u)
        v = N(g);
    Eigen::MatrixXd y(n, 2);
    for (std::size_t i = 0; i < n; ++i) {
        const double clean = 0.5 * u[i] + (i ? 0.25 * u[i - 1] : 0.0);
        y(i, 0) = clean;
        y(i, 1) = clean + 0.5 * N(g);
    }
    WelchOptions o{fs, 1024, 0.5, SpectralWindow::hann};
    const FrfEstimate e = welch_frf(u, y, o);
    EXPECT_EQ(e.averages, static_cast<int>((n - 1024) / 512 + 1));
    const Eigen::MatrixXcd H = e.h1();
    const Eigen::MatrixXd G = e.coherence();
    // Random errors (Bendat & Piersol): |H1 - H|/|H| ~ sqrt(1 - g2)/(|g| sqrt(2 n_d)), coherence
    // ~ sqrt(2) |g| (1 - g2)/sqrt(n_d), with n_d ~ averages / 1.1 independent averages (Hann, 50 % overlap).
    // Every line within 4 of those (511 lines: a 4-sigma excursion is unlikely, 5-sigma essentially never).
    const double nd = e.averages / 1.1;
    double worst0 = 0.0, worst1 = 0.0, worst_coh = 0.0;
    for (Eigen::Index k = 1; k + 1 < e.frequency_hz.size(); ++k) {
        const cd h = 0.5 + 0.25 * std::polar(1.0, -2 * pi * e.frequency_hz(k) / fs);
        const double g2 = std::norm(h) / (std::norm(h) + 0.25);
        const double eh = std::sqrt(1 - g2) / (std::sqrt(g2) * std::sqrt(2 * nd));
        const double eg = std::sqrt(2.0) * std::sqrt(g2) * (1 - g2) / std::sqrt(nd);
        worst0 = std::max(worst0, std::abs(H(k, 0) - h) / std::abs(h));
        worst1 = std::max(worst1, std::abs(H(k, 1) - h) / std::abs(h) / eh);
        worst_coh = std::max(worst_coh, std::fabs(G(k, 1) - g2) / eg);
        EXPECT_GT(G(k, 0), 0.999);
    }
    EXPECT_LT(worst0, 2e-3); // noise-free channel: window leakage of the one-sample delay only
    EXPECT_LT(worst1, 5.0);  // in units of the expected random error
    EXPECT_LT(worst_coh, 5.0);
    // Parseval: the integral of S_uu is the variance (1).
    const double var = e.suu.sum() * e.resolution_hz;
    EXPECT_NEAR(var, 1.0, 0.02);
}

TEST(ModalDamping, Eq22IsExactForAViscousReceptance) {
    for (const double zeta : {0.001, 0.02, 0.06, 0.15}) {
        const double wn = 2 * pi * 1000.0;
        // Exact extremes of Re R: w1^2 = wn^2 (1 - 2 zeta), w2^2 = wn^2 (1 + 2 zeta).
        const double f1 = 1000.0 * std::sqrt(1 - 2 * zeta), f2 = 1000.0 * std::sqrt(1 + 2 * zeta);
        EXPECT_NEAR(zeta_from_real_part(f1, f2), zeta, 1e-12 * zeta);
        auto re = [&](double f) {
            const double w = 2 * pi * f;
            return (1.0 / cd(wn * wn - w * w, 2 * zeta * wn * w)).real();
        };
        const double h = 1e-4;
        EXPECT_GT(re(f1), re(f1 - h));
        EXPECT_GT(re(f1), re(f1 + h));
        EXPECT_LT(re(f2), re(f2 - h));
        EXPECT_LT(re(f2), re(f2 + h));
    }
    EXPECT_THROW(zeta_from_real_part(100.0, 90.0), common::Error);
}

TEST(ModalDamping, FrequencyDomainEstimatesOnAnAnalyticMobility) {
    // Y = i w / (wn^2 - w^2 + 2 i zeta wn w) on lines 0.5 Hz apart: both estimates to the line resolution.
    const double fn = 1000.0, zeta = 0.02, wn = 2 * pi * fn;
    const int lines = 4001;
    Eigen::VectorXd f(lines), coh = Eigen::VectorXd::Ones(lines);
    Eigen::VectorXcd Y(lines);
    for (int k = 0; k < lines; ++k) {
        f(k) = 0.5 * k;
        const double w = 2 * pi * f(k);
        Y(k) = cd(0, w) / cd(wn * wn - w * w, 2 * zeta * wn * w);
    }
    const FrfDampingEstimate e = estimate_frf_damping(f, Y, coh, 1010.0);
    EXPECT_TRUE(e.resolved) << e.note;
    EXPECT_NEAR(e.f_peak_hz, fn, 0.05);
    EXPECT_NEAR(e.zeta_real_part, zeta, 1e-3 * zeta);
    EXPECT_NEAR(e.zeta_half_power, zeta, 1e-3 * zeta);
    EXPECT_NEAR(e.f1_hz, fn * std::sqrt(1 - 2 * zeta), 0.05);
    EXPECT_NEAR(e.f2_hz, fn * std::sqrt(1 + 2 * zeta), 0.05);
    // A bandwidth of one line is flagged as unresolved.
    Eigen::VectorXd fc = 40.0 * Eigen::VectorXd::LinSpaced(51, 0, 50);
    Eigen::VectorXcd Yc(51);
    for (int k = 0; k < 51; ++k) {
        const double w = 2 * pi * fc(k);
        Yc(k) = cd(0, w) / cd(wn * wn - w * w, 2 * 0.01 * wn * w);
    }
    const FrfDampingEstimate u = estimate_frf_damping(fc, Yc, Eigen::VectorXd::Ones(51), 1000.0);
    EXPECT_FALSE(u.resolved);
    EXPECT_NE(u.note.find("unresolved"), std::string::npos) << u.note;
}

TEST(ModalDamping, ComplexModesProjectionAndPairAlignment) {
    // Two DOF with proportional damping C = a M + b K: state-space zeta = a/(2 w) + b w/2 = projection.
    Eigen::MatrixXd M(2, 2), K(2, 2);
    M << 2, 0, 0, 1;
    K << 3e6, -1e6, -1e6, 1e6;
    const Eigen::MatrixXd C = 10.0 * M + 2e-5 * K;
    const std::vector<ComplexMode> cm = complex_modes(M, C, K);
    ASSERT_EQ(cm.size(), 2u);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M);
    std::vector<BearingMode> modes(2);
    for (int i = 0; i < 2; ++i) {
        const double w = std::sqrt(es.eigenvalues()(i));
        modes[i].f_hz = w / (2 * pi);
        modes[i].shape = es.eigenvectors().col(i);
        EXPECT_NEAR(cm[i].f_hz, modes[i].f_hz, 1e-9 * modes[i].f_hz);
        EXPECT_NEAR(cm[i].zeta, 10.0 / (2 * w) + 2e-5 * w / 2, 1e-10);
        EXPECT_NEAR(projected_zeta(C, modes[i]), cm[i].zeta, 1e-10);
    }
    const auto match = match_complex_modes(M, modes, cm);
    EXPECT_EQ(match[0].index, 0);
    EXPECT_EQ(match[1].index, 1);
    EXPECT_NEAR(match[0].correlation, 1.0, 1e-9);
    // Degenerate pair (equal frequencies): rotated so that the first carries all the participation.
    std::vector<BearingMode> pair(2);
    pair[0].f_hz = pair[1].f_hz = 100.0;
    pair[0].shape = Eigen::Vector2d(1, 0) / std::sqrt(2.0);
    pair[1].shape = Eigen::Vector2d(0, 1);
    const Eigen::VectorXd b = Eigen::Vector2d(0.3, -0.7);
    const Eigen::VectorXd p = align_degenerate_modes(pair, b);
    EXPECT_NEAR(p(1), 0.0, 1e-15);
    EXPECT_NEAR(p(0), std::hypot(0.3 / std::sqrt(2.0), 0.7), 1e-15);
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
            EXPECT_NEAR(pair[i].shape.dot(M * pair[j].shape), i == j ? 1.0 : 0.0, 1e-14);
}

TEST(FrfPipeline, SdofDampingRecoveredWithin2Percent) {
    // m x'' + c x' + k x = u(t): f_n = 1 kHz, zeta = 0.02 (0.05). Band-limited random force, Newmark with
    // 8 steps per sample, Welch H1 of the velocity, real-part (eq 22) and half-power estimates.
    for (const double zeta : {0.02, 0.05}) {
        const double fn = 1000.0, m = 0.5, wn = 2 * pi * fn, k = m * wn * wn, c = 2 * zeta * m * wn;
        const double fs = 20000.0;
        const long long samples = 400000; // 20 s: 47 averages, H1 noise ~0.5 % per line (coherence ~0.999)
        const std::vector<double> u = band_limited_random({fs, samples, 50.0, 5000.0, 1.0, 11});
        const SampledSignal sig(u, fs);
        LinearDynamicSystem sys(Eigen::MatrixXd::Constant(1, 1, m), Eigen::MatrixXd::Constant(1, 1, c),
                                Eigen::MatrixXd::Constant(1, 1, k),
                                [&](double t, Eigen::VectorXd& f) { f(0) = sig.at(t); });
        NewmarkOptions o;
        const int substeps = 8;
        o.dt = 1.0 / (fs * substeps);
        NewmarkIntegrator nm(sys, o);
        nm.initialize(0.0, Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(1));
        WelchEstimator w(1, {fs, 16384, 0.5, SpectralWindow::hann});
        for (long long i = 0; i < samples; ++i) {
            if (i > 0) nm.advance(substeps);
            const double v = nm.state().v(0);
            w.push(u[static_cast<std::size_t>(i)], &v);
        }
        const FrfEstimate e = w.estimate();
        // Modal mobility of the mass-normalised SDOF: phi = 1/sqrt(m), participation 1/sqrt(m), so
        // Y = H1 * m (H1 = velocity / force).
        const Eigen::VectorXcd Y = e.h1().col(0) * m;
        const FrfDampingEstimate d = estimate_frf_damping(e.frequency_hz, Y, e.coherence().col(0), fn);
        std::printf(
            "[ info ] SDOF zeta = %.3f: real part %.5f, half power %.5f (f_peak %.2f Hz, %d averages)\n",
            zeta, d.zeta_real_part, d.zeta_half_power, d.f_peak_hz, e.averages);
        EXPECT_TRUE(d.resolved) << d.note;
        EXPECT_NEAR(d.zeta_real_part, zeta, 0.02 * zeta);
        EXPECT_NEAR(d.zeta_half_power, zeta, 0.02 * zeta);
        EXPECT_NEAR(d.f_peak_hz, fn, 0.005 * fn);
        const auto cm =
            complex_modes(sys.mass(), Eigen::MatrixXd::Constant(1, 1, c), Eigen::MatrixXd::Constant(1, 1, k));
        ASSERT_EQ(cm.size(), 1u);
        EXPECT_NEAR(cm[0].zeta, zeta, 1e-12);
    }
}
