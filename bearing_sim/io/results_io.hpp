#pragma once
/// Result files of bearing_sim: CSV tables (for spreadsheets and plots) and HDF5 files (for h5py), each
/// written atomically and carrying the effective configuration, program version and git commit. Column,
/// dataset and attribute names come from output_fields.hpp.

#include "bearing_sim/analysis/bearing_analysis.hpp"
#include "common/io/output.hpp"

#include <filesystem>
#include <span>
#include <string>

namespace common::h5 {
class File;
}

namespace bearing {

/// The --set overrides of the run as " --set k=v ..." ("" if none).
std::string overrides_text(const BearingConfig& cfg);

/// Provenance line "bearing_sim <command> | version | commit | config [--set k=v ...]".
std::string provenance(const BearingConfig& cfg, const std::string& command);

/// Provenance attributes of an HDF5 result file's root: program, version, git_commit, config_file,
/// config_overrides, effective_config, contact_model.
void write_provenance_attributes(common::h5::File& f, const BearingConfig& cfg, const std::string& command);

/// Refuses to write non-finite numbers into result files: throws common::Error naming `what`.
void check_finite(std::span<const double> values, const std::string& what);

/// How the contact laws obtained their values over all balls: the described union of the flags of the
/// inner and of the outer contacts ("" where none is set; see common::describe_contact_flags).
struct ContactNotes {
    std::string inner, outer;
};
ContactNotes contact_notes(const std::vector<BallEval>& balls);

/// The per-ball table of static.csv: ball, azimuth, contact angles, loads and approaches (the console's
/// columns, in this order), then stiffness, sum velocity, M, L, damping and flags of both contacts.
common::Table static_ball_table(const StaticResult& s);

/// static.csv (per ball) and static.h5 (state, per-ball datasets, summary attributes).
void write_static(const std::filesystem::path& dir, const BearingConfig& cfg, const BearingModel& model,
                  const StaticResult& s);

/// modes.csv and modes.h5 (frequencies, labels, mass-normalised shapes).
void write_modes(const std::filesystem::path& dir, const BearingConfig& cfg, const BearingModel& model,
                 const std::vector<BearingMode>& modes);

/// sweep.csv and sweep.h5 (per speed: tracked frequencies lubricated and dry, contact angles and forces).
/// sweep.csv columns: speed, angles, loads, stiffness; per mode f_, f_dry_, ratio_; then every mac_ last.
void write_sweep(const std::filesystem::path& dir, const BearingConfig& cfg, const SweepResult& sweep);

/// effective_config.toml.
void write_effective_config(const std::filesystem::path& dir, const BearingConfig& cfg,
                            const std::string& command);

} // namespace bearing
