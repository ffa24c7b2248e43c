#include "ehl_tables/sweep_runner.hpp"

#include "common/error.hpp"
#include "common/version.hpp"
#include "ehl_tables/damping_fit.hpp"

#include <algorithm>
#include <chrono>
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
    return v;
}

std::vector<std::size_t> schedule_order(const SweepConfig& cfg, const std::vector<std::size_t>& pending) {
    const std::vector<CaseSpec> all = enumerate_cases(cfg);
    std::vector<std::size_t> order = pending;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (all[a].kind != all[b].kind) return all[a].kind == CaseKind::damping;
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

} // namespace

CaseRecord run_case(const SweepConfig& cfg, const CaseSpec& spec) {
    if (spec.kind == CaseKind::damping) return run_damping_case(cfg, spec);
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

common::EhlTable assemble_table(const SweepConfig& cfg, const std::vector<CaseRecord>& records) {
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
    for (const CaseRecord& r : records) {
        const std::size_t i = r.spec.table_index;
        if (i >= tab.size())
            throw common::Error("sweep: case index " + std::to_string(i) + " outside the table");
        if (r.spec.kind == CaseKind::damping) {
            if (!tab.damping)
                throw common::Error("sweep: damping record for case " + std::to_string(i) +
                                    " but the config has no [damping] section");
            tab.damping->C[i] = r.C;
            tab.damping->numerical_error[i] = r.numerical_error;
            tab.damping->fit_rms[i] = r.fit_rms;
            tab.damping->estimate_grid[i] = r.space_grid;
            tab.damping->status[i] = r.status;
            continue;
        }
        tab.status[i] = r.status;
        tab.delta_inf[i] = r.delta_inf;
        tab.hc[i] = r.hc;
        tab.hmin[i] = r.hmin;
        tab.pmax[i] = r.pmax;
        tab.residual[i] = r.residual;
        tab.wall_s[i] = r.wall_s;
    }
    common::TableMeta& m = tab.meta;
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
            m.failures += std::string(r.spec.kind == CaseKind::damping ? "damping: " : "") +
                          failure_key(r.spec) + t::to_string(static_cast<t::CaseStatus>(r.status)) + " (" +
                          r.reason + ")\n";
    return tab;
}

} // namespace ehl
