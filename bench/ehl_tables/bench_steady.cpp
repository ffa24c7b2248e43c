// Benchmark of the steady EHL solver.
//   ehl_bench [--table]           : table of wall/CPU time, cycles and work units per solve at 65^2 ..
//                                   513^2 for (M, L) = (200, 10), kappa = 1 and 0.1 (best of `repeats` runs;
//                                   the first, cold run includes FFTW planning and first memory touch and is
//                                   reported separately).
//   ehl_bench M [L [kappa [grid [max_cycles]]]] : one solve, one summary line (diagnostics; EHL_* environment
//                                   variables override solver settings, see `ehl_bench --help`).
// Malformed or out-of-range numbers (arguments and EHL_* variables) are rejected with common::Error.
#include "common/core/error.hpp"
#include "ehl_tables/app/heap_policy.hpp"
#include "ehl_tables/multigrid/grid.hpp"
#include "ehl_tables/steady/steady_solver.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace {

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/// Parses the whole of `text` as a finite number in [lo, hi] ((lo, hi] if `lo_open`; an integer if
/// `integer`); throws common::Error naming `name` otherwise.
double parse_number(std::string_view name, std::string_view text, double lo, double hi, bool integer,
                    bool lo_open = false) {
    std::string_view t = text;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || ptr != t.data() + t.size())
        throw common::Error(std::string(name) + " = '" + std::string(text) + "' is not " +
                            (integer ? "an integer" : "a number"));
    if (integer && v != std::floor(v))
        throw common::Error(std::string(name) + " = '" + std::string(text) + "' is not an integer");
    common::require_range(name, v, lo, hi);
    if (lo_open && v == lo)
        throw common::Error(std::string(name) + " = " + common::format_value(v) + " must be > " +
                            common::format_value(lo));
    return v;
}

/// One EHL_* variable that overrides a solver setting in the single-solve mode.
struct EnvSetting {
    const char* name;   ///< environment variable
    const char* target; ///< SteadyProblem field it sets
    bool integer;       ///< integer (or 0/1 switch) rather than real
    double lo, hi;      ///< allowed range [lo, hi]
    bool lo_open;       ///< true: (lo, hi]
    std::function<void(ehl::SteadyProblem&, double)> set;
    std::function<double(ehl::SteadyProblem)> get; ///< value (for the default in --help)
};

/// Shorthands: a real field, an integer field, a 0/1 switch (`invert`: 1 clears the field).
template <class F>
EnvSetting real_env(const char* name, const char* target, double lo, double hi, F field,
                    bool lo_open = false) {
    return {name,
            target,
            false,
            lo,
            hi,
            lo_open,
            [field](ehl::SteadyProblem& p, double v) { field(p) = v; },
            [field](ehl::SteadyProblem p) { return field(p); }};
}
template <class F>
EnvSetting int_env(const char* name, const char* target, double lo, double hi, F field) {
    return {name,
            target,
            true,
            lo,
            hi,
            false,
            [field](ehl::SteadyProblem& p, double v) { field(p) = static_cast<int>(v); },
            [field](ehl::SteadyProblem p) { return static_cast<double>(field(p)); }};
}
template <class F>
EnvSetting switch_env(const char* name, const char* target, bool invert, F field) {
    return {name,
            target,
            true,
            0.0,
            1.0,
            false,
            [field, invert](ehl::SteadyProblem& p, double v) { field(p) = (v != 0.0) != invert; },
            [field, invert](ehl::SteadyProblem p) { return (field(p) != invert) ? 1.0 : 0.0; }};
}

