#include "bearing_sim/app/bearing_sim_app.hpp"

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/app/app_common.hpp"
#include "bearing_sim/app/bearing_contact_app.hpp"
#include "bearing_sim/app/bearing_transient_app.hpp"
#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/io/output_fields.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "common/io/output.hpp"
#include "common/physics/contact_law.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <optional>

namespace bearing {

namespace fs = std::filesystem;

namespace {

void echo_run(std::ostream& log, const BearingConfig& cfg, const std::string& command,
              const OuterRing& ring) {
    log << provenance(cfg, command) << "\n"
        << "case " << cfg.name << ": contact " << to_string(cfg.contact.model) << ", damping "
        << to_string(cfg.contact.damping) << ", F_a = " << cfg.operating.axial_load
        << " N, F_r = " << cfg.operating.radial_load << " N, speed " << cfg.operating.shaft_speed_rpm
        << " rpm, centrifugal " << (cfg.operating.centrifugal ? "on" : "off") << ", ring "
        << ring.description() << "\n";
}

// --- static ----------------------------------------------------------------------------------------------

nlohmann::json static_json(const BearingModel& model, const StaticResult& s) {
    using namespace field;
    nlohmann::json j;
    j[speed.name] = model.speed_rpm();
    j[axial_stiffness.name] = s.axial_stiffness;
    j[axial_displacement.name] = s.axial_displacement;
    j[newton_iterations.name] = s.iterations;
    for (const auto& b : s.balls)
        j["balls"].push_back({{theta.name, deg(b.theta)},
                              {alpha_inner.name, deg(b.inner.angle)},
                              {alpha_outer.name, deg(b.outer.angle)},
                              {Q_inner.name, b.inner.force},
                              {Q_outer.name, b.outer.force},
                              {approach_inner.name, b.inner.approach},
                              {approach_outer.name, b.outer.approach},
                              {c_inner.name, b.inner.damping},
                              {c_outer.name, b.outer.damping},
                              {flags_inner.name, b.inner.flags},
                              {flags_outer.name, b.outer.flags}});
    const ContactNotes notes = bearing::contact_notes(s.balls);
    j[field::contact_notes.name] = {{"inner", notes.inner}, {"outer", notes.outer}};
    return j;
}

void print_static(std::ostream& os, const StaticResult& s) {
    const common::Table t = static_ball_table(s).first_columns(8); // ball .. approach_outer
    os << "static equilibrium (" << s.iterations << " Newton iterations, residual " << s.residual
       << " N): axial stiffness " << s.axial_stiffness << " N/m, mean axial ring displacement "
       << s.axial_displacement << " m\n"
       << t.pretty();
    const ContactNotes notes = bearing::contact_notes(s.balls);
    if (!notes.inner.empty()) os << "inner contacts: " << notes.inner << "\n";
    if (!notes.outer.empty()) os << "outer contacts: " << notes.outer << "\n";
}

// --- modes -----------------------------------------------------------------------------------------------

nlohmann::json modes_json(const std::vector<BearingMode>& modes, ModalDamping damping) {
    using namespace field;
    nlohmann::json j = nlohmann::json::array();
    for (const auto& m : modes) {
        nlohmann::json e{{f.name, m.f_hz},
                         {label.name, m.label},
                         {harmonic.name, m.harmonic},
                         {ball_energy_fraction.name, m.ball_fraction}};
        if (m.dynamic_iterations > 0) {
            e[f_static.name] = m.static_f_hz;
            e[dynamic_iterations.name] = m.dynamic_iterations;
            e[dynamic_notes.name] = common::describe_contact_flags(m.dynamic_flags);
        }
        if (damping != ModalDamping::none) {
            e[zeta.name] = json_number(m.zeta);
            if (damping == ModalDamping::dynamic)
                e[damping_notes.name] = common::describe_contact_flags(m.damping_flags);
        }
        j.push_back(std::move(e));
    }
    return j;
}

void print_modes(std::ostream& os, const std::vector<BearingMode>& modes, bool ring_only,
                 ModalDamping damping) {
    bool dynamic = false;
    unsigned flags = 0, dflags = 0;
    for (const auto& m : modes) {
        dynamic = dynamic || m.dynamic_iterations > 0;
        flags |= m.dynamic_flags;
        dflags |= m.damping_flags;
    }
    std::vector<std::string> cols{field::mode.name, field::f.name, field::label.name, field::harmonic.name,
                                  field::ball_energy_fraction.name};
    if (dynamic) cols.push_back(field::f_static.name);
    if (damping != ModalDamping::none) cols.push_back(field::zeta.name);
    common::Table t(cols);
    int k = 0;
    for (const auto& m : modes) {
        ++k;
        if (ring_only && m.label == "ball") continue;
        t.row()
            .add(static_cast<double>(k))
            .add(m.f_hz)
            .add(m.label)
            .add(static_cast<double>(m.harmonic))
            .add(m.ball_fraction);
        if (dynamic) t.add(m.dynamic_iterations > 0 ? m.static_f_hz : m.f_hz);
        if (damping != ModalDamping::none) t.add(m.zeta);
    }
    os << t.pretty(5);
    if (dynamic)
        os << "dynamic contact stiffness (each mode at its own frequency)"
           << (flags ? ": " + common::describe_contact_flags(flags) : std::string()) << "\n";
    if (damping == ModalDamping::constant)
        os << "modal damping: phi^T C phi / (2 omega) with the contact dampers (contact.damping)\n";
    if (damping == ModalDamping::dynamic)
        os << "modal damping: phi^T C(f) phi / (2 omega), each contact's C(w) at the mode's own frequency"
           << (dflags ? ": " + common::describe_contact_flags(dflags) : std::string()) << "\n";
}

// --- sweep -----------------------------------------------------------------------------------------------

double sweep_wall_s(const SweepResult& sw) {
    double total = 0.0;
    for (const auto& p : sw.points)
        total += p.wall_s;
    return total;
}

/// Speed, contact angles, inner force and the lubricated/dry ratio of every tracked mode (columns named by
/// the mode keys).
void print_sweep(std::ostream& os, const SweepResult& sw) {
    os << "\nspeed sweep: " << sw.points.size() << " speeds in " << sweep_wall_s(sw)
       << " s; lubricated/dry ratios:\n";
    std::vector<std::string> cols{field::speed.name, field::alpha_inner.name, field::alpha_outer.name,
                                  field::Q_inner.name};
    for (const auto& k : sw.keys)
        cols.push_back(k);
    common::Table r(cols);
    for (const auto& p : sw.points) {
        r.row().add(p.speed_rpm).add(deg(p.alpha_inner)).add(deg(p.alpha_outer)).add(p.force_inner);
        for (std::size_t k = 0; k < sw.keys.size(); ++k)
            r.add(p.f_dry[k] > 0 ? p.f_lubricated[k] / p.f_dry[k] : 0.0);
    }
    os << r.pretty(5);
}

nlohmann::json sweep_json(const SweepResult& sw, const std::vector<std::string>& uncertain) {
    using namespace field;
    nlohmann::json j;
    j[keys.name] = sw.keys;
    j[field::uncertain_track_mac.name] = bearing::uncertain_track_mac;
    j[field::uncertain_tracks.name] = uncertain;
    for (const auto& p : sw.points)
        j["points"].push_back({{speed.name, p.speed_rpm},
                               {f_lubricated.name, p.f_lubricated},
                               {f_dry.name, p.f_dry},
                               {mac_lubricated.name, p.mac_lubricated},
                               {mac_dry.name, p.mac_dry},
                               {mac_lub_dry.name, p.mac_lub_dry},
                               {label_lubricated.name, p.label_lubricated},
                               {label_dry.name, p.label_dry},
                               {alpha_inner.name, deg(p.alpha_inner)},
                               {alpha_outer.name, deg(p.alpha_outer)},
                               {alpha_inner_nocf.name, deg(p.alpha_inner_nocf)},
                               {Q_inner.name, p.force_inner},
                               {Q_inner_nocf.name, p.force_inner_nocf}});
    j[wall.name] = sweep_wall_s(sw);
    return j;
}

// --- run, static, modes, sweep ---------------------------------------------------------------------------

enum class Task { statics, modes, sweep, run };

/// One analysis command: what it computes, its results and the files to write once everything is
/// computed (a failed analysis leaves no output).
struct AnalysisRun {
    const BearingConfig& cfg;
    std::shared_ptr<const OuterRing> ring;
    fs::path out;
    bool print; ///< tables on stdout (not with --json)
    nlohmann::json j;
    std::vector<std::function<void()>> writes;
    std::optional<BearingModel> model;
    std::optional<StaticResult> statics;
    std::vector<BearingMode> modes;
    std::optional<SweepResult> sweep;
};

void run_statics_step(AnalysisRun& r) {
    BearingModel& model = r.model.emplace(r.cfg, r.ring);
    const StaticResult& s = r.statics.emplace(run_static(model));
    r.writes.push_back([&r] { write_static(r.out, r.cfg, *r.model, *r.statics); });
    if (r.print) print_static(std::cout, s);
    r.j["static"] = static_json(model, s);
}

void run_modes_step(AnalysisRun& r) {
    const BearingConfig& cfg = r.cfg;
    r.modes = solve_modes(*r.model, r.statics->x, cfg.analysis.max_frequency_hz, 1000,
                          cfg.contact.dynamic_stiffness);
    if (cfg.analysis.modal_damping != ModalDamping::none)
        modal_damping(*r.model, r.statics->x, r.modes, cfg.analysis.modal_damping == ModalDamping::dynamic);
    r.writes.push_back([&r] { write_modes(r.out, r.cfg, *r.model, r.modes); });
    if (r.print) {
        std::cout << "\nnatural frequencies below " << cfg.analysis.max_frequency_hz
                  << " Hz (ball modes omitted; all in modes.csv):\n";
        print_modes(std::cout, r.modes, true, cfg.analysis.modal_damping);
    }
    r.j[field::speed.name] = r.model->speed_rpm();
    r.j["modes"] = modes_json(r.modes, cfg.analysis.modal_damping);
}

void run_sweep_step(AnalysisRun& r) {
    const SweepResult& sw = r.sweep.emplace(run_speed_sweep(r.cfg, r.ring, progress_printer("speed sweep")));
    r.writes.push_back([&r] { write_sweep(r.out, r.cfg, *r.sweep); });
    if (r.print) print_sweep(std::cout, sw);
    const std::vector<std::string> uncertain = uncertain_tracks(sw);
    for (const auto& w : uncertain)
        std::cerr << "warning: speed sweep: " << w << "\n";
    r.j["sweep"] = sweep_json(sw, uncertain);
}

const char* task_name(Task task) {
    switch (task) {
    case Task::statics:
        return "static";
    case Task::modes:
        return "modes";
    case Task::sweep:
        return "sweep";
    case Task::run:
        break;
    }
    return "run";
}

int run_analysis(const CommonOptions& o, Task task) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    std::ostream& log = log_stream(o);
    const auto t0 = std::chrono::steady_clock::now();
    AnalysisRun r{cfg, build_outer_ring(cfg), output_dir(o, cfg), !o.json, {}, {}, {}, {}, {}, {}};
    const double t_ring = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string name = task_name(task);
    echo_run(log, cfg, name, *r.ring);
    log << "outer ring built in " << t_ring << " s\n";

