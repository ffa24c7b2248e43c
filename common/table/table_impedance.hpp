#pragma once
/// Interpolation of a table's impedance section (common/table/ehl_table.hpp): the contact's dynamic stiffness
/// ratio k(w)/k(0) and damping C(w) at (M, L, kappa, w). At every w node the (kappa, L, M) field is
/// interpolated like the table's damping (TableField, Kind::power, partial stencil: only the two
/// bracketing lines in L and kappa must be valid); between the nodes linearly in w. Above the last node the
/// last node's value is used (flagged contact_flag_impedance_w_clamped). k(w)/k(0) is formed per case from
/// the same discretization, so a consumer multiplies its own static stiffness by it. A state outside the
/// computed M range of its lines is not covered (no power-law tails: the ratio is not a power law in M).
/// C is interpolated as ln C where it is positive; the k coverage does not depend on it.

#include "common/table/ehl_table.hpp"
#include "common/table/table_interpolator.hpp"

#include <vector>

namespace common {

/// Impedance at one state.
struct ImpedanceSample {
    double k_ratio = 1.0; ///< k(w)/k(0): dynamic over static stiffness [-]
    double C = 0.0;       ///< damping C(w) (eq 8 convention, Hertzian units) [-]; 0 when !has_C
    bool has_C = false;   ///< C(w) is tabulated here
    unsigned flags = 0;   ///< common::ContactFlag bits of k(w)/k(0)
    unsigned C_flags = 0; ///< common::ContactFlag bits of C(w) (when has_C)
};

class ImpedanceField {
public:
    ImpedanceField() = default;
    /// Throws common::Error if the table has no impedance section or no case with a valid k at every w node.
    ImpedanceField(const EhlTable& table, TableRangePolicy policy = {});

    /// True if k(w)/k(0) is tabulated at (M, L, kappa): every w node's stencil valid, M inside its lines.
    bool covers(double M, double L, double kappa) const;
    /// Throws common::Error naming the query when !covers(M, L, kappa) or w < 0.
    ImpedanceSample evaluate(double M, double L, double kappa, double w) const;

private:
    std::vector<double> w_;
    std::vector<TableField> ratio_; ///< k(w_j)/k(0) per node j >= 1
    std::vector<TableField> C_;     ///< C(w_j) per node j
};

} // namespace common
