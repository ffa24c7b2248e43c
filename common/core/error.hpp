#pragma once
/// Project error type and always-on argument checks.
///
/// Every check throws common::Error with a message naming the quantity, its value, its unit and the
/// allowed range, e.g. "kappa = 1.2 is out of range [0.03, 1]". Only main() catches.

#include <stdexcept>
#include <string>
#include <string_view>

namespace common {

/// The single exception type of the project.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Shortest round-trip text of a double (for messages).
std::string format_value(double value);

/// Throws unless `value` is finite.
void require_finite(std::string_view name, double value, std::string_view unit = {});
/// Throws unless `value` is finite and > 0.
void require_positive(std::string_view name, double value, std::string_view unit = {});
/// Throws unless `value` is finite and >= 0.
void require_non_negative(std::string_view name, double value, std::string_view unit = {});
/// Throws unless `value` is finite and in the closed interval [lo, hi].
void require_range(std::string_view name, double value, double lo, double hi, std::string_view unit = {});

} // namespace common
