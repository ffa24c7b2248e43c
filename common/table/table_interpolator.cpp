#include "common/table/table_interpolator.hpp"

#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"
#include "common/table/interpolation.hpp"

#include <cassert>
#include <cmath>
#include <span>

namespace common {

namespace {
constexpr std::int32_t ok_status = static_cast<std::int32_t>(table::CaseStatus::converged);

/// A value in the interpolation space (ln C) with its d/d ln M.
struct SpaceValue {
    double y = 0.0;
    double dy = 0.0;
    unsigned flags = 0;
};

/// Cubic Hermite interpolation along one axis x at t from the usable nodes near t: the two nodes bracketing
/// t are required (one if t is on a node); the outer neighbours j - 1 and j + 2 are used when usable, else
/// the slope there is one-sided. at(i, v) evaluates node i and returns false where it is unusable.
template <class At>
bool along_axis(const std::vector<double>& x, double t, At&& at, SpaceValue& out) {
    const std::size_t n = x.size();
    if (n == 1) return at(0, out);
    const std::size_t j = static_cast<std::size_t>(find_interval(x, t));
    if (t == x[j]) return at(j, out);
    if (t == x[j + 1]) return at(j + 1, out);
    SpaceValue v[4]; // v[k] is node j - 1 + k
    if (!at(j, v[1]) || !at(j + 1, v[2])) return false;
    const bool lower = j >= 1 && at(j - 1, v[0]);
    const bool upper = j + 2 < n && at(j + 2, v[3]);
    const std::size_t k0 = lower ? 0 : 1, k1 = upper ? 3 : 2;
    double sub[4];
    for (std::size_t k = k0; k <= k1; ++k)
        sub[k - k0] = x[j + k - 1];
    const HermiteWeights w = hermite_weights(std::span<const double>(sub, k1 - k0 + 1), t);
    out = {};
    for (int m = 0; m < w.count; ++m) {
        const SpaceValue& vm = v[k0 + static_cast<std::size_t>(w.first + m)];
        out.y += w.w[m] * vm.y;
        out.dy += w.w[m] * vm.dy;
        if (w.w[m] != 0.0) out.flags |= vm.flags;
    }
    return true;
}
} // namespace

TableField::TableField(const EhlTable& t, const std::vector<double>& values,
                       const std::vector<std::int32_t>& status, Kind kind, std::string name,
                       TableRangePolicy policy)
    : kind_(kind), name_(std::move(name)), policy_(policy) {
    if (policy_.partial_stencil && kind_ != Kind::power)
        throw Error("table field " + name_ + ": the partial stencil applies to positive (power) fields only");
    if (values.size() != t.size() || status.size() != t.size())
        throw Error("table field " + name_ + ": size does not match the axes");
    for (double m : t.M())
        lnM_.push_back(std::log(m));
    L_ = t.L();
    for (double k : t.kappa())
        lnk_.push_back(std::log(k));
    lines_.resize(t.kappa().size() * t.L().size());
    for (std::size_t ik = 0; ik < t.kappa().size(); ++ik)
        for (std::size_t iL = 0; iL < t.L().size(); ++iL) {
            Line& ln = lines_[ik * t.L().size() + iL];
            set_values(ln, t, values, status, ik, iL);
            set_slopes(ln);
            set_tails(ln);
        }
}

void TableField::set_values(Line& ln, const EhlTable& t, const std::vector<double>& values,
                            const std::vector<std::int32_t>& status, std::size_t ik, std::size_t iL) const {
    const std::size_t nM = t.M().size();
    ln.y.resize(nM);
    ln.slope.assign(nM, 0.0);
    ln.valid.assign(nM, 0);
    ln.log1m = kind_ == Kind::approach;
    for (std::size_t m = 0; m < nM; ++m) {
        const std::size_t i = t.index(ik, iL, m);
        ln.valid[m] = status[i] == ok_status && std::isfinite(values[i]);
        if (ln.valid[m] && kind_ == Kind::approach && !(values[i] < 1.0)) ln.log1m = false;
    }
    for (std::size_t m = 0; m < nM; ++m) {
        const double v = values[t.index(ik, iL, m)];
        if (kind_ == Kind::power) {
            ln.valid[m] = ln.valid[m] && v > 0.0;
            ln.y[m] = ln.valid[m] ? std::log(v) : 0.0;
        } else if (ln.log1m) {
            ln.y[m] = ln.valid[m] ? std::log(1.0 - v) : 0.0;
        } else {
            ln.y[m] = ln.valid[m] ? v : 0.0;
        }
    }
}

void TableField::set_slopes(Line& ln) const {
    const std::size_t nM = lnM_.size();
    ln.bridged.assign(nM, 0);
    for (std::size_t m = 1; m + 1 < nM; ++m)
        ln.bridged[m] = !ln.valid[m] && ln.valid[m - 1] && ln.valid[m + 1];
    std::size_t a = 0;
    while (a < nM) {
        if (!ln.valid[a]) {
            ++a;
            continue;
        }
        std::vector<std::size_t> idx{a};
        std::size_t b = a;
        while (b + 1 < nM && (ln.valid[b + 1] || ln.bridged[b + 1])) {
            ++b;
            if (ln.valid[b]) idx.push_back(b);
        }
        if (idx.size() >= 2) {
            std::vector<double> x, y, d(idx.size());
            for (std::size_t i : idx) {
                x.push_back(lnM_[i]);
                y.push_back(ln.y[i]);
            }
            pchip_slopes(x, y, d);
            for (std::size_t k = 0; k < idx.size(); ++k)
                ln.slope[idx[k]] = d[k];
        }
        a = b + 1;
    }
}

void TableField::set_tails(Line& ln) const {
    const std::size_t nM = lnM_.size();
    auto tail = [&](std::size_t i0, std::size_t i1, double& ta, double& tb) {
        if (nM < 2 || !ln.valid[i0] || !ln.valid[i1]) return false;
        double y0 = ln.y[i0], y1 = ln.y[i1];
        if (kind_ == Kind::approach && !ln.log1m) {
            if (!(y0 < 1.0 && y1 < 1.0)) return false;
            y0 = std::log(1.0 - y0);
            y1 = std::log(1.0 - y1);
        }
        tb = (y1 - y0) / (lnM_[i1] - lnM_[i0]);
        ta = y1 - tb * lnM_[i1];
        return std::isfinite(ta) && std::isfinite(tb);
    };
    ln.first = 0;
    while (ln.first + 1 < nM && !ln.valid[ln.first])
        ++ln.first;
    ln.last = nM - 1;
    while (ln.last > 0 && !ln.valid[ln.last])
        --ln.last;
    if (nM >= 2 && ln.last > ln.first) {
        const std::size_t a = ln.first, b = ln.last;
        ln.upper_ok = tail(b - 1, b, ln.upper_a, ln.upper_b);
        ln.lower_ok = tail(a + 1, a, ln.lower_a, ln.lower_b);
        // Matching end slopes make the join C1.
        const bool linear_y = kind_ == Kind::approach && !ln.log1m;
        if (ln.upper_ok) ln.slope[b] = linear_y ? -ln.upper_b * (1.0 - ln.y[b]) : ln.upper_b;
        if (ln.lower_ok) ln.slope[a] = linear_y ? -ln.lower_b * (1.0 - ln.y[a]) : ln.lower_b;
    }
}

TableField::LineSample TableField::line_value(const Line& ln, double lnM, bool& ok) const {
    LineSample s;
    const std::size_t nM = lnM_.size();
    auto from_tail = [&](double a, double b) {
        s.y = a + b * lnM;
        s.dy = b;
        s.log = true;
    };
    if (nM == 1 || lnM > lnM_[ln.last]) {
        if (!ln.upper_ok) {
            ok = false;
            return s;
        }
        from_tail(ln.upper_a, ln.upper_b);
        s.flags |= contact_flag_M_above_fit;
        return s;
    }
    if (lnM < lnM_[ln.first]) {
        if (!ln.lower_ok) {
            ok = false;
            return s;
        }
        from_tail(ln.lower_a, ln.lower_b);
        s.flags |= contact_flag_M_below_fit;
        return s;
    }
    const int j = find_interval(lnM_, lnM);
    int j0 = j, j1 = j + 1;
    if (!ln.valid[j0] && ln.bridged[j0]) {
        --j0;
        s.flags |= contact_flag_table_gap;
    }
    if (!ln.valid[j1] && ln.bridged[j1]) {
        ++j1;
        s.flags |= contact_flag_table_gap;
    }
    if (!ln.valid[j0] || !ln.valid[j1]) {
        ok = false;
        return s;
    }
    const HermiteSample h =
        hermite_segment(lnM_[j0], lnM_[j1], ln.y[j0], ln.y[j1], ln.slope[j0], ln.slope[j1], lnM);
    s.y = h.value;
    s.dy = h.derivative;
    s.log = kind_ == Kind::power || ln.log1m;
    return s;
}

TableSample TableField::to_value(const LineSample& s) const {
    TableSample v;
    v.flags = s.flags;
    if (!s.log) {
        v.value = s.y;
        v.dlnM = s.dy;
    } else if (kind_ == Kind::power) {
        v.value = std::exp(s.y);
        v.dlnM = s.dy * v.value;
    } else {
        const double pm = std::exp(s.y);
        v.value = 1.0 - pm;
        v.dlnM = -s.dy * pm;
    }
    return v;
}

TableSample TableField::evaluate_impl(double M, double L, double kappa, bool* ok_out) const {
    require_positive("M", M);
    require_finite("L", L);
    require_positive("kappa", kappa);
    const bool strict = ok_out == nullptr;
    auto range = [&](const char* name, double v, double lo, double hi, bool clamp) {
        const double tol = 1e-9 * std::max(1.0, std::fabs(hi));
        if (v < lo - tol || v > hi + tol) {
            if (!clamp) require_range(std::string(name) + " (table " + name_ + " range)", v, lo, hi);
        }
        return std::min(std::max(v, lo), hi);
    };
    const double Lc = range("L", L, L_.front(), L_.back(), policy_.clamp_L);
    const double lnk =
        std::log(range("kappa", kappa, std::exp(lnk_.front()), std::exp(lnk_.back()), policy_.clamp_kappa));
    if (policy_.partial_stencil) return evaluate_partial(M, Lc, lnk, ok_out);
    const HermiteWeights wL = hermite_weights(L_, Lc);
    const HermiteWeights wk = hermite_weights(lnk_, lnk);
    const double lnM = std::log(M);
    TableSample out;
    // Combine the lines across L and kappa in the transformed space (ln C; ln(1 - Delta_inf) when every line
    // of the stencil allows it), else on Delta_inf itself.
    struct Used {
        const Line* line;
        double w;
        std::size_t ik, iL;
    };
    Used used[16];
    int n_used = 0;
    bool all_log1m = true;
    for (int a = 0; a < wk.count; ++a) {
        for (int b = 0; b < wL.count; ++b) {
            const double w = wk.w[a] * wL.w[b];
            if (w == 0.0) continue;
            const std::size_t ik = static_cast<std::size_t>(wk.first + a);
            const std::size_t iL = static_cast<std::size_t>(wL.first + b);
            const Line& line = lines_[ik * L_.size() + iL];
            used[n_used++] = {&line, w, ik, iL};
            all_log1m = all_log1m && line.log1m;
        }
    }
    double acc = 0.0, dacc = 0.0;
    for (int u = 0; u < n_used; ++u) {
        bool ok = true;
        const LineSample s = line_value(*used[u].line, lnM, ok);
        if (!ok) {
            if (!strict) {
                *ok_out = false;
                return out;
            }
            throw Error("table " + name_ + ": no valid data near M = " + format_value(M) +
                        " on the line L = " + format_value(L_[used[u].iL]) +
                        ", kappa = " + format_value(std::exp(lnk_[used[u].ik])) +
                        " (a case there did not converge, or the M tail cannot be fitted)");
        }
        out.flags |= s.flags;
        const double w = used[u].w;
        if (kind_ == Kind::power || all_log1m) {
            // every sample is in the log space already (ln C, ln(1 - Delta_inf))
            acc += w * s.y;
            dacc += w * s.dy;
        } else {
            const TableSample v = to_value(s);
            acc += w * v.value;
            dacc += w * v.dlnM;
        }
    }
    LineSample combined; // back from the space the lines were combined in
    combined.y = acc;
    combined.dy = dacc;
    combined.log = kind_ == Kind::power || all_log1m;
    combined.flags = out.flags;
    if (ok_out) *ok_out = true;
    return to_value(combined);
}

TableSample TableField::evaluate_partial(double M, double Lc, double lnk, bool* ok_out) const {
    const double lnM = std::log(M);
    std::size_t bad_k = 0, bad_L = 0; // the last line found unusable
    auto on_line = [&](std::size_t ik, std::size_t iL, SpaceValue& v) {
        bool ok = true;
        const LineSample ls = line_value(lines_[ik * L_.size() + iL], lnM, ok);
        if (!ok) {
            bad_k = ik;
            bad_L = iL;
            return false;
        }
        assert(ls.log); // partial stencils are Kind::power only (constructor): the sample is ln C already
        v = {ls.y, ls.dy, ls.flags};
        return true;
    };
    auto at_kappa = [&](std::size_t ik, SpaceValue& v) {
        return along_axis(
            L_, Lc, [&](std::size_t iL, SpaceValue& u) { return on_line(ik, iL, u); }, v);
    };
    SpaceValue r;
    if (!along_axis(lnk_, lnk, at_kappa, r)) {
        if (ok_out) {
            *ok_out = false;
            return {};
        }
        throw Error("table " + name_ + ": no valid data near M = " + format_value(M) + " on the line L = " +
                    format_value(L_[bad_L]) + ", kappa = " + format_value(std::exp(lnk_[bad_k])) +
                    " (a case there did not converge or was not computed, or the M tail cannot be fitted)");
    }
    TableSample out;
    out.value = std::exp(r.y);
    out.dlnM = r.dy * out.value;
    out.flags = r.flags;
    if (ok_out) *ok_out = true;
    return out;
}

TableSample TableField::evaluate(double M, double L, double kappa) const {
    return evaluate_impl(M, L, kappa, nullptr);
}

bool TableField::covers(double M, double L, double kappa) const {
    bool ok = false;
    try {
        evaluate_impl(M, L, kappa, &ok);
    } catch (const Error&) {
        return false;
    }
    return ok;
}

} // namespace common
