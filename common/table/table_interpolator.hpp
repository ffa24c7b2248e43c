#pragma once
/// Smooth interpolation of EHL table fields in (ln M, L, ln kappa):
/// monotone-preserving PCHIP along ln M (C1), C1 cubic Hermite with three-point slopes along L and
/// ln kappa (linear in the data, so d/d ln M is exact). Along M, Delta_inf is interpolated as
/// ln(1 - Delta_inf) (exactly linear in ln M for the paper's form 1 - p M^q) wherever the line has
/// Delta_inf < 1, else as is; the damping as ln C. Beyond the tabulated M range the line is continued
/// by the power law through its two end points (1 - p M^q, resp. C = r M^s), joined C1 and flagged; a
/// line whose last (or first) cases did not converge starts its tail at its last (first) valid case. A
/// single failed case between two valid ones in M is bridged by the PCHIP through the valid cases
/// (flagged contact_flag_table_gap); two or more consecutive failed cases inside a line are an error. Outside
/// the L or kappa range: an error, unless clamping is requested. Cases that did not converge are never used:
/// a query that needs one throws, naming the case. With TableRangePolicy::partial_stencil (damping, whose
/// jobs cover only part of the axes), only the two lines bracketing the query in L and in kappa must be
/// usable; a missing outer neighbour makes the slope at that node one-sided (as at an axis end).

#include "common/table/ehl_table.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace common {

/// What to do outside the tabulated L and kappa ranges.
struct TableRangePolicy {
    bool clamp_L = false;     ///< clamp L to the table range instead of throwing
    bool clamp_kappa = false; ///< clamp kappa to the table range instead of throwing
    /// only the bracketing lines in L and kappa are required (outer neighbours optional); Kind::power only
    bool partial_stencil = false;
};

/// An interpolated value and how it was obtained.
struct TableSample {
    double value = 0.0; ///< field value [-]
    double dlnM = 0.0;  ///< d value / d ln M [-]
    unsigned flags = 0; ///< common::ContactFlag bits: M below / above the table, bridged gap
};

/// One field of a table (values on the (kappa, L, M) grid with a validity mask).
class TableField {
public:
    /// Tail form beyond the M range.
    enum class Kind {
        approach, ///< Delta_inf: tails 1 - p M^q, interpolated as is
        power,    ///< positive field interpolated as ln(value): tails r M^s
    };
    TableField() = default;
    TableField(const EhlTable& t, const std::vector<double>& values, const std::vector<std::int32_t>& status,
               Kind kind, std::string name, TableRangePolicy policy = {});

    TableSample evaluate(double M, double L, double kappa) const;
    /// True if every case of the stencil of (M, L, kappa) is valid (no throw).
    bool covers(double M, double L, double kappa) const;

private:
    struct Line {
        std::vector<double> y;     ///< (transformed) values along ln M
        std::vector<double> slope; ///< PCHIP slopes (within valid runs)
        std::vector<char> valid;
        std::vector<char> bridged; ///< invalid node with valid neighbours on both sides
        bool log1m = false;        ///< approach lines: y = ln(1 - Delta_inf)
        // tails: y = a + b lnM in transformed space of the tail (approach: ln(1 - y) = ln p + q lnM)
        std::size_t first = 0, last = 0; ///< first and last valid node (tails start there)
        bool lower_ok = false, upper_ok = false;
        double lower_a = 0, lower_b = 0, upper_a = 0, upper_b = 0;
    };
    /// A line's value at ln M in the space it is interpolated in: y = ln C (power), ln(1 - Delta_inf)
    /// (approach, log = true: log1m lines and M tails) or Delta_inf (log = false); dy = dy/d ln M.
    struct LineSample {
        double y = 0.0, dy = 0.0;
        bool log = false;
        unsigned flags = 0;
    };
    /// Line (ik, iL): validity of the cases and the values in the space the line is interpolated in.
    void set_values(Line& line, const EhlTable& t, const std::vector<double>& values,
                    const std::vector<std::int32_t>& status, std::size_t ik, std::size_t iL) const;
    /// PCHIP slopes on each run of valid nodes; a single invalid node inside a run is bridged.
    void set_slopes(Line& line) const;
    /// Power-law tails from the two end nodes, joined C1 (the end slopes are set to match).
    void set_tails(Line& line) const;
    LineSample line_value(const Line& line, double lnM, bool& ok) const;
    /// The field value and d/d ln M of a line sample.
    TableSample to_value(const LineSample& s) const;
    TableSample evaluate_impl(double M, double L, double kappa, bool* ok) const;
    TableSample evaluate_partial(double M, double Lc, double lnk, bool* ok) const;

    Kind kind_ = Kind::approach;
    std::string name_;
    TableRangePolicy policy_;
    std::vector<double> lnM_, L_, lnk_;
    std::vector<Line> lines_; ///< index ik * nL + iL
};

} // namespace common
