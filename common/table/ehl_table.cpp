#include "common/table/ehl_table.hpp"

#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/table/table_seal.hpp"

#include <cmath>

namespace common {

namespace t = common::table;

const char* table::to_string(CaseStatus s) {
    switch (s) {
    case CaseStatus::not_computed:
        return "not_computed";
    case CaseStatus::converged:
        return "converged";
    case CaseStatus::max_cycles:
        return "max_cycles";
    case CaseStatus::diverged:
        return "diverged";
    case CaseStatus::invalid_input:
        return "invalid_input";
    case CaseStatus::flagged:
        return "flagged";
    }
    return "unknown";
}

EhlTable::EhlTable(std::vector<double> M, std::vector<double> L, std::vector<double> kappa)
    : M_(std::move(M)), L_(std::move(L)), kappa_(std::move(kappa)) {
    const std::size_t n = size();
    delta_inf.assign(n, 0.0);
    hc.assign(n, 0.0);
    hmin.assign(n, 0.0);
    pmax.assign(n, 0.0);
    residual.assign(n, 0.0);
    wall_s.assign(n, 0.0);
    status.assign(n, static_cast<std::int32_t>(t::CaseStatus::not_computed));
}

std::size_t EhlTable::converged_count() const {
    std::size_t k = 0;
    for (auto s : status)
        if (s == static_cast<std::int32_t>(t::CaseStatus::converged)) ++k;
    return k;
}

namespace {

void check_axis(const std::filesystem::path& p, const char* name, const std::vector<double>& a,
                bool allow_zero) {
    if (a.empty()) throw Error("table " + p.string() + ": axis " + name + " is empty");
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(a[i]) || (allow_zero ? a[i] < 0 : a[i] <= 0))
            throw Error("table " + p.string() + ": axis " + name + " has invalid value " +
                        format_value(a[i]));
        if (i > 0 && !(a[i] > a[i - 1]))
            throw Error("table " + p.string() + ": axis " + name + " is not strictly increasing at index " +
                        std::to_string(i));
    }
}

/// A double dataset that must have dimensions d.
std::vector<double> read_values(const h5::File& f, const std::string& where, const char* name,
                                const std::vector<std::size_t>& d) {
    auto a = f.read_double(name);
    if (a.dims != d) throw Error(where + ": dataset " + name + " has dimensions that do not match the axes");
    return a.data;
}

/// An int32 (status or grid) dataset that must have dimensions d.
std::vector<std::int32_t> read_codes(const h5::File& f, const std::string& where, const char* name,
                                     const std::vector<std::size_t>& d) {
    auto s = f.read_int32(name);
    if (s.dims != d) throw Error(where + ": dataset " + std::string(name) + " has wrong dimensions");
    return s.data;
}

void read_meta(const h5::File& f, TableMeta& m) {
    auto str = [&](const char* a) {
        return f.has_attribute("/", a) ? f.attribute_string("/", a) : std::string();
    };
    m.program_version = str(t::attr_program_version);
    m.git_commit = str(t::attr_git_commit);
    m.created = str(t::attr_created);
    m.domain_rule = str(t::attr_domain_rule);
    m.viscosity = str(t::attr_viscosity);
    m.density = str(t::attr_density);
    m.sweep_config = str(t::attr_sweep_config);
    if (f.exists(t::failures)) m.failures = f.read_text(t::failures);
    m.grid = f.attribute_int("/", t::attr_grid);
    m.z = f.attribute_double("/", t::attr_z);
    m.p0 = f.attribute_double("/", t::attr_p0);
    m.alpha_ref = f.attribute_double("/", t::attr_alpha_ref);
}

TableDamping read_damping(const h5::File& f, const std::string& where, const std::vector<std::size_t>& dims) {
    TableDamping d;
    d.C = read_values(f, where, t::damping_C, dims);
    d.numerical_error = read_values(f, where, t::damping_numerical, dims);
    d.fit_rms = read_values(f, where, t::damping_fit_rms, dims);
    d.status = read_codes(f, where, t::damping_status, dims);
    if (f.exists(t::damping_estimate_grid))
        d.estimate_grid = read_codes(f, where, t::damping_estimate_grid, dims);
    d.omega = f.attribute_double(t::damping_group, t::attr_omega);
    return d;
}

TableImpedance read_impedance(const h5::File& f, const std::filesystem::path& path, const std::string& where,
                              const std::vector<std::size_t>& dims) {
    TableImpedance z;
    z.w = f.read_double(t::axis_w).data;
    check_axis(path, "w", z.w, true);
    if (z.w.front() != 0.0) throw Error(where + ": axis w must start at 0 (the steady limit)");
    std::vector<std::size_t> dz = dims;
    dz.push_back(z.w.size());
    z.k = read_values(f, where, t::impedance_k, dz);
    z.C = read_values(f, where, t::impedance_C, dz);
    z.status = read_codes(f, where, t::impedance_status, dz);
    for (std::size_t i = 0; i < z.status.size(); ++i)
        if (z.status[i] == static_cast<std::int32_t>(t::CaseStatus::converged) &&
            !(std::isfinite(z.k[i]) && std::isfinite(z.C[i]) && z.k[i] > 0))
            throw Error(where + ": converged impedance case " + std::to_string(i) +
                        " has a non-finite or non-positive k");
    z.amplitude = f.attribute_double(t::impedance_group, t::attr_amplitude);
    z.grid = f.attribute_int(t::impedance_group, t::attr_impedance_grid);
    return z;
}

} // namespace