/// Every numeric EHL_* override of the single-solve mode.
const std::vector<EnvSetting>& env_settings() {
    using P = ehl::SteadyProblem;
    static const std::vector<EnvSetting> v = {
        int_env("EHL_GAMMA", "gamma (1 = V-, 2 = W-cycle)", 1, 2, [](P& p) -> int& { return p.gamma; }),
        real_env("EHL_WGS", "relax.omega_gs", 1e-3, 1.5, [](P& p) -> double& { return p.relax.omega_gs; }),
        real_env("EHL_WGS0", "omega_gs_start", 0.0, 1.5, [](P& p) -> double& { return p.omega_gs_start; }),
        real_env("EHL_WSR", "omega_switch_ratio", 0.0, 10.0,
                 [](P& p) -> double& { return p.omega_switch_ratio; }),
        real_env("EHL_WJD", "relax.omega_jd", 1e-3, 1.0, [](P& p) -> double& { return p.relax.omega_jd; }),
        real_env("EHL_XI", "relax.xi_threshold", 0.0, 1e6,
                 [](P& p) -> double& { return p.relax.xi_threshold; }),
        real_env("EHL_BOOST", "relax.jd_diagonal_boost", 0.0, 100.0,
                 [](P& p) -> double& { return p.relax.jd_diagonal_boost; }),
        real_env("EHL_MAXCH", "relax.max_change", 1e-6, 10.0,
                 [](P& p) -> double& { return p.relax.max_change; }),
        switch_env("EHL_LS", "line_search", false, [](P& p) -> bool& { return p.line_search; }),
        real_env("EHL_LSG", "line_search_growth", 0.0, 1e3,
                 [](P& p) -> double& { return p.line_search_growth; }),
        switch_env("EHL_DIC", "delta_in_cycle", false, [](P& p) -> bool& { return p.delta_in_cycle; }),
        real_env("EHL_DOR", "delta_outer_relax", 1e-3, 2.0,
                 [](P& p) -> double& { return p.delta_outer_relax; }),
        switch_env("EHL_MASKN", "correction_mask_neighbours", false,
                   [](P& p) -> bool& { return p.correction_mask_neighbours; }),
        real_env("EHL_DMS", "delta_min_slope", 1e-6, 1e3, [](P& p) -> double& { return p.delta_min_slope; }),
        switch_env("EHL_DISTALL", "1: relax.distribute_to_gs_only_jd = false", true,
                   [](P& p) -> bool& { return p.relax.distribute_to_gs_only_jd; }),
        switch_env("EHL_NOHNEXT", "1: relax.update_next_line_film = false", true,
                   [](P& p) -> bool& { return p.relax.update_next_line_film; }),
        switch_env("EHL_J1U", "relax.first_order_jacobian", false,
                   [](P& p) -> bool& { return p.relax.first_order_jacobian; }),
        switch_env("EHL_GSCAV", "relax.gs_next_to_cavitation", false,
                   [](P& p) -> bool& { return p.relax.gs_next_to_cavitation; }),
        int_env("EHL_STAG", "stagnation_cycles", 1, 1000, [](P& p) -> int& { return p.stagnation_cycles; }),
        switch_env("EHL_CONT", "continuation", false, [](P& p) -> bool& { return p.continuation; }),
        int_env("EHL_PRE", "pre_sweeps", 0, 20, [](P& p) -> int& { return p.pre_sweeps; }),
        int_env("EHL_POST", "post_sweeps", 0, 20, [](P& p) -> int& { return p.post_sweeps; }),
        int_env("EHL_COARSE", "coarse_grid (2^k + 1, <= grid)", 5, 4097,
                [](P& p) -> int& { return p.coarse_grid; }),
        int_env("EHL_MAXCOARSE", "max_coarse_grid", 5, 4097, [](P& p) -> int& { return p.max_coarse_grid; }),
        real_env("EHL_CFF", "coarse_film_factor", 1e-6, 100.0,
                 [](P& p) -> double& { return p.coarse_film_factor; }),
        real_env("EHL_DRELAX", "delta_relax", 1e-4, 2.0, [](P& p) -> double& { return p.delta_relax; }),
        int_env("EHL_CIT", "coarse_iterations", 1, 100000, [](P& p) -> int& { return p.coarse_iterations; }),
        real_env(
            "EHL_TOLR", "tol_residual", 0.0, 1.0, [](P& p) -> double& { return p.tol_residual; }, true),
        real_env(
            "EHL_TOLD", "tol_delta", 0.0, 1.0, [](P& p) -> double& { return p.tol_delta; }, true),
        real_env(
            "EHL_TOLF", "tol_force", 0.0, 1.0, [](P& p) -> double& { return p.tol_force; }, true),
        int_env("EHL_FMG", "fmg_cycles", 0, 100, [](P& p) -> int& { return p.fmg_cycles; }),
    };
    return v;
}

constexpr int default_repeats = 3;
constexpr int default_max_grid = 513;

