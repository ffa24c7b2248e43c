#include "ehl_tables/sweep/sweep_runner.hpp"

#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/transient/damping_fit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <set>
#include <sstream>

namespace ehl {

namespace t = common::table;

std::vector<CaseSpec> enumerate_cases(const SweepConfig& cfg) {
    std::vector<CaseSpec> v;
    v.reserve(cfg.cases());
    std::size_t i = 0;
    for (std::size_t ik = 0; ik < cfg.kappa.size(); ++ik)
        for (std::size_t iL = 0; iL < cfg.L.size(); ++iL)
            for (std::size_t iM = 0; iM < cfg.M.size(); ++iM) {
                v.push_back({i, ik, iL, iM, cfg.M[iM], cfg.L[iL], cfg.kappa[ik], CaseKind::stiffness, i});
                ++i;
            }
    const std::size_t nLM = cfg.L.size() * cfg.M.size();
    for (std::size_t ti : cfg.damping_cases) {
        const std::size_t ik = ti / nLM, iL = (ti % nLM) / cfg.M.size(), iM = ti % cfg.M.size();
        v.push_back({i++, ik, iL, iM, cfg.M[iM], cfg.L[iL], cfg.kappa[ik], CaseKind::damping, ti});
    }
    const std::vector<double> w = cfg.impedance.axis();
    for (std::size_t ti : cfg.impedance_cases) {
        const std::size_t ik = ti / nLM, iL = (ti % nLM) / cfg.M.size(), iM = ti % cfg.M.size();
        for (std::size_t iw = 0; iw < w.size(); ++iw)
            v.push_back(
                {i++, ik, iL, iM, cfg.M[iM], cfg.L[iL], cfg.kappa[ik], CaseKind::impedance, ti, iw, w[iw]});
    }
    return v;
}

std::vector<std::size_t> schedule_order(const SweepConfig& cfg, const std::vector<std::size_t>& pending) {
    const std::vector<CaseSpec> all = enumerate_cases(cfg);
    std::vector<std::size_t> order = pending;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        auto rank = [](CaseKind k) { return k == CaseKind::damping ? 0 : k == CaseKind::impedance ? 1 : 2; };
        if (all[a].kind != all[b].kind) return rank(all[a].kind) < rank(all[b].kind);
        if (all[a].kind == CaseKind::impedance && all[a].iw != all[b].iw) {
            if (all[a].iw == 0 || all[b].iw == 0) return all[a].iw != 0; // steady limits (cheap) last
            return all[a].iw < all[b].iw;
        }
        if (all[a].iM != all[b].iM) return all[a].iM > all[b].iM;
        return all[a].ik < all[b].ik;
    });
    return order;
}

namespace {

SteadyProblem problem_of(const SweepConfig& cfg, const CaseSpec& c) {
    SteadyProblem p = cfg.solver;
    p.M = c.M;
    p.L = c.L;
    p.kappa = c.kappa;
    p.grid = cfg.grid_for(c.M);
    p.domain.reset();
    return p;
}

std::int32_t status_code(const SteadySolution& s) {
    switch (s.status) {
    case SolveStatus::converged:
        return static_cast<std::int32_t>(t::CaseStatus::converged);
    case SolveStatus::max_cycles:
        return static_cast<std::int32_t>(t::CaseStatus::max_cycles);
    case SolveStatus::diverged:
        return static_cast<std::int32_t>(t::CaseStatus::diverged);
    case SolveStatus::invalid_input:
        return static_cast<std::int32_t>(t::CaseStatus::invalid_input);
    }
    return static_cast<std::int32_t>(t::CaseStatus::diverged);
}

void fill(CaseRecord& r, const SteadySolution& s) {
    r.status = status_code(s);
    r.delta_inf = s.delta_inf;
    r.hc = s.hc;
    r.hmin = s.hmin;
    r.pmax = s.pmax;
    r.residual = s.residual;
    r.reason = s.converged ? "" : s.reason;
}

} // namespace

