#pragma once
/// The EHL contact law driven by a precomputed table: the spring of eq 7 / eq 10 with
/// Delta_inf interpolated from the table instead of the paper's fits, and the damping of each contact
/// from the table's C (eq 9) where it has valid values, else from eq 11 (flagged). Beyond the damping jobs'
/// M range the table's C continues as the power law through its two end cases (the form of eq 11, but
/// with this contact's kappa), flagged contact_flag_damping_tail; a single failed case between valid ones
/// is bridged (contact_flag_damping_gap).

#include "common/physics/contact_law.hpp"
#include "common/table/ehl_table.hpp"
#include "common/table/table_impedance.hpp"
#include "common/table/table_interpolator.hpp"

#include <filesystem>
#include <memory>

namespace common {

/// A table loaded once and shared by every contact.
class EhlTableSource {
public:
    /// Reads and validates the table; the policy applies to L and kappa outside the table.
    explicit EhlTableSource(const std::filesystem::path& path, TableRangePolicy policy = {});
    explicit EhlTableSource(EhlTable table, TableRangePolicy policy = {});
    const EhlTable& table() const { return table_; }
    const TableField& delta_inf() const { return delta_inf_; }
    /// Damping field, if the table has one.
    const TableField* damping() const { return has_damping_ ? &damping_ : nullptr; }
    /// Impedance field (dynamic stiffness and damping over w), if the table has a usable one.
    const ImpedanceField* impedance() const { return has_impedance_ ? &impedance_ : nullptr; }
    /// Why the table's impedance section is not usable ("" if it is or the table has none).
    const std::string& impedance_error() const { return impedance_error_; }
    const std::string& path() const { return path_; }

private:
    EhlTable table_;
    TableField delta_inf_, damping_;
    bool has_damping_ = false;
    ImpedanceField impedance_;
    bool has_impedance_ = false;
    std::string impedance_error_;
    std::string path_;
};

class TableContactLaw final : public ContactLaw {
public:
    enum class Damping { none, table, eq11 };
    TableContactLaw(const HertzGeometry& g, const Lubricant& lub,
                    std::shared_ptr<const EhlTableSource> source, Damping damping);
    ContactResponse evaluate(double delta, double delta_rate, double u_s) const override;
    std::string name() const override { return "ehl-table"; }
    const HertzGeometry& geometry() const override { return g_; }
    /// Approach [m] at load f [N] and u_s [m/s] (explicit direction of eq 7).
    double approach_from_load(double load, double u_s) const override;
    /// From the table's impedance section at this contact's kappa.
    bool dynamic_response(double M, double L, double w, DynamicResponse& out) const override;

private:
    HertzGeometry g_;
    Lubricant lub_;
    std::shared_ptr<const EhlTableSource> source_;
    Damping damping_;
};

} // namespace common
