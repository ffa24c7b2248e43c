#include "bearing_sim/app/bearing_transient_app.hpp"

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/io/output_fields.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "bearing_sim/transient/transient_analysis.hpp"
#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace bearing {

namespace fs = std::filesystem;

namespace {

std::string site_text(const TransientSettings& t) {
    if (t.site == ExcitationSite::ball)
        return "ball " + std::to_string(t.ball) + ", direction " + common::format_value(t.direction_deg) +
               " deg from radial towards axial";
    return "outer raceway at " + common::format_value(t.ring_angle_deg) + " deg, direction " +
           common::format_value(t.direction_deg) + " deg";
}

/// "mode<k>_<label>": the mode part of the mobility.csv columns.
std::string mobility_key(int k, const std::string& label) {
    return column_key("mode" + std::to_string(k + 1) + "_" + label);
}

// --- CSV -------------------------------------------------------------------------------------------------

common::Table damping_table(const BearingTransientResult& r) {
    using namespace field;
    common::Table t({mode.name, f.name, label.name, participation.name, f_peak.name, zeta_real_part.name,
                     f1.name, f2.name, zeta_half_power.name, fa.name, fb.name, bandwidth_lines.name,
                     resolved.name, coherence_peak.name, zeta_eigen.name, f_eigen.name, zeta_projection.name,
                     note.name});
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
        const TransientModeDamping& d = r.modes[k];
        t.row()
            .add(static_cast<double>(k + 1))
            .add(d.mode.f_hz)
            .add(d.mode.label)
            .add(d.participation)
            .add(d.frf.f_peak_hz)
            .add(d.frf.zeta_real_part)
            .add(d.frf.f1_hz)
            .add(d.frf.f2_hz)
            .add(d.frf.zeta_half_power)
            .add(d.frf.fa_hz)
            .add(d.frf.fb_hz)
            .add(d.frf.bandwidth_lines)
            .add(d.frf.resolved ? std::string("yes") : std::string("no"))
            .add(d.frf.coherence)
            .add(d.zeta_eigen)
            .add(d.f_eigen_hz)
            .add(d.zeta_projection)
            .add(d.frf.note);
    }
    return t;
}

void write_modal_damping_csv(const fs::path& dir, const BearingConfig& cfg, const BearingTransientResult& r) {
    const TransientSettings& ts = cfg.transient;
    common::write_text_atomic(
        dir / "modal_damping.csv",
        damping_table(r).csv(provenance(cfg, "transient") + "\nexcitation: " + site_text(ts) + ", RMS " +
                             common::format_value(ts.amplitude_n) + " N, band [" +
                             common::format_value(ts.band_min_hz) + ", " +
                             common::format_value(ts.band_max_hz) + "] Hz; FRF resolution " +
                             common::format_value(r.frf.resolution_hz) + " Hz, " +
                             std::to_string(r.frf.averages) + " averages"));
}

/// Mobility of the excited modes on the lines of the force band.
void write_mobility_csv(const fs::path& dir, const BearingConfig& cfg, const BearingTransientResult& r,
                        const Eigen::MatrixXcd& H, const Eigen::MatrixXd& coh) {
    const TransientSettings& ts = cfg.transient;
    const int m = static_cast<int>(r.modes.size());
    std::vector<std::string> cols{field::frequency.name};
    std::vector<int> excited;
    for (int k = 0; k < m; ++k)
        if (r.modes[static_cast<std::size_t>(k)].excited) {
            excited.push_back(k);
            const std::string c = mobility_key(k, r.modes[static_cast<std::size_t>(k)].mode.label);
            for (const OutputField* f :
                 {&field::mobility_re, &field::mobility_im, &field::mobility_coherence})
                cols.push_back(per_mode(*f, c));
        }
    cols.insert(cols.end(),
                {field::drive_point_re.name, field::drive_point_im.name, field::drive_point_coherence.name});
    common::Table mt(cols);
    for (Eigen::Index l = 0; l < r.frf.frequency_hz.size(); ++l) {
        const double f = r.frf.frequency_hz(l);
        if (f < ts.band_min_hz || f > ts.band_max_hz) continue;
        mt.row().add(f);
        for (int k : excited) {
            const std::complex<double> y = H(l, k) / r.modes[static_cast<std::size_t>(k)].participation;
            mt.add(y.real()).add(y.imag()).add(coh(l, k));
        }
        mt.add(H(l, m).real()).add(H(l, m).imag()).add(coh(l, m));
    }
    common::write_text_atomic(dir / "mobility.csv",
                              mt.csv(provenance(cfg, "transient") +
                                     "\nmodal mobility Y_k = H1(force -> d eta_k/dt) / participation_k [s] "
                                     "(mass-normalised modes); drive point: H1(force -> b^T v) [m/(N s)]"));
}

