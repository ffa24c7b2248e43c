#pragma once
/// Integrity seal of table files (common/table/table_schema.hpp: seal_block, seal_magic): written after the
/// HDF5 file is closed, verified before HDF5 opens it.

#include <filesystem>

namespace common {

/// Hashes every byte after the user block of `path` (an HDF5 file created with a seal_block user block)
/// and writes the seal into the block; the file is then flushed to disk. Throws common::Error on I/O errors.
void seal_table_file(const std::filesystem::path& path);

/// Throws common::Error naming `path` unless it carries a seal matching its size and content: a foreign or
/// older file (no seal), a truncated file (size differs) or a corrupt one (hash differs).
void verify_table_seal(const std::filesystem::path& path);

} // namespace common
