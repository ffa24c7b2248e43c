#include "bearing_sim/io/results_io.hpp"

#include "common/physics/contact_law.hpp"
#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/core/version.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

namespace bearing {

namespace fs = std::filesystem;

namespace {

double deg(double rad) {
    return rad * 180.0 / std::numbers::pi;
}

/// Refuses to write non-finite numbers into result files.
void check_finite(const std::vector<double>& v, const std::string& what) {
    for (double x : v)
        if (!std::isfinite(x)) throw common::Error("refusing to write a non-finite value into " + what);
}

void write_common_attributes(common::h5::File& f, const BearingConfig& cfg, const std::string& command) {
    f.set_attribute("/", "program", "bearing_sim " + command);
    f.set_attribute("/", "version", common::program_version());
    f.set_attribute("/", "git_commit", common::git_commit());
    f.set_attribute("/", "config_file", cfg.raw.source());
    f.set_attribute("/", "config_overrides", overrides_text(cfg));
    f.set_attribute("/", "effective_config", cfg.effective_toml);
    f.set_attribute("/", "contact_model", to_string(cfg.contact.model));
}

} // namespace

std::string overrides_text(const BearingConfig& cfg) {
    std::string s;
    for (const std::string& o : cfg.overrides)
        s += " --set " + o;
    return s;
}

std::string provenance(const BearingConfig& cfg, const std::string& command) {
    return "bearing_sim " + command + " | version " + common::program_version() + " | commit " +
           common::git_commit() + " | config " + cfg.raw.source() + overrides_text(cfg);
}

void write_effective_config(const fs::path& dir, const BearingConfig& cfg, const std::string& command) {
    common::write_text_atomic(dir / "effective_config.toml",
                              "# " + provenance(cfg, command) + "\n" + cfg.effective_toml);
}

ContactNotes contact_notes(const std::vector<BallEval>& balls) {
    unsigned fi = 0, fo = 0;
    for (const BallEval& b : balls) {
        fi |= b.inner.flags;
        fo |= b.outer.flags;
    }
    return {common::describe_contact_flags(fi), common::describe_contact_flags(fo)};
}

void write_static(const fs::path& dir, const BearingConfig& cfg, const BearingModel& model,
                  const StaticResult& s) {
    common::Table t({"ball", "theta_deg", "alpha_inner_deg", "alpha_outer_deg", "Q_inner_N", "Q_outer_N",
                     "approach_inner_m", "approach_outer_m", "k_inner_N_per_m", "k_outer_N_per_m",
                     "u_s_m_per_s", "M_inner", "L_inner", "M_outer", "L_outer", "c_inner_Ns_per_m",
                     "c_outer_Ns_per_m", "flags_inner", "flags_outer"});
    std::vector<double> ai, ao, fi, fo, di, dout, th;
    for (std::size_t i = 0; i < s.balls.size(); ++i) {
        const BallEval& b = s.balls[i];
        t.row()
            .add(static_cast<double>(i + 1))
            .add(deg(b.theta))
            .add(deg(b.inner.angle))
            .add(deg(b.outer.angle))
            .add(b.inner.force)
            .add(b.outer.force)
            .add(b.inner.approach)
            .add(b.outer.approach)
            .add(b.inner.stiffness)
            .add(b.outer.stiffness)
            .add(b.inner.sum_velocity)
            .add(b.inner.M)
            .add(b.inner.L)
            .add(b.outer.M)
            .add(b.outer.L)
            .add(b.inner.damping)
            .add(b.outer.damping)
            .add(static_cast<double>(b.inner.flags))
            .add(static_cast<double>(b.outer.flags));
        th.push_back(b.theta);
        ai.push_back(b.inner.angle);
        ao.push_back(b.outer.angle);
        fi.push_back(b.inner.force);
        fo.push_back(b.outer.force);
        di.push_back(b.inner.approach);
        dout.push_back(b.outer.approach);
    }
    const std::string header = provenance(cfg, "static") + "\nring: " + model.ring().description() +
                               "\nspeed " + common::format_value(model.speed_rpm()) +
                               " rpm, axial stiffness " + common::format_value(s.axial_stiffness) + " N/m";
    const ContactNotes notes = contact_notes(s.balls);
    const std::string flag_note =
        "\nflags (common::ContactFlag bits): inner: " + (notes.inner.empty() ? "none" : notes.inner) +
        "; outer: " + (notes.outer.empty() ? "none" : notes.outer);
    common::write_text_atomic(dir / "static.csv", t.csv(header + flag_note));

    const std::vector<double> x(s.x.data(), s.x.data() + s.x.size());
    for (const std::vector<double>* v :
         std::initializer_list<const std::vector<double>*>{&x, &th, &ai, &ao, &fi, &fo, &di, &dout})
        check_finite(*v, "static.h5");
    common::TemporaryFile tmp(dir / "static.h5");
    {
        common::h5::File f = common::h5::File::create(tmp.path());
        write_common_attributes(f, cfg, "static");
        f.write("/state/x", x);
        f.set_attribute("/state/x", "meaning",
                        "outer-ring generalised coordinates, then (v, w) of each ball");
        f.set_attribute("/state/x", "unit", "m");
        f.write("/balls/theta", th);
        f.set_attribute("/balls/theta", "unit", "rad");
        f.write("/balls/alpha_inner", ai);
        f.write("/balls/alpha_outer", ao);
        f.set_attribute("/balls/alpha_inner", "unit", "rad");
        f.set_attribute("/balls/alpha_outer", "unit", "rad");
        f.write("/balls/load_inner", fi);
        f.write("/balls/load_outer", fo);
        f.set_attribute("/balls/load_inner", "unit", "N");
        f.set_attribute("/balls/load_outer", "unit", "N");
        f.write("/balls/approach_inner", di);
        f.write("/balls/approach_outer", dout);
        f.set_attribute("/balls/approach_inner", "unit", "m");
        f.set_attribute("/balls/approach_outer", "unit", "m");
        f.set_attribute("/", "speed_rpm", model.speed_rpm());
        f.set_attribute("/", "axial_stiffness_N_per_m", s.axial_stiffness);
        f.set_attribute("/", "axial_displacement_m", s.axial_displacement);
        f.set_attribute("/", "ring_model", model.ring().description());
        f.set_attribute("/", "newton_iterations", static_cast<std::int64_t>(s.iterations));
        f.set_attribute("/", "residual_N", s.residual);
        f.set_attribute("/", "contact_notes_inner", notes.inner);
        f.set_attribute("/", "contact_notes_outer", notes.outer);
    }
    tmp.commit();
}

void write_modes(const fs::path& dir, const BearingConfig& cfg, const BearingModel& model,
                 const std::vector<BearingMode>& modes) {
    const bool dynamic = cfg.contact.dynamic_stiffness;
    std::vector<std::string> cols{
        "mode", "f_hz", "label", "harmonic", "ball_energy_fraction", "ring_axial_fraction"};
    if (dynamic) cols.insert(cols.end(), {"f_static_hz", "dynamic_iterations", "dynamic_notes"});
    const ModalDamping damping = cfg.analysis.modal_damping;
    if (damping != ModalDamping::none) cols.push_back("zeta");
    if (damping == ModalDamping::dynamic) cols.push_back("damping_notes");
    common::Table t(cols);
    std::vector<double> f;
    std::string labels;
    for (std::size_t i = 0; i < modes.size(); ++i) {
        t.row()
            .add(static_cast<double>(i + 1))
            .add(modes[i].f_hz)
            .add(modes[i].label)
            .add(static_cast<double>(modes[i].harmonic))
            .add(modes[i].ball_fraction)
            .add(modes[i].axial_fraction);
        if (dynamic)
            t.add(modes[i].dynamic_iterations > 0 ? modes[i].static_f_hz : modes[i].f_hz)
                .add(static_cast<double>(modes[i].dynamic_iterations))
                .add(common::describe_contact_flags(modes[i].dynamic_flags));
        if (damping != ModalDamping::none) t.add(modes[i].zeta);
        if (damping == ModalDamping::dynamic) t.add(common::describe_contact_flags(modes[i].damping_flags));
        f.push_back(modes[i].f_hz);
        labels += (i ? "," : "") + modes[i].label;
    }
    const std::string damping_note =
        damping == ModalDamping::constant
            ? "\nzeta: modal damping phi^T C phi / (2 omega) with the contact dampers (contact.damping = " +
                  to_string(cfg.contact.damping) + ")"
        : damping == ModalDamping::dynamic
            ? std::string(
                  "\nzeta: modal damping phi^T C(f) phi / (2 omega), each contact's C(w) at the mode's own "
                  "frequency (table impedance section); damping_notes: where that was not possible")
            : std::string();
    common::write_text_atomic(dir / "modes.csv",
                              t.csv(provenance(cfg, "modes") + "\nring: " + model.ring().description() +
                                    "\nspeed " + common::format_value(model.speed_rpm()) + " rpm" +
                                    damping_note));
    check_finite(f, "modes.h5");
    std::vector<double> shapes;
    for (const auto& m : modes)
        shapes.insert(shapes.end(), m.shape.data(), m.shape.data() + m.shape.size());
    check_finite(shapes, "modes.h5");
    common::TemporaryFile tmp(dir / "modes.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        write_common_attributes(h, cfg, "modes");
        h.write("/modes/f_hz", f);
        h.set_attribute("/modes/f_hz", "unit", "Hz");
        h.set_attribute("/modes/f_hz", "labels", labels);
        if (dynamic) {
            std::vector<double> fs;
            for (const auto& m : modes)
                fs.push_back(m.dynamic_iterations > 0 ? m.static_f_hz : m.f_hz);
            h.write("/modes/f_static_hz", fs);
            h.set_attribute("/modes/f_static_hz", "unit", "Hz");
            h.set_attribute("/modes/f_static_hz", "meaning",
                            "frequency of each mode with the static contact stiffness (f_hz: with the "
                            "contacts' dynamic stiffness at the mode's own frequency)");
        }
        if (damping != ModalDamping::none) {
            std::vector<double> z;
            std::vector<std::int32_t> zf;
            for (const auto& m : modes) {
                z.push_back(m.zeta);
                zf.push_back(static_cast<std::int32_t>(m.damping_flags));
            }
            h.write("/modes/zeta", z);
            h.set_attribute(
                "/modes/zeta", "meaning",
                damping == ModalDamping::constant
                    ? "modal damping ratio phi^T C phi / (2 omega), contact dampers of contact.damping "
                      "(NaN: mode at 0 Hz)"
                    : "modal damping ratio phi^T C(f) phi / (2 omega), each contact's C(w) at the "
                      "mode's frequency from the table's impedance section (NaN: mode at 0 Hz)");
            if (damping == ModalDamping::dynamic) {
                h.write("/modes/damping_flags", std::span<const std::int32_t>(zf), {zf.size()});
                h.set_attribute("/modes/damping_flags", "meaning",
                                "common::ContactFlag bits of the contacts' C(w) per mode (0: all tabulated)");
            }
        }
        h.write("/modes/shapes", shapes, {modes.size(), static_cast<std::size_t>(model.size())});
        h.set_attribute("/modes/shapes", "meaning",
                        "row i: mass-normalised shape of mode i (state layout of /state/x)");
        h.set_attribute("/", "speed_rpm", model.speed_rpm());
        h.set_attribute("/", "ring_model", model.ring().description());
    }
    tmp.commit();
}

void write_sweep(const fs::path& dir, const BearingConfig& cfg, const SweepResult& sw) {
    std::vector<std::string> cols{"speed_rpm",
                                  "alpha_inner_deg",
                                  "alpha_outer_deg",
                                  "alpha_inner_nocf_deg",
                                  "alpha_outer_nocf_deg",
                                  "alpha_dry_deg",
                                  "Q_inner_N",
                                  "Q_outer_N",
                                  "Q_inner_nocf_N",
                                  "Q_outer_nocf_N",
                                  "Q_dry_N",
                                  "axial_stiffness_N_per_m"};
    std::vector<std::string> names;
    for (const auto& k : sw.keys) {
        std::string c = k;
        for (char& ch : c)
            if (ch == ' ' || ch == '-') ch = '_';
        cols.push_back("f_" + c + "_hz");
        cols.push_back("f_dry_" + c + "_hz");
        cols.push_back("ratio_" + c);
        names.push_back(c);
    }
    // The MAC columns come last, after every frequency and ratio column, so that readers by column
    // position of the layout without them keep working.
    for (const auto& c : names)
        cols.push_back("mac_" + c);
    const bool dynamic = cfg.contact.dynamic_stiffness;
    if (dynamic) cols.push_back("dynamic_notes");
    // modal damping last (after every column of the layout without it)
    const ModalDamping damping = cfg.analysis.modal_damping;
    if (damping != ModalDamping::none)
        for (const auto& c : names)
            cols.push_back("zeta_" + c);
    if (damping == ModalDamping::dynamic) cols.push_back("damping_notes");
    common::Table t(cols);
    const std::size_t n = sw.points.size(), m = sw.keys.size();
    std::vector<double> speed, flub(n * m), fdry(n * m), mlub(n * m), mdry(n * m), mld(n * m), ai, ao, ain,
        aon, ad, qi, qo, qin, qon, qd, ka;
    std::vector<std::int32_t> dflags(n * m, 0), zflags(n * m, 0);
    constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> zeta(n * m, nan_value);
    for (std::size_t i = 0; i < n; ++i) {
        const SweepPoint& p = sw.points[i];
        t.row()
            .add(p.speed_rpm)
            .add(deg(p.alpha_inner))
            .add(deg(p.alpha_outer))
            .add(deg(p.alpha_inner_nocf))
            .add(deg(p.alpha_outer_nocf))
            .add(deg(p.alpha_dry))
            .add(p.force_inner)
            .add(p.force_outer)
            .add(p.force_inner_nocf)
            .add(p.force_outer_nocf)
            .add(p.force_dry)
            .add(p.axial_stiffness);
        for (std::size_t k = 0; k < m; ++k) {
            t.add(p.f_lubricated[k])
                .add(p.f_dry[k])
                .add(p.f_dry[k] > 0 ? p.f_lubricated[k] / p.f_dry[k] : 0.0);
            flub[i * m + k] = p.f_lubricated[k];
            fdry[i * m + k] = p.f_dry[k];
            mlub[i * m + k] = p.mac_lubricated[k];
            mdry[i * m + k] = p.mac_dry[k];
            mld[i * m + k] = p.mac_lub_dry[k];
        }
        for (std::size_t k = 0; k < m; ++k)
            t.add(std::min({p.mac_lubricated[k], p.mac_dry[k], p.mac_lub_dry[k]}));
        if (dynamic) {
            unsigned any = 0;
            for (std::size_t k = 0; k < m; ++k) {
                const unsigned fl = k < p.dynamic_flags.size() ? p.dynamic_flags[k] : 0u;
                any |= fl;
                dflags[i * m + k] = static_cast<std::int32_t>(fl);
            }
            t.add(common::describe_contact_flags(any));
        }
        if (damping != ModalDamping::none) {
            unsigned any = 0;
            for (std::size_t k = 0; k < m; ++k) {
                const double z = k < p.zeta_lubricated.size() ? p.zeta_lubricated[k] : nan_value;
                t.add(z);
                zeta[i * m + k] = z;
                const unsigned fl = k < p.damping_flags.size() ? p.damping_flags[k] : 0u;
                any |= fl;
                zflags[i * m + k] = static_cast<std::int32_t>(fl);
            }
            if (damping == ModalDamping::dynamic) t.add(common::describe_contact_flags(any));
        }
        speed.push_back(p.speed_rpm);
        ai.push_back(p.alpha_inner);
        ao.push_back(p.alpha_outer);
        ain.push_back(p.alpha_inner_nocf);
        aon.push_back(p.alpha_outer_nocf);
        ad.push_back(p.alpha_dry);
        qi.push_back(p.force_inner);
        qo.push_back(p.force_outer);
        qin.push_back(p.force_inner_nocf);
        qon.push_back(p.force_outer_nocf);
        qd.push_back(p.force_dry);
        ka.push_back(p.axial_stiffness);
    }
    common::write_text_atomic(
        dir / "sweep.csv",
        t.csv(provenance(cfg, "sweep") + "\nfrequencies: lubricated (" + to_string(cfg.contact.model) +
              ") and dry; each mode of the dry 0 rpm reference followed from speed "
              "to speed by its shape (mass-weighted MAC), named at the reference; "
              "ratio = lubricated/dry; mac = smallest MAC of the lubricated and dry "
              "steps from the previous speed and of the lubricated vs dry shape (< " +
              common::format_value(uncertain_track_mac) +
              ": uncertain track); 0 = mode not found at that speed; angles and "
              "loads are means over the balls" +
              (dynamic ? std::string("; lubricated modes with the contacts' dynamic "
                                     "stiffness k(w) at each mode's own frequency "
                                     "(contact.stiffness = dynamic), dynamic_notes: "
                                     "where that was not possible")
                       : std::string()) +
              (damping == ModalDamping::constant
                   ? "; zeta_*: modal damping phi^T C phi / (2 omega) of the lubricated "
                     "mode (NaN: not found), contact dampers of contact.damping = " +
                         to_string(cfg.contact.damping)
               : damping == ModalDamping::dynamic
                   ? std::string("; zeta_*: modal damping of the lubricated mode with "
                                 "each contact's C(w) at the mode's own frequency (table "
                                 "impedance section; NaN: not found), damping_notes: where "
                                 "that was not possible")
                   : std::string())));
    for (const std::vector<double>* v :
         std::initializer_list<const std::vector<double>*>{&speed, &flub, &fdry, &mlub, &mdry, &mld, &ai, &ao,
                                                           &ain, &aon, &ad, &qi, &qo, &qin, &qon, &qd, &ka})
        check_finite(*v, "sweep.h5");
    std::string keys;
    for (std::size_t k = 0; k < m; ++k)
        keys += (k ? "," : "") + sw.keys[k];
    common::TemporaryFile tmp(dir / "sweep.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        write_common_attributes(h, cfg, "sweep");
        h.write("/speed_rpm", speed);
        h.write("/modes/f_lubricated_hz", flub, {n, m});
        h.write("/modes/f_dry_hz", fdry, {n, m});
        h.set_attribute("/modes/f_lubricated_hz", "keys", keys);
        h.set_attribute("/modes/f_dry_hz", "keys", keys);
        h.write("/modes/mac_lubricated", mlub, {n, m});
        h.write("/modes/mac_dry", mdry, {n, m});
        h.write("/modes/mac_lub_dry", mld, {n, m});
        if (dynamic) {
            h.write("/modes/dynamic_flags", std::span<const std::int32_t>(dflags), {n, m});
            h.set_attribute(
                "/modes/dynamic_flags", "meaning",
                "contact.stiffness = dynamic: ContactFlag bits of the contacts' frequency responses "
                "per speed and mode (256: w above the table's last node, its value used; 512: a "
                "contact outside the impedance section kept its static stiffness; 32: a failed case "
                "bridged); 0 = dynamic throughout, within the tabulated range");
        }
        if (damping != ModalDamping::none) {
            h.write("/modes/zeta_lubricated", std::span<const double>(zeta), {n, m});
            h.set_attribute("/modes/zeta_lubricated", "keys", keys);
            h.set_attribute(
                "/modes/zeta_lubricated", "meaning",
                damping == ModalDamping::constant
                    ? "modal damping ratio phi^T C phi / (2 omega) of the lubricated mode, contact "
                      "dampers of contact.damping (NaN: mode not found)"
                    : "modal damping ratio of the lubricated mode with each contact's C(w) at the "
                      "mode's own frequency from the table's impedance section (NaN: not found)");
            if (damping == ModalDamping::dynamic) {
                h.write("/modes/damping_flags", std::span<const std::int32_t>(zflags), {n, m});
                h.set_attribute(
                    "/modes/damping_flags", "meaning",
                    "analysis.modal_damping = dynamic: ContactFlag bits of the contacts' C(w) per "
                    "speed and mode (1024: no C(w), contact.damping used; 256: w above the last "
                    "node); 0 = C(w) throughout");
            }
        }
        h.set_attribute("/modes", "note",
                        "columns follow the 'keys' attribute (names at the dry 0 rpm reference); each mode "
                        "followed from speed to speed by its shape; mac_lubricated/mac_dry: mass-weighted "
                        "MAC with the previous speed (first row: with the reference), mac_lub_dry: of the "
                        "lubricated and dry shapes at the same speed; 0 = mode not found");
        h.write("/contact/alpha_inner", ai);
        h.write("/contact/alpha_outer", ao);
        h.write("/contact/alpha_inner_nocf", ain);
        h.write("/contact/alpha_outer_nocf", aon);
        h.write("/contact/alpha_dry", ad);
        h.write("/contact/load_inner", qi);
        h.write("/contact/load_outer", qo);
        h.write("/contact/load_inner_nocf", qin);
        h.write("/contact/load_outer_nocf", qon);
        h.write("/contact/load_dry", qd);
        h.set_attribute("/contact", "units",
                        "alpha_* [rad], load_* [N]; means over the balls; nocf = no centrifugal force");
        h.write("/axial_stiffness", ka);
        h.set_attribute("/axial_stiffness", "unit", "N/m");
    }
    tmp.commit();
}

} // namespace bearing