    const bool do_static = task == Task::statics || task == Task::modes ||
                           (task == Task::run && (cfg.analysis.statics || cfg.analysis.modes));
    const bool do_modes = task == Task::modes || (task == Task::run && cfg.analysis.modes);
    const bool do_sweep = task == Task::sweep || (task == Task::run && cfg.analysis.sweep);
    r.j = json_header(cfg, name);
    r.j[field::ring.name] = r.ring->description();
    r.writes.push_back([&] { write_effective_config(r.out, cfg, name); });
    if (do_static) run_statics_step(r);
    if (do_static && do_modes) run_modes_step(r);
    if (do_sweep) run_sweep_step(r);
    common::ensure_output_directory(r.out);
    for (const auto& w : r.writes)
        w();
    if (o.json) std::cout << r.j.dump(2) << "\n";
    log << "results in " << r.out.string() << "\n";
    return 0;
}

int print_output_fields() {
    std::cout << "bearing_sim output fields (CSV columns, console columns, JSON keys; HDF5 name where it "
                 "differs; <mode>: one per mode):\n";
    for (const OutputField* f : output_fields()) {
        std::cout << "  " << f->name;
        if (*f->unit) std::cout << " [" << f->unit << "]";
        if (f->h5)
            std::cout << " (HDF5: " << f->h5 << (f->h5_unit ? std::string(" [") + f->h5_unit + "]" : "")
                      << ")";
        std::cout << "\n      " << f->doc << "\n";
    }
    return 0;
}

} // namespace

