// libFuzzer harness for the EHL table reader: arbitrary bytes written to a file and read as a
// contact table, then interpolated. Only common::Error may escape; any other exception, crash or
// sanitizer report is a bug (in this project's reader or in the HDF5 library it drives).
#include "common/core/error.hpp"
#include "common/table/ehl_table.hpp"
#include "common/table/table_contact_law.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/dev/shm/ehlb_fuzz_table_" + std::to_string(::getpid()) + ".h5";
    if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
        std::fwrite(data, 1, size, f);
        std::fclose(f);
    } else {
        return 0;
    }
    try {
        const common::EhlTableSource src(path);
        const auto& t = src.table();
        src.delta_inf().evaluate(t.M().front() * 1.5, t.L().front(), t.kappa().back());
    } catch (const common::Error&) {
    }
    return 0;
}
