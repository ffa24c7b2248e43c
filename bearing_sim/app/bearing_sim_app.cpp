#include "bearing_sim/app/bearing_sim_app.hpp"

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/config/bearing_config.hpp"
#include "bearing_sim/analysis/contact_analysis.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "bearing_sim/app/bearing_transient_app.hpp"
#include "common/core/error.hpp"
#include "common/io/output.hpp"
#include "common/core/version.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <unistd.h>

namespace bearing {

namespace fs = std::filesystem;

namespace {

/// Options shared by the analysis subcommands.
struct CommonOptions {
    std::string config;
    std::vector<std::string> overrides;
    std::string out;
    bool json = false;
};

void add_common(CLI::App* sub, CommonOptions& o) {
    sub->add_option("config", o.config, "bearing config file (TOML), e.g. configs/6202.toml")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("--set", o.overrides,
                    "override a config key: --set operating.axial_load=100 (repeatable)")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sub->add_option("--out", o.out, "output directory (default: output.directory of the config)");
    sub->add_flag("--json", o.json,
                  "print the result as one JSON object on stdout (progress goes to stderr)");
}

double deg(double rad) {
    return rad * 180.0 / std::numbers::pi;
}

int run_contact(const CommonOptions& o) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    const fs::path out = o.out.empty() ? fs::path(cfg.output_directory) : fs::path(o.out);
    std::ostream& log = o.json ? std::cerr : std::cout;
    log << provenance(cfg, "contact") << "\n";
    log << "case " << cfg.name << ": Z = " << cfg.geometry.balls << ", D = " << cfg.geometry.ball_diameter
        << " m, d_m = " << cfg.geometry.pitch_diameter << " m, P_d = " << cfg.geometry.radial_clearance
        << " m, F_a = " << cfg.operating.axial_load << " N, eta0 = " << cfg.lubricant.eta0
        << " Pa s, alpha = " << cfg.lubricant.alpha << " 1/Pa (EHL law: "
        << (cfg.contact.model == ContactModel::ehl_table ? "table " + cfg.contact.table_path
                                                         : std::string("paper's corrected fits"))
        << ")\n";

    const ContactAnalysis a = run_contact_analysis(cfg);
    const common::Table st = static_table(a);
    const common::Table sp = speed_table(a);

    common::Table curve({"speed_rpm", "approach_m", "force_ehl_N", "stiffness_ehl_N_per_m", "force_dry_N",
                         "stiffness_dry_N_per_m", "L"});
    for (double rpm : {1000.0, 6000.0, cfg.sweep.max_rpm}) {
        if (rpm <= 0.0) continue;
        for (const auto& p : stiffness_curve(cfg, a.dry.contact_angle, a.dry.ball_load, rpm, 61))
            curve.row()
                .add(p.speed_rpm)
                .add(p.approach)
                .add(p.force_ehl)
                .add(p.stiffness_ehl)
                .add(p.force_dry)
                .add(p.stiffness_dry)
                .add(p.L);
    }
    common::ensure_output_directory(out);
    const std::string header =
        provenance(cfg, "contact") + "\nrigid rings, pure axial load, Harris equilibrium";
    common::write_text_atomic(
        out / "contact_stiffness.csv",
        curve.csv(header + "\ninner contact stiffness vs approach (Figure 5), EHL and dry"));
    common::write_text_atomic(out / "contact_static.csv", st.csv(header));
    common::write_text_atomic(out / "contact_speed.csv",
                              sp.csv(header +
                                     "\nper speed: EHL quantities at the dry-equilibrium ball load and "
                                     "contact angle; C_eq11: eq 11; C, c: the damping of the configured "
                                     "law (eq 9; fit_flags bit 16: eq 11 fallback, no table value); "
                                     "alpha_ehl, Q_ehl: rigid-ring equilibrium with EHL contacts"));
    write_effective_config(out, cfg, "contact");

