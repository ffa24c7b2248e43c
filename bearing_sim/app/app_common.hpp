#pragma once
/// Pieces shared by the bearing_sim subcommands: the options every analysis takes (config, --set, --out,
/// --json), the output directory, the JSON header and progress lines.

#include "bearing_sim/config/bearing_config.hpp"

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace bearing {

/// Options shared by the analysis subcommands.
struct CommonOptions {
    std::string config;                 ///< bearing config file (TOML)
    std::vector<std::string> overrides; ///< --set key=value
    std::string out;                    ///< --out directory ("" = output.directory of the config)
    bool json = false;                  ///< --json: result as one JSON object on stdout
};

/// Adds the config argument and --set, --out, --json to a subcommand.
void add_common_options(CLI::App* sub, CommonOptions& o);

/// --out, or output.directory of the config.
std::filesystem::path output_dir(const CommonOptions& o, const BearingConfig& cfg);

/// Where the progress and summary lines go: stderr with --json (stdout holds the JSON), else stdout.
std::ostream& log_stream(const CommonOptions& o);

/// The keys every JSON result starts with: command, version, commit, config, set.
nlohmann::json json_header(const BearingConfig& cfg, const std::string& command);

/// A number for JSON: NaN and infinities as null.
nlohmann::json json_number(double v);

/// Progress lines on stderr ("what done/total, elapsed, ETA"; one updating line on a terminal).
std::function<void(int, int)> progress_printer(const std::string& what);

} // namespace bearing
