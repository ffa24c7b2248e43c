#include "common/table/table_impedance.hpp"

#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"

#include <algorithm>

namespace common {

namespace t = common::table;

ImpedanceField::ImpedanceField(const EhlTable& table, TableRangePolicy policy) {
    if (!table.impedance) throw Error("EHL table has no impedance section (/impedance)");
    const TableImpedance& z = *table.impedance;
    w_ = z.w;
    policy.partial_stencil = true; // impedance jobs cover only part of the (kappa, L, M) axes
    const std::size_t n = table.size();
    const auto ok = static_cast<std::int32_t>(t::CaseStatus::converged);
    const auto bad = static_cast<std::int32_t>(t::CaseStatus::not_computed);
    std::size_t usable = 0;
    for (std::size_t i = 0; i < n; ++i) {
        bool all = true;
        for (std::size_t j = 0; j < w_.size(); ++j)
            all = all && z.status[z.index(i, j)] == ok && z.k[z.index(i, j)] > 0.0;
        if (all) ++usable;
    }
    if (usable == 0) throw Error("EHL table impedance section: no case has a valid k at every w");
    for (std::size_t j = 0; j < w_.size(); ++j) {
        std::vector<double> ratio(n, 0.0), C(n, 0.0);
        std::vector<std::int32_t> s_ratio(n, bad), s_C(n, bad);
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t a = z.index(i, 0), b = z.index(i, j);
            if (z.status[a] == ok && z.status[b] == ok && z.k[a] > 0.0 && z.k[b] > 0.0) {
                ratio[i] = z.k[b] / z.k[a];
                s_ratio[i] = ok;
            }
            if (z.status[b] == ok && z.C[b] > 0.0) { // C is interpolated as ln C
                C[i] = z.C[b];
                s_C[i] = ok;
            }
        }
        if (j > 0)
            ratio_.emplace_back(table, ratio, s_ratio, TableField::Kind::power,
                                "impedance k/k0 at w = " + format_value(w_[j]), policy);
        C_.emplace_back(table, C, s_C, TableField::Kind::power, "impedance C at w = " + format_value(w_[j]),
                        policy);
    }
}

bool ImpedanceField::covers(double M, double L, double kappa) const {
    constexpr unsigned tail = contact_flag_M_below_fit | contact_flag_M_above_fit;
    for (const TableField& f : ratio_) {
        if (!f.covers(M, L, kappa)) return false;
        if (f.evaluate(M, L, kappa).flags & tail) return false; // outside the computed M range
    }
    return !ratio_.empty() || !C_.empty();
}

ImpedanceSample ImpedanceField::evaluate(double M, double L, double kappa, double w) const {
    require_non_negative("impedance frequency w", w, "");
    if (!covers(M, L, kappa))
        throw Error("EHL table impedance section does not cover M = " + format_value(M) +
                    ", L = " + format_value(L) + ", kappa = " + format_value(kappa));
    ImpedanceSample out;
    auto ratio_at = [&](std::size_t j) {
        if (j == 0) return 1.0;
        const TableSample s = ratio_[j - 1].evaluate(M, L, kappa);
        out.flags |= s.flags;
        return s.value;
    };
    bool has_C = true;
    auto C_at = [&](std::size_t j) {
        if (!has_C || !C_[j].covers(M, L, kappa)) {
            has_C = false;
            return 0.0;
        }
        const TableSample s = C_[j].evaluate(M, L, kappa);
        if (s.flags & (contact_flag_M_below_fit | contact_flag_M_above_fit)) has_C = false;
        out.C_flags |= s.flags;
        return s.value;
    };
    const std::size_t last = w_.size() - 1;
    if (w >= w_[last]) {
        out.k_ratio = ratio_at(last);
        out.C = C_at(last);
        out.has_C = has_C;
        if (!has_C) out.C = 0.0;
        if (w > w_[last]) {
            out.flags |= contact_flag_impedance_w_clamped;
            out.C_flags |= contact_flag_impedance_w_clamped;
        }
        if (!has_C) out.C_flags = 0;
        return out;
    }
    const std::size_t j =
        static_cast<std::size_t>(std::upper_bound(w_.begin(), w_.end(), w) - w_.begin()) - 1;
    const double s = (w - w_[j]) / (w_[j + 1] - w_[j]);
    out.k_ratio = (1.0 - s) * ratio_at(j) + s * ratio_at(j + 1);
    out.C = (1.0 - s) * C_at(j) + s * C_at(j + 1);
    out.has_C = has_C;
    if (!has_C) {
        out.C = 0.0;
        out.C_flags = 0;
    }
    return out;
}

} // namespace common