    if (o.json) {
        nlohmann::json j;
        j["command"] = "contact";
        j["version"] = common::program_version();
        j["commit"] = common::git_commit();
        j["config"] = cfg.raw.source();
        j["set"] = cfg.overrides;
        j["contact_angle_deg"] = deg(a.dry.contact_angle);
        j["free_contact_angle_deg"] = deg(a.dry.free_angle);
        j["ball_load_N"] = a.dry.ball_load;
        j["axial_stiffness_N_per_m"] = a.dry.axial_stiffness;
        for (const auto& c : a.contacts)
            j["contacts"].push_back({{"race", c.race},
                                     {"Rx_m", c.Rx},
                                     {"Ry_m", c.Ry},
                                     {"kappa", c.kappa},
                                     {"a_m", c.a},
                                     {"b_m", c.b},
                                     {"p_h_Pa", c.p_h},
                                     {"approach_m", c.approach},
                                     {"stiffness_N_per_m", c.stiffness}});
        for (const auto& r : a.rows)
            j["speeds"].push_back({{"speed_rpm", r.speed_rpm},
                                   {"race", r.race},
                                   {"u_s_m_per_s", r.u_s},
                                   {"M", r.M},
                                   {"L", r.L},
                                   {"delta_inf", r.delta_inf},
                                   {"stiffness_dry_N_per_m", r.stiffness_dry},
                                   {"stiffness_ehl_N_per_m", r.stiffness_ehl},
                                   {"C_eq11", r.C_eq11},
                                   {"C", r.C},
                                   {"c_Ns_per_m", r.c},
                                   {"alpha_ehl_deg", deg(r.alpha_ehl)},
                                   {"Q_ehl_N", r.load_ehl},
                                   {"flags", r.flags}});
        j["output_directory"] = out.string();
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "\nDry rigid-ring equilibrium: contact angle " << deg(a.dry.contact_angle)
                  << " deg (free " << deg(a.dry.free_angle) << " deg), ball load " << a.dry.ball_load
                  << " N, axial shift " << a.dry.axial_shift << " m, axial stiffness "
                  << a.dry.axial_stiffness << " N/m\n\n"
                  << st.pretty() << "\nLubricated contacts over speed (contact law "
                  << to_string(cfg.contact.model == ContactModel::dry ? ContactModel::ehl_fit
                                                                      : cfg.contact.model)
                  << ", damping "
                  << to_string(cfg.contact.damping == ContactDamping::table ? ContactDamping::table
                                                                            : ContactDamping::eq11)
                  << "; C_eq11: the paper's eq 11; C, c: the "
                  << "damping the law uses, eq 9 - flag 16: eq 11 fallback where the table has none):\n"
                  << sp.pretty(4);
        if (!a.skipped_speeds.empty())
            std::cout << "(speed 0 rpm: no entrainment, the contacts are dry - see the static table)\n";
    }
    log << "wrote " << (out / "contact_static.csv").string() << ", " << (out / "contact_speed.csv").string()
        << ", " << (out / "contact_stiffness.csv").string() << ", "
        << (out / "effective_config.toml").string() << "\n";
    return 0;
}

fs::path output_dir(const CommonOptions& o, const BearingConfig& cfg) {
    return o.out.empty() ? fs::path(cfg.output_directory) : fs::path(o.out);
}

void echo_run(std::ostream& log, const BearingConfig& cfg, const std::string& command,
              const OuterRing& ring) {
    log << provenance(cfg, command) << "\n"
        << "case " << cfg.name << ": contact " << to_string(cfg.contact.model) << ", damping "
        << to_string(cfg.contact.damping) << ", F_a = " << cfg.operating.axial_load
        << " N, F_r = " << cfg.operating.radial_load << " N, speed " << cfg.operating.shaft_speed_rpm
        << " rpm, centrifugal " << (cfg.operating.centrifugal ? "on" : "off") << ", ring "
        << ring.description() << "\n";
}

nlohmann::json static_json(const BearingModel& model, const StaticResult& s) {
    nlohmann::json j;
    j["speed_rpm"] = model.speed_rpm();
    j["axial_stiffness_N_per_m"] = s.axial_stiffness;
    j["axial_displacement_m"] = s.axial_displacement;
    j["newton_iterations"] = s.iterations;
    for (const auto& b : s.balls)
        j["balls"].push_back({{"theta_deg", deg(b.theta)},
                              {"alpha_inner_deg", deg(b.inner.angle)},
                              {"alpha_outer_deg", deg(b.outer.angle)},
                              {"load_inner_N", b.inner.force},
                              {"load_outer_N", b.outer.force},
                              {"approach_inner_m", b.inner.approach},
                              {"approach_outer_m", b.outer.approach},
                              {"damping_inner_Ns_per_m", b.inner.damping},
                              {"damping_outer_Ns_per_m", b.outer.damping},
                              {"flags_inner", b.inner.flags},
                              {"flags_outer", b.outer.flags}});
    const ContactNotes notes = contact_notes(s.balls);
    j["contact_notes"] = {{"inner", notes.inner}, {"outer", notes.outer}};
    return j;
}

nlohmann::json modes_json(const BearingModel& model, const std::vector<BearingMode>& modes) {
    const ModalDamping damping = model.config().analysis.modal_damping;
    nlohmann::json j;
    j["speed_rpm"] = model.speed_rpm();
    j["modes"] = nlohmann::json::array();
    for (const auto& m : modes) {
        nlohmann::json e{{"f_hz", m.f_hz},
                         {"label", m.label},
                         {"harmonic", m.harmonic},
                         {"ball_energy_fraction", m.ball_fraction}};
        if (m.dynamic_iterations > 0) {
            e["f_static_hz"] = m.static_f_hz;
            e["dynamic_iterations"] = m.dynamic_iterations;
            e["dynamic_notes"] = common::describe_contact_flags(m.dynamic_flags);
        }
        if (damping != ModalDamping::none) {
            e["zeta"] = std::isfinite(m.zeta) ? nlohmann::json(m.zeta) : nlohmann::json(nullptr);
            if (damping == ModalDamping::dynamic)
                e["damping_notes"] = common::describe_contact_flags(m.damping_flags);
        }
        j["modes"].push_back(std::move(e));
    }
    return j;
}

void print_static(std::ostream& os, const StaticResult& s) {
    common::Table t({"ball", "theta_deg", "alpha_in_deg", "alpha_out_deg", "Q_in_N", "Q_out_N", "delta_in_m",
                     "delta_out_m"});
    for (std::size_t i = 0; i < s.balls.size(); ++i) {
        const auto& b = s.balls[i];
        t.row()
            .add(static_cast<double>(i + 1))
            .add(deg(b.theta))
            .add(deg(b.inner.angle))
            .add(deg(b.outer.angle))
            .add(b.inner.force)
            .add(b.outer.force)
            .add(b.inner.approach)
            .add(b.outer.approach);
    }
    os << "static equilibrium (" << s.iterations << " Newton iterations, residual " << s.residual
       << " N): axial stiffness " << s.axial_stiffness << " N/m, mean axial ring displacement "
       << s.axial_displacement << " m\n"
       << t.pretty();
    const ContactNotes notes = contact_notes(s.balls);
    if (!notes.inner.empty()) os << "inner contacts: " << notes.inner << "\n";
    if (!notes.outer.empty()) os << "outer contacts: " << notes.outer << "\n";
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
    std::vector<std::string> cols{"mode", "f_hz", "label", "harmonic", "ball_energy"};
    if (dynamic) cols.push_back("f_static_hz");
    if (damping != ModalDamping::none) cols.push_back("zeta");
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

/// Progress lines on stderr ("done/total, ETA").
std::function<void(int, int)> progress_printer(const std::string& what) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool tty = ::isatty(2) != 0;
    return [=](int done, int total) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = done > 0 ? el / done * (total - done) : 0.0;
        std::fprintf(stderr, "%s%s %d/%d, %.1f s elapsed, ETA %.1f s%s", tty ? "\r" : "", what.c_str(), done,
                     total, el, eta, tty && done < total ? "" : "\n");
        std::fflush(stderr);
    };
}