// --- HDF5 ------------------------------------------------------------------------------------------------

/// The FRF lines of the force band [band_min, band_max] (outside it H1 has no meaning): first, count.
struct BandLines {
    std::size_t first = 0, count = 0;
};

BandLines band_lines(const Eigen::VectorXd& fr, const TransientSettings& ts) {
    BandLines b;
    const auto size = static_cast<std::size_t>(fr.size());
    while (b.first < size && fr(static_cast<Eigen::Index>(b.first)) < ts.band_min_hz)
        ++b.first;
    while (b.first + b.count < size && fr(static_cast<Eigen::Index>(b.first + b.count)) <= ts.band_max_hz)
        ++b.count;
    return b;
}

/// H1, coherence and output spectra on the band lines, lines x (modes + drive point), row-major.
struct BandFrf {
    std::vector<double> h_re, h_im, coherence, syy;
};

BandFrf band_frf(const BearingTransientResult& r, const BandLines& band, const Eigen::MatrixXcd& H,
                 const Eigen::MatrixXd& coh) {
    const std::size_t channels = r.modes.size() + 1;
    BandFrf b;
    b.h_re.resize(band.count * channels);
    b.h_im.resize(b.h_re.size());
    b.coherence.resize(b.h_re.size());
    b.syy.resize(b.h_re.size());
    for (std::size_t l = 0; l < band.count; ++l)
        for (std::size_t c = 0; c < channels; ++c) {
            const std::size_t i = l * channels + c;
            const auto row = static_cast<Eigen::Index>(band.first + l);
            const auto col = static_cast<Eigen::Index>(c);
            b.h_re[i] = H(row, col).real();
            b.h_im[i] = H(row, col).imag();
            b.coherence[i] = coh(row, col);
            b.syy[i] = r.frf.syy(row, col);
        }
    return b;
}

std::string h5_path(const std::string& group, const OutputField& f) {
    return group + "/" + f.h5_name();
}

void write_transient_attributes(common::h5::File& h, const BearingConfig& cfg,
                                const BearingTransientResult& r) {
    using namespace field;
    write_provenance_attributes(h, cfg, "transient");
    h.set_attribute("/", contact_damping.name, to_string(cfg.contact.damping));
    const ContactNotes notes = bearing::contact_notes(r.statics.balls);
    h.set_attribute("/", contact_notes_inner.name, notes.inner);
    h.set_attribute("/", contact_notes_outer.name, notes.outer);
    h.set_attribute("/", speed.name, cfg.operating.shaft_speed_rpm);
    h.set_attribute("/", axial_load.name, cfg.operating.axial_load);
    h.set_attribute("/", excitation.name, site_text(cfg.transient));
    h.set_attribute("/", sample_rate.name, r.sample_rate_hz);
    h.set_attribute("/", newmark_dt.h5_name(), r.dt);
    h.set_attribute("/", discarded_samples.name, static_cast<std::int64_t>(r.discarded));
    h.set_attribute("/", max_ball_excursion.name, r.max_ball_excursion);
    h.set_attribute("/", max_relative_approach_change.name, r.max_approach_change);
}

