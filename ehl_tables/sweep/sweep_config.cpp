#include "ehl_tables/sweep/sweep_config.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace ehl {

std::vector<double> log_spaced(double lo, double hi, int count) {
    std::vector<double> v;
    if (count == 1) return {lo};
    for (int i = 0; i < count; ++i)
        v.push_back(lo * std::pow(hi / lo, static_cast<double>(i) / (count - 1)));
    v.front() = lo;
    v.back() = hi;
    return v;
}

namespace {

void add_axes_keys(common::ConfigSchema& s) {
    s.real_list("axes.M", std::vector<double>{}, "",
                "explicit load parameters M (if given, axes.M_min/M_max/M_count must not be)", 0.0, 1e9, true,
                true);
    s.real("axes.M_min", 5.0, "", "smallest M of the log-spaced M axis", 0.0, 1e9, true);
    s.real("axes.M_max", 2e4, "", "largest M of the log-spaced M axis", 0.0, 1e9, true);
    s.integer("axes.M_count", 31, "number of log-spaced M values", 1, 10000);
    s.real_list("axes.L", std::nullopt, "", "lubricant parameters L (strictly increasing)", 0.0, 100.0);
    s.real_list("axes.kappa", std::nullopt, "", "ellipticities kappa = a/b (strictly increasing)", 0.03, 1.0);
}

void add_solver_keys(common::ConfigSchema& s) {
    const SteadyProblem d;
    s.integer("solver.grid", d.grid, "points per side of the finest grid (2^k + 1)", 17, 4097);
    s.string("solver.viscosity", "roelands", "viscosity-pressure law", {"roelands", "barus"});
    s.string("solver.density", "dowson-higginson", "density-pressure law",
             {"dowson-higginson", "incompressible"});
    s.real("solver.alpha_ref", 1e-8, "1/Pa", "closure p_h = alpha_bar/alpha_ref of Roelands/Dowson-Higginson",
           0.0, 1e-6, true);
    s.real("solver.z", common::roelands_z_default, "", "Roelands index z", 0.0, 2.0, true);
    s.real("solver.p0", common::roelands_p0_default, "Pa", "Roelands reference pressure p0", 0.0, 1e12, true);
    s.integer("solver.fine_grid", 0,
              "finer grid (2^k + 1) for the high-load cases M >= solver.fine_grid_M, whose thin films need "
              "it (0: solver.grid everywhere)",
              0, 4097);
    s.real("solver.fine_grid_M", 1000.0, "", "load parameter from which solver.fine_grid is used", 0.0, 1e9,
           true);
    s.integer("solver.max_cycles", d.max_cycles, "multigrid cycles on the finest grid", 1, 100000);
    s.real("solver.tol_residual", d.tol_residual, "", "mean |Reynolds residual| tolerance", 0.0, 1.0, true);
    s.real("solver.tol_force", d.tol_force, "", "force-balance tolerance |1 - 3/(2 pi) int P|", 0.0, 1.0,
           true);
    s.real("solver.tol_delta", d.tol_delta, "", "Delta change per cycle tolerance", 0.0, 1.0, true);
    s.boolean("solver.continuation", d.continuation,
              "solver retries from lighter loads when a direct start fails");
}

void add_damping_keys(common::ConfigSchema& s) {
    const DampingSweep dd;
    s.boolean("damping.enabled", false, "compute the damping section /damping/* from transient runs");
    s.real("damping.omega", dd.omega, "", "dimensionless frequency Omega of the transient runs (eq 5)", 0.0,
           1e4, true);
    s.real_list("damping.kappa", std::vector<double>{1.0}, "",
                "ellipticities where damping is computed (each must be on axes.kappa)", 0.03, 1.0);
    s.real("damping.M_min", dd.M_min, "", "smallest M of the damping jobs", 0.0, 1e9);
    s.real("damping.M_max", dd.M_max, "", "largest M of the damping jobs", 0.0, 1e9, true);
    s.real("damping.L_max", dd.L_max, "", "largest L of the damping jobs", 0.0, 100.0);
    s.real_list("damping.L_min", std::vector<double>{0.0}, "",
                "smallest L of the damping jobs: one value for every damping.kappa, or one per kappa", 0.0,
                100.0);
    s.integer(
        "damping.grid", 0,
        "grid of the base transient run (0 = the case's stiffness grid: solver.grid, or solver.fine_grid "
        "for M >= solver.fine_grid_M)",
        0, 4097);
    s.integer("damping.coarse_grid", 0, "grid of the spatial error estimate (0 = (grid + 1)/2)", 0, 4097);
    s.real("damping.dt", 0.0, "", "time step dT (0 = mesh size dX of the base grid)", 0.0, 10.0);
    s.real("damping.dt_ratio", dd.dt_ratio, "", "time step of the temporal error estimate = dt_ratio * dt",
           0.05, 0.95);
    s.real("damping.lift", dd.lift, "", "release: ball held at Delta_inf - lift, then let go", 0.0, 0.5,
           true);
    s.real("damping.t_end", dd.t_end, "", "end time T of each transient run (the fit window)", 0.0, 1e4,
           true);
    s.real("damping.flag_fraction", dd.flag_fraction, "",
           "status flagged when |numerical part| > flag_fraction * C", 0.0, 10.0);
    s.boolean(
        "damping.estimate_error", true,
        "estimate the numerical part of C from a second time step and a coarser grid (3 runs per value)");
    s.boolean("damping.refine_estimate", true,
              "where the coarse-grid run fails (film not resolved at high M), estimate the spatial part on "
              "the refined grid 2 grid - 1 instead");
    s.integer("damping.spring_points", dd.spring_points,
              "steady solves of the self-consistent spring per grid", 2, 20);
}

void add_impedance_keys(common::ConfigSchema& s) {
    const ImpedanceSweep di;
    s.boolean("impedance.enabled", false,
              "compute the impedance section /impedance/* (dynamic stiffness k(w) and damping C(w)) "
              "from forced oscillations");
    s.real_list("impedance.w", std::vector<double>{0.5, 1.0, 2.0}, "",
                "angular frequencies w > 0 of the forced runs, strictly increasing (unit T = 2a/u_s; "
                "the steady limit w = 0 is always added)",
                0.01, 100.0);
    s.real_list("impedance.kappa", std::vector<double>{1.0}, "",
                "ellipticities with impedance jobs (each must be on axes.kappa)", 0.03, 1.0);
    s.real("impedance.M_min", di.M_min, "", "smallest M of the impedance jobs", 0.0, 1e9);
    s.real("impedance.M_max", di.M_max, "", "largest M of the impedance jobs", 0.0, 1e9, true);
    s.real("impedance.L_min", di.L_min, "", "smallest L of the impedance jobs", 0.0, 100.0);
    s.real("impedance.L_max", di.L_max, "", "largest L of the impedance jobs", 0.0, 100.0);
    s.integer("impedance.grid", 0, "grid of the forced runs (0 = solver.grid)", 0, 4097);
    s.real("impedance.amplitude", di.amplitude, "", "amplitude A of the forced approach", 0.0, 0.2, true);
    s.integer("impedance.fit_periods", di.fit_periods, "whole periods in the harmonic fit window", 1, 100);
}

} // namespace

