#include "bearing_sim/transient/modal_damping.hpp"

#include "common/core/error.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace bearing {

namespace {
constexpr double two_pi = 2.0 * std::numbers::pi;

/// Extremum near line i0 of a least-squares cubic y ~ c0 + c1 t + c2 t^2 + c3 t^3 through the lines
/// i0 - h .. i0 + h (clipped to [lo, hi]), t in lines from i0 (a cubic follows the asymmetry of a resonance
/// curve about its extremes, which would bias a parabola fitted over a wide span). Returns the offset of the
/// stationary point of the expected kind (maximum: y'' < 0, minimum: y'' > 0) nearest to i0 inside the span,
/// and the value there; with fewer than 4 lines a parabola through 3; i0 itself if there is none.
struct Vertex {
    double offset = 0.0;
    double value = 0.0;
};
template <class Y>
Vertex fit_vertex(const Y& y, Eigen::Index i0, int h, Eigen::Index lo, Eigen::Index hi, bool maximum) {
    const Eigen::Index a = std::max(lo, i0 - h), b = std::min(hi, i0 + h);
    Vertex v{0.0, y(i0)};
    if (b - a < 2) return v;
    const int degree = b - a >= 4 ? 3 : 2;
    Eigen::MatrixXd A(b - a + 1, degree + 1);
    Eigen::VectorXd r(b - a + 1);
    for (Eigen::Index k = a; k <= b; ++k) {
        const double t = static_cast<double>(k - i0);
        double p = 1.0;
        for (int j = 0; j <= degree; ++j, p *= t)
            A(k - a, j) = p;
        r(k - a) = y(k);
    }
    Eigen::Vector4d c = Eigen::Vector4d::Zero();
    c.head(degree + 1) = A.colPivHouseholderQr().solve(r);
    // Stationary points: c1 + 2 c2 t + 3 c3 t^2 = 0.
    double roots[2];
    int nroots = 0;
    if (std::fabs(c(3)) < 1e-14 * (std::fabs(c(2)) + std::fabs(c(1)))) {
        if (c(2) != 0.0) roots[nroots++] = -c(1) / (2.0 * c(2));
    } else {
        const double disc = 4.0 * c(2) * c(2) - 12.0 * c(3) * c(1);
        if (disc >= 0.0) {
            const double sq = std::sqrt(disc);
            roots[nroots++] = (-2.0 * c(2) + sq) / (6.0 * c(3));
            roots[nroots++] = (-2.0 * c(2) - sq) / (6.0 * c(3));
        }
    }
    bool found = false;
    for (int i = 0; i < nroots; ++i) {
        const double t = roots[i];
        const double curvature = 2.0 * c(2) + 6.0 * c(3) * t;
        if ((maximum && !(curvature < 0.0)) || (!maximum && !(curvature > 0.0))) continue;
        if (!(t >= static_cast<double>(a - i0) && t <= static_cast<double>(b - i0))) continue;
        if (found && std::fabs(t) >= std::fabs(v.offset)) continue;
        v.offset = t;
        v.value = c(0) + t * (c(1) + t * (c(2) + t * c(3)));
        found = true;
    }
    return v;
}

/// Frequency [lines from k] where a least-squares line through y on k - h .. k + 1 + h crosses `level`
/// (the discrete crossing lies between k and k + 1).
template <class Y>
double fit_crossing(const Y& y, Eigen::Index k, int h, Eigen::Index lo, Eigen::Index hi, double level) {
    const Eigen::Index a = std::max(lo, k - h), b = std::min(hi, k + 1 + h);
    double st = 0, sy = 0, stt = 0, sty = 0;
    const double m = static_cast<double>(b - a + 1);
    for (Eigen::Index i = a; i <= b; ++i) {
        const double t = static_cast<double>(i - k);
        st += t;
        sy += y(i);
        stt += t * t;
        sty += t * y(i);
    }
    const double slope = (m * sty - st * sy) / (m * stt - st * st);
    const double icpt = (sy - slope * st) / m;
    const double t = slope != 0.0 ? (level - icpt) / slope : 0.5;
    return std::clamp(t, -static_cast<double>(h), 1.0 + h);
}

void append_note(std::string& note, const std::string& what) {
    note += (note.empty() ? "" : "; ") + what;
}
} // namespace