/// Time, force, static and sampled states, modal coordinates, drive-point velocity.
void write_time_signals(common::h5::File& h, const BearingTransientResult& r, std::size_t n) {
    const auto N = static_cast<std::size_t>(r.samples);
    const std::size_t m = r.modes.size();
    std::vector<double> time(N);
    for (std::size_t i = 0; i < N; ++i)
        time[i] = static_cast<double>(i) / r.sample_rate_hz;
    const std::string tp = h5_path("", field::time), fp = h5_path("", field::force);
    h.write(tp, time);
    h.set_attribute(tp, "unit", field::time.unit);
    h.write(fp, r.force);
    h.set_attribute(fp, "unit", field::force.unit);
    h.set_attribute(fp, "meaning", field::force.doc);
    const std::string bp = h5_path("", field::force_vector);
    h.write(bp, std::vector<double>(r.force_vector.data(), r.force_vector.data() + n));
    h.set_attribute(bp, "meaning", field::force_vector.doc);
    const std::string sp = h5_path("/static", field::state_x);
    h.write(sp, std::vector<double>(r.statics.x.data(), r.statics.x.data() + n));
    h.set_attribute(sp, "unit", field::state_x.unit);
    if (!r.x.empty()) {
        const std::string xp = h5_path("/states", field::state_x);
        h.write(xp, r.x, {N, n});
        h.set_attribute(xp, "meaning",
                        "generalised coordinates: outer-ring CMS coordinates, then (v, w) per ball");
        h.set_attribute(xp, "unit", field::state_x.unit);
    }
    if (!r.eta.empty()) {
        const std::string ep = h5_path("/modal", field::eta), dp = h5_path("/modal", field::eta_dot);
        h.write(ep, r.eta, {N, m});
        h.write(dp, r.eta_dot, {N, m});
        h.set_attribute(ep, "meaning", field::eta.doc);
        h.set_attribute(ep, "unit", field::eta.unit);
        h.set_attribute(dp, "unit", field::eta_dot.unit);
    }
    const std::string vp = h5_path("", field::drive_velocity);
    h.write(vp, r.drive_velocity);
    h.set_attribute(vp, "meaning", field::drive_velocity.doc);
    h.set_attribute(vp, "unit", field::drive_velocity.unit);
}

/// /modes (frequencies, labels, shapes, participations) and /damping (the estimates per mode).
void write_modes_and_damping(common::h5::File& h, const BearingTransientResult& r, std::size_t n) {
    std::vector<double> shapes;
    std::string labels;
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
        const BearingMode& mode = r.modes[k].mode;
        shapes.insert(shapes.end(), mode.shape.data(), mode.shape.data() + mode.shape.size());
        labels += (k ? "," : "") + mode.label;
    }
    const auto per_mode_value = [&](double (*get)(const TransientModeDamping&)) {
        std::vector<double> v;
        for (const TransientModeDamping& d : r.modes)
            v.push_back(get(d));
        return v;
    };
    const std::string fp = h5_path("/modes", field::f);
    h.write(fp, per_mode_value([](const TransientModeDamping& d) { return d.mode.f_hz; }));
    h.set_attribute(fp, "labels", labels);
    h.write(h5_path("/modes", field::shapes), shapes, {r.modes.size(), n});
    const std::string pp = h5_path("/modes", field::participation);
    h.write(pp, per_mode_value([](const TransientModeDamping& d) { return d.participation; }));
    h.set_attribute(pp, "unit", field::participation.unit);
    using D = TransientModeDamping;
    const std::pair<const OutputField*, double (*)(const D&)> estimates[] = {
        {&field::zeta_real_part, [](const D& d) { return d.frf.zeta_real_part; }},
        {&field::zeta_half_power, [](const D& d) { return d.frf.zeta_half_power; }},
        {&field::zeta_eigen, [](const D& d) { return d.zeta_eigen; }},
        {&field::zeta_projection, [](const D& d) { return d.zeta_projection; }},
        {&field::f_eigen, [](const D& d) { return d.f_eigen_hz; }},
        {&field::f_peak, [](const D& d) { return d.frf.f_peak_hz; }},
        {&field::f1, [](const D& d) { return d.frf.f1_hz; }},
        {&field::f2, [](const D& d) { return d.frf.f2_hz; }},
        {&field::fa, [](const D& d) { return d.frf.fa_hz; }},
        {&field::fb, [](const D& d) { return d.frf.fb_hz; }},
        {&field::bandwidth_lines, [](const D& d) { return d.frf.bandwidth_lines; }},
        {&field::coherence_peak, [](const D& d) { return d.frf.coherence; }}};
    for (const auto& [f, get] : estimates)
        h.write(h5_path("/damping", *f), per_mode_value(get));
    h.set_attribute("/damping", "note",
                    "per mode (order of /modes); NaN = not estimated (see modal_damping.csv)");
}

