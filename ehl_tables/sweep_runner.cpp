#include "ehl_tables/sweep_runner.hpp"

#include "common/error.hpp"
#include "common/version.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>

namespace ehl {

namespace t = common::table;

std::vector<CaseSpec> enumerate_cases(const SweepConfig& cfg) {
    std::vector<CaseSpec> v;
    v.reserve(cfg.cases());
    std::size_t i = 0;
    for (std::size_t ik = 0; ik < cfg.kappa.size(); ++ik)
        for (std::size_t iL = 0; iL < cfg.L.size(); ++iL)
            for (std::size_t iM = 0; iM < cfg.M.size(); ++iM)
                v.push_back({i++, ik, iL, iM, cfg.M[iM], cfg.L[iL], cfg.kappa[ik]});
    return v;
}

std::vector<std::size_t> schedule_order(const SweepConfig& cfg, const std::vector<std::size_t>& pending) {
    const std::vector<CaseSpec> all = enumerate_cases(cfg);
    std::vector<std::size_t> order = pending;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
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
    case SolveStatus::converged: return static_cast<std::int32_t>(t::CaseStatus::converged);
    case SolveStatus::max_cycles: return static_cast<std::int32_t>(t::CaseStatus::max_cycles);
    case SolveStatus::diverged: return static_cast<std::int32_t>(t::CaseStatus::diverged);
    case SolveStatus::invalid_input: return static_cast<std::int32_t>(t::CaseStatus::invalid_input);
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

CaseRecord run_case(const SweepConfig& cfg, const CaseSpec& spec) {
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
            if (!s2.converged) r.reason = "first attempt: " + first + "; retry from M = " +
                                          common::format_value(nb.M) + ": " + s2.reason;
        } else {
            r.reason = "first attempt: " + s.reason + "; retry impossible: neighbour M = " +
                       common::format_value(nb.M) + " did not converge either";
        }
    }
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

common::EhlTable assemble_table(const SweepConfig& cfg, const std::vector<CaseRecord>& records) {
    common::EhlTable tab(cfg.M, cfg.L, cfg.kappa);
    for (const CaseRecord& r : records) {
        const std::size_t i = r.spec.index;
        if (i >= tab.size()) throw common::Error("sweep: case index " + std::to_string(i) + " outside the table");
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
            m.failures += "M = " + common::format_value(r.spec.M) + ", L = " + common::format_value(r.spec.L) +
                          ", kappa = " + common::format_value(r.spec.kappa) + ": " +
                          t::to_string(static_cast<t::CaseStatus>(r.status)) + " (" + r.reason + ")\n";
    return tab;
}

} // namespace ehl
