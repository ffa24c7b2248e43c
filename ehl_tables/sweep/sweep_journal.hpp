#pragma once
/// Durable record of finished sweep cases. The journal of table `T` is the directory
/// `T.journal/`: `header.json` (config fingerprint and axes) and one append-only part file per writer
/// process, one JSON line per finished case, each line fsync'ed before the writer takes its next case.
/// A torn last line (process killed mid-write) is ignored when reading; a case without a complete line is
/// recomputed on resume. Doubles are written in shortest round-trip form, so a resumed table is
/// identical to an uninterrupted one.

#include "ehl_tables/sweep/sweep_runner.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace ehl {

class SweepJournal {
public:
    /// Journal directory of a table path.
    static std::filesystem::path directory_for(const std::filesystem::path& table);

    /// Starts a new journal; throws if one exists (use resume) or the directory cannot be written.
    static SweepJournal create(const std::filesystem::path& table, const SweepConfig& cfg);
    /// Opens an existing journal for resume; throws if missing or made by a different sweep config.
    static SweepJournal resume(const std::filesystem::path& table, const SweepConfig& cfg);
    /// Opens an existing journal for reading and appending without checks (worker ranks).
    static SweepJournal attach(const std::filesystem::path& table);

    /// Every complete record in every part file (later duplicates of a case are ignored).
    std::vector<CaseRecord> read_all() const;

    /// Opens this process's part file (name contains `writer`, e.g. the MPI rank, and the pid).
    void open_part(int writer);
    /// Appends one record and makes it durable (write + fsync); throws on any I/O failure.
    void append(const CaseRecord& r);
    /// Closes the part file.
    void close_part();
    /// Removes the journal directory (after the table has been committed).
    void remove();

    SweepJournal(SweepJournal&& o) noexcept;
    SweepJournal& operator=(SweepJournal&&) = delete;
    SweepJournal(const SweepJournal&) = delete;
    ~SweepJournal();

private:
    explicit SweepJournal(std::filesystem::path dir) : dir_(std::move(dir)) {}
    std::filesystem::path dir_;
    int fd_ = -1;
    long appended_ = 0;
    std::filesystem::path part_;
};

/// Fingerprint of a sweep config (FNV-1a of the effective TOML), recorded in the journal header.
std::string sweep_fingerprint(const SweepConfig& cfg);

/// Record <-> one JSON line.
std::string to_json_line(const CaseRecord& r);
bool from_json_line(const std::string& line, CaseRecord& r);

} // namespace ehl