void write_frf(common::h5::File& h, const BearingTransientResult& r, const TransientSettings& ts,
               const BandLines& band, const BandFrf& b) {
    const std::size_t l0 = band.first, lines = band.count, channels = r.modes.size() + 1;
    h.write(h5_path("/frf", field::frequency),
            std::vector<double>(r.frf.frequency_hz.data() + l0, r.frf.frequency_hz.data() + l0 + lines));
    h.write(h5_path("/frf", field::suu),
            std::vector<double>(r.frf.suu.data() + l0, r.frf.suu.data() + l0 + lines));
    h.set_attribute("/frf", "lines", "the FRF lines inside the force band [band_min, band_max] only");
    h.write(h5_path("/frf", field::h1_real), b.h_re, {lines, channels});
    h.write(h5_path("/frf", field::h1_imag), b.h_im, {lines, channels});
    h.write(h5_path("/frf", field::coherence), b.coherence, {lines, channels});
    h.write(h5_path("/frf", field::syy), b.syy, {lines, channels});
    h.set_attribute("/frf", "channels",
                    "columns 0..m-1: d eta_k/dt of the modes; column m: drive-point velocity");
    h.set_attribute("/frf", field::frf_averages.h5_name(), static_cast<std::int64_t>(r.frf.averages));
    h.set_attribute("/frf", field::frf_resolution.h5_name(), r.frf.resolution_hz);
    h.set_attribute("/frf", "window", ts.window == WelchWindow::hann ? "hann" : "rectangular");
    h.set_attribute("/frf", "overlap", ts.overlap);
}

/// The model linearised at the static state (for the exact linear mobility).
void write_linear_model(common::h5::File& h, const BearingTransientResult& r) {
    const std::pair<const OutputField*, const Eigen::MatrixXd*> matrices[] = {
        {&field::mass, &r.mass}, {&field::stiffness, &r.stiffness}, {&field::damping, &r.damping}};
    for (const auto& [f, A] : matrices) {
        const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = *A;
        const std::string path = h5_path("/linear", *f);
        h.write(path, std::vector<double>(rm.data(), rm.data() + rm.size()),
                {static_cast<std::size_t>(A->rows()), static_cast<std::size_t>(A->cols())});
        h.set_attribute(path, "unit", f->unit);
    }
    h.set_attribute("/linear", "meaning",
                    "model linearised at the static state (for the exact linear mobility)");
}

void write_newmark_counters(common::h5::File& h, const BearingTransientResult& r) {
    h.create_group("/newmark");
    h.set_attribute("/newmark", field::steps.name, static_cast<std::int64_t>(r.newmark.steps));
    h.set_attribute("/newmark", field::iterations.name, static_cast<std::int64_t>(r.newmark.iterations));
    h.set_attribute("/newmark", field::residual_evaluations.name,
                    static_cast<std::int64_t>(r.newmark.residual_evaluations));
    h.set_attribute("/newmark", field::tangent_updates.name,
                    static_cast<std::int64_t>(r.newmark.tangent_updates));
    h.set_attribute("/newmark", field::max_step_iterations.name,
                    static_cast<std::int64_t>(r.newmark.max_step_iterations));
    h.set_attribute("/newmark", field::wall.name, r.integration_wall_s);
}

void write_transient_h5(const fs::path& dir, const BearingConfig& cfg, const BearingTransientResult& r, int n,
                        const Eigen::MatrixXcd& H, const Eigen::MatrixXd& coh) {
    const BandLines band = band_lines(r.frf.frequency_hz, cfg.transient);
    const BandFrf b = band_frf(r, band, H, coh);
    for (const std::vector<double>* v :
         {&r.force, &r.x, &r.eta, &r.eta_dot, &r.drive_velocity, &b.h_re, &b.h_im})
        check_finite(*v, "transient.h5");
    common::TemporaryFile tmp(dir / "transient.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        write_transient_attributes(h, cfg, r);
        write_time_signals(h, r, static_cast<std::size_t>(n));
        write_modes_and_damping(h, r, static_cast<std::size_t>(n));
        write_frf(h, r, cfg.transient, band, b);
        write_linear_model(h, r);
        write_newmark_counters(h, r);
    }
    tmp.commit();
}

