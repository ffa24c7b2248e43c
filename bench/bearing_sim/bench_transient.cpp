// Transient benchmark and study (not a test). Usage:
//   bench_transient steps  [config] [--set k=v ...]
//       Newmark steps/s of the bearing model under the random force
//   bench_transient run    [config] [--set k=v ...]
//       the whole transient analysis (statics, modes, integration, FRFs, damping) as `bearing_sim
//       transient` runs it, wall time
//   bench_transient energy [config] [--set k=v ...] [--amplitude m]
//       undamped bearing (use --set contact.damping=none), dry contacts, small-amplitude free vibration:
//       relative energy drift over 1e5 steps
// config defaults to configs/6202.toml of the source tree. Prints one line of key = value per result.
#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/transient/transient_analysis.hpp"
#include "common/core/error.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

using namespace bearing;

namespace {

double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// CPU time of this process [s] (wall time is reported too; on a loaded machine the two differ).
double cpu_s() {
    return static_cast<double>(std::clock()) / CLOCKS_PER_SEC;
}

struct Args {
    std::string mode;
    std::string config = std::string(EHLB_SOURCE_DIR) + "/configs/6202.toml";
    std::vector<std::string> overrides;
    double amplitude = 1e-9; ///< energy mode: initial peak displacement scale [m]
};

/// The usage text of --help (the modes of the header comment above).
constexpr const char* usage =
    "usage: bench_transient steps|run|energy [config] [--set k=v ...] [--amplitude m]\n"
    "  steps   Newmark steps/s of the bearing model under the random force\n"
    "  run     the whole transient analysis as `bearing_sim transient` runs it, wall time\n"
    "  energy  undamped bearing (--set contact.damping=none), dry contacts, small-amplitude free vibration:\n"
    "          relative energy drift over 1e5 steps (--amplitude: initial peak displacement scale [m])\n"
    "config defaults to configs/6202.toml of the source tree; prints one line of key = value per result.\n";

Args parse(int argc, char** argv) {
    Args a;
    if (argc < 2) throw common::Error("usage: bench_transient steps|run|energy [config] [--set k=v ...]");
    a.mode = argv[1];
    for (int i = 2; i < argc; ++i) {
        const std::string s = argv[i];
        if (s == "--set" && i + 1 < argc)
            a.overrides.push_back(argv[++i]);
        else if (s == "--amplitude" && i + 1 < argc)
            a.amplitude = std::stod(argv[++i]);
        else
            a.config = s;
    }
    return a;
}

void header(const BearingConfig& cfg) {
    std::time_t t = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M", std::localtime(&t));
    std::cout << "date = " << date << "\nconfig = " << cfg.raw.source()
              << "\ncontact = " << to_string(cfg.contact.model)
              << ", damping = " << to_string(cfg.contact.damping) << ", F_a = " << cfg.operating.axial_load
              << " N, speed = " << cfg.operating.shaft_speed_rpm << " rpm\n";
}

int bench_steps(const BearingConfig& cfg) {
    const auto ring = build_outer_ring(cfg);
    BearingModel model(cfg, ring);
    const StaticResult s = run_static(model);
    const TransientSettings& ts = cfg.transient;
    const long long samples = std::llround(ts.duration_s * ts.sample_rate_hz);
    const std::vector<double> u = band_limited_random(
        {ts.sample_rate_hz, samples, ts.band_min_hz, ts.band_max_hz, ts.amplitude_n, ts.seed});
    const SampledSignal signal(u, ts.sample_rate_hz);
    if (ts.contact_interpolation) model.enable_contact_interpolation(s.x);
    BearingDynamics sys(model, ball_force_vector(model, ts.ball - 1, ts.direction_deg * M_PI / 180), &signal);
    NewmarkIntegrator nm(sys, newmark_options(ts));
    nm.initialize(0.0, s.x, Eigen::VectorXd::Zero(model.size()));
    const long long steps = (samples - 1) * ts.substeps;
    const double t0 = now_s(), c0 = cpu_s();
    nm.advance(steps);
    const double wall = now_s() - t0, cpu = cpu_s() - c0;
    const NewmarkStats& st = nm.stats();
    std::cout << "dofs = " << model.size() << "\ndt_s = " << nm.options().dt << "\nsteps = " << st.steps
              << "\nwall_s = " << wall << "\ncpu_s = " << cpu << "\nsteps_per_s = " << st.steps / wall
              << "\nsteps_per_cpu_s = " << st.steps / cpu
              << "\ncorrections_per_step = " << double(st.iterations) / st.steps
              << "\nresiduals_per_step = " << double(st.residual_evaluations) / st.steps
              << "\nsolves_per_step = " << double(st.solves) / st.steps
              << "\ntangent_updates = " << st.tangent_updates
              << "\nmax_step_iterations = " << st.max_step_iterations
              << "\ntabulated_contacts = " << model.interpolated_contacts() << "\n";
    return 0;
}

int bench_run(const BearingConfig& cfg) {
    const double t0 = now_s(), c0 = cpu_s();
    const auto ring = build_outer_ring(cfg);
    const BearingTransientResult r = run_bearing_transient(cfg, ring);
    const double wall = now_s() - t0, cpu = cpu_s() - c0;
    std::cout << "bearing_time_s = " << cfg.transient.duration_s
              << "\nsample_rate_hz = " << cfg.transient.sample_rate_hz
              << "\nsubsteps = " << cfg.transient.substeps << "\nsteps = " << r.newmark.steps
              << "\nintegration_wall_s = " << r.integration_wall_s
              << "\nintegration_steps_per_s = " << r.newmark.steps / r.integration_wall_s
              << "\ntotal_wall_s = " << wall
              << " (ring build, statics, modes, complex modes, integration, FRF)"
              << "\ntotal_cpu_s = " << cpu << "\n";
    return 0;
}

int bench_energy(const BearingConfig& cfg, double amplitude) {
    const auto ring = build_outer_ring(cfg);
    BearingModel model(cfg, ring);
    const StaticResult s = run_static(model);
    const int n = model.size();
    const auto modes = solve_modes(model, s.x, cfg.analysis.max_frequency_hz);
    // Small-amplitude free vibration: an initial velocity with equal modal displacement amplitudes of the
    // modes below analysis.max_frequency (ring and ball modes), scaled to a peak displacement ~amplitude [m].
    Eigen::VectorXd v0 = Eigen::VectorXd::Zero(n);
    for (const auto& m : modes)
        v0 += m.shape * (2 * M_PI * m.f_hz);
    double disp = 0.0;
    for (const auto& m : modes)
        disp += m.shape.cwiseAbs().maxCoeff();
    v0 *= amplitude / disp;
    BearingDynamics sys(model);
    NewmarkOptions o = newmark_options(cfg.transient);
    o.residual_absolute = 1e-11; // no excitation: an absolute residual tolerance [N]
    NewmarkIntegrator nm(sys, o);
    nm.initialize(0.0, s.x, v0);
    const double e0 = bearing_energy_change(model, s.x, v0, s.x, sys.static_force());
    double worst = 0.0;
    const long long steps = 100000;
    const double t0 = now_s();
    for (long long i = 1; i <= steps; ++i) {
        nm.step();
        if (i % 100 == 0) {
            const double e =
                bearing_energy_change(model, nm.state().x, nm.state().v, s.x, sys.static_force());
            worst = std::max(worst, std::fabs(e - e0) / e0);
        }
    }
    const double wall = now_s() - t0;
    const double e_end = bearing_energy_change(model, nm.state().x, nm.state().v, s.x, sys.static_force());
    Eigen::VectorXd di, dout, di0, do0;
    model.contact_approaches(nm.state().x, di, dout);
    model.contact_approaches(s.x, di0, do0);
    const double rel_approach = std::max(((di - di0).array() / di0.array()).abs().maxCoeff(),
                                         ((dout - do0).array() / do0.array()).abs().maxCoeff());
    std::cout << "dt_s = " << o.dt << "\nsteps = " << steps << "\nbearing_time_s = " << steps * o.dt
              << "\nmodes_excited = " << modes.size() << "\ninitial_peak_displacement_scale_m = " << amplitude
              << "\nvibration_energy_J = " << e0 << "\nrelative_approach_change_at_end = " << rel_approach
              << "\nmax_relative_energy_error = " << worst << " (sampled every 100 steps)"
              << "\nfinal_relative_energy_drift = " << (e_end - e0) / e0
              << "\ncorrections_per_step = " << double(nm.stats().iterations) / nm.stats().steps
              << "\nwall_s = " << wall << "\n";
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    try {
        if (argc > 1 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
            std::cout << usage;
            return 0;
        }
        const Args a = parse(argc, argv);
        const BearingConfig cfg = load_bearing_config(a.config, a.overrides);
        header(cfg);
        if (a.mode == "steps") return bench_steps(cfg);
        if (a.mode == "run") return bench_run(cfg);
        if (a.mode == "energy") return bench_energy(cfg, a.amplitude);
        throw common::Error("unknown mode '" + a.mode + "' (steps, run, energy)");
    } catch (const std::exception& e) {
        std::cerr << "bench_transient: error: " << e.what() << "\n";
        return 1;
    }
}
