#include "common/table/table_seal.hpp"

#include "common/core/error.hpp"
#include "common/io/output.hpp"
#include "common/table/table_schema.hpp"

#include <array>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace common {

namespace {

namespace t = table;

/// FNV-1a 64 of the bytes of `in` from the current position to the end; counts them into `bytes`.
std::uint64_t fnv1a_rest(std::ifstream& in, std::uint64_t& bytes) {
    std::uint64_t h = 14695981039346656037ull;
    std::vector<char> buf(1 << 16);
    bytes = 0;
    while (in) {
        in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
        const std::streamsize n = in.gcount();
        for (std::streamsize i = 0; i < n; ++i) {
            h ^= static_cast<unsigned char>(buf[static_cast<std::size_t>(i)]);
            h *= 1099511628211ull;
        }
        bytes += static_cast<std::uint64_t>(n);
    }
    return h;
}

std::string seal_text(std::uint64_t size, std::uint64_t hash) {
    char line[128];
    std::snprintf(line, sizeof line, "%s\nbytes %" PRIu64 "\nfnv1a64 %016" PRIx64 "\n", t::seal_magic, size,
                  hash);
    return line;
}

} // namespace

void seal_table_file(const std::filesystem::path& path) {
    std::uint64_t rest = 0, hash = 0;
    {
        std::ifstream in(path, std::ios::binary);
        if (!in) throw Error("table " + path.string() + ": cannot reopen to seal it");
        in.seekg(static_cast<std::streamoff>(t::seal_block));
        if (!in) throw Error("table " + path.string() + ": shorter than its seal block");
        hash = fnv1a_rest(in, rest);
    }
    const std::string text = seal_text(rest + t::seal_block, hash);
    {
        std::fstream f(path, std::ios::binary | std::ios::in | std::ios::out);
        if (!f) throw Error("table " + path.string() + ": cannot open to write its seal");
        std::array<char, t::seal_block> block{};
        std::memcpy(block.data(), text.data(), text.size());
        f.seekp(0);
        f.write(block.data(), static_cast<std::streamsize>(block.size()));
        f.flush();
        if (!f) throw Error("table " + path.string() + ": cannot write its seal (disk full?)");
    }
    sync_file(path);
}

void verify_table_seal(const std::filesystem::path& path) {
    const std::string where = "table " + path.string();
    if (!std::filesystem::exists(path)) throw Error(where + ": does not exist");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(where + ": cannot open");
    std::array<char, t::seal_block> block{};
    in.read(block.data(), static_cast<std::streamsize>(block.size()));
    const std::string magic = std::string(t::seal_magic) + "\n";
    if (in.gcount() != static_cast<std::streamsize>(block.size()) ||
        std::memcmp(block.data(), magic.data(), magic.size()) != 0)
        throw Error(where +
                    ": no integrity seal at the start of the file (not a table written by ehl_tables " +
                    "0.1 or later: a foreign, older or non-HDF5 file)");
    std::uint64_t size = 0, hash = 0;
    const std::string head(block.data(), block.size());
    if (std::sscanf(head.c_str() + magic.size(), "bytes %" SCNu64 "\nfnv1a64 %" SCNx64, &size, &hash) != 2)
        throw Error(where + ": unreadable integrity seal (corrupt file)");
    std::uint64_t rest = 0;
    const std::uint64_t actual = fnv1a_rest(in, rest);
    if (rest + t::seal_block != size)
        throw Error(where + ": " + std::to_string(rest + t::seal_block) + " bytes, the seal says " +
                    std::to_string(size) + " (truncated or corrupt file)");
    if (actual != hash) throw Error(where + ": content does not match its integrity seal (corrupt file)");
}

} // namespace common