double zeta_from_real_part(double f1_hz, double f2_hz) {
    if (!(f1_hz > 0.0 && f2_hz > f1_hz))
        throw common::Error("real-part damping estimate: needs 0 < f1 < f2, got f1 = " +
                            common::format_value(f1_hz) + " Hz, f2 = " + common::format_value(f2_hz) + " Hz");
    const double r2 = (f2_hz / f1_hz) * (f2_hz / f1_hz);
    return 0.5 * (r2 - 1.0) / (r2 + 1.0);
}

namespace {

/// Running median of y over [k - h, k + h] for k in [lo, hi].
template <class Y>
std::vector<double> running_median(const Y& y, Eigen::Index lo, Eigen::Index hi, int h) {
    std::vector<double> out(static_cast<std::size_t>(hi - lo + 1)), buf;
    for (Eigen::Index k = lo; k <= hi; ++k) {
        if (h == 0) {
            out[static_cast<std::size_t>(k - lo)] = y(k);
            continue;
        }
        buf.clear();
        for (Eigen::Index i = std::max(lo, k - h); i <= std::min(hi, k + h); ++i)
            buf.push_back(y(i));
        std::nth_element(buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(buf.size() / 2), buf.end());
        out[static_cast<std::size_t>(k - lo)] = buf[buf.size() / 2];
    }
    return out;
}

/// The FRF lines of one mode's search window [lo, hi] and the two curves the estimates read.
struct ModeWindow {
    const Eigen::VectorXd& f;  ///< line frequencies [Hz]
    const Eigen::VectorXcd& Y; ///< mobility
    Eigen::Index lo = -1, hi = -1;
    double df = 0.0; ///< line spacing [Hz]
    /// |Y|^2 at line k.
    double p2(Eigen::Index k) const { return std::norm(Y(k)); }
    /// Re R = Im Y / w at line k, R = Y / (i w) the receptance.
    double re_r(Eigen::Index k) const { return Y(k).imag() / (two_pi * f(k)); }
};

/// The lines of f inside [f_nominal (1 - w), f_nominal (1 + w)] and the excitation band: sets w.lo, w.hi
/// (-1 when there is none).
void find_search_window(ModeWindow& w, double f_nominal, const FrfDampingOptions& o) {
    const double flo = std::max(f_nominal * (1.0 - o.search_width), o.band_min_hz);
    const double fhi = std::min(f_nominal * (1.0 + o.search_width), o.band_max_hz);
    for (Eigen::Index k = 0; k < w.f.size(); ++k) {
        if (w.f(k) <= 0.0 || w.f(k) < flo || w.f(k) > fhi) continue;
        if (w.lo < 0) w.lo = k;
        w.hi = k;
    }
}

/// The line of the mobility peak: the largest running median of |Y|^2 (half-width hm), then the largest raw
/// line within hm of it.
Eigen::Index locate_peak(const ModeWindow& w, int hm) {
    const auto p2 = [&w](Eigen::Index k) { return w.p2(k); };
    const std::vector<double> p2_peak = running_median(p2, w.lo, w.hi, hm);
    Eigen::Index ip0 = w.lo;
    for (Eigen::Index k = w.lo; k <= w.hi; ++k)
        if (p2_peak[static_cast<std::size_t>(k - w.lo)] > p2_peak[static_cast<std::size_t>(ip0 - w.lo)])
            ip0 = k;
    Eigen::Index ip = ip0;
    for (Eigen::Index k = std::max(w.lo, ip0 - hm); k <= std::min(w.hi, ip0 + hm); ++k)
        if (p2(k) > p2(ip)) ip = k;
    return ip;
}

/// Lines before the half-power crossings below (ka) and above (kb) the peak line ip, -1 where none.
struct Crossings {
    Eigen::Index ka = -1, kb = -1;
    bool found() const { return ka >= 0 && kb >= 0; }
};

/// Crossings of half the peak value `peak` of |Y|^2: on the running medians `med` (half-width h), then the
/// raw crossing nearest to each within the median span.
Crossings half_power_crossings(const ModeWindow& w, Eigen::Index ip, const std::vector<double>& med, int h,
                               double peak) {
    const Eigen::Index lo = w.lo, hi = w.hi;
    auto p2 = [&w](Eigen::Index k) { return w.p2(k); };
    auto p2s = [&](Eigen::Index k) { return med[static_cast<std::size_t>(k - lo)]; };
    const double half = 0.5 * peak;
    Crossings c;
    Eigen::Index ma = -1, mb = -1;
    for (Eigen::Index k = ip; k > lo; --k)
        if (p2s(k - 1) < half && p2s(k) >= half) {
            ma = k - 1;
            break;
        }
    for (Eigen::Index k = ip; k < hi; ++k)
        if (p2s(k) >= half && p2s(k + 1) < half) {
            mb = k;
            break;
        }
    auto nearest = [&](Eigen::Index m, bool lower) {
        Eigen::Index best = -1;
        for (Eigen::Index k = std::max(lo, m - h); k <= std::min(hi - 1, m + h); ++k) {
            const bool x = lower ? (p2(k) < half && p2(k + 1) >= half) : (p2(k) >= half && p2(k + 1) < half);
            if (x && (best < 0 || std::abs(k - m) < std::abs(best - m))) best = k;
        }
        return best >= 0 ? best : m;
    };
    if (ma >= 0) c.ka = nearest(ma, true);
    if (mb >= 0) c.kb = nearest(mb, false);
    return c;
}

/// Estimate 2: the peak refined by a cubic over +-15 % of the bandwidth, the half-power frequencies and
/// zeta = (f_b - f_a)/(2 f_peak), from the medians p2m of |Y|^2 (half-width hc) around the peak line ip.
void estimate_half_power(const ModeWindow& w, Eigen::Index ip, const std::vector<double>& p2m, int hc,
                         FrfDampingEstimate& e) {
    const Eigen::Index lo = w.lo, hi = w.hi;
    const double df = w.df;
    const auto p2 = [&w](Eigen::Index k) { return w.p2(k); };
    Crossings c = half_power_crossings(w, ip, p2m, hc, p2(ip));
    double peak = p2(ip);
    e.f_peak_hz = w.f(ip);
    if (c.found()) {
        const double bw = static_cast<double>(c.kb - c.ka); // lines
        const Vertex v =
            fit_vertex(p2, ip, std::max(1, static_cast<int>(std::lround(0.15 * bw))), lo, hi, true);
        e.f_peak_hz = w.f(ip) + v.offset * df;
        peak = v.value;
        c = half_power_crossings(w, ip, p2m, hc, peak);
    } else {
        const Vertex v = fit_vertex(p2, ip, 1, lo, hi, true);
        e.f_peak_hz = w.f(ip) + v.offset * df;
        peak = v.value;
    }
    if (c.found()) {
        e.fa_hz = w.f(c.ka) + fit_crossing(p2, c.ka, 0, lo, hi, 0.5 * peak) * df;
        e.fb_hz = w.f(c.kb) + fit_crossing(p2, c.kb, 0, lo, hi, 0.5 * peak) * df;
        e.zeta_half_power = (e.fb_hz - e.fa_hz) / (2.0 * e.f_peak_hz);
        e.bandwidth_lines = (e.fb_hz - e.fa_hz) / df;
    } else {
        append_note(e.note, "half-power point outside the search window");
    }
}

/// Estimate 1 (eq 22 corrected): the extremes of Re R located on its medians rrm, searched within twice the
/// half-power distances from the peak line ip when those are known, refined by cubics over 50 % of their
/// distance from the peak.
void estimate_real_part(const ModeWindow& w, Eigen::Index ip, const std::vector<double>& rrm,
                        FrfDampingEstimate& e) {
    const Eigen::Index lo = w.lo, hi = w.hi;
    const double df = w.df;
    const Eigen::VectorXd& f = w.f;
    const auto re_r = [&w](Eigen::Index k) { return w.re_r(k); };
    auto rrs = [&](Eigen::Index k) { return rrm[static_cast<std::size_t>(k - lo)]; };
    Eigen::Index rlo = lo, rhi = hi;
    if (std::isfinite(e.fa_hz) && std::isfinite(e.fb_hz)) {
        const double a = e.f_peak_hz - 2.0 * (e.f_peak_hz - e.fa_hz),
                     b = e.f_peak_hz + 2.0 * (e.fb_hz - e.f_peak_hz);
        while (rlo < ip - 1 && f(rlo) < a)
            ++rlo;
        while (rhi > ip + 1 && f(rhi) > b)
            --rhi;
        rlo = std::max(lo, rlo - 1);
        rhi = std::min(hi, rhi + 1);
    }
    Eigen::Index imax = rlo, imin = ip;
    for (Eigen::Index k = rlo; k <= ip; ++k)
        if (rrs(k) > rrs(imax)) imax = k;
    for (Eigen::Index k = ip; k <= rhi; ++k)
        if (rrs(k) < rrs(imin)) imin = k;
    if (imax == rlo || imin == rhi || imax >= imin) {
        append_note(e.note, "real-part extreme at the edge of the search window");
        return;
    }
    // Fit spans: 50 % of the distance of each extreme from the peak (the extremes are broad, ~zeta f).
    const int h1 = std::max(1, static_cast<int>(std::lround(0.5 * static_cast<double>(ip - imax))));
    const int h2 = std::max(1, static_cast<int>(std::lround(0.5 * static_cast<double>(imin - ip))));
    e.f1_hz = f(imax) + fit_vertex(re_r, imax, h1, rlo, rhi, true).offset * df;
    e.f2_hz = f(imin) + fit_vertex(re_r, imin, h2, rlo, rhi, false).offset * df;
    if (e.f2_hz > e.f1_hz && e.f1_hz > 0.0) {
        e.zeta_real_part = zeta_from_real_part(e.f1_hz, e.f2_hz);
        if (!std::isfinite(e.bandwidth_lines)) e.bandwidth_lines = (e.f2_hz - e.f1_hz) / df;
    } else {
        append_note(e.note, "real-part extremes not separated");
    }
}

/// The coherence note and the resolution verdict (half-power bandwidth of at least min_bandwidth_lines).
void judge_resolution(FrfDampingEstimate& e, const FrfDampingOptions& o) {
    if (e.coherence < o.low_coherence)
        append_note(e.note, "coherence at the peak " +
                                common::format_value(std::round(e.coherence * 1000) / 1000) + " (< " +
                                common::format_value(o.low_coherence) + ")");
    e.resolved = std::isfinite(e.zeta_half_power) && std::isfinite(e.zeta_real_part) &&
                 e.bandwidth_lines >= o.min_bandwidth_lines;
    if (!e.resolved && std::isfinite(e.bandwidth_lines) && e.bandwidth_lines < o.min_bandwidth_lines)
        append_note(e.note, "unresolved: half-power bandwidth spans " +
                                common::format_value(std::round(e.bandwidth_lines * 100) / 100) +
                                " FRF lines (< " + common::format_value(o.min_bandwidth_lines) +
                                "); the estimates are an upper bound set by the resolution");
}

} // namespace

