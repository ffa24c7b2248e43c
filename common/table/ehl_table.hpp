#pragma once
/// An EHL contact table in memory (schema: common/table/table_schema.hpp): axes, the steady results
/// Delta_inf, hc, hmin, pmax with status, residual and wall time per case, optional damping, and the
/// metadata. Reading validates everything a consumer relies on; writing is atomic.

#include "common/table/table_schema.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace common {

/// Metadata recorded with every table.
struct TableMeta {
    std::string program_version;
    std::string git_commit;
    std::string created;   ///< ISO 8601 UTC
    std::int64_t grid = 0; ///< finest grid points per side
    std::string domain_rule;
    std::string viscosity;    ///< roelands | barus
    std::string density;      ///< dowson-higginson | incompressible
    double z = 0.0;           ///< Roelands z [-]
    double p0 = 0.0;          ///< Roelands p0 [Pa]
    double alpha_ref = 0.0;   ///< closure [1/Pa]
    std::string sweep_config; ///< full sweep config text
    std::string failures;     ///< one line per case that did not converge: M, L, kappa, status, reason
};

/// Optional damping section.
struct TableDamping {
    double omega = 0.0;                      ///< Omega of the transient runs [-]
    std::vector<double> C;                   ///< dimensionless damping [-]
    std::vector<std::int32_t> status;        ///< table::CaseStatus
    std::vector<double> numerical_error;     ///< estimated numerical part of C [-]
    std::vector<double> fit_rms;             ///< [-]
    std::vector<std::int32_t> estimate_grid; ///< grid of the spatial error estimate, 0 = none; empty when
                                             ///< the table predates the dataset [-]
};

/// Optional impedance section: k(w), C(w) on (kappa, L, M, w), w fastest; w[0] = 0 is the steady limit.
struct TableImpedance {
    double amplitude = 0.0;           ///< A of the forced runs [-]
    std::int64_t grid = 0;            ///< grid of the forced runs
    std::vector<double> w;            ///< angular frequencies, w[0] = 0, strictly increasing [-]
    std::vector<double> k;            ///< dynamic stiffness dI/dDelta [-]
    std::vector<double> C;            ///< damping C(w) [-]
    std::vector<std::int32_t> status; ///< table::CaseStatus
    /// Flat index of (table index of (kappa, L, M), w index).
    std::size_t index(std::size_t table_index, std::size_t iw) const { return table_index * w.size() + iw; }
};

class EhlTable {
public:
    EhlTable() = default;
    /// Empty table on the given axes (all cases not_computed).
    EhlTable(std::vector<double> M, std::vector<double> L, std::vector<double> kappa);

    const std::vector<double>& M() const { return M_; }
    const std::vector<double>& L() const { return L_; }
    const std::vector<double>& kappa() const { return kappa_; }
    std::size_t size() const { return M_.size() * L_.size() * kappa_.size(); }
    /// Flat index of case (kappa index, L index, M index).
    std::size_t index(std::size_t ik, std::size_t iL, std::size_t iM) const {
        return (ik * L_.size() + iL) * M_.size() + iM;
    }

    TableMeta meta;
    std::vector<double> delta_inf, hc, hmin, pmax, residual, wall_s;
    std::vector<std::int32_t> status;
    std::optional<TableDamping> damping;
    std::optional<TableImpedance> impedance;

    /// Number of cases with status converged.
    std::size_t converged_count() const;

    /// Reads and validates a table: format and schema version, axes strictly increasing and positive
    /// (L >= 0), dataset dimensions, finite values for converged cases. Throws common::Error naming the
    /// file and what is wrong.
    static EhlTable read(const std::filesystem::path& path);

    /// Writes the table atomically (temporary file + rename); refuses non-finite values in converged
    /// cases (non-converged cases are written as 0 with their status).
    void write(const std::filesystem::path& path) const;

private:
    std::vector<double> M_, L_, kappa_;
};

} // namespace common