void write_outputs(const fs::path& dir, const BearingConfig& cfg, const BearingTransientResult& r, int n) {
    write_modal_damping_csv(dir, cfg, r);
    const Eigen::MatrixXcd H = r.frf.h1();
    const Eigen::MatrixXd coh = r.frf.coherence();
    write_mobility_csv(dir, cfg, r, H, coh);
    write_transient_h5(dir, cfg, r, n, H, coh);
    write_effective_config(dir, cfg, "transient");
}

// --- console and JSON ------------------------------------------------------------------------------------

void echo_transient_case(std::ostream& log, const BearingConfig& cfg, const OuterRing& ring) {
    const TransientSettings& ts = cfg.transient;
    log << provenance(cfg, "transient") << "\n"
        << "case " << cfg.name << ": contact " << to_string(cfg.contact.model) << ", damping "
        << to_string(cfg.contact.damping)
        << (cfg.contact.damping == ContactDamping::fixed
                ? " (" + common::format_value(cfg.contact.fixed_damping) + " N s/m per contact)"
                : "")
        << ", F_a = " << cfg.operating.axial_load << " N, F_r = " << cfg.operating.radial_load << " N, speed "
        << cfg.operating.shaft_speed_rpm << " rpm, ring " << ring.description() << "\n"
        << "random force: " << site_text(ts) << ", RMS " << ts.amplitude_n << " N, band [" << ts.band_min_hz
        << ", " << ts.band_max_hz << "] Hz, seed " << ts.seed << "; " << ts.duration_s << " s at "
        << ts.sample_rate_hz << " Hz, " << ts.substeps << " Newmark steps per sample\n";
}

/// Progress of the time integration on stderr (every 10 % when stderr is not a terminal).
std::function<void(double)> transient_progress() {
    const bool tty = ::isatty(2) != 0;
    const auto t0 = std::chrono::steady_clock::now();
    return [=](double frac) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!tty && std::fmod(std::round(frac * 100), 10.0) != 0.0) return;
        std::fprintf(stderr, "%stransient %3.0f %%, %.1f s elapsed, ETA %.1f s%s", tty ? "\r" : "",
                     frac * 100, el, frac > 0 ? el / frac * (1 - frac) : 0.0, tty && frac < 1.0 ? "" : "\n");
        std::fflush(stderr);
    };
}

double steps_per_second(const BearingTransientResult& r) {
    return r.integration_wall_s > 0 ? r.newmark.steps / r.integration_wall_s : 0.0;
}

void log_transient_summary(std::ostream& log, const BearingTransientResult& r) {
    log << "Newmark: " << r.newmark.steps << " steps (dt = " << r.dt << " s) in " << r.integration_wall_s
        << " s (" << std::round(steps_per_second(r)) << " steps/s), " << r.newmark.iterations
        << " corrections, " << r.newmark.residual_evaluations << " residuals, " << r.newmark.tangent_updates
        << " tangent refreshes, at most " << r.newmark.max_step_iterations << " corrections in a step; "
        << r.interpolated_contacts << " tabulated contacts\n"
        << "FRF: Welch H1, " << r.frf.averages << " averages, resolution " << r.frf.resolution_hz << " Hz\n"
        << "amplitude: largest ball excursion " << r.max_ball_excursion
        << " m, largest relative contact approach "
        << "change " << r.max_approach_change << " (small-amplitude analysis: keep it << 1)\n";
    const ContactNotes notes = contact_notes(r.statics.balls);
    if (!notes.inner.empty()) log << "inner contacts at the static state: " << notes.inner << "\n";
    if (!notes.outer.empty()) log << "outer contacts at the static state: " << notes.outer << "\n";
}