FrfDampingEstimate estimate_frf_damping(const Eigen::VectorXd& f, const Eigen::VectorXcd& Y,
                                        const Eigen::VectorXd& coherence, double f_nominal,
                                        const FrfDampingOptions& o) {
    FrfDampingEstimate e;
    const Eigen::Index n = f.size();
    if (Y.size() != n || coherence.size() != n) throw common::Error("FRF damping: line counts differ");
    common::require_positive("nominal mode frequency", f_nominal, "Hz");
    ModeWindow w{f, Y};
    find_search_window(w, f_nominal, o);
    if (w.lo < 0 || w.hi - w.lo < 4) {
        e.note = "fewer than 5 FRF lines in the search window";
        return e;
    }
    w.df = f(1) - f(0);
    // Robust location: discrete extremes and crossings are searched on running medians, so that the narrow
    // resonance/anti-resonance pairs leaked in from lightly damped neighbours cannot be taken for the mode;
    // values and refinements use the raw lines. The peak always uses medians over ~0.2 % of f_nominal (a
    // narrow peak keeps its location: its skirts are symmetric); crossings and real-part extremes use medians
    // no wider than 1/16 of the mode's own half-power bandwidth (measured first on the raw lines).
    const int hm = std::max(0, static_cast<int>(std::lround(1e-3 * f_nominal / w.df)));
    const Eigen::Index ip = locate_peak(w, hm);
    e.coherence = coherence(ip);
    if (ip == w.lo || ip == w.hi) {
        e.note = "the mobility peak lies at the edge of the search window";
        return e;
    }
    const auto p2 = [&w](Eigen::Index k) { return w.p2(k); };
    const auto re_r = [&w](Eigen::Index k) { return w.re_r(k); };
    int hc = 0; // median half-width for crossings and extremes, from the raw bandwidth
    const Crossings raw = half_power_crossings(w, ip, running_median(p2, w.lo, w.hi, 0), 0, p2(ip));
    if (raw.found()) hc = std::min(hm, static_cast<int>((raw.kb - raw.ka) / 16));
    estimate_half_power(w, ip, running_median(p2, w.lo, w.hi, hc), hc, e);
    estimate_real_part(w, ip, running_median(re_r, w.lo, w.hi, hc), e);
    judge_resolution(e, o);
    return e;
}

