#include "common/core/error.hpp"

#include <charconv>
#include <cmath>

namespace common {

std::string format_value(double value) {
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, value);
    return std::string(buf, res.ptr);
}

namespace {

std::string with_unit(double value, std::string_view unit) {
    std::string s = format_value(value);
    if (!unit.empty()) {
        s += ' ';
        s += unit;
    }
    return s;
}

[[noreturn]] void fail(std::string_view name, double value, std::string_view unit, std::string_view what) {
    std::string msg(name);
    msg += " = ";
    msg += with_unit(value, unit);
    msg += ' ';
    msg += what;
    throw Error(msg);
}

} // namespace

void require_finite(std::string_view name, double value, std::string_view unit) {
    if (!std::isfinite(value)) fail(name, value, unit, "is not a finite number");
}

void require_positive(std::string_view name, double value, std::string_view unit) {
    require_finite(name, value, unit);
    if (!(value > 0.0)) fail(name, value, unit, "must be > 0");
}

void require_non_negative(std::string_view name, double value, std::string_view unit) {
    require_finite(name, value, unit);
    if (!(value >= 0.0)) fail(name, value, unit, "must be >= 0");
}

void require_range(std::string_view name, double value, double lo, double hi, std::string_view unit) {
    require_finite(name, value, unit);
    if (!(value >= lo && value <= hi))
        fail(name, value, unit, "is out of range [" + format_value(lo) + ", " + format_value(hi) + "]");
}

} // namespace common
