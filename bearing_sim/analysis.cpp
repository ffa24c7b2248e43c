#include "bearing_sim/analysis.hpp"

#include "common/error.hpp"

#include <chrono>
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

StaticResult run_static(BearingModel& model) {
    StaticResult s = solve_static(model);
    if (!s.converged)
        throw common::Error("static equilibrium not found at " + common::format_value(model.speed_rpm()) +
                            " rpm: " + s.message);
    return s;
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
    if (!s.converged)
        throw common::Error("static equilibrium not found at " + common::format_value(model.speed_rpm()) +
                            " rpm: " + s.message);
    return s;
}

/// Frequencies of `modes` in the order of `keys` (0 where a key has no match).
std::vector<double> match(const std::vector<std::string>& keys, const std::vector<BearingMode>& modes) {
    const std::vector<std::string> k = mode_keys(modes);
    std::vector<double> f(keys.size(), 0.0);
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (std::size_t j = 0; j < k.size(); ++j)
            if (k[j] == keys[i]) f[i] = modes[j].f_hz;
    return f;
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
    std::vector<BearingMode> ring_modes;
    for (const auto& m : solve_modes(dry, s0.x, fmax))
        if (m.label != "ball") ring_modes.push_back(m);
    out.keys = mode_keys(ring_modes);

    const std::vector<double> speeds = cfg.sweep.speeds();
    Eigen::VectorXd x_lub = s0.x, x_nocf = s0.x, x_dry = s0.x;
    for (std::size_t i = 0; i < speeds.size(); ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        SweepPoint p;
        p.speed_rpm = speeds[i];
        lub.set_speed(speeds[i]);
        dry.set_speed(speeds[i]);

        lub.set_centrifugal(false);
        const StaticResult sn = run_static_from(lub, x_nocf);
        x_nocf = sn.x;
        means(sn, p.alpha_inner_nocf, p.alpha_outer_nocf, p.force_inner_nocf, p.force_outer_nocf);

        lub.set_centrifugal(cfg.operating.centrifugal);
        const StaticResult sl = run_static_from(lub, x_lub);
        x_lub = sl.x;
        means(sl, p.alpha_inner, p.alpha_outer, p.force_inner, p.force_outer);
        p.axial_stiffness = sl.axial_stiffness;
        p.f_lubricated = match(out.keys, solve_modes(lub, sl.x, 1.5 * fmax));

        const StaticResult sd = run_static_from(dry, x_dry);
        x_dry = sd.x;
        double ao, fo;
        means(sd, p.alpha_dry, ao, p.force_dry, fo);
        p.f_dry = match(out.keys, solve_modes(dry, sd.x, 1.5 * fmax));
        p.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        out.points.push_back(std::move(p));
        if (progress) progress(static_cast<int>(i + 1), static_cast<int>(speeds.size()));
    }
    return out;
}

} // namespace bearing
