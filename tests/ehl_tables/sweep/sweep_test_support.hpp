#pragma once
/// Helpers shared by the sweep test suites (test_sweep, test_sweep_damping, test_sweep_impedance).

#include "common/core/error.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"

#include <filesystem>
#include <string>

namespace ehl::test {

/// The error message of parsing a sweep config text ("" if it parses).
inline std::string sweep_config_error(const std::string& text) {
    try {
        parse_sweep_config(text, "sweep.toml");
    } catch (const common::Error& e) {
        return e.what();
    }
    return "";
}

/// An empty directory <tmp>/<suite>/<name>.
inline std::filesystem::path fresh_directory(const std::string& suite, const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / suite / name;
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

} // namespace ehl::test