nlohmann::json transient_modes_json(const BearingTransientResult& r) {
    using namespace field;
    nlohmann::json j = nlohmann::json::array();
    for (const TransientModeDamping& d : r.modes)
        j.push_back({{f.name, d.mode.f_hz},
                     {label.name, d.mode.label},
                     {zeta_real_part.name, json_number(d.frf.zeta_real_part)},
                     {zeta_half_power.name, json_number(d.frf.zeta_half_power)},
                     {zeta_eigen.name, json_number(d.zeta_eigen)},
                     {zeta_projection.name, json_number(d.zeta_projection)},
                     {f_peak.name, json_number(d.frf.f_peak_hz)},
                     {f_eigen.name, json_number(d.f_eigen_hz)},
                     {participation.name, d.participation},
                     {excited.name, d.excited},
                     {resolved.name, d.frf.resolved},
                     {bandwidth_lines.name, json_number(d.frf.bandwidth_lines)},
                     {coherence_peak.name, json_number(d.frf.coherence)},
                     {note.name, d.frf.note}});
    return j;
}

nlohmann::json transient_json(const BearingConfig& cfg, const BearingTransientResult& r,
                              const fs::path& out) {
    using namespace field;
    nlohmann::json j = json_header(cfg, "transient");
    const ContactNotes notes = bearing::contact_notes(r.statics.balls);
    j[speed.name] = cfg.operating.shaft_speed_rpm;
    j[axial_load.name] = cfg.operating.axial_load;
    j[field::contact_damping.name] = to_string(cfg.contact.damping);
    j[field::contact_notes.name] = {{"inner", notes.inner}, {"outer", notes.outer}};
    j[excitation.name] = site_text(cfg.transient);
    j[frf_resolution.name] = r.frf.resolution_hz;
    j[frf_averages.name] = r.frf.averages;
    j[max_ball_excursion.name] = r.max_ball_excursion;
    j[max_relative_approach_change.name] = r.max_approach_change;
    j["modes"] = transient_modes_json(r);
    j["newmark"] = {{steps.name, r.newmark.steps},
                    {newmark_dt.name, r.dt},
                    {wall.name, r.integration_wall_s},
                    {steps_per_s.name, steps_per_second(r)},
                    {iterations.name, r.newmark.iterations},
                    {residual_evaluations.name, r.newmark.residual_evaluations},
                    {tangent_updates.name, r.newmark.tangent_updates},
                    {max_step_iterations.name, r.newmark.max_step_iterations}};
    j["output_directory"] = out.string();
    return j;
}

void print_modal_damping(std::ostream& os, const BearingTransientResult& r) {
    using namespace field;
    common::Table t({mode.name, f.name, label.name, f_peak.name, zeta_real_part.name, zeta_half_power.name,
                     zeta_eigen.name, zeta_projection.name, bandwidth_lines.name, coherence_peak.name});
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
        const TransientModeDamping& d = r.modes[k];
        if (!d.excited) continue;
        t.row()
            .add(static_cast<double>(k + 1))
            .add(d.mode.f_hz)
            .add(d.mode.label)
            .add(d.frf.f_peak_hz)
            .add(d.frf.zeta_real_part)
            .add(d.frf.zeta_half_power)
            .add(d.zeta_eigen)
            .add(d.zeta_projection)
            .add(d.frf.bandwidth_lines)
            .add(d.frf.coherence);
    }
    os << "\nmodal damping (excited modes; degenerate partners carry no force and are omitted; "
          "bandwidth_lines < 4: unresolved, see modal_damping.csv):\n"
       << t.pretty(4);
}

} // namespace

int run_transient_command(const CommonOptions& o) {
    const BearingConfig cfg = load_bearing_config(o.config, o.overrides);
    const fs::path out = output_dir(o, cfg);
    std::ostream& log = log_stream(o);
    common::ensure_output_directory(out);
    const auto ring = build_outer_ring(cfg);
    echo_transient_case(log, cfg, *ring);
    const BearingTransientResult r = run_bearing_transient(cfg, ring, transient_progress());
    write_outputs(out, cfg, r, static_cast<int>(r.force_vector.size()));
    log_transient_summary(log, r);
    if (o.json)
        std::cout << transient_json(cfg, r, out).dump(2) << "\n";
    else
        print_modal_damping(std::cout, r);
    log << "results in " << out.string() << " (transient.h5, modal_damping.csv, mobility.csv)\n";
    return 0;
}

} // namespace bearing
