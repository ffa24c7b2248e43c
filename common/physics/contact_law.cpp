#include "common/physics/contact_law.hpp"

#include "common/core/error.hpp"
#include "common/physics/ehl_spring.hpp"
#include "common/physics/moes.hpp"

#include <cmath>
#include <utility>

namespace common {

std::string describe_contact_flags(unsigned flags) {
    static const std::pair<unsigned, const char*> phrases[] = {
        {contact_flag_M_below_fit, "M below the fitted/tabulated range: power law continued"},
        {contact_flag_M_above_fit, "M above the fitted/tabulated range: power-law tail towards Hertz"},
        {contact_flag_damping_noncircular, "damping from eq 11 (a kappa = 1 fit) at kappa < 1"},
        {contact_flag_dry_no_speed, "u_s = 0: dry Hertz"},
        {contact_flag_damping_fallback, "damping from eq 11: no valid table value"},
        {contact_flag_table_gap, "Delta_inf: a failed table case bridged"},
        {contact_flag_damping_tail, "table damping beyond its M range: power-law tail"},
        {contact_flag_damping_gap, "table damping: a failed case bridged"},
        {contact_flag_impedance_w_clamped, "impedance: w above the tabulated range, last node used"},
        {contact_flag_impedance_static, "impedance: not tabulated here, static stiffness used"},
        {contact_flag_impedance_damping_constant, "impedance: no C(w) here, contact.damping used"},
    };
    std::string out;
    for (const auto& [bit, text] : phrases)
        if (flags & bit) out += (out.empty() ? "" : "; ") + std::string(text);
    return out;
}

ContactResponse DryHertzLaw::evaluate(double delta, double delta_rate, double u_s) const {
    require_finite("approach", delta, "m");
    require_finite("approach rate", delta_rate, "m/s");
    require_non_negative("u_s", u_s, "m/s");
    ContactResponse r;
    if (delta > 0.0) {
        const double sq = std::sqrt(delta);
        r.force = g_.k_hertz * delta * sq;
        r.stiffness = 1.5 * g_.k_hertz * sq;
    }
    return r;
}

double DryHertzLaw::approach_from_load(double load, double u_s) const {
    require_non_negative("u_s", u_s, "m/s");
    return hertz_approach_from_load(g_, load);
}

EhlFitLaw::EhlFitLaw(const HertzGeometry& g, const Lubricant& lub, DampingModel damping)
    : g_(g), lub_(lub), damping_(damping) {
    validate(lub_);
    require_range("kappa", g_.kappa, fit_domain.kappa_min * (1.0 - 1e-9), fit_domain.kappa_max);
}

namespace {

unsigned m_flags(double M) {
    if (M < fit_domain.M_min) return contact_flag_M_below_fit;
    if (M > fit_domain.M_max) return contact_flag_M_above_fit;
    return contact_flag_none;
}

} // namespace

std::optional<ContactResponse> dry_without_speed(const HertzGeometry& g, double delta, double delta_rate,
                                                 double u_s) {
    require_finite("approach", delta, "m");
    require_finite("approach rate", delta_rate, "m/s");
    require_non_negative("u_s", u_s, "m/s");
    if (u_s != 0.0) return std::nullopt;
    ContactResponse r = DryHertzLaw(g).evaluate(delta, delta_rate, u_s);
    r.flags |= contact_flag_dry_no_speed;
    return r;
}

ContactResponse EhlFitLaw::evaluate(double delta, double delta_rate, double u_s) const {
    if (const auto dry = dry_without_speed(g_, delta, delta_rate, u_s)) return *dry;
    const MoesParameters unit = moes_parameters(1.0, g_.e_prime, g_.Rx, lub_.eta0, lub_.alpha, u_s);
    const double L = unit.L;
    require_range("L", L, fit_domain.L_min, fit_domain.L_max);
    const double kappa = g_.kappa;
    auto source = [&](double M) {
        const DeltaInf d = delta_inf_fit(M, L, kappa, MRange::power_law);
        return DeltaInfSample{d.value, d.dlnM};
    };
    const SpringSolution s = solve_ehl_spring(delta, unit.M, g_.k_hertz, source);
    ContactResponse r;
    r.force = s.force;
    r.stiffness = s.stiffness;
    r.M = s.M;
    r.L = L;
    r.flags = m_flags(s.M);
    if (damping_ == DampingModel::eq11_fit) {
        const Eq11Damping C = eq11_damping(s.M, L, MRange::power_law);
        r.damping = damping_dimensional(g_, s.force, u_s, C.value);
        if (kappa < 1.0) r.flags |= contact_flag_damping_noncircular;
    }
    return r;
}

double EhlFitLaw::approach_from_load(double load, double u_s) const {
    require_positive("load", load, "N");
    require_non_negative("u_s", u_s, "m/s");
    const double c = hertz_approach_from_load(g_, load);
    if (u_s == 0.0) return c;
    const MoesParameters mp = moes_parameters(load, g_.e_prime, g_.Rx, lub_.eta0, lub_.alpha, u_s);
    return delta_inf_fit(mp.M, mp.L, g_.kappa, MRange::power_law).value * c;
}

DimensionlessSpring ehl_fit_dimensionless_force(double Delta, double M, double L, double kappa,
                                                MRange policy) {
    require_positive("M", M);
    auto source = [&](double m) {
        const DeltaInf d = delta_inf_fit(m, L, kappa, policy);
        return DeltaInfSample{d.value, d.dlnM};
    };
    const SpringSolution s = solve_ehl_spring(Delta, M, 1.0, source);
    return {s.force, s.stiffness};
}

} // namespace common