std::vector<ComplexMode> complex_modes(const Eigen::MatrixXd& M, const Eigen::MatrixXd& C,
                                       const Eigen::MatrixXd& K) {
    const Eigen::Index n = M.rows();
    if (M.cols() != n || C.rows() != n || C.cols() != n || K.rows() != n || K.cols() != n)
        throw common::Error("complex modes: M, C, K must be square and of equal size");
    Eigen::LLT<Eigen::MatrixXd> llt(M);
    if (llt.info() != Eigen::Success) throw common::Error("complex modes: mass matrix not positive definite");
    // Mass-normalised, balanced state: y = L^T x (M = L L^T), z = [y; y' / w_s] with w_s^2 = |L^-1 K L^-T|,
    // so that both blocks of A are of size ~w_s and the eigenvalues carry an absolute error ~eps w_s instead
    // of ~eps w_max^2 (which would swamp the real parts of the lightly damped modes).
    const Eigen::MatrixXd Linv = llt.matrixL().solve(Eigen::MatrixXd::Identity(n, n));
    const Eigen::MatrixXd Kt = Linv * K * Linv.transpose();
    const Eigen::MatrixXd Ct = Linv * C * Linv.transpose();
    const double ws = std::sqrt(std::max(Kt.cwiseAbs().rowwise().sum().maxCoeff(), 1e-300));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n) = ws * Eigen::MatrixXd::Identity(n, n);
    A.bottomLeftCorner(n, n) = -Kt / ws;
    A.bottomRightCorner(n, n) = -Ct;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
    if (es.info() != Eigen::Success) throw common::Error("complex modes: state-space eigen-analysis failed");
    std::vector<ComplexMode> out;
    for (Eigen::Index i = 0; i < 2 * n; ++i) {
        const std::complex<double> lam = es.eigenvalues()(i);
        if (!(lam.imag() > 1e-9 * std::abs(lam))) continue;
        ComplexMode m;
        m.lambda = lam;
        m.f_hz = std::abs(lam) / two_pi;
        m.f_damped_hz = lam.imag() / two_pi;
        m.zeta = -lam.real() / std::abs(lam);
        m.shape = Linv.transpose().cast<std::complex<double>>() * es.eigenvectors().col(i).head(n);
        out.push_back(std::move(m));
    }
    std::sort(out.begin(), out.end(),
              [](const ComplexMode& a, const ComplexMode& b) { return a.f_hz < b.f_hz; });
    return out;
}