const common::ConfigSchema& sweep_schema() {
    static const common::ConfigSchema schema = [] {
        common::ConfigSchema s;
        add_axes_keys(s);
        add_solver_keys(s);
        s.boolean("sweep.retry", true,
                  "retry a failed case once, starting from its converged neighbour in M");
        // [damping] and then [impedance] must stay the last sections (to_toml order): each is cut from the
        // fingerprint when disabled
        add_damping_keys(s);
        add_impedance_keys(s);
        return s;
    }();
    return schema;
}

namespace {

void check_increasing(const common::Config& cfg, const std::string& key, const std::vector<double>& v) {
    for (std::size_t i = 1; i < v.size(); ++i)
        if (!(v[i] > v[i - 1])) cfg.fail(key, "must be strictly increasing");
}

/// Index of kappa value k on the axis; fails naming `key` if it is not there.
std::size_t kappa_index(const common::Config& cfg, const std::string& key, const std::vector<double>& axis,
                        double k) {
    for (std::size_t i = 0; i < axis.size(); ++i)
        if (std::fabs(axis[i] - k) <= 1e-12 * axis[i]) return i;
    cfg.fail(key, "value " + common::format_value(k) + " is not on axes.kappa");
}

/// The M, L and kappa axes.
void build_axes(const common::Config& cfg, SweepConfig& s) {
    const auto& list = cfg.real_list("axes.M");
    if (!list.empty()) {
        for (const char* k : {"axes.M_min", "axes.M_max", "axes.M_count"})
            if (cfg.given(k)) cfg.fail(k, "must not be given together with the explicit list axes.M");
        s.M = list;
    } else {
        const double lo = cfg.real("axes.M_min"), hi = cfg.real("axes.M_max");
        const int n = static_cast<int>(cfg.integer("axes.M_count"));
        if (n > 1 && !(hi > lo)) cfg.fail("axes.M_max", "must exceed axes.M_min");
        s.M = log_spaced(lo, hi, n);
    }
    s.L = cfg.real_list("axes.L");
    s.kappa = cfg.real_list("axes.kappa");
    check_increasing(cfg, "axes.M", s.M);
    check_increasing(cfg, "axes.L", s.L);
    check_increasing(cfg, "axes.kappa", s.kappa);
}

/// The solver template of every case, the grid rule and the retry option.
void build_solver(const common::Config& cfg, SweepConfig& s) {
    SteadyProblem& p = s.solver;
    p.grid = static_cast<int>(cfg.integer("solver.grid"));
    {
        int g = p.grid - 1;
        if (g < 16 || (g & (g - 1)) != 0)
            cfg.fail("solver.grid", "must be 2^k + 1 (17, 33, 65, 129, 257, ...)");
    }
    s.fine_grid = static_cast<int>(cfg.integer("solver.fine_grid"));
    s.fine_grid_M = cfg.real("solver.fine_grid_M");
    if (s.fine_grid != 0) {
        int g = s.fine_grid - 1;
        if (g < 16 || (g & (g - 1)) != 0)
            cfg.fail("solver.fine_grid", "must be 0 or 2^k + 1 (33, 65, 129, 257, ...)");
    }
    p.viscosity = common::parse_viscosity_model(cfg.string("solver.viscosity"), "solver.viscosity");
    p.density = common::parse_density_model(cfg.string("solver.density"), "solver.density");
    p.alpha_ref = cfg.real("solver.alpha_ref");
    p.z = cfg.real("solver.z");
    p.p0 = cfg.real("solver.p0");
    p.max_cycles = static_cast<int>(cfg.integer("solver.max_cycles"));
    p.tol_residual = cfg.real("solver.tol_residual");
    p.tol_force = cfg.real("solver.tol_force");
    p.tol_delta = cfg.real("solver.tol_delta");
    p.continuation = cfg.boolean("solver.continuation");
    s.retry = cfg.boolean("sweep.retry");
}

/// The [damping] section and, when enabled, its jobs (needs the axes and the solver).
void build_damping(const common::Config& cfg, SweepConfig& s) {
    DampingSweep& d = s.damping;
    d.enabled = cfg.boolean("damping.enabled");
    d.omega = cfg.real("damping.omega");
    d.kappa = cfg.real_list("damping.kappa");
    d.M_min = cfg.real("damping.M_min");
    d.M_max = cfg.real("damping.M_max");
    d.L_max = cfg.real("damping.L_max");
    d.L_min = cfg.real_list("damping.L_min");
    d.grid = static_cast<int>(cfg.integer("damping.grid"));
    d.coarse_grid = static_cast<int>(cfg.integer("damping.coarse_grid"));
    d.dt = cfg.real("damping.dt");
    d.dt_ratio = cfg.real("damping.dt_ratio");
    d.lift = cfg.real("damping.lift");
    d.t_end = cfg.real("damping.t_end");
    d.flag_fraction = cfg.real("damping.flag_fraction");
    d.estimate_error = cfg.boolean("damping.estimate_error");
    d.refine_estimate = cfg.boolean("damping.refine_estimate");
    d.spring_points = static_cast<int>(cfg.integer("damping.spring_points"));
    if (!d.enabled) return;
    const int g = d.grid > 0 ? d.grid : s.solver.grid;
    if (!is_multigrid_size(g)) cfg.fail("damping.grid", "must be 0 or 2^k + 1 (33, 65, 129, 257, ...)");
    const int gc = d.coarse_grid > 0 ? d.coarse_grid : (g + 1) / 2;
    if (d.estimate_error && (!is_multigrid_size(gc) || gc >= g))
        cfg.fail("damping.coarse_grid", "must be 0 or 2^k + 1 below the damping grid " + std::to_string(g));
    if (!(d.M_max >= d.M_min)) cfg.fail("damping.M_max", "must not be below damping.M_min");
    check_increasing(cfg, "damping.kappa", d.kappa);
    if (d.L_min.size() != 1 && d.L_min.size() != d.kappa.size())
        cfg.fail("damping.L_min", "must hold one value or one per damping.kappa (" +
                                      std::to_string(d.kappa.size()) + "), not " +
                                      std::to_string(d.L_min.size()));
    std::vector<std::size_t> ks;
    for (double k : d.kappa)
        ks.push_back(kappa_index(cfg, "damping.kappa", s.kappa, k));
    for (std::size_t j = 0; j < ks.size(); ++j) {
        const double L_lo = d.L_min.size() == 1 ? d.L_min[0] : d.L_min[j];
        for (std::size_t iL = 0; iL < s.L.size(); ++iL)
            for (std::size_t iM = 0; iM < s.M.size(); ++iM)
                if (s.L[iL] >= L_lo && s.L[iL] <= d.L_max && s.M[iM] >= d.M_min && s.M[iM] <= d.M_max)
                    s.damping_cases.push_back((ks[j] * s.L.size() + iL) * s.M.size() + iM);
    }
    if (s.damping_cases.empty())
        cfg.fail("damping.enabled", "no (kappa, L, M) case lies in the damping ranges");
}

/// The [impedance] section and, when enabled, its cases; every forced run must be a valid input (e.g. >= 8
/// time steps per period), before any job runs.
void build_impedance(const common::Config& cfg, SweepConfig& s) {
    ImpedanceSweep& zi = s.impedance;
    zi.enabled = cfg.boolean("impedance.enabled");
    zi.w = cfg.real_list("impedance.w");
    zi.kappa = cfg.real_list("impedance.kappa");
    zi.M_min = cfg.real("impedance.M_min");
    zi.M_max = cfg.real("impedance.M_max");
    zi.L_min = cfg.real("impedance.L_min");
    zi.L_max = cfg.real("impedance.L_max");
    zi.grid = static_cast<int>(cfg.integer("impedance.grid"));
    zi.amplitude = cfg.real("impedance.amplitude");
    zi.fit_periods = static_cast<int>(cfg.integer("impedance.fit_periods"));
    if (!zi.enabled) return;
    const int g = zi.grid > 0 ? zi.grid : s.solver.grid;
    if (!is_multigrid_size(g)) cfg.fail("impedance.grid", "must be 0 or 2^k + 1 (33, 65, 129, 257, ...)");
    if (zi.w.empty()) cfg.fail("impedance.w", "must hold at least one frequency");
    check_increasing(cfg, "impedance.w", zi.w);
    check_increasing(cfg, "impedance.kappa", zi.kappa);
    if (!(zi.M_max >= zi.M_min)) cfg.fail("impedance.M_max", "must not be below impedance.M_min");
    if (!(zi.L_max >= zi.L_min)) cfg.fail("impedance.L_max", "must not be below impedance.L_min");
    for (double k : zi.kappa) {
        const std::size_t ik = kappa_index(cfg, "impedance.kappa", s.kappa, k);
        for (std::size_t iL = 0; iL < s.L.size(); ++iL)
            for (std::size_t iM = 0; iM < s.M.size(); ++iM)
                if (s.L[iL] >= zi.L_min && s.L[iL] <= zi.L_max && s.M[iM] >= zi.M_min && s.M[iM] <= zi.M_max)
                    s.impedance_cases.push_back((ik * s.L.size() + iL) * s.M.size() + iM);
    }
    if (s.impedance_cases.empty())
        cfg.fail("impedance.enabled", "no (kappa, L, M) case lies in the impedance ranges");
    const std::size_t nLM = s.L.size() * s.M.size();
    for (std::size_t ti : s.impedance_cases)
        for (double w : zi.w) {
            const double M = s.M[ti % s.M.size()], L = s.L[(ti % nLM) / s.M.size()], k = s.kappa[ti / nLM];
            try {
                validate(impedance_settings(s, M, L, k, w));
            } catch (const common::Error& e) {
                cfg.fail("impedance.w", "w = " + common::format_value(w) + " at (M = " +
                                            common::format_value(M) + ", L = " + common::format_value(L) +
                                            ", kappa = " + common::format_value(k) + "): " + e.what());
            }
        }
}

/// Every case must be a valid solver input: checked at the corners of the axes.
void check_cases(const SweepConfig& s) {
    for (double M : {s.M.front(), s.M.back()})
        for (double L : {s.L.front(), s.L.back()})
            for (double k : {s.kappa.front(), s.kappa.back()}) {
                SteadyProblem c = s.solver;
                c.M = M;
                c.L = L;
                c.kappa = k;
                try {
                    validate(c);
                } catch (const common::Error& e) {
                    throw common::Error(s.source + ": sweep case (M = " + common::format_value(M) + ", L = " +
                                        common::format_value(L) + ", kappa = " + common::format_value(k) +
                                        ") is not a valid solver input: " + e.what());
                }
            }
}

SweepConfig build(const common::Config& cfg, const std::string& source) {
    SweepConfig s;
    s.source = source;
    build_axes(cfg, s);
    build_solver(cfg, s);
    build_damping(cfg, s);
    build_impedance(cfg, s);
    s.domain_rule = "ehl::default_domain(M, L, kappa) (steady_solver.cpp): inlet enlarged for small M";
    check_cases(s);
    const std::string full = cfg.to_toml();
    s.stiffness_toml = without_damping_section(full);
    // sweeps without damping or impedance keep the config text (and journal fingerprint) of earlier versions
    const auto damping_at = full.find("\n[damping]\n"), impedance_at = full.find("\n[impedance]\n");
    s.effective_toml = s.stiffness_toml;
    if (s.damping.enabled) s.effective_toml += full.substr(damping_at, impedance_at - damping_at);
    if (s.impedance.enabled) s.effective_toml += full.substr(impedance_at);
    return s;
}

} // namespace

