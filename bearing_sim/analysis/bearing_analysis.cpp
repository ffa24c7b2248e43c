#include "bearing_sim/analysis/bearing_analysis.hpp"

#include "bearing_sim/model/mode_tracking.hpp"
#include "common/core/error.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <map>

namespace bearing {

RingSection ring_section_of(const BearingConfig& cfg) {
    const BearingGeometry& g = cfg.geometry;
    return RingSection::deep_groove_outer(g.outer_diameter, g.width, g.outer_shoulder_diameter,
                                          g.pitch_diameter, g.ball_diameter, g.outer_conformity,
                                          g.radial_clearance);
}

std::shared_ptr<const OuterRing> build_outer_ring(const BearingConfig& cfg) {
    const RingSection section = ring_section_of(cfg);
    if (cfg.ring.model == RingModel::rigid)
        return std::make_shared<RigidOuterRing>(section, cfg.materials.ring_density);
    RingMaterial mat;
    mat.youngs_modulus = cfg.materials.ring_youngs_modulus;
    mat.poisson_ratio = cfg.materials.ring_poisson;
    mat.density = cfg.materials.ring_density;
    return std::make_shared<CmsOuterRing>(CmsRing::build(section, mat, cfg.ring.mesh, cfg.ring.cms));
}

namespace {

/// s, or common::Error when it has not converged.
StaticResult require_converged(const BearingModel& model, StaticResult s) {
    if (!s.converged)
        throw common::Error("static equilibrium not found at " + common::format_value(model.speed_rpm()) +
                            " rpm: " + s.message);
    return s;
}

} // namespace

StaticResult run_static(BearingModel& model) {
    return require_converged(model, solve_static(model));
}

std::vector<std::string> mode_keys(const std::vector<BearingMode>& modes) {
    std::map<std::string, int> rank;
    std::vector<std::string> keys;
    for (const auto& m : modes)
        keys.push_back(m.label + " " + std::to_string(++rank[m.label]));
    return keys;
}

namespace {

/// Static equilibrium continued from a previous state; throws when not found.
StaticResult run_static_from(BearingModel& model, const Eigen::VectorXd& start) {
    StaticResult s = solve_static(model, &start);
    if (!s.converged) s = solve_static(model);
    return require_converged(model, std::move(s));
}

/// Shapes (columns) and frequencies of `modes`.
Eigen::MatrixXd shapes_of(const std::vector<BearingMode>& modes, Eigen::Index n) {
    Eigen::MatrixXd s(n, static_cast<Eigen::Index>(modes.size()));
    for (std::size_t j = 0; j < modes.size(); ++j)
        s.col(static_cast<Eigen::Index>(j)) = modes[j].shape;
    return s;
}

std::vector<double> frequencies_of(const std::vector<BearingMode>& modes) {
    std::vector<double> f;
    for (const auto& m : modes)
        f.push_back(m.f_hz);
    return f;
}

/// Tracked modes of one speed: frequency, step MAC and label of the reference modes `ring` [Hz], [-].
void fill(const TrackStep& t, const std::vector<BearingMode>& modes, const std::vector<int>& ring,
          std::vector<double>& f, std::vector<double>& mac, std::vector<std::string>& label) {
    for (int r : ring) {
        const int j = t.index[r];
        f.push_back(j >= 0 ? modes[j].f_hz : 0.0);
        mac.push_back(j >= 0 ? t.mac[r] : 0.0);
        label.push_back(j >= 0 ? modes[j].label : "");
    }
}

void means(const StaticResult& s, double& ai, double& ao, double& fi, double& fo) {
    ai = ao = fi = fo = 0.0;
    for (const auto& b : s.balls) {
        ai += b.inner.angle;
        ao += b.outer.angle;
        fi += b.inner.force;
        fo += b.outer.force;
    }
    const double n = static_cast<double>(s.balls.size());
    ai /= n;
    ao /= n;
    fi /= n;
    fo /= n;
}

/// One static branch of the sweep (lubricated, lubricated without centrifugal force, dry) and its last two
/// equilibria: from the third speed on, Newton starts from their linear extrapolation (a failed start falls
/// back to the default start, run_static_from).
struct SweepBranch {
    Eigen::VectorXd x, prev;

