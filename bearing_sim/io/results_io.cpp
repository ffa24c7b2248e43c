#include "bearing_sim/io/results_io.hpp"

#include "bearing_sim/io/output_fields.hpp"
#include "common/core/error.hpp"
#include "common/core/version.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/physics/contact_law.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace bearing {

namespace fs = std::filesystem;

common::Table static_ball_table(const StaticResult& s) {
    using namespace field;
    common::Table t({ball.name, theta.name, alpha_inner.name, alpha_outer.name, Q_inner.name, Q_outer.name,
                     approach_inner.name, approach_outer.name, k_inner.name, k_outer.name, u_s.name,
                     M_inner.name, L_inner.name, M_outer.name, L_outer.name, c_inner.name, c_outer.name,
                     flags_inner.name, flags_outer.name});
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
    }
    return t;
}

namespace {

constexpr double nan_value = std::numeric_limits<double>::quiet_NaN();

/// A named series of numbers for an HDF5 file.
struct Series {
    const OutputField* field;
    std::vector<double> values;
};

template <class Item>
std::vector<double> collect(const std::vector<Item>& items, const std::function<double(const Item&)>& get) {
    std::vector<double> v;
    v.reserve(items.size());
    for (const Item& i : items)
        v.push_back(get(i));
    return v;
}

// --- static ----------------------------------------------------------------------------------------------

/// Per-ball datasets of static.h5 (SI units).
std::vector<Series> static_ball_series(const StaticResult& s) {
    using B = BallEval;
    const auto& v = s.balls;
    return {{&field::theta, collect<B>(v, [](const B& b) { return b.theta; })},
            {&field::alpha_inner, collect<B>(v, [](const B& b) { return b.inner.angle; })},
            {&field::alpha_outer, collect<B>(v, [](const B& b) { return b.outer.angle; })},
            {&field::Q_inner, collect<B>(v, [](const B& b) { return b.inner.force; })},
            {&field::Q_outer, collect<B>(v, [](const B& b) { return b.outer.force; })},
            {&field::approach_inner, collect<B>(v, [](const B& b) { return b.inner.approach; })},
            {&field::approach_outer, collect<B>(v, [](const B& b) { return b.outer.approach; })}};
}

void write_static_h5(const fs::path& dir, const BearingConfig& cfg, const BearingModel& model,
                     const StaticResult& s, const ContactNotes& notes) {
    const std::vector<double> x(s.x.data(), s.x.data() + s.x.size());
    const std::vector<Series> balls = static_ball_series(s);
    check_finite(x, "static.h5");
    for (const Series& b : balls)
        check_finite(b.values, "static.h5");
    common::TemporaryFile tmp(dir / "static.h5");
    {
        common::h5::File f = common::h5::File::create(tmp.path());
        write_provenance_attributes(f, cfg, "static");
        const std::string state = std::string("/state/") + field::state_x.name;
        f.write(state, x);
        f.set_attribute(state, "meaning", "outer-ring generalised coordinates, then (v, w) of each ball");
        f.set_attribute(state, "unit", field::state_x.unit);
        for (const Series& b : balls) {
            const std::string path = std::string("/balls/") + b.field->h5_name();
            f.write(path, b.values);
            f.set_attribute(path, "unit", b.field->h5_unit_name());
        }
        f.set_attribute("/", field::speed.name, model.speed_rpm());
        f.set_attribute("/", field::axial_stiffness.name, s.axial_stiffness);
        f.set_attribute("/", field::axial_displacement.name, s.axial_displacement);
        f.set_attribute("/", field::ring.h5_name(), model.ring().description());
        f.set_attribute("/", field::newton_iterations.name, static_cast<std::int64_t>(s.iterations));
        f.set_attribute("/", field::residual.name, s.residual);
        f.set_attribute("/", field::contact_notes_inner.name, notes.inner);
        f.set_attribute("/", field::contact_notes_outer.name, notes.outer);
    }
    tmp.commit();
}

// --- modes -----------------------------------------------------------------------------------------------

common::Table modes_table(const BearingConfig& cfg, const std::vector<BearingMode>& modes) {
    const bool dynamic = cfg.contact.dynamic_stiffness;
    const ModalDamping damping = cfg.analysis.modal_damping;
    using namespace field;
    std::vector<std::string> cols{
        mode.name, f.name, label.name, harmonic.name, ball_energy_fraction.name, ring_axial_fraction.name};
    if (dynamic) cols.insert(cols.end(), {f_static.name, dynamic_iterations.name, dynamic_notes.name});
    if (damping != ModalDamping::none) cols.push_back(zeta.name);
    if (damping == ModalDamping::dynamic) cols.push_back(damping_notes.name);
    common::Table t(cols);
    for (std::size_t i = 0; i < modes.size(); ++i) {
        const BearingMode& m = modes[i];
        t.row()
            .add(static_cast<double>(i + 1))
            .add(m.f_hz)
            .add(m.label)
            .add(static_cast<double>(m.harmonic))
            .add(m.ball_fraction)
            .add(m.axial_fraction);
        if (dynamic)
            t.add(m.dynamic_iterations > 0 ? m.static_f_hz : m.f_hz)
                .add(static_cast<double>(m.dynamic_iterations))
                .add(common::describe_contact_flags(m.dynamic_flags));
        if (damping != ModalDamping::none) t.add(m.zeta);
        if (damping == ModalDamping::dynamic) t.add(common::describe_contact_flags(m.damping_flags));
    }
    return t;
}

std::string modes_comment(const BearingConfig& cfg, const BearingModel& model) {
    const ModalDamping damping = cfg.analysis.modal_damping;
    const std::string damping_note =
        damping == ModalDamping::constant
            ? "\nzeta: modal damping phi^T C phi / (2 omega) with the contact dampers (contact.damping = " +
                  to_string(cfg.contact.damping) + ")"
        : damping == ModalDamping::dynamic
            ? std::string(
                  "\nzeta: modal damping phi^T C(f) phi / (2 omega), each contact's C(w) at the mode's own "
                  "frequency (table impedance section); damping_notes: where that was not possible")
            : std::string();
    return provenance(cfg, "modes") + "\nring: " + model.ring().description() + "\nspeed " +
           common::format_value(model.speed_rpm()) + " rpm" + damping_note;
}

/// /modes/zeta (and with dynamic modal damping /modes/damping_flags) of modes.h5.
void write_modes_damping(common::h5::File& h, ModalDamping damping, const std::vector<BearingMode>& modes) {
    std::vector<double> z;
    std::vector<std::int32_t> zf;
    for (const auto& m : modes) {
        z.push_back(m.zeta);
        zf.push_back(static_cast<std::int32_t>(m.damping_flags));
    }
    const std::string zeta = std::string("/modes/") + field::zeta.name;
    h.write(zeta, z);
    h.set_attribute(zeta, "meaning",
                    damping == ModalDamping::constant
                        ? "modal damping ratio phi^T C phi / (2 omega), contact dampers of contact.damping "
                          "(NaN: mode at 0 Hz)"
                        : "modal damping ratio phi^T C(f) phi / (2 omega), each contact's C(w) at the "
                          "mode's frequency from the table's impedance section (NaN: mode at 0 Hz)");
    if (damping == ModalDamping::dynamic) {
        const std::string flags = std::string("/modes/") + field::damping_flags.name;
        h.write(flags, std::span<const std::int32_t>(zf), {zf.size()});
        h.set_attribute(flags, "meaning",
                        "common::ContactFlag bits of the contacts' C(w) per mode (0: all tabulated)");
    }
}

void write_modes_h5(const fs::path& dir, const BearingConfig& cfg, const BearingModel& model,
                    const std::vector<BearingMode>& modes) {
    std::vector<double> f, shapes;
    std::string labels;
    for (std::size_t i = 0; i < modes.size(); ++i) {
        f.push_back(modes[i].f_hz);
        labels += (i ? "," : "") + modes[i].label;
    }
    check_finite(f, "modes.h5");
    for (const auto& m : modes)
        shapes.insert(shapes.end(), m.shape.data(), m.shape.data() + m.shape.size());
    check_finite(shapes, "modes.h5");
    common::TemporaryFile tmp(dir / "modes.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        write_provenance_attributes(h, cfg, "modes");
        const std::string fp = std::string("/modes/") + field::f.name;
        h.write(fp, f);
        h.set_attribute(fp, "unit", field::f.unit);
        h.set_attribute(fp, "labels", labels);
        if (cfg.contact.dynamic_stiffness) {
            const std::string sp = std::string("/modes/") + field::f_static.name;
            h.write(sp, collect<BearingMode>(modes, [](const BearingMode& m) {
                        return m.dynamic_iterations > 0 ? m.static_f_hz : m.f_hz;
                    }));
            h.set_attribute(sp, "unit", field::f_static.unit);
            h.set_attribute(sp, "meaning", field::f_static.doc);
        }
        if (cfg.analysis.modal_damping != ModalDamping::none)
            write_modes_damping(h, cfg.analysis.modal_damping, modes);
        const std::string shp = std::string("/modes/") + field::shapes.name;
        h.write(shp, shapes, {modes.size(), static_cast<std::size_t>(model.size())});
        h.set_attribute(shp, "meaning", "row i: mass-normalised shape of mode i (state layout of /state/x)");
        h.set_attribute("/", field::speed.name, model.speed_rpm());
        h.set_attribute("/", field::ring.h5_name(), model.ring().description());
    }
    tmp.commit();
}

// --- sweep -----------------------------------------------------------------------------------------------

/// The sweep's per-speed contact quantities: CSV column (degrees for angles) and HDF5 /contact dataset.
struct SweepContactColumn {
    const OutputField* field;
    double (*get)(const SweepPoint&);
    bool angle;
};

const std::vector<SweepContactColumn>& sweep_contact_columns() {
    using P = SweepPoint;
    static const std::vector<SweepContactColumn> c{
        {&field::alpha_inner, [](const P& p) { return p.alpha_inner; }, true},
        {&field::alpha_outer, [](const P& p) { return p.alpha_outer; }, true},
        {&field::alpha_inner_nocf, [](const P& p) { return p.alpha_inner_nocf; }, true},
        {&field::alpha_outer_nocf, [](const P& p) { return p.alpha_outer_nocf; }, true},
        {&field::alpha_dry, [](const P& p) { return p.alpha_dry; }, true},
        {&field::Q_inner, [](const P& p) { return p.force_inner; }, false},
        {&field::Q_outer, [](const P& p) { return p.force_outer; }, false},
        {&field::Q_inner_nocf, [](const P& p) { return p.force_inner_nocf; }, false},
        {&field::Q_outer_nocf, [](const P& p) { return p.force_outer_nocf; }, false},
        {&field::Q_dry, [](const P& p) { return p.force_dry; }, false}};
    return c;
}

/// sweep.csv header: speed, contact angles and forces, axial stiffness; per mode f_, f_dry_, ratio_; every
/// mac_; then dynamic_notes, zeta_ per mode and damping_notes where configured.
std::vector<std::string> sweep_columns(const BearingConfig& cfg, const SweepResult& sw) {
    std::vector<std::string> cols{field::speed.name};
    for (const SweepContactColumn& c : sweep_contact_columns())
        cols.push_back(c.field->name);
    cols.push_back(field::axial_stiffness.name);
    std::vector<std::string> names;
    for (const auto& k : sw.keys)
        names.push_back(column_key(k));
    for (const auto& c : names)
        for (const OutputField* f : {&field::f_mode, &field::f_dry_mode, &field::ratio_mode})
            cols.push_back(per_mode(*f, c));
    // The MAC columns come last, after every frequency and ratio column, so that readers by column
    // position of the layout without them keep working.
    for (const auto& c : names)
        cols.push_back(per_mode(field::mac_mode, c));
    if (cfg.contact.dynamic_stiffness) cols.push_back(field::dynamic_notes.name);
    // modal damping last (after every column of the layout without it)
    const ModalDamping damping = cfg.analysis.modal_damping;
    if (damping != ModalDamping::none)
        for (const auto& c : names)
            cols.push_back(per_mode(field::zeta_mode, c));
    if (damping == ModalDamping::dynamic) cols.push_back(field::damping_notes.name);
    return cols;
}

/// The flag of tracked mode k at a point (0 where the point has none).
unsigned flag_of(const std::vector<unsigned>& flags, std::size_t k) {
    return k < flags.size() ? flags[k] : 0u;
}

double zeta_of(const SweepPoint& p, std::size_t k) {
    return k < p.zeta_lubricated.size() ? p.zeta_lubricated[k] : nan_value;
}

void add_sweep_row(common::Table& t, const BearingConfig& cfg, const SweepPoint& p, std::size_t m) {
    t.row().add(p.speed_rpm);
    for (const SweepContactColumn& c : sweep_contact_columns())
        t.add(c.angle ? deg(c.get(p)) : c.get(p));
    t.add(p.axial_stiffness);
    for (std::size_t k = 0; k < m; ++k)
        t.add(p.f_lubricated[k]).add(p.f_dry[k]).add(p.f_dry[k] > 0 ? p.f_lubricated[k] / p.f_dry[k] : 0.0);
    for (std::size_t k = 0; k < m; ++k)
        t.add(std::min({p.mac_lubricated[k], p.mac_dry[k], p.mac_lub_dry[k]}));
    if (cfg.contact.dynamic_stiffness) {
        unsigned any = 0;
        for (std::size_t k = 0; k < m; ++k)
            any |= flag_of(p.dynamic_flags, k);
        t.add(common::describe_contact_flags(any));
    }
    const ModalDamping damping = cfg.analysis.modal_damping;
    if (damping != ModalDamping::none) {
        unsigned any = 0;
        for (std::size_t k = 0; k < m; ++k) {
            t.add(zeta_of(p, k));
            any |= flag_of(p.damping_flags, k);
        }
        if (damping == ModalDamping::dynamic) t.add(common::describe_contact_flags(any));
    }
}

std::string sweep_comment(const BearingConfig& cfg) {
    const ModalDamping damping = cfg.analysis.modal_damping;
    return provenance(cfg, "sweep") + "\nfrequencies: lubricated (" + to_string(cfg.contact.model) +
           ") and dry; each mode of the dry 0 rpm reference followed from speed "
           "to speed by its shape (mass-weighted MAC), named at the reference; "
           "ratio = lubricated/dry; mac = smallest MAC of the lubricated and dry "
           "steps from the previous speed and of the lubricated vs dry shape (< " +
           common::format_value(uncertain_track_mac) +
           ": uncertain track); 0 = mode not found at that speed; angles and "
           "loads are means over the balls" +
           (cfg.contact.dynamic_stiffness ? std::string("; lubricated modes with the contacts' dynamic "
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
                : std::string());
}

/// speed x mode matrix (row-major) of a per-mode quantity of the sweep points.
template <class T>
std::vector<T> per_speed_and_mode(const SweepResult& sw,
                                  const std::function<T(const SweepPoint&, std::size_t)>& get) {
    const std::size_t m = sw.keys.size();
    std::vector<T> v(sw.points.size() * m);
    for (std::size_t i = 0; i < sw.points.size(); ++i)
        for (std::size_t k = 0; k < m; ++k)
            v[i * m + k] = get(sw.points[i], k);
    return v;
}

/// /modes/dynamic_flags, /modes/zeta_lubricated and /modes/damping_flags of sweep.h5, where configured.
void write_sweep_modal_extras(common::h5::File& h, const BearingConfig& cfg, const SweepResult& sw,
                              const std::string& keys) {
    const std::size_t n = sw.points.size(), m = sw.keys.size();
    if (cfg.contact.dynamic_stiffness) {
        const std::string path = std::string("/modes/") + field::dynamic_flags.name;
        const std::vector<std::int32_t> flags = per_speed_and_mode<std::int32_t>(
            sw, [](const SweepPoint& p, std::size_t k) { return std::int32_t(flag_of(p.dynamic_flags, k)); });
        h.write(path, std::span<const std::int32_t>(flags), {n, m});
        h.set_attribute(path, "meaning",
                        "contact.stiffness = dynamic: ContactFlag bits of the contacts' frequency responses "
                        "per speed and mode (256: w above the table's last node, its value used; 512: a "
                        "contact outside the impedance section kept its static stiffness; 32: a failed case "
                        "bridged); 0 = dynamic throughout, within the tabulated range");
    }
    const ModalDamping damping = cfg.analysis.modal_damping;
    if (damping == ModalDamping::none) return;
    const std::string zp = std::string("/modes/") + field::zeta_lubricated.name;
    const std::vector<double> zeta = per_speed_and_mode<double>(sw, zeta_of);
    h.write(zp, std::span<const double>(zeta), {n, m});
    h.set_attribute(zp, "keys", keys);
    h.set_attribute(zp, "meaning",
                    damping == ModalDamping::constant
                        ? "modal damping ratio phi^T C phi / (2 omega) of the lubricated mode, contact "
                          "dampers of contact.damping (NaN: mode not found)"
                        : "modal damping ratio of the lubricated mode with each contact's C(w) at the "
                          "mode's own frequency from the table's impedance section (NaN: not found)");
    if (damping == ModalDamping::dynamic) {
        const std::string path = std::string("/modes/") + field::damping_flags.name;
        const std::vector<std::int32_t> flags = per_speed_and_mode<std::int32_t>(
            sw, [](const SweepPoint& p, std::size_t k) { return std::int32_t(flag_of(p.damping_flags, k)); });
        h.write(path, std::span<const std::int32_t>(flags), {n, m});
        h.set_attribute(path, "meaning",
                        "analysis.modal_damping = dynamic: ContactFlag bits of the contacts' C(w) per "
                        "speed and mode (1024: no C(w), contact.damping used; 256: w above the last "
                        "node); 0 = C(w) throughout");
    }
}

void write_sweep_h5(const fs::path& dir, const BearingConfig& cfg, const SweepResult& sw) {
    const std::size_t n = sw.points.size(), m = sw.keys.size();
    const std::vector<Series> modal{
        {&field::f_lubricated, per_speed_and_mode<double>(
                                   sw, [](const SweepPoint& p, std::size_t k) { return p.f_lubricated[k]; })},
        {&field::f_dry,
         per_speed_and_mode<double>(sw, [](const SweepPoint& p, std::size_t k) { return p.f_dry[k]; })},
        {&field::mac_lubricated,
         per_speed_and_mode<double>(sw,
                                    [](const SweepPoint& p, std::size_t k) { return p.mac_lubricated[k]; })},
        {&field::mac_dry,
         per_speed_and_mode<double>(sw, [](const SweepPoint& p, std::size_t k) { return p.mac_dry[k]; })},
        {&field::mac_lub_dry, per_speed_and_mode<double>(
                                  sw, [](const SweepPoint& p, std::size_t k) { return p.mac_lub_dry[k]; })}};
    std::vector<Series> contact;
    for (const SweepContactColumn& c : sweep_contact_columns())
        contact.push_back({c.field, collect<SweepPoint>(sw.points, c.get)});
    const std::vector<double> speed =
        collect<SweepPoint>(sw.points, [](const SweepPoint& p) { return p.speed_rpm; });
    const std::vector<double> stiffness =
        collect<SweepPoint>(sw.points, [](const SweepPoint& p) { return p.axial_stiffness; });
    check_finite(speed, "sweep.h5");
    for (const Series& s : modal)
        check_finite(s.values, "sweep.h5");
    for (const Series& s : contact)
        check_finite(s.values, "sweep.h5");
    check_finite(stiffness, "sweep.h5");
    std::string keys;
    for (std::size_t k = 0; k < m; ++k)
        keys += (k ? "," : "") + sw.keys[k];
    common::TemporaryFile tmp(dir / "sweep.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        write_provenance_attributes(h, cfg, "sweep");
        h.write(std::string("/") + field::speed.name, speed);
        for (const Series& s : modal) {
            const std::string path = std::string("/modes/") + s.field->name;
            h.write(path, s.values, {n, m});
            if (s.field == &field::f_lubricated || s.field == &field::f_dry)
                h.set_attribute(path, "keys", keys);
        }
        write_sweep_modal_extras(h, cfg, sw, keys);
        h.set_attribute("/modes", "note",
                        "columns follow the 'keys' attribute (names at the dry 0 rpm reference); each mode "
                        "followed from speed to speed by its shape; mac_lubricated/mac_dry: mass-weighted "
                        "MAC with the previous speed (first row: with the reference), mac_lub_dry: of the "
                        "lubricated and dry shapes at the same speed; 0 = mode not found");
        for (const Series& s : contact)
            h.write(std::string("/contact/") + s.field->h5_name(), s.values);
        h.set_attribute("/contact", "units",
                        "alpha_* [rad], Q_* [N]; means over the balls; nocf = no centrifugal force");
        const std::string kp = std::string("/") + field::axial_stiffness.name;
        h.write(kp, stiffness);
        h.set_attribute(kp, "unit", field::axial_stiffness.unit);
    }
    tmp.commit();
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

void write_provenance_attributes(common::h5::File& f, const BearingConfig& cfg, const std::string& command) {
    f.set_attribute("/", "program", "bearing_sim " + command);
    f.set_attribute("/", "version", common::program_version());
    f.set_attribute("/", "git_commit", common::git_commit());
    f.set_attribute("/", "config_file", cfg.raw.source());
    f.set_attribute("/", "config_overrides", overrides_text(cfg));
    f.set_attribute("/", "effective_config", cfg.effective_toml);
    f.set_attribute("/", field::contact_model.name, to_string(cfg.contact.model));
}

void check_finite(std::span<const double> values, const std::string& what) {
    for (double x : values)
        if (!std::isfinite(x)) throw common::Error("refusing to write a non-finite value into " + what);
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
    const std::string header = provenance(cfg, "static") + "\nring: " + model.ring().description() +
                               "\nspeed " + common::format_value(model.speed_rpm()) +
                               " rpm, axial stiffness " + common::format_value(s.axial_stiffness) + " N/m";
    const ContactNotes notes = contact_notes(s.balls);
    const std::string flag_note =
        "\nflags (common::ContactFlag bits): inner: " + (notes.inner.empty() ? "none" : notes.inner) +
        "; outer: " + (notes.outer.empty() ? "none" : notes.outer);
    common::write_text_atomic(dir / "static.csv", static_ball_table(s).csv(header + flag_note));
    write_static_h5(dir, cfg, model, s, notes);
}

void write_modes(const fs::path& dir, const BearingConfig& cfg, const BearingModel& model,
                 const std::vector<BearingMode>& modes) {
    common::write_text_atomic(dir / "modes.csv", modes_table(cfg, modes).csv(modes_comment(cfg, model)));
    write_modes_h5(dir, cfg, model, modes);
}

void write_sweep(const fs::path& dir, const BearingConfig& cfg, const SweepResult& sw) {
    common::Table t(sweep_columns(cfg, sw));
    for (const SweepPoint& p : sw.points)
        add_sweep_row(t, cfg, p, sw.keys.size());
    common::write_text_atomic(dir / "sweep.csv", t.csv(sweep_comment(cfg)));
    write_sweep_h5(dir, cfg, sw);
}

} // namespace bearing
