#include "bearing_sim/app/bearing_transient_app.hpp"

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "bearing_sim/io/results_io.hpp"
#include "bearing_sim/transient/transient_analysis.hpp"
#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/core/version.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <numbers>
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

/// NaN -> JSON null.
nlohmann::json number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::string column_key(int k, const std::string& label) {
    std::string c = "mode" + std::to_string(k + 1) + "_" + label;
    for (char& ch : c)
        if (ch == ' ' || ch == '-') ch = '_';
    return c;
}

common::Table damping_table(const BearingTransientResult& r) {
    common::Table t({"mode", "f_hz", "label", "participation", "f_peak_hz", "zeta_real_part", "f1_hz",
                     "f2_hz", "zeta_half_power", "fa_hz", "fb_hz", "bandwidth_lines", "resolved",
                     "coherence_peak", "zeta_eigen", "f_eigen_hz", "zeta_projection", "note"});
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

void write_outputs(const fs::path& dir, const BearingConfig& cfg, const BearingTransientResult& r, int n) {
    const std::string prov = provenance(cfg, "transient");
    const TransientSettings& ts = cfg.transient;
    common::write_text_atomic(dir / "modal_damping.csv",
                              damping_table(r).csv(prov + "\nexcitation: " + site_text(ts) + ", RMS " +
                                                   common::format_value(ts.amplitude_n) + " N, band [" +
                                                   common::format_value(ts.band_min_hz) + ", " +
                                                   common::format_value(ts.band_max_hz) +
                                                   "] Hz; FRF resolution " +
                                                   common::format_value(r.frf.resolution_hz) + " Hz, " +
                                                   std::to_string(r.frf.averages) + " averages"));
    // Mobility of the excited modes on the lines of the force band.
    const Eigen::MatrixXcd H = r.frf.h1();
    const Eigen::MatrixXd coh = r.frf.coherence();
    const int m = static_cast<int>(r.modes.size());
    std::vector<std::string> cols{"f_hz"};
    std::vector<int> excited;
    for (int k = 0; k < m; ++k)
        if (r.modes[static_cast<std::size_t>(k)].excited) {
            excited.push_back(k);
            const std::string c = column_key(k, r.modes[static_cast<std::size_t>(k)].mode.label);
            cols.insert(cols.end(), {c + "_re_s", c + "_im_s", c + "_coherence"});
        }
    cols.insert(cols.end(), {"drive_point_re_m_per_Ns", "drive_point_im_m_per_Ns", "drive_point_coherence"});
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
                              mt.csv(prov +
                                     "\nmodal mobility Y_k = H1(force -> d eta_k/dt) / participation_k [s] "
                                     "(mass-normalised modes); drive point: H1(force -> b^T v) [m/(N s)]"));

    // HDF5.
    const auto N = static_cast<std::size_t>(r.samples);
    // FRF lines of the force band only (outside it H1 has no meaning).
    std::size_t l0 = 0, lines = 0;
    {
        const Eigen::VectorXd& fr = r.frf.frequency_hz;
        while (l0 < static_cast<std::size_t>(fr.size()) && fr(static_cast<Eigen::Index>(l0)) < ts.band_min_hz)
            ++l0;
        while (l0 + lines < static_cast<std::size_t>(fr.size()) &&
               fr(static_cast<Eigen::Index>(l0 + lines)) <= ts.band_max_hz)
            ++lines;
    }
    std::vector<double> time(N);
    for (std::size_t i = 0; i < N; ++i)
        time[i] = static_cast<double>(i) / r.sample_rate_hz;
    std::vector<double> f_hz, shapes, part, zr, zh, ze, zp, fe, fp, f1, f2, fa, fb, bw, cp;
    std::string labels;
    for (std::size_t k = 0; k < r.modes.size(); ++k) {
        const TransientModeDamping& d = r.modes[k];
        f_hz.push_back(d.mode.f_hz);
        shapes.insert(shapes.end(), d.mode.shape.data(), d.mode.shape.data() + d.mode.shape.size());
        part.push_back(d.participation);
        zr.push_back(d.frf.zeta_real_part);
        zh.push_back(d.frf.zeta_half_power);
        ze.push_back(d.zeta_eigen);
        zp.push_back(d.zeta_projection);
        fe.push_back(d.f_eigen_hz);
        fp.push_back(d.frf.f_peak_hz);
        f1.push_back(d.frf.f1_hz);
        f2.push_back(d.frf.f2_hz);
        fa.push_back(d.frf.fa_hz);
        fb.push_back(d.frf.fb_hz);
        bw.push_back(d.frf.bandwidth_lines);
        cp.push_back(d.frf.coherence);
        labels += (k ? "," : "") + d.mode.label;
    }
    std::vector<double> h_re(lines * static_cast<std::size_t>(m + 1)), h_im(h_re.size()), g(h_re.size()),
        syy(h_re.size());
    for (std::size_t l = 0; l < lines; ++l)
        for (int c = 0; c <= m; ++c) {
            const std::size_t i = l * static_cast<std::size_t>(m + 1) + static_cast<std::size_t>(c);
            const auto row = static_cast<Eigen::Index>(l0 + l);
            h_re[i] = H(row, c).real();
            h_im[i] = H(row, c).imag();
            g[i] = coh(row, c);
            syy[i] = r.frf.syy(row, c);
        }
    for (const std::vector<double>* v : std::initializer_list<const std::vector<double>*>{
             &r.force, &r.x, &r.eta, &r.eta_dot, &r.drive_velocity, &h_re, &h_im})
        for (double x : *v)
            if (!std::isfinite(x))
                throw common::Error("refusing to write a non-finite value into transient.h5");

    common::TemporaryFile tmp(dir / "transient.h5");
    {
        common::h5::File h = common::h5::File::create(tmp.path());
        h.set_attribute("/", "program", "bearing_sim transient");
        h.set_attribute("/", "version", common::program_version());
        h.set_attribute("/", "git_commit", common::git_commit());
        h.set_attribute("/", "config_file", cfg.raw.source());
        h.set_attribute("/", "config_overrides", overrides_text(cfg));
        h.set_attribute("/", "effective_config", cfg.effective_toml);
        h.set_attribute("/", "contact_model", to_string(cfg.contact.model));
        h.set_attribute("/", "contact_damping", to_string(cfg.contact.damping));
        const ContactNotes notes = contact_notes(r.statics.balls);
        h.set_attribute("/", "contact_notes_inner", notes.inner);
        h.set_attribute("/", "contact_notes_outer", notes.outer);
        h.set_attribute("/", "speed_rpm", cfg.operating.shaft_speed_rpm);
        h.set_attribute("/", "axial_load_N", cfg.operating.axial_load);
        h.set_attribute("/", "excitation", site_text(ts));
        h.set_attribute("/", "sample_rate_hz", r.sample_rate_hz);
        h.set_attribute("/", "newmark_dt_s", r.dt);
        h.set_attribute("/", "discarded_samples", static_cast<std::int64_t>(r.discarded));
        h.write("/time", time);
        h.set_attribute("/time", "unit", "s");
        h.write("/force", r.force);
        h.set_attribute("/force", "unit", "N");
        h.set_attribute("/force", "meaning", "random force u(t) on the excited ball / raceway point");
        h.write("/force_vector", std::vector<double>(r.force_vector.data(), r.force_vector.data() + n));
        h.set_attribute("/force_vector", "meaning",
                        "generalised force b of a unit excitation: f_ext = f_static + b u(t)");
        h.write("/static/x", std::vector<double>(r.statics.x.data(), r.statics.x.data() + n));
        h.set_attribute("/static/x", "unit", "m");
        if (!r.x.empty()) {
            h.write("/states/x", r.x, {N, static_cast<std::size_t>(n)});
            h.set_attribute("/states/x", "meaning",
                            "generalised coordinates: outer-ring CMS coordinates, then (v, w) per ball");
            h.set_attribute("/states/x", "unit", "m");
        }
        if (!r.eta.empty()) {
            h.write("/modal/eta", r.eta, {N, static_cast<std::size_t>(m)});
            h.write("/modal/eta_dot", r.eta_dot, {N, static_cast<std::size_t>(m)});
            h.set_attribute("/modal/eta", "meaning",
                            "natural coordinates eta = Phi^T M (x - x_static), Phi mass-normalised");
            h.set_attribute("/modal/eta", "unit", "sqrt(kg) m");
            h.set_attribute("/modal/eta_dot", "unit", "sqrt(kg) m/s");
        }
        h.write("/drive_velocity", r.drive_velocity);
        h.set_attribute("/drive_velocity", "meaning",
                        "b^T v: velocity of the excitation point along the force");
        h.set_attribute("/drive_velocity", "unit", "m/s");
        h.write("/modes/f_hz", f_hz);
        h.set_attribute("/modes/f_hz", "labels", labels);
        h.write("/modes/shapes", shapes, {r.modes.size(), static_cast<std::size_t>(n)});
        h.write("/modes/participation", part);
        h.set_attribute("/modes/participation", "unit", "1/sqrt(kg)");
        h.write("/damping/zeta_real_part", zr);
        h.write("/damping/zeta_half_power", zh);
        h.write("/damping/zeta_eigen", ze);
        h.write("/damping/zeta_projection", zp);
        h.write("/damping/f_eigen_hz", fe);
        h.write("/damping/f_peak_hz", fp);
        h.write("/damping/f1_hz", f1);
        h.write("/damping/f2_hz", f2);
        h.write("/damping/fa_hz", fa);
        h.write("/damping/fb_hz", fb);
        h.write("/damping/bandwidth_lines", bw);
        h.write("/damping/coherence_peak", cp);
        h.set_attribute("/damping", "note",
                        "per mode (order of /modes); NaN = not estimated (see modal_damping.csv)");
        h.write("/frf/frequency_hz",
                std::vector<double>(r.frf.frequency_hz.data() + l0, r.frf.frequency_hz.data() + l0 + lines));
        h.write("/frf/suu", std::vector<double>(r.frf.suu.data() + l0, r.frf.suu.data() + l0 + lines));
        h.set_attribute("/frf", "lines", "the FRF lines inside the force band [band_min, band_max] only");
        h.write("/frf/h1_real", h_re, {lines, static_cast<std::size_t>(m + 1)});
        h.write("/frf/h1_imag", h_im, {lines, static_cast<std::size_t>(m + 1)});
        h.write("/frf/coherence", g, {lines, static_cast<std::size_t>(m + 1)});
        h.write("/frf/syy", syy, {lines, static_cast<std::size_t>(m + 1)});
        auto matrix = [&](const std::string& name, const Eigen::MatrixXd& A, const char* unit) {
            const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = A;
            h.write(name, std::vector<double>(rm.data(), rm.data() + rm.size()),
                    {static_cast<std::size_t>(A.rows()), static_cast<std::size_t>(A.cols())});
            h.set_attribute(name, "unit", unit);
        };
        matrix("/linear/mass", r.mass, "kg");
        matrix("/linear/stiffness", r.stiffness, "N/m");
        matrix("/linear/damping", r.damping, "N s/m");
        h.set_attribute("/linear", "meaning",
                        "model linearised at the static state (for the exact linear mobility)");
        h.set_attribute("/", "max_ball_excursion_m", r.max_ball_excursion);
        h.set_attribute("/", "max_relative_approach_change", r.max_approach_change);
        h.set_attribute("/frf", "channels",
                        "columns 0..m-1: d eta_k/dt of the modes; column m: drive-point velocity");
        h.set_attribute("/frf", "averages", static_cast<std::int64_t>(r.frf.averages));
        h.set_attribute("/frf", "resolution_hz", r.frf.resolution_hz);
        h.set_attribute("/frf", "window", ts.window == WelchWindow::hann ? "hann" : "rectangular");
        h.set_attribute("/frf", "overlap", ts.overlap);
        h.create_group("/newmark");
        h.set_attribute("/newmark", "steps", static_cast<std::int64_t>(r.newmark.steps));
        h.set_attribute("/newmark", "iterations", static_cast<std::int64_t>(r.newmark.iterations));
        h.set_attribute("/newmark", "residual_evaluations",
                        static_cast<std::int64_t>(r.newmark.residual_evaluations));
        h.set_attribute("/newmark", "tangent_updates", static_cast<std::int64_t>(r.newmark.tangent_updates));
        h.set_attribute("/newmark", "max_step_iterations",
                        static_cast<std::int64_t>(r.newmark.max_step_iterations));
        h.set_attribute("/newmark", "wall_s", r.integration_wall_s);
    }
    tmp.commit();
    write_effective_config(dir, cfg, "transient");
}

} // namespace

