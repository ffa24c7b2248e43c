#include "ehl_tables/sweep/sweep_journal.hpp"

#include "common/core/error.hpp"
#include "common/io/output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

namespace ehl {

namespace fs = std::filesystem;

std::string sweep_fingerprint(const SweepConfig& cfg) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : cfg.effective_toml) {
        h ^= c;
        h *= 1099511628211ull;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string to_json_line(const CaseRecord& r) {
    nlohmann::json j{{"i", r.spec.index},
                     {"ik", r.spec.ik},
                     {"iL", r.spec.iL},
                     {"iM", r.spec.iM},
                     {"M", r.spec.M},
                     {"L", r.spec.L},
                     {"kappa", r.spec.kappa},
                     {"status", r.status},
                     {"delta_inf", r.delta_inf},
                     {"hc", r.hc},
                     {"hmin", r.hmin},
                     {"pmax", r.pmax},
                     {"residual", r.residual},
                     {"wall_s", r.wall_s},
                     {"attempts", r.attempts},
                     {"reason", r.reason}};
    if (r.spec.kind == CaseKind::damping) { // stiffness lines keep the format of earlier versions
        j["kind"] = "damping";
        j["ti"] = r.spec.table_index;
        j["C"] = r.C;
        j["numerical_error"] = r.numerical_error;
        j["time_part"] = r.time_part;
        j["space_part"] = r.space_part;
        j["fit_rms"] = r.fit_rms;
        j["space_grid"] = r.space_grid;
    } else if (r.spec.kind == CaseKind::impedance) {
        j["kind"] = "impedance";
        j["ti"] = r.spec.table_index;
        j["iw"] = r.spec.iw;
        j["w"] = r.spec.w;
        j["k"] = r.k;
        j["C"] = r.C;
        j["fit_rms"] = r.fit_rms;
    }
    return j.dump() + "\n";
}

bool from_json_line(const std::string& line, CaseRecord& r) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("i") || !j.contains("reason")) return false;
    try {
        r.spec.index = j.at("i").get<std::size_t>();
        r.spec.ik = j.at("ik").get<std::size_t>();
        r.spec.iL = j.at("iL").get<std::size_t>();
        r.spec.iM = j.at("iM").get<std::size_t>();
        r.spec.M = j.at("M").get<double>();
        r.spec.L = j.at("L").get<double>();
        r.spec.kappa = j.at("kappa").get<double>();
        r.status = j.at("status").get<std::int32_t>();
        r.delta_inf = j.at("delta_inf").get<double>();
        r.hc = j.at("hc").get<double>();
        r.hmin = j.at("hmin").get<double>();
        r.pmax = j.at("pmax").get<double>();
        r.residual = j.at("residual").get<double>();
        r.wall_s = j.at("wall_s").get<double>();
        r.attempts = j.at("attempts").get<int>();
        r.reason = j.at("reason").get<std::string>();
        r.spec.kind = CaseKind::stiffness;
        r.spec.table_index = r.spec.index;
        if (j.contains("kind") && j.at("kind").get<std::string>() == "impedance") {
            r.spec.kind = CaseKind::impedance;
            r.spec.table_index = j.at("ti").get<std::size_t>();
            r.spec.iw = j.at("iw").get<std::size_t>();
            r.spec.w = j.at("w").get<double>();
            r.k = j.at("k").get<double>();
            r.C = j.at("C").get<double>();
            r.fit_rms = j.at("fit_rms").get<double>();
        } else if (j.contains("kind")) {
            if (j.at("kind").get<std::string>() != "damping") return false;
            r.spec.kind = CaseKind::damping;
            r.spec.table_index = j.at("ti").get<std::size_t>();
            r.C = j.at("C").get<double>();
            r.numerical_error = j.at("numerical_error").get<double>();
            r.time_part = j.at("time_part").get<double>();
            r.space_part = j.at("space_part").get<double>();
            r.fit_rms = j.at("fit_rms").get<double>();
            r.space_grid = j.value("space_grid", 0); // absent in journals of earlier versions
        }
    } catch (const nlohmann::json::exception&) {
        return false;
    }
    return true;
}

fs::path SweepJournal::directory_for(const fs::path& table) {
    fs::path d = table;
    d += ".journal";
    return d;
}

namespace {

std::string header_text(const SweepConfig& cfg) {
    nlohmann::json j{{"format", "ehl-bearing sweep journal"},
                     {"version", 1},
                     {"fingerprint", sweep_fingerprint(cfg)},
                     {"cases", cfg.cases()},
                     {"config", cfg.effective_toml}};
    return j.dump(2) + "\n";
}

} // namespace