ImpedanceSettings impedance_settings(const SweepConfig& cfg, double M, double L, double kappa, double w) {
    ImpedanceSettings st;
    TransientProblem& p = st.run;
    p.steady = cfg.solver;
    p.steady.M = M;
    p.steady.L = L;
    p.steady.kappa = kappa;
    // one grid for the whole section (the table records it as /impedance's grid): no solver.fine_grid rule
    p.steady.grid = cfg.impedance.grid > 0 ? cfg.impedance.grid : cfg.solver.grid;
    p.steady.domain.reset();
    p.tol_force = impedance_tol_force;
    p.tol_residual = impedance_tol_residual;
    p.lift = 0.0;
    st.amplitude = cfg.impedance.amplitude;
    st.fit_periods = cfg.impedance.fit_periods;
    st.w = w > 0.0 ? w : 1.0;
    return st;
}

std::string without_damping_section(const std::string& effective_toml) {
    return effective_toml.substr(
        0, std::min(effective_toml.find("\n[damping]\n"), effective_toml.find("\n[impedance]\n")));
}

std::string SweepConfig::grid_rule() const {
    std::string r = std::to_string(solver.grid) + "^2";
    if (fine_grid > 0)
        r += ", " + std::to_string(fine_grid) + "^2 for M >= " + common::format_value(fine_grid_M);
    return r;
}

SweepConfig load_sweep_config(const std::filesystem::path& path, const std::vector<std::string>& overrides) {
    return build(common::parse_config_file(sweep_schema(), path, overrides), path.string());
}

SweepConfig parse_sweep_config(const std::string& text, const std::string& source,
                               const std::vector<std::string>& overrides) {
    return build(common::parse_config_string(sweep_schema(), text, source, overrides), source);
}

} // namespace ehl