    /// Equilibrium of `model` at speeds[i] (the model set to that speed).
    StaticResult solve(BearingModel& model, const std::vector<double>& speeds, std::size_t i) {
        StaticResult s = run_static_from(model, predict(speeds, i));
        prev = x;
        x = s.x;
        return s;
    }
    Eigen::VectorXd predict(const std::vector<double>& speeds, std::size_t i) const {
        if (i < 2) return Eigen::VectorXd(x);
        const double r = (speeds[i] - speeds[i - 1]) / (speeds[i - 1] - speeds[i - 2]);
        return Eigen::VectorXd(x + r * (x - prev));
    }
};

/// Lubricated modes of one speed at the equilibrium sl (up to 1.5 fmax, with the configured contact
/// stiffness and modal damping), tracked from the shapes `track` (updated) into p for the reported modes
/// `ring` of the reference.
void track_lubricated(const BearingModel& lub, const BearingConfig& cfg, const StaticResult& sl, double fmax,
                      const std::vector<int>& ring, Eigen::MatrixXd& track, SweepPoint& p) {
    std::vector<BearingMode> ml = solve_modes(lub, sl.x, 1.5 * fmax, 1000, cfg.contact.dynamic_stiffness);
    if (cfg.analysis.modal_damping != ModalDamping::none)
        modal_damping(lub, sl.x, ml, cfg.analysis.modal_damping == ModalDamping::dynamic);
    const TrackStep tl = track_modes(track, shapes_of(ml, lub.size()), frequencies_of(ml), lub.mass());
    track = tl.shapes;
    fill(tl, ml, ring, p.f_lubricated, p.mac_lubricated, p.label_lubricated);
    for (int r : ring)
        p.dynamic_flags.push_back(tl.index[r] >= 0 ? ml[tl.index[r]].dynamic_flags : 0u);
    if (cfg.analysis.modal_damping != ModalDamping::none)
        for (int r : ring) {
            const bool found = tl.index[r] >= 0;
            p.zeta_lubricated.push_back(found ? ml[tl.index[r]].zeta
                                              : std::numeric_limits<double>::quiet_NaN());
            p.damping_flags.push_back(found ? ml[tl.index[r]].damping_flags : 0u);
        }
}

/// Dry modes of one speed at the equilibrium sd, tracked from `track` (updated) into p, and the MAC of each
/// reported mode's lubricated (track_lub) and dry shapes.
void track_dry(const BearingModel& dry, const StaticResult& sd, double fmax, const std::vector<int>& ring,
               const Eigen::MatrixXd& track_lub, Eigen::MatrixXd& track, SweepPoint& p) {
    const std::vector<BearingMode> md = solve_modes(dry, sd.x, 1.5 * fmax);
    const TrackStep td = track_modes(track, shapes_of(md, dry.size()), frequencies_of(md), dry.mass());
    track = td.shapes;
    fill(td, md, ring, p.f_dry, p.mac_dry, p.label_dry);
    for (int r : ring) {
        const double c = track_lub.col(r).dot(dry.mass() * track.col(r));
        p.mac_lub_dry.push_back(c * c);
    }
}

} // namespace

SweepResult run_speed_sweep(const BearingConfig& cfg, const std::shared_ptr<const OuterRing>& ring,
                            const std::function<void(int, int)>& progress) {
    BearingConfig dry_cfg = cfg;
    dry_cfg.contact.model = ContactModel::dry;
    BearingModel lub(cfg, ring);
    BearingModel dry(dry_cfg, ring);
    const double fmax = cfg.analysis.max_frequency_hz;

    SweepResult out;
    dry.set_speed(0.0);
    const StaticResult s0 = run_static(dry);
    // Every reference mode (ball modes too, so that they keep their own shapes) is tracked; the ring modes
    // are reported.
    const std::vector<BearingMode> reference = solve_modes(dry, s0.x, fmax);
    const std::vector<std::string> all_keys = mode_keys(reference);
    std::vector<int> ring_modes;
    for (std::size_t i = 0; i < reference.size(); ++i)
        if (reference[i].label != "ball") {
            ring_modes.push_back(static_cast<int>(i));
            out.keys.push_back(all_keys[i]);
        }
    Eigen::MatrixXd track_lub = shapes_of(reference, dry.size()), track_dry_shapes = track_lub;

    const std::vector<double> speeds = cfg.sweep.speeds();
    SweepBranch b_lub{s0.x, s0.x}, b_nocf{s0.x, s0.x}, b_dry{s0.x, s0.x};
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        SweepPoint p;
        p.speed_rpm = speeds[i];
        lub.set_speed(speeds[i]);
        dry.set_speed(speeds[i]);

        lub.set_centrifugal(false);
        const StaticResult sn = b_nocf.solve(lub, speeds, i);
        means(sn, p.alpha_inner_nocf, p.alpha_outer_nocf, p.force_inner_nocf, p.force_outer_nocf);

        lub.set_centrifugal(cfg.operating.centrifugal);
        const StaticResult sl = b_lub.solve(lub, speeds, i);
        means(sl, p.alpha_inner, p.alpha_outer, p.force_inner, p.force_outer);
        p.axial_stiffness = sl.axial_stiffness;
        track_lubricated(lub, cfg, sl, fmax, ring_modes, track_lub, p);

        const StaticResult sd = b_dry.solve(dry, speeds, i);
        double ao, fo;
        means(sd, p.alpha_dry, ao, p.force_dry, fo);
        track_dry(dry, sd, fmax, ring_modes, track_lub, track_dry_shapes, p);
        p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.points.push_back(std::move(p));
        if (progress) progress(static_cast<int>(i + 1), static_cast<int>(speeds.size()));
    }
    return out;
}

std::vector<std::string> uncertain_tracks(const SweepResult& sweep, double threshold) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < sweep.points.size(); ++i) {
        const SweepPoint& p = sweep.points[i];
        const std::string from =
            i == 0 ? "the dry 0 rpm reference" : common::format_value(sweep.points[i - 1].speed_rpm) + " rpm";
        const std::string at = common::format_value(p.speed_rpm) + " rpm";
        const auto mac_text = [&](double mac) {
            return "MAC " + common::format_value(std::round(mac * 1000) / 1000) + " < " +
                   common::format_value(threshold);
        };
        for (std::size_t k = 0; k < sweep.keys.size(); ++k) {
            for (const bool lubricated : {true, false}) {
                const double mac = lubricated ? p.mac_lubricated[k] : p.mac_dry[k];
                if (mac < threshold)
                    out.push_back("mode '" + sweep.keys[k] + "' (" + (lubricated ? "lubricated" : "dry") +
                                  ") tracked from " + from + " to " + at + " with " + mac_text(mac) +
                                  ": uncertain track");
            }
            if (p.mac_lub_dry[k] < threshold)
                out.push_back("mode '" + sweep.keys[k] + "' at " + at +
                              ": lubricated and dry shapes differ (" + mac_text(p.mac_lub_dry[k]) +
                              "): its ratio compares different shapes");
        }
    }
    return out;
}

} // namespace bearing