void print_help() {
    const ehl::SteadyProblem d;
    std::printf(
        "ehl_bench: benchmark and diagnostics of the steady EHL solver (Roelands + Dowson-Higginson,\n"
        "alpha_ref 2.2e-8 unless EHL_BARUS is set).\n\n"
        "usage:\n"
        "  ehl_bench [--table]                           benchmark table (below)\n"
        "  ehl_bench M [L [kappa [grid [max_cycles]]]]   one solve, one summary line\n"
        "  ehl_bench --help                              this text\n\n"
        "table mode: (M, L) = (200, 10), kappa = 1 and 0.1, grids 65^2 .. EHL_BENCH_MAXGRID; per grid the "
        "cold\n"
        "  first solve (cold_s, wall clock, includes FFTW planning and first memory touch), then the best "
        "of\n"
        "  EHL_BENCH_REPEATS solves: wall_s = wall-clock time, cpu_s = CPU time of the process (minimum of\n"
        "  each taken separately); growth_wall and growth_cpu = ratio to the previous (coarser) grid of\n"
        "  wall_s and of cpu_s. docs/performance.md quotes wall_s and growth_wall.\n"
        "  EHL_BENCH_REPEATS  timed runs after the cold one, integer in [1, 100] (default %d)\n"
        "  EHL_BENCH_MAXGRID  finest grid, 2^k + 1 in [65, 4097] (default %d)\n\n"
        "single solve: arguments (missing trailing ones take the default)\n"
        "  M           Moes load parameter, [0.01, 1e6] (default %g)\n"
        "  L           Moes lubricant parameter, [0, 100] (default %g)\n"
        "  kappa       ellipticity a/b, [0.03, 1] (default %g)\n"
        "  grid        points per side, 2^k + 1 in [5, 4097] (default %d)\n"
        "  max_cycles  finest-grid cycle limit per strategy attempt, [0, 10000] (default %d)\n"
        "  prints status, Delta, films, residuals, cycles, work units and the solver's wall time; exit code\n"
        "  0 converged, 2 not converged, 1 invalid input or error.\n\n"
        "single solve: environment variables (diagnostics; unset = default; switches take 0 or 1)\n"
        "  EHL_TRACE     set (any value): one line per cycle on stderr (default off)\n"
        "  EHL_BARUS     set (any value): Barus viscosity + incompressible density (default off)\n"
        "  EHL_STARTM    M of a preliminary solve whose solution starts this one, [0.01, 1e6] (default: "
        "none)\n"
        "  EHL_DUMP      file to write 'X Y P H' per node as text (default: none)\n",
        default_repeats, default_max_grid, d.M, d.L, d.kappa, d.grid, d.max_cycles);
    for (const auto& e : env_settings()) {
        std::string range = "0 | 1";
        if (!(e.integer && e.lo == 0.0 && e.hi == 1.0)) {
            range = e.lo_open ? "(" : "[";
            range += common::format_value(e.lo);
            range += ", ";
            range += common::format_value(e.hi);
            range += "]";
        }
        std::printf("  %-13s %s, %s %s (default %g)\n", e.name, e.target, e.integer ? "integer" : "real",
                    range.c_str(), e.get(d));
    }
}

int benchmark(int repeats, int max_grid) {
    std::printf(
        "# ehl_bench: steady solve, Roelands + Dowson-Higginson, alpha_ref 2.2e-8, default tolerances\n"
        "# cold_s: first solve, wall clock; wall_s / cpu_s: best of %d, wall clock / process CPU time;\n"
        "# growth_wall / growth_cpu: wall_s / cpu_s relative to the previous grid\n",
        repeats);
    std::printf("# %-6s %-5s %-5s %-10s %-9s %-9s %-9s %-7s %-8s %-11s %-10s %-9s\n", "kappa", "M", "L",
                "grid", "cold_s", "wall_s", "cpu_s", "cycles", "work_u", "growth_wall", "growth_cpu",
                "Delta");
    auto growth = [](double now, double prev) {
        if (prev <= 0.0) return std::string("-");
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.2fx", now / prev);
        return std::string(buf);
    };
    for (double kappa : {1.0, 0.1}) {
        double prev_wall = 0.0, prev_cpu = 0.0;
        for (int n = 65; n <= max_grid; n = 2 * n - 1) {
            ehl::SteadyProblem p;
            p.M = 200.0;
            p.L = 10.0;
            p.kappa = kappa;
            p.grid = n;
            double best_wall = 1e30, best_cpu = 1e30, cold = 0.0;
            ehl::SteadySolution s;
            for (int r = 0; r < repeats + 1; ++r) {
                const double c0 = cpu_seconds();
                const auto w0 = std::chrono::steady_clock::now();
                s = ehl::solve_steady(p);
                const double wall =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
                const double cpu = cpu_seconds() - c0;
                if (r == 0) {
                    cold = wall;
                    continue;
                }
                best_wall = std::min(best_wall, wall);
                best_cpu = std::min(best_cpu, cpu);
            }
            std::printf("  %-6g %-5g %-5g %4d^2     %-9.3f %-9.3f %-9.3f %-7d %-8.1f %-11s %-10s %-9.6f %s\n",
                        kappa, p.M, p.L, n, cold, best_wall, best_cpu, s.cycles, s.work_units,
                        growth(best_wall, prev_wall).c_str(), growth(best_cpu, prev_cpu).c_str(), s.delta_inf,
                        ehl::to_string(s.status));
            std::fflush(stdout);
            prev_wall = best_wall;
            prev_cpu = best_cpu;
        }
    }
    return 0;
}

