// Benchmark of the steady EHL solver (issue 3, item 6).
//   ehl_bench                     : table of wall/CPU time, cycles and work units per solve at 65^2 ..
//                                   513^2 for (M, L) = (200, 10), kappa = 1 and 0.1 (best of `repeats` runs;
//                                   the first, cold run includes FFTW planning and first memory touch and is
//                                   reported separately).
//   ehl_bench M L kappa grid [max_cycles] : one solve, one summary line (diagnostics; EHL_* environment
//                                   variables override solver settings, see below).
#include "ehl_tables/heap_policy.hpp"
#include "ehl_tables/steady_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

namespace {

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

int benchmark(int repeats, int max_grid) {
    std::printf(
        "# ehl_bench: steady solve, Roelands + Dowson-Higginson, alpha_ref 2.2e-8, default tolerances\n");
    std::printf("# %-6s %-5s %-5s %-10s %-9s %-9s %-9s %-7s %-8s %-8s %-9s\n", "kappa", "M", "L", "grid",
                "cold_s", "wall_s", "cpu_s", "cycles", "work_u", "growth", "Delta");
    for (double kappa : {1.0, 0.1}) {
        double prev = 0.0;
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
            std::printf("  %-6g %-5g %-5g %4d^2     %-9.3f %-9.3f %-9.3f %-7d %-8.1f %-8s %-9.6f %s\n", kappa,
                        p.M, p.L, n, cold, best_wall, best_cpu, s.cycles, s.work_units,
                        prev > 0 ? (std::to_string(best_cpu / prev).substr(0, 5) + "x").c_str() : "-",
                        s.delta_inf, ehl::to_string(s.status));
            prev = best_cpu;
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    ehl::keep_freed_heap_memory();
    if (argc == 1 || (argc >= 2 && std::string(argv[1]) == "--table")) {
        const int repeats =
            std::getenv("EHL_BENCH_REPEATS") ? std::atoi(std::getenv("EHL_BENCH_REPEATS")) : 3;
        const int max_grid =
            std::getenv("EHL_BENCH_MAXGRID") ? std::atoi(std::getenv("EHL_BENCH_MAXGRID")) : 513;
        return benchmark(repeats, max_grid);
    }
    ehl::SteadyProblem p;
    if (argc > 1) p.M = std::atof(argv[1]);
    if (argc > 2) p.L = std::atof(argv[2]);
    if (argc > 3) p.kappa = std::atof(argv[3]);
    if (argc > 4) p.grid = std::atoi(argv[4]);
    if (argc > 5) p.max_cycles = std::atoi(argv[5]);
    if (std::getenv("EHL_TRACE")) p.trace = true;
    if (const char* v = std::getenv("EHL_GAMMA")) p.gamma = std::atoi(v);
    if (const char* v = std::getenv("EHL_WGS")) p.relax.omega_gs = std::atof(v);
    if (const char* v = std::getenv("EHL_WJD")) p.relax.omega_jd = std::atof(v);
    if (const char* v = std::getenv("EHL_XI")) p.relax.xi_threshold = std::atof(v);
    if (const char* v = std::getenv("EHL_BOOST")) p.relax.jd_diagonal_boost = std::atof(v);
    if (const char* v = std::getenv("EHL_MAXCH")) p.relax.max_change = std::atof(v);
    if (const char* v = std::getenv("EHL_LS")) p.line_search = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_LSG")) p.line_search_growth = std::atof(v);
    if (const char* v = std::getenv("EHL_DIC")) p.delta_in_cycle = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_DOR")) p.delta_outer_relax = std::atof(v);
    if (const char* v = std::getenv("EHL_MASKN")) p.correction_mask_neighbours = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_DMS")) p.delta_min_slope = std::atof(v);
    if (const char* v = std::getenv("EHL_DISTALL")) p.relax.distribute_to_gs_only_jd = std::atoi(v) == 0;
    if (const char* v = std::getenv("EHL_NOHNEXT")) p.relax.update_next_line_film = std::atoi(v) == 0;
    if (const char* v = std::getenv("EHL_J1U")) p.relax.first_order_jacobian = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_GSCAV")) p.relax.gs_next_to_cavitation = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_STAG")) p.stagnation_cycles = std::atoi(v);
    if (const char* v = std::getenv("EHL_CONT")) p.continuation = std::atoi(v) != 0;
    if (const char* v = std::getenv("EHL_PRE")) p.pre_sweeps = std::atoi(v);
    if (const char* v = std::getenv("EHL_POST")) p.post_sweeps = std::atoi(v);
    if (const char* v = std::getenv("EHL_COARSE")) p.coarse_grid = std::atoi(v);
    if (const char* v = std::getenv("EHL_MAXCOARSE")) p.max_coarse_grid = std::atoi(v);
    if (const char* v = std::getenv("EHL_CFF")) p.coarse_film_factor = std::atof(v);
    if (const char* v = std::getenv("EHL_DRELAX")) p.delta_relax = std::atof(v);
    if (const char* v = std::getenv("EHL_CIT")) p.coarse_iterations = std::atoi(v);
    if (const char* v = std::getenv("EHL_BARUS")) {
        p.viscosity = common::ViscosityModel::barus;
        p.density = common::DensityModel::incompressible;
        (void)v;
    }
    if (const char* v = std::getenv("EHL_TOLR")) p.tol_residual = std::atof(v);
    if (const char* v = std::getenv("EHL_TOLD")) p.tol_delta = std::atof(v);
    if (const char* v = std::getenv("EHL_TOLF")) p.tol_force = std::atof(v);
    if (const char* v = std::getenv("EHL_FMG")) p.fmg_cycles = std::atoi(v);
    ehl::SteadySolution pre;
    const ehl::SteadySolution* startp = nullptr;
    if (const char* v = std::getenv("EHL_STARTM")) {
        ehl::SteadyProblem q = p;
        q.M = std::atof(v);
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
        for (int j = 0; j < s.P.rows(); ++j)
            for (int i = 0; i < s.P.cols(); ++i)
                std::fprintf(fp, "%.10g %.10g %.12g %.12g\n", s.X[i], s.Y[j], s.P(j, i), s.H(j, i));
        std::fclose(fp);
    }
    return s.converged ? 0 : 1;
}
