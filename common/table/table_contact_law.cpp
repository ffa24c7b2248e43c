#include "common/table/table_contact_law.hpp"

#include "common/core/error.hpp"
#include "common/physics/ehl_spring.hpp"
#include "common/physics/moes.hpp"

#include <cmath>

namespace common {

EhlTableSource::EhlTableSource(const std::filesystem::path& path, TableRangePolicy policy)
    : EhlTableSource(EhlTable::read(path), policy) {
    path_ = path.string();
}

EhlTableSource::EhlTableSource(EhlTable table, TableRangePolicy policy) : table_(std::move(table)) {
    if (table_.converged_count() == 0) throw Error("EHL table has no converged case");
    delta_inf_ =
        TableField(table_, table_.delta_inf, table_.status, TableField::Kind::approach, "delta_inf", policy);
    if (table_.damping) {
        TableRangePolicy damping_policy = policy;
        damping_policy.partial_stencil = true; // damping jobs cover only part of the (kappa, L) axes
        damping_ = TableField(table_, table_.damping->C, table_.damping->status, TableField::Kind::power,
                              "damping C", damping_policy);
        has_damping_ = true;
    }
    if (table_.impedance) { // a broken impedance section leaves the static uses of the table intact
        try {
            impedance_ = ImpedanceField(table_, policy);
            has_impedance_ = true;
        } catch (const Error& e) {
            impedance_error_ = e.what();
        }
    }
}

TableContactLaw::TableContactLaw(const HertzGeometry& g, const Lubricant& lub,
                                 std::shared_ptr<const EhlTableSource> source, Damping damping)
    : g_(g), lub_(lub), source_(std::move(source)), damping_(damping) {
    validate(lub_);
    if (!source_) throw Error("table contact law: no table");
}

ContactResponse TableContactLaw::evaluate(double delta, double delta_rate, double u_s) const {
    if (const auto dry = dry_without_speed(g_, delta, delta_rate, u_s)) return *dry;
    const MoesParameters unit = moes_parameters(1.0, g_.e_prime, g_.Rx, lub_.eta0, lub_.alpha, u_s);
    const double L = unit.L;
    const double kappa = g_.kappa;
    const TableField& field = source_->delta_inf();
    unsigned flags = 0;
    unsigned last_flags = 0; // flags of the last sample: the spring's solution is the last M evaluated
    auto source = [&](double M) {
        const TableSample s = field.evaluate(M, L, kappa);
        last_flags = s.flags;
        return DeltaInfSample{s.value, s.dlnM};
    };
    const SpringSolution s = solve_ehl_spring(delta, unit.M, g_.k_hertz, source);
    flags |= last_flags;
    ContactResponse r;
    r.force = s.force;
    r.stiffness = s.stiffness;
    r.M = s.M;
    r.L = L;
    if (damping_ != Damping::none) {
        double C = 0.0;
        const TableField* dfield = damping_ == Damping::table ? source_->damping() : nullptr;
        if (dfield && dfield->covers(s.M, L, kappa)) {
            const TableSample ds = dfield->evaluate(s.M, L, kappa);
            C = ds.value;
            if (ds.flags & (contact_flag_M_below_fit | contact_flag_M_above_fit))
                flags |= contact_flag_damping_tail;
            if (ds.flags & contact_flag_table_gap) flags |= contact_flag_damping_gap;
        } else {
            C = eq11_damping(s.M, L, MRange::power_law).value;
            if (damping_ == Damping::table) flags |= contact_flag_damping_fallback;
            if (kappa < 1.0) flags |= contact_flag_damping_noncircular;
        }
        r.damping = damping_dimensional(g_, s.force, u_s, C);
    }
    r.flags = flags;
    return r;
}

double TableContactLaw::approach_from_load(double load, double u_s) const {
    require_positive("load", load, "N");
    const double c = hertz_approach_from_load(g_, load);
    if (u_s == 0.0) return c;
    const MoesParameters mp = moes_parameters(load, g_.e_prime, g_.Rx, lub_.eta0, lub_.alpha, u_s);
    return source_->delta_inf().evaluate(mp.M, mp.L, g_.kappa).value * c;
}

bool TableContactLaw::dynamic_response(double M, double L, double w, DynamicResponse& out) const {
    const ImpedanceField* z = source_->impedance();
    if (!z || !(M > 0.0) || !z->covers(M, L, g_.kappa)) return false;
    const ImpedanceSample s = z->evaluate(M, L, g_.kappa, w);
    out.k_ratio = s.k_ratio;
    out.C = s.C; // 0 where C(w) is not tabulated
    out.has_C = s.has_C;
    out.C_flags = s.C_flags;
    out.flags = s.flags;
    return true;
}

} // namespace common
