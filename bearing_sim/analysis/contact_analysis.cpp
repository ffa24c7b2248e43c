#include "bearing_sim/analysis/contact_analysis.hpp"

#include "bearing_sim/contact/contact_law_builder.hpp"
#include "bearing_sim/contact/kinematics.hpp"
#include "bearing_sim/io/output_fields.hpp"
#include "common/physics/contact_law.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/physics/moes.hpp"

#include <cmath>

namespace bearing {

ContactAnalysis run_contact_analysis(const BearingConfig& cfg) {
    const BearingGeometry& geom = cfg.geometry;
    const Materials& mat = cfg.materials;
    const double Fa = cfg.operating.axial_load;
    ContactAnalysis out;
    out.dry = harris_axial_equilibrium(geom, mat, Fa, 0.0, dry_approach);
    const double alpha = out.dry.contact_angle;
    const double Q = out.dry.ball_load;
    for (bool inner : {true, false}) {
        const common::HertzGeometry g = contact_hertz_geometry(geom, mat, inner, alpha);
        const common::HertzContact c = common::hertz_contact(g, Q);
        out.contacts.push_back(
            {inner ? "inner" : "outer", g.Rx, g.Ry, g.kappa, c.a, c.b, c.p_h, c.approach, c.stiffness});
    }
    const common::Lubricant lub = cfg.lubricant;
    BearingConfig lub_cfg = cfg;
    if (lub_cfg.contact.model == ContactModel::dry) lub_cfg.contact.model = ContactModel::ehl_fit;
    if (lub_cfg.contact.damping == ContactDamping::none || lub_cfg.contact.damping == ContactDamping::fixed)
        lub_cfg.contact.damping = ContactDamping::eq11;
    const ApproachFunction ehl = [&](const common::HertzGeometry& g, double load, double u_s) {
        return make_contact_law(lub_cfg, g)->approach_from_load(load, u_s);
    };
    for (double rpm : cfg.sweep.speeds()) {
        if (rpm <= 0.0) {
            out.skipped_speeds.push_back(rpm);
            continue;
        }
        const double w = rpm_to_rad_s(rpm);
        const HarrisAxialEquilibrium e = harris_axial_equilibrium(geom, mat, Fa, w, ehl);
        for (bool inner : {true, false}) {
            const common::HertzGeometry g = contact_hertz_geometry(geom, mat, inner, alpha);
            const auto law = make_contact_law(lub_cfg, g);
            const double us = sum_velocity(geom, w, alpha);
            const common::MoesParameters mp =
                common::moes_parameters(Q, g.e_prime, g.Rx, lub.eta0, lub.alpha, us);
            const double d_ehl = law->approach_from_load(Q, us);
            const common::ContactResponse r = law->evaluate(d_ehl, 0.0, us);
            ContactSpeedRow row{};
            row.speed_rpm = rpm;
            row.race = inner ? "inner" : "outer";
            row.u_s = us;
            row.M = mp.M;
            row.L = mp.L;
            row.delta_inf = d_ehl / common::hertz_approach_from_load(g, Q);
            row.approach_ehl = d_ehl;
            row.stiffness_dry = common::hertz_contact(g, Q).stiffness;
            row.stiffness_ehl = r.stiffness;
            row.C_eq11 = common::eq11_damping(mp.M, mp.L, common::MRange::power_law).value;
            row.c = r.damping;
            row.C = r.damping / common::damping_dimensional(g, r.force, us, 1.0);
            row.alpha_ehl = e.contact_angle;
            row.load_ehl = e.ball_load;
            row.flags = r.flags;
            out.rows.push_back(row);
        }
    }
    return out;
}

std::vector<StiffnessPoint> stiffness_curve(const BearingConfig& cfg, double alpha, double Q, double rpm,
                                            int points) {
    BearingConfig lub_cfg = cfg;
    if (lub_cfg.contact.model == ContactModel::dry) lub_cfg.contact.model = ContactModel::ehl_fit;
    lub_cfg.contact.damping = ContactDamping::none;
    const common::HertzGeometry g = contact_hertz_geometry(cfg.geometry, cfg.materials, true, alpha);
    const auto law = make_contact_law(lub_cfg, g);
    const common::DryHertzLaw dry(g);
    const double us = sum_velocity(cfg.geometry, rpm_to_rad_s(rpm), alpha);
    // Loads log-spaced from 1 % of the load (deep in the film) to 3 x the load: the points cluster where
    // the stiffness changes (the film-to-Hertz transition), not in the thick-film tail.
    std::vector<StiffnessPoint> v;
    for (int i = 0; i < points; ++i) {
        const double q = 0.01 * Q * std::pow(300.0, static_cast<double>(i) / (points - 1));
        const double d = law->approach_from_load(q, us);
        const common::ContactResponse e = law->evaluate(d, 0.0, us);
        const common::ContactResponse h = dry.evaluate(d, 0.0, us);
        v.push_back({rpm, d, e.force, e.stiffness, h.force, h.stiffness, e.L});
    }
    return v;
}

common::Table static_table(const ContactAnalysis& a) {
    using namespace field;
    common::Table t({race.name, alpha.name, Q.name, Rx.name, Ry.name, kappa.name, field::a.name, b.name,
                     p_h.name, approach.name, k_dry.name});
    for (const auto& s : a.contacts)
        t.row()
            .add(s.race)
            .add(deg(a.dry.contact_angle))
            .add(a.dry.ball_load)
            .add(s.Rx)
            .add(s.Ry)
            .add(s.kappa)
            .add(s.a)
            .add(s.b)
            .add(s.p_h)
            .add(s.approach)
            .add(s.stiffness);
    return t;
}

common::Table speed_table(const ContactAnalysis& a) {
    using namespace field;
    common::Table t({speed.name, race.name, u_s.name, M.name, L.name, delta_inf.name, approach_ehl.name,
                     k_dry.name, k_ehl.name, C_eq11.name, C.name, c.name, alpha_ehl.name, Q_ehl.name,
                     flags.name});
    for (const auto& r : a.rows)
        t.row()
            .add(r.speed_rpm)
            .add(r.race)
            .add(r.u_s)
            .add(r.M)
            .add(r.L)
            .add(r.delta_inf)
            .add(r.approach_ehl)
            .add(r.stiffness_dry)
            .add(r.stiffness_ehl)
            .add(r.C_eq11)
            .add(r.C)
            .add(r.c)
            .add(deg(r.alpha_ehl))
            .add(r.load_ehl)
            .add(static_cast<double>(r.flags));
    return t;
}

} // namespace bearing
