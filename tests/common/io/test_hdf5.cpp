#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace common;
namespace fs = std::filesystem;

namespace {
fs::path temp_path(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "ehlb_test_hdf5";
    fs::create_directories(dir);
    return dir / name;
}
} // namespace

TEST(Hdf5, DatasetsAndAttributesRoundTrip) {
    const fs::path p = temp_path("roundtrip.h5");
    {
        h5::File f = h5::File::create(p);
        f.write("/axes/M", std::vector<double>{1.0, 2.5, 1e3});
        const std::vector<std::int32_t> status{0, 1, 2, 3, 4, 5};
        f.write("/stiffness/status", std::span<const std::int32_t>(status), {2, 3});
        f.set_attribute("/", "schema_version", std::int64_t{3});
        f.set_attribute("/", "note", "Roelands + Dowson-Higginson");
        f.set_attribute("/axes/M", "unit", "-");
        f.set_attribute("/axes/M", "range", std::vector<double>{1.0, 1e3});
        f.set_attribute("/axes/M", "scale", 2.0);
        f.set_attribute("/axes/M", "scale", 3.0); // replaced
    }
    const h5::File f = h5::File::open(p);
    EXPECT_TRUE(f.exists("/axes/M"));
    EXPECT_FALSE(f.exists("/axes/L"));
    EXPECT_FALSE(f.exists("/nothing/here"));
    const auto M = f.read_double("/axes/M");
    EXPECT_EQ(M.data, (std::vector<double>{1.0, 2.5, 1e3}));
    const auto st = f.read_int32("/stiffness/status");
    EXPECT_EQ(st.dims, (std::vector<std::size_t>{2, 3}));
    EXPECT_EQ(st.data[5], 5);
    EXPECT_EQ(f.attribute_int("/", "schema_version"), 3);
    EXPECT_EQ(f.attribute_string("/", "note"), "Roelands + Dowson-Higginson");
    EXPECT_EQ(f.attribute_string("/axes/M", "unit"), "-");
    EXPECT_DOUBLE_EQ(f.attribute_double("/axes/M", "scale"), 3.0);
    EXPECT_EQ(f.attribute_doubles("/axes/M", "range").size(), 2u);
    EXPECT_TRUE(f.has_attribute("/", "note"));
    EXPECT_FALSE(f.has_attribute("/", "missing"));
}

TEST(Hdf5, ErrorsAreClear) {
    EXPECT_THROW(h5::File::open(temp_path("does_not_exist.h5")), Error);
    const fs::path txt = temp_path("not_hdf5.h5");
    std::ofstream(txt) << "this is not an HDF5 file\n";
    try {
        h5::File::open(txt);
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
    }
    // Truncated file: write a real one, cut it.
    const fs::path p = temp_path("truncated.h5");
    {
        h5::File f = h5::File::create(p);
        f.write("/data", std::vector<double>(10000, 1.0));
    }
    fs::resize_file(p, fs::file_size(p) / 3);
    EXPECT_THROW(
        {
            const h5::File f = h5::File::open(p);
            f.read_double("/data");
        },
        Error);
    const fs::path ok = temp_path("types.h5");
    h5::File f = h5::File::create(ok);
    f.write("/x", std::vector<double>{1.0});
    EXPECT_THROW(f.read_int32("/x"), Error);
    EXPECT_THROW(f.read_double("/y"), Error);
    EXPECT_THROW(f.attribute_string("/x", "nope"), Error);
    EXPECT_THROW(f.write("/z", std::span<const double>(), {3}), Error);
    EXPECT_THROW(h5::File::create("/nonexistent_dir_xyz/file.h5"), Error);
}
