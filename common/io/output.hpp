#pragma once
/// Result files that are either complete or absent: text is written to a temporary file beside the
/// target, flushed and fsync'ed, then renamed over it (atomic on POSIX). A failed run never leaves a
/// partial file and never damages an existing one. Also a small CSV/console table.

#include <filesystem>
#include <string>
#include <vector>

namespace common {

/// Temporary path beside `target` (same directory, so the final rename is atomic).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

/// fsyncs a file and its directory entry; throws on failure.
void sync_file(const std::filesystem::path& path);

/// Renames `tmp` over `target` after fsync, and fsyncs the directory; throws naming both on failure.
void commit_file(const std::filesystem::path& tmp, const std::filesystem::path& target);

/// Writes `text` to `target` atomically (temporary file, fsync, rename).
void write_text_atomic(const std::filesystem::path& target, const std::string& text);

/// Creates a directory (and parents) for outputs; throws naming it if impossible or not writable.
void ensure_output_directory(const std::filesystem::path& dir);

/// Removes a temporary file when a scope is left without commit (failure paths).
class TemporaryFile {
public:
    explicit TemporaryFile(const std::filesystem::path& target);
    ~TemporaryFile();
    TemporaryFile(const TemporaryFile&) = delete;
    TemporaryFile& operator=(const TemporaryFile&) = delete;
    const std::filesystem::path& path() const { return tmp_; }
    /// Atomically moves the temporary file to the target.
    void commit();

private:
    std::filesystem::path target_;
    std::filesystem::path tmp_;
    bool committed_ = false;
};

/// A table of named columns, written as CSV or printed aligned for a terminal.
class Table {
public:
    explicit Table(std::vector<std::string> columns) : columns_(std::move(columns)) {}
    /// Starts a new row; then add one cell per column.
    Table& row();
    Table& add(double v);
    Table& add(const std::string& s);
    /// CSV with a header line; numbers with 10 significant digits. `comment` lines are prefixed by "# ".
    std::string csv(const std::string& comment = {}) const;
    /// Aligned text with `digits` significant digits.
    std::string pretty(int digits = 5) const;
    /// The table of the first n columns (all of them if n is larger).
    Table first_columns(std::size_t n) const;
    std::size_t rows() const { return cells_.size(); }

private:
    struct Cell {
        bool is_number;
        double number;
        std::string text;
    };
    std::vector<std::string> columns_;
    std::vector<std::vector<Cell>> cells_;
};

} // namespace common
