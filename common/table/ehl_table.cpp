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
    auto read_dims = [&](const char* name, const std::vector<std::size_t>& d) {
        auto a = f.read_double(name);
        if (a.dims != d)
            throw Error(where + ": dataset " + name + " has dimensions that do not match the axes");
        return a.data;
    };
    auto read_d = [&](const char* name) { return read_dims(name, dims); };
    tab.delta_inf = read_d(t::delta_inf);
    tab.hc = read_d(t::hc);
    tab.hmin = read_d(t::hmin);
    tab.pmax = read_d(t::pmax);
    tab.residual = read_d(t::residual);
    tab.wall_s = read_d(t::wall_s);
    {
        auto s = f.read_int32(t::status);
        if (s.dims != dims)
            throw Error(where + ": dataset " + std::string(t::status) + " has wrong dimensions");
        tab.status = s.data;
    }
    for (std::size_t i = 0; i < tab.size(); ++i) {
        if (tab.status[i] == static_cast<std::int32_t>(t::CaseStatus::converged) &&
            !(std::isfinite(tab.delta_inf[i]) && std::isfinite(tab.hc[i]) && std::isfinite(tab.hmin[i])))
            throw Error(where + ": converged case " + std::to_string(i) + " has non-finite values");
    }
    TableMeta& m = tab.meta;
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
    if (f.exists(t::damping_C)) {
        TableDamping d;
        d.C = read_d(t::damping_C);
        d.numerical_error = read_d(t::damping_numerical);
        d.fit_rms = read_d(t::damping_fit_rms);
        auto s = f.read_int32(t::damping_status);
        if (s.dims != dims)
            throw Error(where + ": dataset " + std::string(t::damping_status) + " has wrong dimensions");
        d.status = s.data;
        if (f.exists(t::damping_estimate_grid)) {
            auto g = f.read_int32(t::damping_estimate_grid);
            if (g.dims != dims)
                throw Error(where + ": dataset " + std::string(t::damping_estimate_grid) +
                            " has wrong dimensions");
            d.estimate_grid = g.data;
        }
        d.omega = f.attribute_double(t::damping_group, t::attr_omega);
        tab.damping = std::move(d);
    }
    if (f.exists(t::impedance_k)) {
        TableImpedance z;
        z.w = f.read_double(t::axis_w).data;
        check_axis(path, "w", z.w, true);
        if (z.w.front() != 0.0) throw Error(where + ": axis w must start at 0 (the steady limit)");
        std::vector<std::size_t> dz = dims;
        dz.push_back(z.w.size());
        z.k = read_dims(t::impedance_k, dz);
        z.C = read_dims(t::impedance_C, dz);
        auto s = f.read_int32(t::impedance_status);
        if (s.dims != dz)
            throw Error(where + ": dataset " + std::string(t::impedance_status) + " has wrong dimensions");
        z.status = s.data;
        for (std::size_t i = 0; i < z.status.size(); ++i)
            if (z.status[i] == static_cast<std::int32_t>(t::CaseStatus::converged) &&
                !(std::isfinite(z.k[i]) && std::isfinite(z.C[i]) && z.k[i] > 0))
                throw Error(where + ": converged impedance case " + std::to_string(i) +
                            " has a non-finite or non-positive k");
        z.amplitude = f.attribute_double(t::impedance_group, t::attr_amplitude);
        z.grid = f.attribute_int(t::impedance_group, t::attr_impedance_grid);
        tab.impedance = std::move(z);
    }
    return tab;
}