EhlTable EhlTable::read(const std::filesystem::path& path) {
    verify_table_seal(path); // before HDF5 parses anything
    const h5::File f = h5::File::open(path);
    const std::string where = "table " + path.string();
    if (!f.has_attribute("/", t::attr_format) || f.attribute_string("/", t::attr_format) != t::format_name)
        throw Error(where + ": not an EHL contact table (root attribute '" + std::string(t::attr_format) +
                    "' missing or different)");
    const std::int64_t version = f.attribute_int("/", t::attr_schema_version);
    if (version != t::schema_version)
        throw Error(where + ": schema_version = " + std::to_string(version) +
                    " is not supported (this program reads " + std::to_string(t::schema_version) + ")");
    EhlTable tab(f.read_double(t::axis_M).data, f.read_double(t::axis_L).data,
                 f.read_double(t::axis_kappa).data);
    check_axis(path, "M", tab.M_, false);
    check_axis(path, "L", tab.L_, true);
    check_axis(path, "kappa", tab.kappa_, false);
    for (double k : tab.kappa_)
        if (k > 1.0) throw Error(where + ": axis kappa has value " + format_value(k) + " > 1");
    const std::vector<std::size_t> dims{tab.kappa_.size(), tab.L_.size(), tab.M_.size()};
    tab.delta_inf = read_values(f, where, t::delta_inf, dims);
    tab.hc = read_values(f, where, t::hc, dims);
    tab.hmin = read_values(f, where, t::hmin, dims);
    tab.pmax = read_values(f, where, t::pmax, dims);
    tab.residual = read_values(f, where, t::residual, dims);
    tab.wall_s = read_values(f, where, t::wall_s, dims);
    tab.status = read_codes(f, where, t::status, dims);
    for (std::size_t i = 0; i < tab.size(); ++i) {
        if (tab.status[i] == static_cast<std::int32_t>(t::CaseStatus::converged) &&
            !(std::isfinite(tab.delta_inf[i]) && std::isfinite(tab.hc[i]) && std::isfinite(tab.hmin[i])))
            throw Error(where + ": converged case " + std::to_string(i) + " has non-finite values");
    }
    read_meta(f, tab.meta);
    if (f.exists(t::damping_C)) tab.damping = read_damping(f, where, dims);
    if (f.exists(t::impedance_k)) tab.impedance = read_impedance(f, path, where, dims);
    return tab;
}

