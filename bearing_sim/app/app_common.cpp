#include "bearing_sim/app/app_common.hpp"

#include "common/core/version.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace bearing {

void add_common_options(CLI::App* sub, CommonOptions& o) {
    sub->add_option("config", o.config, "bearing config file (TOML), e.g. configs/6202.toml")
        ->required()
        ->check(CLI::ExistingFile);
    sub->add_option("--set", o.overrides,
                    "override a config key: --set operating.axial_load=100 (repeatable)")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    sub->add_option("--out", o.out, "output directory (default: output.directory of the config)");
    sub->add_flag("--json", o.json,
                  "print the result as one JSON object on stdout (progress goes to stderr)");
}

std::filesystem::path output_dir(const CommonOptions& o, const BearingConfig& cfg) {
    return o.out.empty() ? std::filesystem::path(cfg.output_directory) : std::filesystem::path(o.out);
}

std::ostream& log_stream(const CommonOptions& o) {
    return o.json ? std::cerr : std::cout;
}

nlohmann::json json_header(const BearingConfig& cfg, const std::string& command) {
    nlohmann::json j;
    j["command"] = command;
    j["version"] = common::program_version();
    j["commit"] = common::git_commit();
    j["config"] = cfg.raw.source();
    j["set"] = cfg.overrides;
    return j;
}

nlohmann::json json_number(double v) {
    return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

std::function<void(int, int)> progress_printer(const std::string& what) {
    const auto t0 = std::chrono::steady_clock::now();
    const bool tty = ::isatty(2) != 0;
    return [=](int done, int total) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = done > 0 ? el / done * (total - done) : 0.0;
        std::fprintf(stderr, "%s%s %d/%d, %.1f s elapsed, ETA %.1f s%s", tty ? "\r" : "", what.c_str(), done,
                     total, el, eta, tty && done < total ? "" : "\n");
        std::fflush(stderr);
    };
}

} // namespace bearing