namespace {

/// A damping job: C with its numerical-error estimate (damping_fit.hpp).
CaseRecord run_damping_case(const SweepConfig& cfg, const CaseSpec& spec) {
    const auto t0 = std::chrono::steady_clock::now();
    CaseRecord r;
    r.spec = spec;
    r.attempts = 1;
    const DampingSweep& d = cfg.damping;
    DampingSettings ds;
    ds.run.steady = problem_of(cfg, spec);
    if (d.grid > 0) ds.run.steady.grid = d.grid;
    ds.run.omega = d.omega;
    ds.run.lift = d.lift;
    ds.run.t_end = d.t_end;
    ds.run.dt = d.dt;
    ds.estimate_error = d.estimate_error;
    ds.refine_on_coarse_failure = d.refine_estimate;
    ds.coarse_grid = d.coarse_grid;
    ds.dt_ratio = d.dt_ratio;
    ds.flag_fraction = d.flag_fraction;
    ds.spring_points = d.spring_points;
    try {
        const DampingEstimate e = estimate_damping(ds);
        r.status = e.status;
        r.C = e.C;
        r.numerical_error = e.numerical_error;
        r.time_part = e.time_part;
        r.space_part = e.space_part;
        r.space_grid = ds.estimate_error ? e.space_run.grid : 0;
        r.fit_rms = e.fit_rms;
        r.delta_inf = e.base.delta_inf;
        r.reason = e.reason;
    } catch (const common::Error& e) { // invalid input of this case (as for the steady cases)
        r.status = static_cast<std::int32_t>(t::CaseStatus::invalid_input);
        r.reason = e.what();
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

/// An impedance job: k, C at one w by forced oscillation, or the steady limit at w = 0.
CaseRecord run_impedance_case(const SweepConfig& cfg, const CaseSpec& spec) {
    const auto t0 = std::chrono::steady_clock::now();
    CaseRecord r;
    r.spec = spec;
    r.attempts = 1;
    ImpedanceSettings st = impedance_settings(cfg, spec.M, spec.L, spec.kappa, spec.w);
    const TransientProblem& p = st.run;
    try {
        if (spec.iw == 0) {
            const LowFrequencyResponse lf = low_frequency_response(p);
            r.k = lf.k0;
            r.C = lf.C0;
            r.delta_inf = lf.delta_inf;
            r.status = static_cast<std::int32_t>(lf.converged ? t::CaseStatus::converged
                                                              : t::CaseStatus::max_cycles);
            r.reason = lf.reason;
        } else {
            const ImpedancePoint ip = measure_impedance(st);
            r.k = ip.k;
            r.C = ip.C;
            r.fit_rms = ip.fit_rms;
            r.delta_inf = ip.delta_inf;
            const bool ok = ip.converged && std::isfinite(ip.k) && std::isfinite(ip.C) && ip.k > 0;
            r.status = static_cast<std::int32_t>(ok ? t::CaseStatus::converged : t::CaseStatus::max_cycles);
            r.reason = ok ? "" : (ip.reason.empty() ? "non-finite or non-positive k" : ip.reason);
        }
        if (r.status == static_cast<std::int32_t>(t::CaseStatus::converged)) r.reason.clear();
    } catch (const common::Error& e) { // invalid input of this case (as for the steady cases)
        r.status = static_cast<std::int32_t>(t::CaseStatus::invalid_input);
        r.reason = e.what();
    }
    for (double* v : {&r.k, &r.C, &r.fit_rms, &r.delta_inf})
        if (!std::isfinite(*v)) *v = 0.0; // the journal holds finite numbers; the status says why
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

} // namespace

CaseRecord run_case(const SweepConfig& cfg, const CaseSpec& spec) {
    if (spec.kind == CaseKind::damping) return run_damping_case(cfg, spec);
    if (spec.kind == CaseKind::impedance) return run_impedance_case(cfg, spec);
    const auto t0 = std::chrono::steady_clock::now();
    CaseRecord r;
    r.spec = spec;
    r.attempts = 1;
    SteadySolution s;
    try {
        s = solve_steady(problem_of(cfg, spec));
    } catch (const common::Error& e) {
        r.status = static_cast<std::int32_t>(t::CaseStatus::invalid_input);
        r.reason = e.what();
        r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    }
    fill(r, s);
    if (!s.converged && s.status != SolveStatus::invalid_input && cfg.retry && cfg.M.size() > 1) {
        CaseSpec nb = spec;
        nb.iM = spec.iM > 0 ? spec.iM - 1 : spec.iM + 1;
        nb.M = cfg.M[nb.iM];
        const SteadySolution ns = solve_steady(problem_of(cfg, nb));
        r.attempts = 2;
        if (ns.converged) {
            const SteadySolution s2 = solve_steady(problem_of(cfg, spec), &ns);
            const std::string first = s.reason;
            fill(r, s2);
            if (!s2.converged)
                r.reason = "first attempt: " + first + "; retry from M = " + common::format_value(nb.M) +
                           ": " + s2.reason;
        } else {
            r.reason = "first attempt: " + s.reason +
                       "; retry impossible: neighbour M = " + common::format_value(nb.M) +
                       " did not converge either";
        }
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

namespace {
/// "M = .., L = .., kappa = ..: " of a failure line (the same text assemble_table writes).
std::string failure_key(const CaseSpec& c) {
    return "M = " + common::format_value(c.M) + ", L = " + common::format_value(c.L) +
           ", kappa = " + common::format_value(c.kappa) + ": ";
}
} // namespace

namespace {
/// Failure reasons of a table by case key ("<failure_key>"), from its failures text: the stiffness lines, or
/// with `damping` the lines that start with "damping: ".
std::map<std::string, std::string> failure_reasons(const std::string& failures, bool damping) {
    std::map<std::string, std::string> reasons;
    std::istringstream lines(failures);
    const std::string tag = "damping: ";
    for (std::string line; std::getline(lines, line);) {
        if (line.rfind("impedance: ", 0) == 0) continue;
        const bool is_damping = line.rfind(tag, 0) == 0;
        if (is_damping != damping) continue;
        if (damping) line = line.substr(tag.size());
        const auto colon = line.find(": ");
        const auto open = line.find(" (", colon);
        if (colon == std::string::npos || open == std::string::npos || line.back() != ')') continue;
        reasons[line.substr(0, colon + 2)] = line.substr(open + 2, line.size() - open - 3);
    }
    return reasons;
}

/// Failure reason of case c with the given status (empty if converged or not recorded).
std::string reason_for(const std::map<std::string, std::string>& reasons, const CaseSpec& c,
                       std::int32_t status) {
    if (status == static_cast<std::int32_t>(t::CaseStatus::converged)) return "";
    const auto it = reasons.find(failure_key(c));
    return it != reasons.end() ? it->second : "";
}

/// The table must come from a sweep with cfg's axes and solver settings (its config without [damping]).
void require_same_stiffness_config(const SweepConfig& cfg, const common::EhlTable& tab,
                                   const std::string& option, const std::string& source) {
    if (without_damping_section(tab.meta.sweep_config) != cfg.stiffness_toml) // a table with damping too
        throw common::Error(option + " " + source +
                            ": the table was made with a different sweep config (axes or solver settings); "
                            "its stored config text must equal this config without [damping]");
    if (tab.M() != cfg.M || tab.L() != cfg.L || tab.kappa() != cfg.kappa)
        throw common::Error(option + " " + source + ": axes differ from the sweep config");
}
} // namespace

std::vector<CaseRecord> stiffness_records_from_table(const SweepConfig& cfg, const common::EhlTable& tab,
                                                     const std::string& source) {
    require_same_stiffness_config(cfg, tab, "--stiffness-from", source);
    const std::map<std::string, std::string> reasons = failure_reasons(tab.meta.failures, false);
    std::vector<CaseRecord> out;
    for (const CaseSpec& c : enumerate_cases(cfg)) {
        if (c.kind != CaseKind::stiffness) continue;
        const std::size_t i = c.table_index;
        if (tab.status[i] == static_cast<std::int32_t>(t::CaseStatus::not_computed))
            continue; // an incomplete table: the sweep computes the missing cases
        CaseRecord r;
        r.spec = c;
        r.status = tab.status[i];
        r.delta_inf = tab.delta_inf[i];
        r.hc = tab.hc[i];
        r.hmin = tab.hmin[i];
        r.pmax = tab.pmax[i];
        r.residual = tab.residual[i];
        r.wall_s = tab.wall_s[i];
        r.attempts = 1;
        r.reason = reason_for(reasons, c, r.status);
        out.push_back(std::move(r));
    }
    return out;
}

namespace {
/// key -> value text of the [damping] section of an effective config text (empty if it has none).
std::map<std::string, std::string> damping_section_keys(const std::string& effective_toml) {
    std::map<std::string, std::string> keys;
    const std::string header = "\n[damping]\n";
    const auto start = effective_toml.find(header);
    if (start == std::string::npos) return keys;
    std::istringstream lines(effective_toml.substr(start + header.size()));
    for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line.front() == '[') break;
        const auto eq = line.find(" = ");
        if (eq != std::string::npos) keys[line.substr(0, eq)] = line.substr(eq + 3);
    }
    return keys;
}
} // namespace

std::string damping_run_settings_difference(const std::string& a_toml, const std::string& b_toml) {
    const std::set<std::string> selection = {"enabled", "kappa", "M_min", "M_max", "L_min", "L_max"};
    const auto a = damping_section_keys(a_toml), b = damping_section_keys(b_toml);
    std::set<std::string> names;
    for (const auto& kv : a)
        names.insert(kv.first);
    for (const auto& kv : b)
        names.insert(kv.first);
    std::string diff;
    for (const std::string& k : names) {
        if (selection.count(k)) continue;
        const auto ia = a.find(k), ib = b.find(k);
        if (ia == a.end() || ib == b.end() || ia->second != ib->second)
            diff += (diff.empty() ? "damping." : ", damping.") + k;
    }
    return diff;
}

DampingReuse damping_records_from_table(const SweepConfig& cfg, const common::EhlTable& tab,
                                        const std::string& source) {
    require_same_stiffness_config(cfg, tab, "--damping-from", source);
    if (!cfg.damping.enabled)
        throw common::Error("--damping-from " + source +
                            ": the sweep config has no enabled [damping] section");
    DampingReuse out;
    if (!tab.damping) {
        out.not_reused = "the table has no damping section";
        return out;
    }
    out.not_reused = damping_run_settings_difference(tab.meta.sweep_config, cfg.effective_toml);
    if (!out.not_reused.empty()) {
        out.not_reused = "its damping runs used other settings (" + out.not_reused + ")";
        return out;
    }
    const std::map<std::string, std::string> reasons = failure_reasons(tab.meta.failures, true);
    const common::TableDamping& d = *tab.damping;
    for (const CaseSpec& c : enumerate_cases(cfg)) {
        if (c.kind != CaseKind::damping) continue;
        const std::size_t i = c.table_index;
        if (d.status[i] == static_cast<std::int32_t>(t::CaseStatus::not_computed)) continue;
        CaseRecord r;
        r.spec = c;
        r.status = d.status[i];
        r.C = d.C[i];
        r.numerical_error = d.numerical_error[i];
        r.fit_rms = d.fit_rms[i];
        r.space_grid = d.estimate_grid[i];
        r.attempts = 1;
        r.reason = reason_for(reasons, c, r.status);
        out.records.push_back(std::move(r));
    }
    return out;
}

ImpedanceReuse impedance_records_from_table(const SweepConfig& cfg, const common::EhlTable& tab,
                                            const std::string& source) {
    require_same_stiffness_config(cfg, tab, "--impedance-from", source);
    ImpedanceReuse out;
    if (!cfg.impedance.enabled) {
        out.not_reused = "the sweep config has no enabled [impedance] section";
        return out;
    }
    if (!tab.impedance) {
        out.not_reused = "the table has no impedance section";
        return out;
    }
    const common::TableImpedance& z = *tab.impedance;
    const int grid = cfg.impedance.grid > 0 ? cfg.impedance.grid : cfg.solver.grid;
    std::string diff;
    if (z.grid != grid) diff += "impedance.grid";
    if (z.amplitude != cfg.impedance.amplitude)
        diff += diff.empty() ? "impedance.amplitude" : ", impedance.amplitude";
    {
        const std::string key = "\n[impedance]\n";
        const auto a = tab.meta.sweep_config.find(key), b = cfg.effective_toml.find(key);
        auto periods = [&](const std::string& text, std::size_t at) {
            const auto k = text.find("\nfit_periods = ", at);
            return k == std::string::npos ? std::string() : text.substr(k, text.find('\n', k + 1) - k);
        };
        if (a == std::string::npos || periods(tab.meta.sweep_config, a) != periods(cfg.effective_toml, b))
            diff += diff.empty() ? "impedance.fit_periods" : ", impedance.fit_periods";
    }
    if (!diff.empty()) {
        out.not_reused = "its forced runs used other settings (" + diff + ")";
        return out;
    }
    // failure lines "impedance: <failure_key>w = <w>: <status> (<reason>)"
    std::map<std::string, std::string> reasons;
    {
        std::istringstream lines(tab.meta.failures);
        const std::string tag = "impedance: ";
        for (std::string line; std::getline(lines, line);) {
            if (line.rfind(tag, 0) != 0) continue;
            const auto wpos = line.find(": w = ");
            const auto colon = wpos == std::string::npos ? wpos : line.find(": ", wpos + 2);
            const auto open = colon == std::string::npos ? colon : line.find(" (", colon);
            if (open == std::string::npos || line.back() != ')') continue;
            reasons[line.substr(tag.size(), colon + 2 - tag.size())] =
                line.substr(open + 2, line.size() - open - 3);
        }
    }
    for (const CaseSpec& c : enumerate_cases(cfg)) {
        if (c.kind != CaseKind::impedance) continue;
        const auto it = std::find(z.w.begin(), z.w.end(), c.w);
        if (it == z.w.end()) continue;
        const std::size_t j = z.index(c.table_index, static_cast<std::size_t>(it - z.w.begin()));
        if (z.status[j] == static_cast<std::int32_t>(t::CaseStatus::not_computed)) continue;
        CaseRecord r;
        r.spec = c;
        r.status = z.status[j];
        r.k = z.k[j];
        r.C = z.C[j];
        r.attempts = 1;
        if (r.status != static_cast<std::int32_t>(t::CaseStatus::converged)) {
            const auto f = reasons.find(failure_key(c) + "w = " + common::format_value(c.w) + ": ");
            r.reason = f != reasons.end() ? f->second : "";
        }
        out.records.push_back(std::move(r));
    }
    return out;
}

namespace {

/// An empty table on the config's axes, with the damping and impedance sections it enables.
common::EhlTable empty_table(const SweepConfig& cfg) {
    common::EhlTable tab(cfg.M, cfg.L, cfg.kappa);
    if (cfg.damping.enabled) {
        common::TableDamping d;
        d.omega = cfg.damping.omega;
        d.C.assign(tab.size(), 0.0);
        d.numerical_error.assign(tab.size(), 0.0);
        d.fit_rms.assign(tab.size(), 0.0);
        d.estimate_grid.assign(tab.size(), 0);
        d.status.assign(tab.size(), static_cast<std::int32_t>(t::CaseStatus::not_computed));
        tab.damping = std::move(d);
    }
    if (cfg.impedance.enabled) {
        common::TableImpedance z;
        z.amplitude = cfg.impedance.amplitude;
        z.grid = cfg.impedance.grid > 0 ? cfg.impedance.grid : cfg.solver.grid;
        z.w = cfg.impedance.axis();
        z.k.assign(tab.size() * z.w.size(), 0.0);
        z.C.assign(tab.size() * z.w.size(), 0.0);
        z.status.assign(tab.size() * z.w.size(), static_cast<std::int32_t>(t::CaseStatus::not_computed));
        tab.impedance = std::move(z);
    }
    return tab;
}

/// Puts one record into its section of the table.
void place_record(common::EhlTable& tab, const CaseRecord& r) {
    const std::size_t i = r.spec.table_index;
    if (i >= tab.size()) throw common::Error("sweep: case index " + std::to_string(i) + " outside the table");
    if (r.spec.kind == CaseKind::damping) {
        if (!tab.damping)
            throw common::Error("sweep: damping record for case " + std::to_string(i) +
                                " but the config has no [damping] section");
        tab.damping->C[i] = r.C;
        tab.damping->numerical_error[i] = r.numerical_error;
        tab.damping->fit_rms[i] = r.fit_rms;
        tab.damping->estimate_grid[i] = r.space_grid;
        tab.damping->status[i] = r.status;
        return;
    }
    if (r.spec.kind == CaseKind::impedance) {
        if (!tab.impedance || r.spec.iw >= tab.impedance->w.size())
            throw common::Error("sweep: impedance record for case " + std::to_string(i) +
                                " outside the config's [impedance] section");
        const std::size_t j = tab.impedance->index(i, r.spec.iw);
        tab.impedance->k[j] = r.k;
        tab.impedance->C[j] = r.C;
        tab.impedance->status[j] = r.status;
        return;
    }
    tab.status[i] = r.status;
    tab.delta_inf[i] = r.delta_inf;
    tab.hc[i] = r.hc;
    tab.hmin[i] = r.hmin;
    tab.pmax[i] = r.pmax;
    tab.residual[i] = r.residual;
    tab.wall_s[i] = r.wall_s;
}

/// Provenance, solver settings and the failed cases of the sweep.
common::TableMeta table_meta(const SweepConfig& cfg, const std::vector<CaseRecord>& records) {
    common::TableMeta m;
    m.program_version = common::program_version();
    m.git_commit = common::git_commit();
    const std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    m.created = buf;
    m.grid = cfg.solver.grid;
    m.domain_rule = cfg.domain_rule + "; grids " + cfg.grid_rule();
    m.viscosity = common::to_string(cfg.solver.viscosity);
    m.density = common::to_string(cfg.solver.density);
    m.z = cfg.solver.z;
    m.p0 = cfg.solver.p0;
    m.alpha_ref = cfg.solver.alpha_ref;
    m.sweep_config = cfg.effective_toml;
    for (const CaseRecord& r : records)
        if (r.status != static_cast<std::int32_t>(t::CaseStatus::converged))
            m.failures += std::string(r.spec.kind == CaseKind::damping     ? "damping: "
                                      : r.spec.kind == CaseKind::impedance ? "impedance: "
                                                                           : "") +
                          failure_key(r.spec) +
                          (r.spec.kind == CaseKind::impedance ? "w = " + common::format_value(r.spec.w) + ": "
                                                              : std::string()) +
                          t::to_string(static_cast<t::CaseStatus>(r.status)) + " (" + r.reason + ")\n";
    return m;
}

} // namespace

common::EhlTable assemble_table(const SweepConfig& cfg, const std::vector<CaseRecord>& records) {
    common::EhlTable tab = empty_table(cfg);
    for (const CaseRecord& r : records)
        place_record(tab, r);
    tab.meta = table_meta(cfg, records);
    return tab;
}

} // namespace ehl