int run_bearing_sim(int argc, char** argv) {
    CLI::App app{"bearing_sim: lubricated ball-bearing dynamics (Wijnant, Wensing & van Nijen 1999).\n"
                 "Reads a TOML bearing config; see configs/6202.toml and `bearing_sim keys`."};
    app.set_version_flag("--version",
                         std::string(common::program_version()) + " (" + common::git_commit() + ")");
    app.require_subcommand(1);

    CommonOptions contact_opts, static_opts, modes_opts, sweep_opts, run_opts, transient_opts;
    CLI::App* contact = app.add_subcommand(
        "contact", "ball-raceway contacts of the bearing with rigid rings under its axial load: Hertz "
                   "quantities and, over the speed sweep, sum velocity, Moes M and L, Delta_inf, dry and EHL "
                   "stiffness, contact damping of eq 11 of Wijnant et al. (1999) and of the configured law "
                   "(contact_static.csv, contact_speed.csv, contact_stiffness.csv)");
    add_common_options(contact, contact_opts);
    CLI::App* stat =
        app.add_subcommand("static", "static equilibrium under the operating loads: contact angles, "
                                     "ball loads, approaches, axial stiffness (static.csv, static.h5)");
    add_common_options(stat, static_opts);
    CLI::App* modes =
        app.add_subcommand("modes", "static equilibrium plus the undamped eigenfrequencies with mode labels "
                                    "at operating.shaft_speed (modes.csv, modes.h5)");
    add_common_options(modes, modes_opts);
    CLI::App* sweep =
        app.add_subcommand("sweep", "speed sweep: eigenfrequencies lubricated over dry, contact angles "
                                    "and loads with and without centrifugal force (sweep.csv, sweep.h5)");
    add_common_options(sweep, sweep_opts);
    CLI::App* run = app.add_subcommand(
        "run", "what the config's [analysis] section asks: static, modes and/or sweep (static.*, modes.*, "
               "sweep.*)");
    add_common_options(run, run_opts);
    CLI::App* transient = app.add_subcommand(
        "transient",
        "Newmark simulation under a random force, Welch mobilities and modal damping ratios "
        "from the real part of the mobility (eq 22 of Wijnant et al. 1999), the half-power bandwidth and "
        "the complex eigenvalues (transient.h5, modal_damping.csv, mobility.csv)");
    add_common_options(transient, transient_opts);
    CLI::App* keys =
        app.add_subcommand("keys", "list every config key with type, unit, default, range and doc");
    CLI::App* fields = app.add_subcommand(
        "fields", "list every output field (CSV and console column, JSON key, HDF5 name) with unit and doc");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (*contact) return run_contact_command(contact_opts);
    if (*stat) return run_analysis(static_opts, Task::statics);
    if (*modes) return run_analysis(modes_opts, Task::modes);
    if (*sweep) return run_analysis(sweep_opts, Task::sweep);
    if (*run) return run_analysis(run_opts, Task::run);
    if (*transient) return run_transient_command(transient_opts);
    if (*keys) {
        std::cout << "bearing_sim config keys:\n" << bearing_schema().describe();
        return 0;
    }
    if (*fields) return print_output_fields();
    return 1;
}

} // namespace bearing
