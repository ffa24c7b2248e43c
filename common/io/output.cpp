#include "common/io/output.hpp"

#include "common/core/error.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sstream>
#include <unistd.h>

namespace common {

namespace fs = std::filesystem;

fs::path temporary_path_for(const fs::path& target) {
    fs::path tmp = target;
    tmp += ".tmp." + std::to_string(::getpid());
    return tmp;
}

namespace {

void fsync_path(const fs::path& p, bool directory) {
    const int fd = ::open(p.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
    if (fd < 0) throw Error(p.string() + ": cannot open for sync: " + std::strerror(errno));
    const int rc = ::fsync(fd);
    const int err = errno;
    ::close(fd);
    if (rc != 0 && !(directory && (err == EINVAL || err == EROFS)))
        throw Error(p.string() + ": fsync failed: " + std::strerror(err));
}

fs::path directory_of(const fs::path& p) {
    const fs::path d = p.parent_path();
    return d.empty() ? fs::path(".") : d;
}

} // namespace

void sync_file(const fs::path& path) {
    fsync_path(path, false);
    fsync_path(directory_of(path), true);
}

void commit_file(const fs::path& tmp, const fs::path& target) {
    fsync_path(tmp, false);
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) throw Error("cannot rename " + tmp.string() + " to " + target.string() + ": " + ec.message());
    fsync_path(directory_of(target), true);
}

void write_text_atomic(const fs::path& target, const std::string& text) {
    TemporaryFile tmp(target);
    std::FILE* f = std::fopen(tmp.path().c_str(), "wb");
    if (!f) throw Error(target.string() + ": cannot write: " + std::strerror(errno));
    const std::size_t n = std::fwrite(text.data(), 1, text.size(), f);
    const bool ok = n == text.size() && std::fflush(f) == 0;
    const int err = errno;
    if (std::fclose(f) != 0 || !ok)
        throw Error(target.string() + ": write failed (disk full?): " + std::strerror(err));
    tmp.commit();
}

void ensure_output_directory(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error("output directory " + dir.string() + ": cannot create: " + ec.message());
    if (::access(dir.c_str(), W_OK) != 0) throw Error("output directory " + dir.string() + ": not writable");
}

TemporaryFile::TemporaryFile(const fs::path& target) : target_(target), tmp_(temporary_path_for(target)) {}

TemporaryFile::~TemporaryFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(tmp_, ec);
    }
}

void TemporaryFile::commit() {
    commit_file(tmp_, target_);
    committed_ = true;
}

Table Table::first_columns(std::size_t n) const {
    n = std::min(n, columns_.size());
    Table t(std::vector<std::string>(columns_.begin(), columns_.begin() + static_cast<std::ptrdiff_t>(n)));
    for (const auto& r : cells_)
        t.cells_.emplace_back(r.begin(), r.begin() + static_cast<std::ptrdiff_t>(std::min(n, r.size())));
    return t;
}

Table& Table::row() {
    cells_.emplace_back();
    return *this;
}

Table& Table::add(double v) {
    if (cells_.empty()) row();
    cells_.back().push_back({true, v, {}});
    return *this;
}

Table& Table::add(const std::string& s) {
    if (cells_.empty()) row();
    cells_.back().push_back({false, 0.0, s});
    return *this;
}

namespace {

std::string number_text(double v, int digits) {
    if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    return buf;
}

} // namespace

namespace {
/// A text cell as a CSV field: quoted (RFC 4180, quotes doubled) when it holds a comma, quote or line break.
std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string q = "\"";
    for (char c : text)
        q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
}
} // namespace

std::string Table::csv(const std::string& comment) const {
    std::ostringstream os;
    if (!comment.empty()) {
        std::istringstream in(comment);
        std::string line;
        while (std::getline(in, line))
            os << "# " << line << '\n';
    }
    for (std::size_t i = 0; i < columns_.size(); ++i)
        os << (i ? "," : "") << columns_[i];
    os << '\n';
    for (const auto& r : cells_) {
        if (r.size() != columns_.size())
            throw Error("table row has " + std::to_string(r.size()) + " cells, expected " +
                        std::to_string(columns_.size()));
        for (std::size_t i = 0; i < r.size(); ++i)
            os << (i ? "," : "") << (r[i].is_number ? number_text(r[i].number, 10) : csv_field(r[i].text));
        os << '\n';
    }
    return os.str();
}

std::string Table::pretty(int digits) const {
    std::vector<std::vector<std::string>> text;
    text.push_back(columns_);
    for (const auto& r : cells_) {
        std::vector<std::string> t;
        for (const auto& c : r)
            t.push_back(c.is_number ? number_text(c.number, digits) : c.text);
        text.push_back(t);
    }
    std::vector<std::size_t> width(columns_.size(), 0);
    for (const auto& r : text)
        for (std::size_t i = 0; i < r.size() && i < width.size(); ++i)
            width[i] = std::max(width[i], r[i].size());
    std::ostringstream os;
    for (const auto& r : text) {
        for (std::size_t i = 0; i < r.size() && i < width.size(); ++i)
            os << (i ? "  " : "") << std::string(width[i] - r[i].size(), ' ') << r[i];
        os << '\n';
    }
    return os.str();
}

} // namespace common