/// Integer environment variable `name` in [lo, hi], or `def` if unset.
int env_int(const char* name, int def, int lo, int hi) {
    const char* v = std::getenv(name);
    return v ? static_cast<int>(parse_number(name, v, lo, hi, true)) : def;
}

int single_solve(int argc, char** argv) {
    ehl::SteadyProblem p;
    if (argc > 6)
        throw common::Error("too many arguments (" + std::to_string(argc - 1) +
                            "; expected M [L [kappa [grid [max_cycles]]]]); see ehl_bench --help");
    if (argc > 1) p.M = parse_number("M", argv[1], 1e-2, 1e6, false);
    if (argc > 2) p.L = parse_number("L", argv[2], 0.0, 100.0, false);
    if (argc > 3) p.kappa = parse_number("kappa", argv[3], 0.03, 1.0, false);
    if (argc > 4) p.grid = static_cast<int>(parse_number("grid", argv[4], 5, 4097, true));
    if (argc > 5) p.max_cycles = static_cast<int>(parse_number("max_cycles", argv[5], 0, 10000, true));
    if (std::getenv("EHL_TRACE")) p.trace = true;
    if (std::getenv("EHL_BARUS")) {
        p.viscosity = common::ViscosityModel::barus;
        p.density = common::DensityModel::incompressible;
    }
    for (const auto& e : env_settings())
        if (const char* v = std::getenv(e.name))
            e.set(p, parse_number(e.name, v, e.lo, e.hi, e.integer, e.lo_open));
    ehl::validate(p); // throws common::Error naming the field (grid 2^k + 1, coarse_grid <= grid, ...)
    ehl::SteadySolution pre;
    const ehl::SteadySolution* startp = nullptr;
    if (const char* v = std::getenv("EHL_STARTM")) {
        ehl::SteadyProblem q = p;
        q.M = parse_number("EHL_STARTM", v, 1e-2, 1e6, false);
        q.trace = false;
        pre = ehl::solve_steady(q);
        std::printf("start M %g: %s delta %.6f\n", q.M, ehl::to_string(pre.status), pre.delta_inf);
        startp = &pre;
    }
    const auto s = ehl::solve_steady(p, startp);
    std::printf(
        "M %g L %g kappa %g grid %d: status %s delta %.6f hc %.6f hmin %.6f pmax %.4f res %.3e ferr %.3e "
        "dd %.3e cycles %d wu %.1f wall %.3f s coarse %d cont %d strategy %d\n%s\n",
        p.M, p.L, p.kappa, p.grid, ehl::to_string(s.status), s.delta_inf, s.hc, s.hmin, s.pmax, s.residual,
        s.force_error, s.delta_change, s.cycles, s.work_units, s.wall_s, s.coarse_grid, s.continuation_steps,
        s.strategy, s.reason.c_str());
    if (const char* fn = std::getenv("EHL_DUMP")) {
        FILE* fp = std::fopen(fn, "w");
        if (!fp)
            throw common::Error(std::string("EHL_DUMP = '") + fn + "': cannot open the file for writing");
        for (int j = 0; j < s.P.rows(); ++j)
            for (int i = 0; i < s.P.cols(); ++i)
                std::fprintf(fp, "%.10g %.10g %.12g %.12g\n", s.X[i], s.Y[j], s.P(j, i), s.H(j, i));
        if (std::fclose(fp) != 0) throw common::Error(std::string("EHL_DUMP = '") + fn + "': write failed");
    }
    return s.converged ? 0 : 2;
}

int run(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            print_help();
            return 0;
        }
    }
    if (argc == 1 || (argc == 2 && std::string(argv[1]) == "--table")) {
        const int repeats = env_int("EHL_BENCH_REPEATS", default_repeats, 1, 100);
        const int max_grid = env_int("EHL_BENCH_MAXGRID", default_max_grid, 65, 4097);
        if (!ehl::is_multigrid_size(max_grid))
            throw common::Error("EHL_BENCH_MAXGRID = " + std::to_string(max_grid) +
                                " is not 2^k + 1 in [65, 4097]");
        return benchmark(repeats, max_grid);
    }
    if (std::string_view(argv[1]).starts_with("-") && !std::isdigit(static_cast<unsigned char>(argv[1][1])) &&
        argv[1][1] != '.')
        throw common::Error(std::string("unknown option '") + argv[1] + "'; see ehl_bench --help");
    return single_solve(argc, argv);
}

} // namespace

int main(int argc, char** argv) {
    ehl::keep_freed_heap_memory();
    try {
        return run(argc, argv);
    } catch (const common::Error& e) {
        std::fprintf(stderr, "ehl_bench: error: %s\n", e.what());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ehl_bench: internal error: %s\n", e.what());
    }
    return 1;
}