SweepJournal SweepJournal::create(const fs::path& table, const SweepConfig& cfg) {
    const fs::path dir = directory_for(table);
    if (fs::exists(dir))
        throw common::Error(
            "journal " + dir.string() +
            " exists: a previous sweep of this table was interrupted; run with --resume to continue "
            "it, or remove the directory to start over");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw common::Error("journal " + dir.string() + ": cannot create: " + ec.message());
    common::write_text_atomic(dir / "header.json", header_text(cfg));
    return SweepJournal(dir);
}

SweepJournal SweepJournal::resume(const fs::path& table, const SweepConfig& cfg) {
    const fs::path dir = directory_for(table);
    const fs::path header = dir / "header.json";
    if (!fs::exists(header))
        throw common::Error("--resume: no journal " + dir.string() +
                            " (nothing to resume; run without --resume)");
    std::ifstream in(header);
    std::stringstream ss;
    ss << in.rdbuf();
    const nlohmann::json j = nlohmann::json::parse(ss.str(), nullptr, false);
    if (j.is_discarded() || !j.contains("fingerprint"))
        throw common::Error("journal header " + header.string() + " is corrupt");
    if (j["fingerprint"].get<std::string>() != sweep_fingerprint(cfg))
        throw common::Error("--resume: journal " + dir.string() +
                            " was written by a different sweep config (axes or solver options changed); "
                            "restore that config or remove the journal");
    return SweepJournal(dir);
}

SweepJournal SweepJournal::attach(const fs::path& table) {
    const fs::path dir = directory_for(table);
    if (!fs::exists(dir)) throw common::Error("journal " + dir.string() + " does not exist");
    return SweepJournal(dir);
}

std::vector<CaseRecord> SweepJournal::read_all() const {
    std::map<std::size_t, CaseRecord> by_index;
    for (const auto& e : fs::directory_iterator(dir_)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("part-", 0) != 0 || e.path().extension() != ".jsonl") continue;
        std::ifstream in(e.path());
        std::string line;
        while (std::getline(in, line)) {
            if (in.eof()) break; // no trailing newline: torn write
            CaseRecord r;
            if (from_json_line(line, r)) by_index.emplace(r.spec.index, r);
        }
    }
    std::vector<CaseRecord> v;
    for (auto& [i, r] : by_index)
        v.push_back(std::move(r));
    return v;
}

void SweepJournal::open_part(int writer) {
    close_part();
    part_ = dir_ / ("part-w" + std::to_string(writer) + "-p" + std::to_string(::getpid()) + ".jsonl");
    fd_ = ::open(part_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0)
        throw common::Error("journal part " + part_.string() + ": cannot open: " + std::strerror(errno));
    common::sync_file(part_); // the new file's directory entry is durable too
}

void SweepJournal::append(const CaseRecord& r) {
    if (fd_ < 0) throw common::Error("journal: no part file open");
    // Fault injection for tests where a small file system cannot be mounted: behave as a full disk
    // after EHLB_SWEEP_DISK_FULL_AFTER records.
    static const long full_after = [] {
        const char* v = std::getenv("EHLB_SWEEP_DISK_FULL_AFTER");
        return v ? std::atol(v) : -1L;
    }();
    if (full_after >= 0 && appended_++ >= full_after)
        throw common::Error("journal part " + part_.string() +
                            ": write failed (disk full?): " + std::strerror(ENOSPC));
    const std::string line = to_json_line(r);
    std::size_t done = 0;
    while (done < line.size()) {
        const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            throw common::Error("journal part " + part_.string() +
                                ": write failed (disk full?): " + std::strerror(errno));
        }
        done += static_cast<std::size_t>(n);
    }
    if (::fsync(fd_) != 0)
        throw common::Error("journal part " + part_.string() + ": fsync failed: " + std::strerror(errno));
}

void SweepJournal::close_part() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

void SweepJournal::remove() {
    close_part();
    std::error_code ec;
    fs::remove_all(dir_, ec);
}

SweepJournal::SweepJournal(SweepJournal&& o) noexcept
    : dir_(std::move(o.dir_)), fd_(o.fd_), part_(std::move(o.part_)) {
    o.fd_ = -1;
}

SweepJournal::~SweepJournal() {
    close_part();
}

} // namespace ehl
