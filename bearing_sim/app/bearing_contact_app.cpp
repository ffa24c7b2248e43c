#include "bearing_sim/app/bearing_contact_app.hpp"

#include "bearing_sim/analysis/contact_analysis.hpp"
#include "bearing_sim/io/output_fields.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "common/core/error.hpp"
#include "common/io/output.hpp"

#include <iostream>

namespace bearing {

namespace fs = std::filesystem;

namespace {

void echo_contact_case(std::ostream& log, const BearingConfig& cfg) {
    log << provenance(cfg, "contact") << "\n";
    log << "case " << cfg.name << ": Z = " << cfg.geometry.balls << ", D = " << cfg.geometry.ball_diameter
        << " m, d_m = " << cfg.geometry.pitch_diameter << " m, P_d = " << cfg.geometry.radial_clearance
        << " m, F_a = " << cfg.operating.axial_load << " N, eta0 = " << cfg.lubricant.eta0
        << " Pa s, alpha = " << cfg.lubricant.alpha << " 1/Pa (EHL law: "
        << (cfg.contact.model == ContactModel::ehl_table ? "table " + cfg.contact.table_path
                                                         : std::string("paper's corrected fits"))
        << ")\n";
}

/// Inner-contact stiffness vs approach at 1000 rpm, 6000 rpm and the sweep's top speed (Figure 5).
common::Table stiffness_curve_table(const BearingConfig& cfg, const ContactAnalysis& a) {
    using namespace field;
    common::Table curve(
        {speed.name, approach.name, force_ehl.name, k_ehl.name, force_dry.name, k_dry.name, L.name});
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
    return curve;
}

void write_contact_files(const fs::path& out, const BearingConfig& cfg, const ContactAnalysis& a) {
    const common::Table curve = stiffness_curve_table(cfg, a);
    common::ensure_output_directory(out);
    const std::string header =
        provenance(cfg, "contact") + "\nrigid rings, pure axial load, Harris equilibrium";
    common::write_text_atomic(
        out / "contact_stiffness.csv",
        curve.csv(header + "\ninner contact stiffness vs approach (Figure 5), EHL and dry"));
    common::write_text_atomic(out / "contact_static.csv", static_table(a).csv(header));
    common::write_text_atomic(
        out / "contact_speed.csv",
        speed_table(a).csv(header + "\nper speed: EHL quantities at the dry-equilibrium ball load "
                                    "and contact angle; C_eq11: eq 11; C, c: the damping of the "
                                    "configured law (eq 9; flags bit 16: eq 11 fallback, no "
                                    "table value); alpha_ehl, Q_ehl: rigid-ring equilibrium "
                                    "with EHL contacts"));
    write_effective_config(out, cfg, "contact");
}

nlohmann::json contact_json(const BearingConfig& cfg, const ContactAnalysis& a, const fs::path& out) {
    using namespace field;
    nlohmann::json j = json_header(cfg, "contact");
    j[alpha.name] = deg(a.dry.contact_angle);
    j[alpha_free.name] = deg(a.dry.free_angle);
    j[Q.name] = a.dry.ball_load;
    j[axial_stiffness.name] = a.dry.axial_stiffness;
    for (const auto& s : a.contacts)
        j["contacts"].push_back({{race.name, s.race},
                                 {Rx.name, s.Rx},
                                 {Ry.name, s.Ry},
                                 {kappa.name, s.kappa},
                                 {field::a.name, s.a},
                                 {field::b.name, s.b},
                                 {p_h.name, s.p_h},
                                 {approach.name, s.approach},
                                 {k_dry.name, s.stiffness}});
    for (const auto& r : a.rows)
        j["speeds"].push_back({{speed.name, r.speed_rpm},
                               {race.name, r.race},
                               {u_s.name, r.u_s},
                               {M.name, r.M},
                               {L.name, r.L},
                               {delta_inf.name, r.delta_inf},
                               {k_dry.name, r.stiffness_dry},
                               {k_ehl.name, r.stiffness_ehl},
                               {C_eq11.name, r.C_eq11},
                               {C.name, r.C},
                               {c.name, r.c},
                               {alpha_ehl.name, deg(r.alpha_ehl)},
                               {Q_ehl.name, r.load_ehl},
                               {flags.name, r.flags}});
    j["output_directory"] = out.string();
    return j;
}

void print_contact(std::ostream& os, const BearingConfig& cfg, const ContactAnalysis& a) {
    const ContactModel law =
        cfg.contact.model == ContactModel::dry ? ContactModel::ehl_fit : cfg.contact.model;
    const ContactDamping damping =
        cfg.contact.damping == ContactDamping::table ? ContactDamping::table : ContactDamping::eq11;
    os << "\nDry rigid-ring equilibrium: contact angle " << deg(a.dry.contact_angle) << " deg (free "
       << deg(a.dry.free_angle) << " deg), ball load " << a.dry.ball_load << " N, axial shift "
       << a.dry.axial_shift << " m, axial stiffness " << a.dry.axial_stiffness << " N/m\n\n"
       << static_table(a).pretty() << "\nLubricated contacts over speed (contact law " << to_string(law)
       << ", damping " << to_string(damping) << "; C_eq11: the paper's eq 11; C, c: the "
       << "damping the law uses, eq 9 - flag 16: eq 11 fallback where the table has none):\n"
       << speed_table(a).pretty(4);
    if (!a.skipped_speeds.empty())
        os << "(speed 0 rpm: no entrainment, the contacts are dry - see the static table)\n";
}

} // namespace

int run_contact_command(const CommonOptions& o) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    const fs::path out = output_dir(o, cfg);
    std::ostream& log = log_stream(o);
    echo_contact_case(log, cfg);
    const ContactAnalysis a = run_contact_analysis(cfg);
    write_contact_files(out, cfg, a);
    if (o.json)
        std::cout << contact_json(cfg, a, out).dump(2) << "\n";
    else
        print_contact(std::cout, cfg, a);
    log << "wrote " << (out / "contact_static.csv").string() << ", " << (out / "contact_speed.csv").string()
        << ", " << (out / "contact_stiffness.csv").string() << ", "
        << (out / "effective_config.toml").string() << "\n";
    return 0;
}

} // namespace bearing
