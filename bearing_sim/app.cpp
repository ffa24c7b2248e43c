#include "bearing_sim/app.hpp"

#include "bearing_sim/bearing_config.hpp"
#include "bearing_sim/contact_analysis.hpp"
#include "common/error.hpp"
#include "common/output.hpp"
#include "common/version.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>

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
    sub->add_option("--set", o.overrides, "override a config key: --set operating.axial_load=100 (repeatable)")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sub->add_option("--out", o.out, "output directory (default: output.directory of the config)");
    sub->add_flag("--json", o.json, "print the result as one JSON object on stdout (progress goes to stderr)");
}

std::string provenance(const BearingConfig& cfg, const std::string& command) {
    return "bearing_sim " + command + " | version " + common::program_version() + " | commit " +
           common::git_commit() + " | config " + cfg.raw.source();
}

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

int run_contact(const CommonOptions& o) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    const fs::path out = o.out.empty() ? fs::path(cfg.output_directory) : fs::path(o.out);
    std::ostream& log = o.json ? std::cerr : std::cout;
    log << provenance(cfg, "contact") << "\n";
    log << "case " << cfg.name << ": Z = " << cfg.geometry.balls << ", D = " << cfg.geometry.ball_diameter
        << " m, d_m = " << cfg.geometry.pitch_diameter << " m, P_d = " << cfg.geometry.radial_clearance
        << " m, F_a = " << cfg.operating.axial_load << " N, eta0 = " << cfg.lubricant.eta0
        << " Pa s, alpha = " << cfg.lubricant.alpha << " 1/Pa (EHL: paper's corrected fits, eq 11 damping)\n";

    const ContactAnalysis a = run_contact_analysis(cfg);
    const common::Table st = static_table(a);
    const common::Table sp = speed_table(a);

    common::ensure_output_directory(out);
    const std::string header = provenance(cfg, "contact") + "\nrigid rings, pure axial load, Harris equilibrium";
    common::write_text_atomic(out / "contact_static.csv", st.csv(header));
    common::write_text_atomic(out / "contact_speed.csv",
                              sp.csv(header + "\nper speed: EHL quantities at the dry-equilibrium ball load and "
                                              "contact angle; alpha_ehl, Q_ehl: rigid-ring equilibrium with EHL "
                                              "contacts"));
    common::write_text_atomic(out / "effective_config.toml",
                              "# " + provenance(cfg, "contact") + "\n" + cfg.effective_toml);

    if (o.json) {
        nlohmann::json j;
        j["command"] = "contact";
        j["version"] = common::program_version();
        j["commit"] = common::git_commit();
        j["config"] = cfg.raw.source();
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
                                   {"c_eq11_Ns_per_m", r.c_eq11},
                                   {"alpha_ehl_deg", deg(r.alpha_ehl)},
                                   {"Q_ehl_N", r.load_ehl},
                                   {"flags", r.flags}});
        j["output_directory"] = out.string();
        std::cout << j.dump(2) << "\n";
    } else {
        std::cout << "\nDry rigid-ring equilibrium: contact angle " << deg(a.dry.contact_angle)
                  << " deg (free " << deg(a.dry.free_angle) << " deg), ball load " << a.dry.ball_load
                  << " N, axial shift " << a.dry.axial_shift << " m, axial stiffness " << a.dry.axial_stiffness
                  << " N/m\n\n"
                  << st.pretty() << "\nLubricated contacts over speed (paper's fits):\n"
                  << sp.pretty(4);
        if (!a.skipped_speeds.empty())
            std::cout << "(speed 0 rpm: no entrainment, the contacts are dry - see the static table)\n";
    }
    log << "wrote " << (out / "contact_static.csv").string() << ", " << (out / "contact_speed.csv").string()
        << ", " << (out / "effective_config.toml").string() << "\n";
    return 0;
}

} // namespace

int run_bearing_sim(int argc, char** argv) {
    CLI::App app{"bearing_sim: lubricated ball-bearing dynamics (Wijnant, Wensing & van Nijen 1999).\n"
                 "Reads a TOML bearing config; see configs/6202.toml and `bearing_sim keys`."};
    app.set_version_flag("--version", std::string(common::program_version()) + " (" + common::git_commit() + ")");
    app.require_subcommand(1);

    CommonOptions contact_opts;
    CLI::App* contact = app.add_subcommand(
        "contact", "ball-raceway contacts of the rigid-ring bearing under axial load: Hertz quantities and, "
                   "over the speed sweep, u_s, M, L, Delta_inf, dry/EHL stiffness and eq 11 damping");
    add_common(contact, contact_opts);

    CLI::App* keys = app.add_subcommand("keys", "list every config key with type, unit, default, range and doc");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    if (*contact) return run_contact(contact_opts);
    if (*keys) {
        std::cout << "bearing_sim config keys:\n" << bearing_schema().describe();
        return 0;
    }
    return 1;
}

} // namespace bearing
