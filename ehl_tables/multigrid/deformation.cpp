#include "ehl_tables/multigrid/deformation.hpp"

#include "common/core/error.hpp"
#include "common/physics/elliptic.hpp"

#include <cmath>
#include <cstring>
#include <fftw3.h>
#include <map>
#include <mutex>
#include <numbers>
#include <utility>

namespace ehl {

namespace {

/// Antiderivative of 1/sqrt(u^2 + v^2): d^2F/(du dv) = 1/r.
double antiderivative(double u, double v) {
    double f = 0.0;
    if (u != 0.0) f += u * std::asinh(v / std::fabs(u));
    if (v != 0.0) f += v * std::asinh(u / std::fabs(v));
    return f;
}

/// Process-wide FFTW plans, one set per grid size (planning is not thread safe: guarded). The convolution
/// of apply() is a 2-D real FFT split into its row and column passes, pruned to the rows that are not
/// zero (forward: the ny - 2 interior rows of P) and to the rows that are needed (inverse: the ny rows of
/// D); this is the same arithmetic as FFTW's 2-D plan (the same row and column transforms) on about
/// 3/4 of the work.
struct PlanSet {
    fftw_plan full_fwd; ///< 2-D r2c of the whole padded array (the kernel, once per Deformation)
    fftw_plan row_fwd;  ///< r2c of rows 1 .. ny-2
    fftw_plan col_fwd;  ///< forward complex transforms of every spectrum column, in place
    fftw_plan col_bwd;  ///< backward complex transforms of every spectrum column, in place
    fftw_plan row_bwd;  ///< c2r of rows 0 .. ny-1
};

std::mutex& plan_mutex() {
    static std::mutex m;
    return m;
}

/// The plans live until exit; then they and FFTW's planner state are released (so leak checkers see a
/// clean exit).
struct PlanCache {
    std::map<std::pair<int, int>, PlanSet> plans;
    ~PlanCache() {
        for (auto& [size, p] : plans)
            for (fftw_plan q : {p.full_fwd, p.row_fwd, p.col_fwd, p.col_bwd, p.row_bwd})
                fftw_destroy_plan(q);
        fftw_cleanup();
    }
};

/// Plans for the padded size s0 x s1 of an nx x ny grid (s0 = 2 (ny - 1), s1 = 2 (nx - 1)).
PlanSet get_plans(int ny, int s0, int s1, double* rin, fftw_complex* spec, double* rout) {
    static PlanCache plan_cache;
    auto& cache = plan_cache.plans;
    std::lock_guard<std::mutex> lock(plan_mutex());
    auto it = cache.find({s0, s1});
    if (it != cache.end()) return it->second;
    // Planning with FFTW_ESTIMATE does not touch the arrays; plans are executed on other arrays of the
    // same (fftw_malloc) alignment and the same row offsets through the new-array interface.
    // FFTW_MEASURE was measured to gain nothing here (257^2: 9.3 against 11.2 ms per 2-D pair, within the
    // noise of the VM) for ~1 s of planning: ESTIMATE.
    const int hc = s1 / 2 + 1;
    const int len_row[1] = {s1};
    const int len_col[1] = {s0};
    const unsigned flags = FFTW_ESTIMATE;
    PlanSet p{};
    p.full_fwd = fftw_plan_dft_r2c_2d(s0, s1, rin, spec, flags);
    p.row_fwd = fftw_plan_many_dft_r2c(1, len_row, ny - 2, rin + s1, nullptr, 1, s1, spec + hc, nullptr, 1,
                                       hc, flags);
    p.col_fwd =
        fftw_plan_many_dft(1, len_col, hc, spec, nullptr, hc, 1, spec, nullptr, hc, 1, FFTW_FORWARD, flags);
    p.col_bwd =
        fftw_plan_many_dft(1, len_col, hc, spec, nullptr, hc, 1, spec, nullptr, hc, 1, FFTW_BACKWARD, flags);
    p.row_bwd = fftw_plan_many_dft_c2r(1, len_row, ny, spec, nullptr, 1, hc, rout, nullptr, 1, s1, flags);
    if (!p.full_fwd || !p.row_fwd || !p.col_fwd || !p.col_bwd || !p.row_bwd)
        throw common::Error("FFTW planning failed for the padded size " + std::to_string(s0) + " x " +
                            std::to_string(s1));
    cache.emplace(std::make_pair(s0, s1), p);
    return p;
}

} // namespace

double kernel_rectangle_integral(double kappa, double x1, double x2, double y1, double y2) {
    const double u1 = kappa * x1, u2 = kappa * x2;
    return (antiderivative(u2, y2) - antiderivative(u1, y2) - antiderivative(u2, y1) +
            antiderivative(u1, y1)) /
           kappa;
}

Deformation::Deformation(const Grid& g, double kappa) : grid_(g), kappa_(kappa) {
    common::require_range("kappa", kappa, 1e-3, 1.0);
    scale_ = 1.0 / (std::numbers::pi * common::elliptic_ke(kappa).K);
    s0_ = 2 * (g.ny - 1);
    s1_ = 2 * (g.nx - 1);
    const std::size_t nreal = static_cast<std::size_t>(s0_) * s1_;
    const std::size_t ncplx = static_cast<std::size_t>(s0_) * (s1_ / 2 + 1);
    real_in_ = fftw_alloc_real(nreal);
    real_out_ = fftw_alloc_real(nreal);
    spec_ = reinterpret_cast<std::complex<double>*>(fftw_alloc_complex(ncplx));
    const PlanSet p = get_plans(g.ny, s0_, s1_, real_in_, reinterpret_cast<fftw_complex*>(spec_), real_out_);
    plan_row_fwd_ = p.row_fwd;
    plan_col_fwd_ = p.col_fwd;
    plan_col_bwd_ = p.col_bwd;
    plan_row_bwd_ = p.row_bwd;

    // Kernel on the periodic padded grid: offsets -(n-1)..(n-2) (offset n-1 aliases -(n-1), which only
    // couples boundary nodes, whose pressure is zero). K is even in both offsets, and a coefficient is a
    // second difference of the antiderivative at the cell corners: evaluate F once per corner
    // (di - 1/2, dj - 1/2), di, dj = 0..n.
    std::memset(real_in_, 0, nreal * sizeof(double));
    const int cx = g.nx + 1, cy = g.ny + 1;
    std::vector<double> F(static_cast<std::size_t>(cx) * cy);
    for (int b = 0; b < cy; ++b)
        for (int a = 0; a < cx; ++a)
            F[static_cast<std::size_t>(b) * cx + a] =
                antiderivative(kappa * (a - 0.5) * g.hx, (b - 0.5) * g.hy);
    auto Fq = [&](int a, int b) { return F[static_cast<std::size_t>(b) * cx + a]; };
    for (int dj = 0; dj < g.ny; ++dj)
        for (int di = 0; di < g.nx; ++di) {
            // corners (di -+ 1/2, dj -+ 1/2); F is odd in each argument, so the lower corner of
            // offset 0 is F(-1/2) = -F(1/2) (index 1 holds +1/2, index 0 holds -1/2).
            const double v =
                (Fq(di + 1, dj + 1) - Fq(di, dj + 1) - Fq(di + 1, dj) + Fq(di, dj)) / kappa * scale_;
            const int rows[2] = {dj, dj == 0 ? -1 : s0_ - dj};
            const int cols[2] = {di, di == 0 ? -1 : s1_ - di};
            for (int r : rows)
                for (int c : cols)
                    if (r >= 0 && c >= 0 && (dj < g.ny - 1 || r == dj) && (di < g.nx - 1 || c == di))
                        real_in_[static_cast<std::size_t>(r) * s1_ + c] = v;
        }
    fftw_execute_dft_r2c(p.full_fwd, real_in_, reinterpret_cast<fftw_complex*>(spec_));
    kernel_spec_.assign(spec_, spec_ + ncplx);
    const double inv = 1.0 / static_cast<double>(nreal);
    for (auto& c : kernel_spec_)
        c *= inv;
    std::memset(real_in_, 0, nreal * sizeof(double));
}

Deformation::Deformation(Deformation&& o) noexcept
    : grid_(o.grid_), kappa_(o.kappa_), scale_(o.scale_), s0_(o.s0_), s1_(o.s1_), real_in_(o.real_in_),
      real_out_(o.real_out_), spec_(o.spec_), kernel_spec_(std::move(o.kernel_spec_)),
      plan_row_fwd_(o.plan_row_fwd_), plan_col_fwd_(o.plan_col_fwd_), plan_col_bwd_(o.plan_col_bwd_),
      plan_row_bwd_(o.plan_row_bwd_) {
    o.real_in_ = o.real_out_ = nullptr;
    o.spec_ = nullptr;
}

Deformation::~Deformation() {
    if (real_in_) fftw_free(real_in_);
    if (real_out_) fftw_free(real_out_);
    if (spec_) fftw_free(spec_);
}

double Deformation::coefficient(int di, int dj) const {
    const double x = di * grid_.hx, y = dj * grid_.hy;
    return scale_ * kernel_rectangle_integral(kappa_, x - 0.5 * grid_.hx, x + 0.5 * grid_.hx,
                                              y - 0.5 * grid_.hy, y + 0.5 * grid_.hy);
}

void Deformation::apply(const double* P, double* D) {
    const int nx = grid_.nx, ny = grid_.ny;
    // Interior of P into the padded buffer; the padding and the boundary rows/columns stay zero.
    for (int j = 1; j < ny - 1; ++j) {
        double* dst = real_in_ + static_cast<std::size_t>(j) * s1_;
        const double* src = P + static_cast<std::size_t>(j) * nx;
        for (int i = 1; i < nx - 1; ++i)
            dst[i] = src[i];
    }
    // row pass over the interior rows only; the spectra of the zero rows (0 and ny-1 .. s0-1) are zero
    const std::size_t hc = static_cast<std::size_t>(s1_ / 2 + 1);
    auto* spec = reinterpret_cast<fftw_complex*>(spec_);
    fftw_execute_dft_r2c(static_cast<fftw_plan>(plan_row_fwd_), real_in_ + s1_, spec + hc);
    std::memset(static_cast<void*>(spec_), 0, hc * sizeof(fftw_complex));
    std::memset(static_cast<void*>(spec_ + (ny - 1) * hc), 0, (s0_ - ny + 1) * hc * sizeof(fftw_complex));
    fftw_execute_dft(static_cast<fftw_plan>(plan_col_fwd_), spec, spec);
    const std::size_t ncplx = static_cast<std::size_t>(s0_) * hc;
    // spectrum times kernel spectrum, written out: std::complex's operator*= guards against NaN results
    // (Annex G), which keeps the loop from vectorising; the finite products are the same
    const double* ks = reinterpret_cast<const double*>(kernel_spec_.data());
    double* sp = reinterpret_cast<double*>(spec_);
    for (std::size_t k = 0; k < ncplx; ++k) {
        const double a = sp[2 * k], b = sp[2 * k + 1], c = ks[2 * k], d = ks[2 * k + 1];
        sp[2 * k] = a * c - b * d;
        sp[2 * k + 1] = a * d + b * c;
    }
    fftw_execute_dft(static_cast<fftw_plan>(plan_col_bwd_), spec, spec);
    // inverse row pass only for the ny rows of D
    fftw_execute_dft_c2r(static_cast<fftw_plan>(plan_row_bwd_), spec, real_out_);
    for (int j = 0; j < ny; ++j) {
        const double* src = real_out_ + static_cast<std::size_t>(j) * s1_;
        double* dst = D + static_cast<std::size_t>(j) * nx;
        for (int i = 0; i < nx; ++i)
            dst[i] = src[i];
    }
}

void Deformation::apply_direct(const double* P, double* D) const {
    const int nx = grid_.nx, ny = grid_.ny;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            double s = 0.0;
            for (int jj = 1; jj < ny - 1; ++jj)
                for (int ii = 1; ii < nx - 1; ++ii)
                    s += coefficient(i - ii, j - jj) * P[jj * nx + ii];
            D[j * nx + i] = s;
        }
}

} // namespace ehl