int run_transient_command(const std::string& config, const std::vector<std::string>& overrides,
                          const std::string& out_dir, bool json) {
    const BearingConfig cfg = load_bearing_config(config, overrides);
    const fs::path out = out_dir.empty() ? fs::path(cfg.output_directory) : fs::path(out_dir);
    std::ostream& log = json ? std::cerr : std::cout;
    common::ensure_output_directory(out);
    const TransientSettings& ts = cfg.transient;
    const auto ring = build_outer_ring(cfg);
    log << provenance(cfg, "transient") << "\n"
        << "case " << cfg.name << ": contact " << to_string(cfg.contact.model) << ", damping "
        << to_string(cfg.contact.damping)
        << (cfg.contact.damping == ContactDamping::fixed
                ? " (" + common::format_value(cfg.contact.fixed_damping) + " N s/m per contact)"
                : "")
        << ", F_a = " << cfg.operating.axial_load << " N, F_r = " << cfg.operating.radial_load << " N, speed "
        << cfg.operating.shaft_speed_rpm << " rpm, ring " << ring->description() << "\n"
        << "random force: " << site_text(ts) << ", RMS " << ts.amplitude_n << " N, band [" << ts.band_min_hz
        << ", " << ts.band_max_hz << "] Hz, seed " << ts.seed << "; " << ts.duration_s << " s at "
        << ts.sample_rate_hz << " Hz, " << ts.substeps << " Newmark steps per sample\n";
    const bool tty = ::isatty(2) != 0;
    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [&](double frac) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!tty && std::fmod(std::round(frac * 100), 10.0) != 0.0) return;
        std::fprintf(stderr, "%stransient %3.0f %%, %.1f s elapsed, ETA %.1f s%s", tty ? "\r" : "",
                     frac * 100, el, frac > 0 ? el / frac * (1 - frac) : 0.0, tty && frac < 1.0 ? "" : "\n");
        std::fflush(stderr);
    };
    const BearingTransientResult r = run_bearing_transient(cfg, ring, progress);
    const int n = static_cast<int>(r.force_vector.size());
    write_outputs(out, cfg, r, n);

    const double steps_per_s = r.integration_wall_s > 0 ? r.newmark.steps / r.integration_wall_s : 0.0;
    log << "Newmark: " << r.newmark.steps << " steps (dt = " << r.dt << " s) in " << r.integration_wall_s
        << " s (" << std::round(steps_per_s) << " steps/s), " << r.newmark.iterations << " corrections, "
        << r.newmark.residual_evaluations << " residuals, " << r.newmark.tangent_updates
        << " tangent refreshes, at most " << r.newmark.max_step_iterations << " corrections in a step; "
        << r.interpolated_contacts << " tabulated contacts\n"
        << "FRF: Welch H1, " << r.frf.averages << " averages, resolution " << r.frf.resolution_hz << " Hz\n"
        << "amplitude: largest ball excursion " << r.max_ball_excursion
        << " m, largest relative contact approach "
        << "change " << r.max_approach_change << " (small-amplitude analysis: keep it << 1)\n";
    const ContactNotes notes = contact_notes(r.statics.balls);
    if (!notes.inner.empty()) log << "inner contacts at the static state: " << notes.inner << "\n";
    if (!notes.outer.empty()) log << "outer contacts at the static state: " << notes.outer << "\n";
    if (json) {
        nlohmann::json j;
        j["command"] = "transient";
        j["version"] = common::program_version();
        j["commit"] = common::git_commit();
        j["config"] = cfg.raw.source();
        j["set"] = cfg.overrides;
        j["speed_rpm"] = cfg.operating.shaft_speed_rpm;
        j["axial_load_N"] = cfg.operating.axial_load;
        j["contact_damping"] = to_string(cfg.contact.damping);
        j["contact_notes"] = {{"inner", notes.inner}, {"outer", notes.outer}};
        j["excitation"] = site_text(ts);
        j["frf_resolution_hz"] = r.frf.resolution_hz;
        j["frf_averages"] = r.frf.averages;
        j["max_ball_excursion_m"] = r.max_ball_excursion;
        j["max_relative_approach_change"] = r.max_approach_change;
        j["modes"] = nlohmann::json::array();
        for (const TransientModeDamping& d : r.modes)
            j["modes"].push_back({{"f_hz", d.mode.f_hz},
                                  {"label", d.mode.label},
                                  {"zeta_real_part", number(d.frf.zeta_real_part)},
                                  {"zeta_half_power", number(d.frf.zeta_half_power)},
                                  {"zeta_eigen", number(d.zeta_eigen)},
                                  {"zeta_projection", number(d.zeta_projection)},
                                  {"f_peak_hz", number(d.frf.f_peak_hz)},
                                  {"f_eigen_hz", number(d.f_eigen_hz)},
                                  {"participation", d.participation},
                                  {"excited", d.excited},
                                  {"resolved", d.frf.resolved},
                                  {"bandwidth_lines", number(d.frf.bandwidth_lines)},
                                  {"coherence_peak", number(d.frf.coherence)},
                                  {"note", d.frf.note}});
        j["newmark"] = {{"steps", r.newmark.steps},
                        {"dt_s", r.dt},
                        {"wall_s", r.integration_wall_s},
                        {"steps_per_s", steps_per_s},
                        {"iterations", r.newmark.iterations},
                        {"residual_evaluations", r.newmark.residual_evaluations},
                        {"tangent_updates", r.newmark.tangent_updates},
                        {"max_step_iterations", r.newmark.max_step_iterations}};
        j["output_directory"] = out.string();
        std::cout << j.dump(2) << "\n";
    } else {
        common::Table t({"mode", "f_hz", "label", "f_peak_hz", "zeta_real_part", "zeta_half_power",
                         "zeta_eigen", "zeta_proj", "bw_lines", "coh"});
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
        std::cout << "\nmodal damping (excited modes; degenerate partners carry no force and are omitted; "
                     "bw_lines < 4: unresolved, see modal_damping.csv):\n"
                  << t.pretty(4);
    }
    log << "results in " << out.string() << " (transient.h5, modal_damping.csv, mobility.csv)\n";
    return 0;
}

} // namespace bearing