std::vector<ModeMatch> match_complex_modes(const Eigen::MatrixXd& M, const std::vector<BearingMode>& modes,
                                           const std::vector<ComplexMode>& complex) {
    std::vector<ModeMatch> out(modes.size());
    if (complex.empty()) return out;
    const Eigen::Index n = M.rows();
    Eigen::MatrixXcd Psi(n, static_cast<Eigen::Index>(complex.size()));
    for (std::size_t j = 0; j < complex.size(); ++j)
        Psi.col(static_cast<Eigen::Index>(j)) = complex[j].shape;
    const Eigen::MatrixXcd MPsi = M.cast<std::complex<double>>() * Psi;
    Eigen::VectorXd norms(Psi.cols());
    for (Eigen::Index j = 0; j < Psi.cols(); ++j)
        norms(j) = std::real(Psi.col(j).dot(MPsi.col(j)));
    for (std::size_t k = 0; k < modes.size(); ++k) {
        const Eigen::VectorXcd phi = modes[k].shape.cast<std::complex<double>>();
        for (Eigen::Index j = 0; j < Psi.cols(); ++j) {
            // conjugate-free projection phi^T M psi (phi is real).
            const double c = norms(j) > 0 ? std::norm((phi.transpose() * MPsi.col(j))(0)) / norms(j) : 0.0;
            if (c > out[k].correlation) out[k] = {static_cast<int>(j), c};
        }
    }
    return out;
}