namespace {

/// A copy of v with its non-finite values (cases that did not converge) replaced by 0.
std::vector<double> finite_or_zero(const std::vector<double>& v) {
    std::vector<double> c = v;
    for (auto& x : c)
        if (!std::isfinite(x)) x = 0.0;
    return c;
}

/// A double dataset (non-finite values written as 0) with its unit and meaning.
void write_values(h5::File& f, const char* name, const std::vector<double>& v,
                  const std::vector<std::size_t>& dims, const char* unit, const char* meaning) {
    f.write(name, finite_or_zero(v), dims);
    f.set_attribute(name, t::attr_unit, unit);
    f.set_attribute(name, t::attr_meaning, meaning);
}

void write_meta(h5::File& f, const TableMeta& meta) {
    f.set_attribute("/", t::attr_format, t::format_name);
    f.set_attribute("/", t::attr_schema_version, t::schema_version);
    f.set_attribute("/", t::attr_program_version, meta.program_version);
    f.set_attribute("/", t::attr_git_commit, meta.git_commit);
    f.set_attribute("/", t::attr_created, meta.created);
    f.set_attribute("/", t::attr_grid, meta.grid);
    f.set_attribute("/", t::attr_domain_rule, meta.domain_rule);
    f.set_attribute("/", t::attr_viscosity, meta.viscosity);
    f.set_attribute("/", t::attr_density, meta.density);
    f.set_attribute("/", t::attr_z, meta.z);
    f.set_attribute("/", t::attr_p0, meta.p0);
    f.set_attribute("/", t::attr_alpha_ref, meta.alpha_ref);
    f.set_attribute("/", t::attr_sweep_config, meta.sweep_config);
}

/// Layout attribute of the (kappa, L, M) sections.
constexpr const char* case_layout = "dims (kappa, L, M), M fastest; valid where status == 0";

void write_damping(h5::File& f, const TableDamping& d, const std::vector<std::size_t>& dims) {
    write_values(f, t::damping_C, d.C, dims, "-", "dimensionless damping C = c a u_s K/(4 f R E) (eq 9)");
    write_values(f, t::damping_numerical, d.numerical_error, dims, "-",
                 "estimated numerical (discretisation) part of C");
    write_values(f, t::damping_fit_rms, d.fit_rms, dims, "-", "rms misfit of the spring-damper fit (eq 8)");
    f.write(t::damping_status, std::span<const std::int32_t>(d.status), dims);
    f.set_attribute(t::damping_status, t::attr_meaning,
                    "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input, 4 flagged "
                    "(numerical part above the flag fraction of C)");
    if (!d.estimate_grid.empty()) {
        f.write(t::damping_estimate_grid, std::span<const std::int32_t>(d.estimate_grid), dims);
        f.set_attribute(t::damping_estimate_grid, t::attr_meaning,
                        "grid of the run that estimates the spatial part of numerical_error: the "
                        "coarse grid, or 2 grid - 1 where the coarse-grid run failed; 0 = none");
    }
    f.set_attribute(t::damping_group, t::attr_omega, d.omega);
    f.set_attribute(t::damping_group, "layout", case_layout);
}

void write_impedance(h5::File& f, const TableImpedance& z, const std::vector<std::size_t>& dims) {
    std::vector<std::size_t> dz = dims;
    dz.push_back(z.w.size());
    f.write(t::axis_w, z.w);
    f.set_attribute(t::axis_w, t::attr_meaning,
                    "angular frequency w of the forced approach Delta_inf + A sin(w T), T = t u_s/(2a); "
                    "w = 0: steady low-frequency limit");
    write_values(f, t::impedance_k, z.k, dz, "-",
                 "dynamic stiffness: in-phase force amplitude / A (dI/dDelta at w = 0)");
    write_values(f, t::impedance_C, z.C, dz, "-",
                 "damping: quadrature force amplitude / (w A), eq 8 convention");
    f.write(t::impedance_status, std::span<const std::int32_t>(z.status), dz);
    f.set_attribute(t::impedance_status, t::attr_meaning,
                    "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input");
    f.set_attribute(t::impedance_group, t::attr_amplitude, z.amplitude);
    f.set_attribute(t::impedance_group, t::attr_impedance_grid, z.grid);
    f.set_attribute(t::impedance_group, "layout",
                    "dims (kappa, L, M, w), w fastest; valid where status == 0");
}

} // namespace

void EhlTable::write(const std::filesystem::path& path) const {
    const std::vector<std::size_t> dims{kappa_.size(), L_.size(), M_.size()};
    for (std::size_t i = 0; i < size(); ++i)
        if (status[i] == static_cast<std::int32_t>(t::CaseStatus::converged))
            for (const std::vector<double>* v : {&delta_inf, &hc, &hmin, &pmax, &residual, &wall_s})
                if (!std::isfinite((*v)[i]))
                    throw Error("table " + path.string() + ": refusing to write non-finite value of case " +
                                std::to_string(i));
    TemporaryFile tmp(path);
    {
        h5::File f = h5::File::create(tmp.path(), t::seal_block);
        write_meta(f, meta);
        f.write(t::axis_M, M_);
        f.write(t::axis_L, L_);
        f.write(t::axis_kappa, kappa_);
        f.set_attribute(t::axis_M, t::attr_meaning,
                        "Moes load parameter M = f/(E' Rx^2) (E' Rx/(eta0 u_s))^(3/4)");
        f.set_attribute(t::axis_L, t::attr_meaning,
                        "Moes lubricant parameter L = alpha E' (eta0 u_s/(E' Rx))^(1/4)");
        f.set_attribute(t::axis_kappa, t::attr_meaning, "ellipticity kappa = a/b");
        write_values(f, t::delta_inf, delta_inf, dims, "-",
                     "dimensionless approach Delta_inf = delta/c at equilibrium");
        write_values(f, t::hc, hc, dims, "-", "central film thickness h/c at X = Y = 0");
        write_values(f, t::hmin, hmin, dims, "-", "minimum film thickness h/c");
        write_values(f, t::pmax, pmax, dims, "-", "maximum pressure p/p_h");
        write_values(f, t::residual, residual, dims, "-", "final Reynolds residual");
        write_values(f, t::wall_s, wall_s, dims, "s", "wall time of the case");
        f.write(t::status, std::span<const std::int32_t>(status), dims);
        f.set_attribute(t::status, t::attr_meaning,
                        "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input, 4 flagged");
        f.set_attribute("/stiffness", "layout", case_layout);
        f.write_text(t::failures, meta.failures);
        f.set_attribute(t::failures, t::attr_meaning,
                        "one line per case that did not converge: M, L, kappa, status, reason");
        if (damping) write_damping(f, *damping, dims);
        if (impedance) write_impedance(f, *impedance, dims);
    }
    seal_table_file(tmp.path());
    tmp.commit();
}

} // namespace common