enum class Task { statics, modes, sweep, run };

int run_analysis(const CommonOptions& o, Task task) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    const fs::path out = output_dir(o, cfg);
    std::ostream& log = o.json ? std::cerr : std::cout;
    const auto t0 = std::chrono::steady_clock::now();
    const std::shared_ptr<const OuterRing> ring = build_outer_ring(cfg);
    const double t_ring = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string name = task == Task::statics ? "static"
                             : task == Task::modes ? "modes"
                             : task == Task::sweep ? "sweep"
                                                   : "run";
    echo_run(log, cfg, name, *ring);
    log << "outer ring built in " << t_ring << " s\n";

    const bool do_static = task == Task::statics || task == Task::modes ||
                           (task == Task::run && (cfg.analysis.statics || cfg.analysis.modes));
    const bool do_modes = task == Task::modes || (task == Task::run && cfg.analysis.modes);
    const bool do_sweep = task == Task::sweep || (task == Task::run && cfg.analysis.sweep);
    nlohmann::json j;
    j["command"] = name;
    j["version"] = common::program_version();
    j["commit"] = common::git_commit();
    j["config"] = cfg.raw.source();
    j["set"] = cfg.overrides;
    j["ring"] = ring->description();
    // Everything is computed before the first file is written: a failed analysis leaves no output.
    std::vector<std::function<void()>> writes{[&] { write_effective_config(out, cfg, name); }};
    std::optional<BearingModel> model_store;
    std::optional<StaticResult> static_store;
    std::vector<BearingMode> modes_store;
    std::optional<SweepResult> sweep_store;
    if (do_static) {
        BearingModel& model = model_store.emplace(cfg, ring);
        const StaticResult& s = static_store.emplace(run_static(model));
        writes.push_back([&] { write_static(out, cfg, *model_store, *static_store); });
        if (!o.json) print_static(std::cout, s);
        j["static"] = static_json(model, s);
        if (do_modes) {
            auto& modes = modes_store =
                solve_modes(model, s.x, cfg.analysis.max_frequency_hz, 1000, cfg.contact.dynamic_stiffness);
            if (cfg.analysis.modal_damping != ModalDamping::none)
                modal_damping(model, s.x, modes, cfg.analysis.modal_damping == ModalDamping::dynamic);
            writes.push_back([&] { write_modes(out, cfg, *model_store, modes_store); });
            if (!o.json) {
                std::cout << "\nnatural frequencies below " << cfg.analysis.max_frequency_hz
                          << " Hz (ball modes omitted; all in modes.csv):\n";
                print_modes(std::cout, modes, true, cfg.analysis.modal_damping);
            }
            const nlohmann::json mj = modes_json(model, modes);
            j["speed_rpm"] = mj["speed_rpm"];
            j["modes"] = mj["modes"];
        }
    }
    if (do_sweep) {
        const SweepResult& sw =
            sweep_store.emplace(run_speed_sweep(cfg, ring, progress_printer("speed sweep")));
        writes.push_back([&] { write_sweep(out, cfg, *sweep_store); });
        double total = 0.0;
        for (const auto& p : sw.points)
            total += p.wall_s;
        if (!o.json) {
            std::cout << "\nspeed sweep: " << sw.points.size() << " speeds in " << total
                      << " s; lubricated/dry ratios:\n";
            std::vector<std::string> cols{"speed_rpm", "alpha_in_deg", "alpha_out_deg", "Q_in_N"};
            for (const auto& k : sw.keys)
                cols.push_back(k);
            common::Table r(cols);
            for (const auto& p : sw.points) {
                r.row().add(p.speed_rpm).add(deg(p.alpha_inner)).add(deg(p.alpha_outer)).add(p.force_inner);
                for (std::size_t k = 0; k < sw.keys.size(); ++k)
                    r.add(p.f_dry[k] > 0 ? p.f_lubricated[k] / p.f_dry[k] : 0.0);
            }
            std::cout << r.pretty(5);
        }
        const std::vector<std::string> uncertain = uncertain_tracks(sw);
        for (const auto& w : uncertain)
            std::cerr << "warning: speed sweep: " << w << "\n";
        j["sweep"]["keys"] = sw.keys;
        j["sweep"]["uncertain_track_mac"] = uncertain_track_mac;
        j["sweep"]["uncertain_tracks"] = uncertain;
        for (const auto& p : sw.points)
            j["sweep"]["points"].push_back({{"speed_rpm", p.speed_rpm},
                                            {"f_lubricated_hz", p.f_lubricated},
                                            {"f_dry_hz", p.f_dry},
                                            {"mac_lubricated", p.mac_lubricated},
                                            {"mac_dry", p.mac_dry},
                                            {"mac_lub_dry", p.mac_lub_dry},
                                            {"label_lubricated", p.label_lubricated},
                                            {"label_dry", p.label_dry},
                                            {"alpha_inner_deg", deg(p.alpha_inner)},
                                            {"alpha_outer_deg", deg(p.alpha_outer)},
                                            {"alpha_inner_nocf_deg", deg(p.alpha_inner_nocf)},
                                            {"load_inner_N", p.force_inner},
                                            {"load_inner_nocf_N", p.force_inner_nocf}});
        j["sweep"]["wall_s"] = total;
    }
    common::ensure_output_directory(out);
    for (const auto& w : writes)
        w();
    if (o.json) std::cout << j.dump(2) << "\n";
    log << "results in " << out.string() << "\n";
    return 0;
}

} // namespace

