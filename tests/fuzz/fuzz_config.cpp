// libFuzzer harness for the strict TOML config layer: arbitrary bytes as a bearing_sim config
// (first byte even) or an ehl_tables sweep config (odd). Only common::Error may escape the parsers; any
// other exception, crash or sanitizer report is a bug.
#include "bearing_sim/config/bearing_config.hpp"
#include "common/core/error.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    try {
        if (data[0] % 2 == 0)
            bearing::parse_bearing_config(text, "fuzz.toml");
        else
            ehl::parse_sweep_config(text, "fuzz.toml");
    } catch (const common::Error&) {
    }
    return 0;
}