double projected_zeta(const Eigen::MatrixXd& C, const BearingMode& mode) {
    const double w = two_pi * mode.f_hz;
    if (!(w > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    return mode.shape.dot(C * mode.shape) / (2.0 * w);
}

Eigen::VectorXd align_degenerate_modes(std::vector<BearingMode>& modes, const Eigen::VectorXd& b,
                                       double rel_tol) {
    const std::size_t m = modes.size();
    Eigen::VectorXd p(static_cast<Eigen::Index>(m));
    for (std::size_t k = 0; k < m; ++k)
        p(static_cast<Eigen::Index>(k)) = modes[k].shape.dot(b);
    for (std::size_t i = 0; i < m;) {
        std::size_t j = i + 1;
        while (j < m && modes[j].f_hz - modes[i].f_hz <= rel_tol * modes[i].f_hz)
            ++j;
        const auto g = static_cast<Eigen::Index>(j - i);
        if (g > 1) {
            const Eigen::VectorXd pg = p.segment(static_cast<Eigen::Index>(i), g);
            const double norm = pg.norm();
            if (norm > 0.0) {
                Eigen::HouseholderQR<Eigen::MatrixXd> qr(pg);
                Eigen::MatrixXd Q = qr.householderQ();
                if (Q.col(0).dot(pg) < 0.0) Q.col(0) *= -1.0;
                Eigen::MatrixXd Phi(modes[i].shape.size(), g);
                for (Eigen::Index c = 0; c < g; ++c)
                    Phi.col(c) = modes[i + static_cast<std::size_t>(c)].shape;
                const Eigen::MatrixXd rotated = Phi * Q;
                for (Eigen::Index c = 0; c < g; ++c) {
                    modes[i + static_cast<std::size_t>(c)].shape = rotated.col(c);
                    p(static_cast<Eigen::Index>(i) + c) = rotated.col(c).dot(b);
                }
            }
        }
        i = j;
    }
    return p;
}

} // namespace bearing