int run_bearing_sim(int argc, char** argv) {
    CLI::App app{"bearing_sim: lubricated ball-bearing dynamics (Wijnant, Wensing & van Nijen 1999).\n"
                 "Reads a TOML bearing config; see configs/6202.toml and `bearing_sim keys`."};
    app.set_version_flag("--version",
                         std::string(common::program_version()) + " (" + common::git_commit() + ")");
    app.require_subcommand(1);

    CommonOptions contact_opts;
    CLI::App* contact = app.add_subcommand(
        "contact", "ball-raceway contacts of the rigid-ring bearing under axial load: Hertz quantities and, "
                   "over the speed sweep, u_s, M, L, Delta_inf, dry/EHL stiffness and eq 11 damping");
    add_common(contact, contact_opts);

    CommonOptions static_opts, modes_opts, sweep_opts, run_opts;
    CLI::App* stat =
        app.add_subcommand("static", "static equilibrium under the operating loads: contact angles, "
                                     "ball loads, approaches, axial stiffness (static.csv, static.h5)");
    add_common(stat, static_opts);
    CLI::App* modes =
        app.add_subcommand("modes", "equilibrium plus undamped eigenfrequencies with mode labels at "
                                    "operating.shaft_speed (modes.csv, modes.h5)");
    add_common(modes, modes_opts);
    CLI::App* sweep =
        app.add_subcommand("sweep", "speed sweep: eigenfrequencies lubricated over dry, contact angles "
                                    "and loads with and without centrifugal force (sweep.csv, sweep.h5)");
    add_common(sweep, sweep_opts);
    CLI::App* run =
        app.add_subcommand("run", "what the config's [analysis] section asks (static, modes, sweep)");
    add_common(run, run_opts);

    CommonOptions transient_opts;
    CLI::App* transient = app.add_subcommand(
        "transient",
        "Newmark simulation under a random force, Welch mobilities and modal damping (real part eq 22, "
        "half-power, complex eigenvalues) (transient.h5, modal_damping.csv, mobility.csv)");
    add_common(transient, transient_opts);

    CLI::App* keys =
        app.add_subcommand("keys", "list every config key with type, unit, default, range and doc");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (*contact) return run_contact(contact_opts);
    if (*stat) return run_analysis(static_opts, Task::statics);
    if (*modes) return run_analysis(modes_opts, Task::modes);
    if (*sweep) return run_analysis(sweep_opts, Task::sweep);
    if (*run) return run_analysis(run_opts, Task::run);
    if (*transient)
        return run_transient_command(transient_opts.config, transient_opts.overrides, transient_opts.out,
                                     transient_opts.json);
    if (*keys) {
        std::cout << "bearing_sim config keys:\n" << bearing_schema().describe();
        return 0;
    }
    return 1;
}

} // namespace bearing