void EhlTable::write(const std::filesystem::path& path) const {
    const std::vector<std::size_t> dims{kappa_.size(), L_.size(), M_.size()};
    for (std::size_t i = 0; i < size(); ++i)
        if (status[i] == static_cast<std::int32_t>(t::CaseStatus::converged))
            for (const std::vector<double>* v : {&delta_inf, &hc, &hmin, &pmax, &residual, &wall_s})
                if (!std::isfinite((*v)[i]))
                    throw Error("table " + path.string() + ": refusing to write non-finite value of case " +
                                std::to_string(i));
    auto clean = [&](const std::vector<double>& v) {
        std::vector<double> c = v;
        for (auto& x : c)
            if (!std::isfinite(x)) x = 0.0;
        return c;
    };
    TemporaryFile tmp(path);
    {
        h5::File f = h5::File::create(tmp.path(), t::seal_block);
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

        f.write(t::axis_M, M_);
        f.write(t::axis_L, L_);
        f.write(t::axis_kappa, kappa_);
        auto ds = [&](const char* name, const std::vector<double>& v, const char* unit, const char* meaning) {
            f.write(name, clean(v), dims);
            f.set_attribute(name, t::attr_unit, unit);
            f.set_attribute(name, t::attr_meaning, meaning);
        };
        f.set_attribute(t::axis_M, t::attr_meaning,
                        "Moes load parameter M = f/(E' Rx^2) (E' Rx/(eta0 u_s))^(3/4)");
        f.set_attribute(t::axis_L, t::attr_meaning,
                        "Moes lubricant parameter L = alpha E' (eta0 u_s/(E' Rx))^(1/4)");
        f.set_attribute(t::axis_kappa, t::attr_meaning, "ellipticity kappa = a/b");
        const char* layout = "dims (kappa, L, M), M fastest; valid where status == 0";
        ds(t::delta_inf, delta_inf, "-", "dimensionless approach Delta_inf = delta/c at equilibrium");
        ds(t::hc, hc, "-", "central film thickness h/c at X = Y = 0");
        ds(t::hmin, hmin, "-", "minimum film thickness h/c");
        ds(t::pmax, pmax, "-", "maximum pressure p/p_h");
        ds(t::residual, residual, "-", "final Reynolds residual");
        ds(t::wall_s, wall_s, "s", "wall time of the case");
        f.write(t::status, std::span<const std::int32_t>(status), dims);
        f.set_attribute(t::status, t::attr_meaning,
                        "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input, 4 flagged");
        f.set_attribute("/stiffness", "layout", layout);
        f.write_text(t::failures, meta.failures);
        f.set_attribute(t::failures, t::attr_meaning,
                        "one line per case that did not converge: M, L, kappa, status, reason");
        if (damping) {
            const TableDamping& d = *damping;
            ds(t::damping_C, d.C, "-", "dimensionless damping C = c a u_s K/(4 f R E) (eq 9)");
            ds(t::damping_numerical, d.numerical_error, "-",
               "estimated numerical (discretisation) part of C");
            ds(t::damping_fit_rms, d.fit_rms, "-", "rms misfit of the spring-damper fit (eq 8)");
            f.write(t::damping_status, std::span<const std::int32_t>(d.status), dims);
            f.set_attribute(
                t::damping_status, t::attr_meaning,
                "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input, 4 flagged "
                "(numerical part above the flag fraction of C)");
            if (!d.estimate_grid.empty()) {
                f.write(t::damping_estimate_grid, std::span<const std::int32_t>(d.estimate_grid), dims);
                f.set_attribute(t::damping_estimate_grid, t::attr_meaning,
                                "grid of the run that estimates the spatial part of numerical_error: the "
                                "coarse grid, or 2 grid - 1 where the coarse-grid run failed; 0 = none");
            }
            f.set_attribute(t::damping_group, t::attr_omega, d.omega);
            f.set_attribute(t::damping_group, "layout", layout);
        }
        if (impedance) {
            const TableImpedance& z = *impedance;
            std::vector<std::size_t> dz = dims;
            dz.push_back(z.w.size());
            f.write(t::axis_w, z.w);
            f.set_attribute(
                t::axis_w, t::attr_meaning,
                "angular frequency w of the forced approach Delta_inf + A sin(w T), T = t u_s/(2a); "
                "w = 0: steady low-frequency limit");
            auto dsz = [&](const char* name, const std::vector<double>& v, const char* meaning) {
                f.write(name, clean(v), dz);
                f.set_attribute(name, t::attr_unit, "-");
                f.set_attribute(name, t::attr_meaning, meaning);
            };
            dsz(t::impedance_k, z.k, "dynamic stiffness: in-phase force amplitude / A (dI/dDelta at w = 0)");
            dsz(t::impedance_C, z.C, "damping: quadrature force amplitude / (w A), eq 8 convention");
            f.write(t::impedance_status, std::span<const std::int32_t>(z.status), dz);
            f.set_attribute(t::impedance_status, t::attr_meaning,
                            "-1 not computed, 0 converged, 1 max cycles, 2 diverged, 3 invalid input");
            f.set_attribute(t::impedance_group, t::attr_amplitude, z.amplitude);
            f.set_attribute(t::impedance_group, t::attr_impedance_grid, z.grid);
            f.set_attribute(t::impedance_group, "layout",
                            "dims (kappa, L, M, w), w fastest; valid where status == 0");
        }
    }
    seal_table_file(tmp.path());
    tmp.commit();
}

} // namespace common
