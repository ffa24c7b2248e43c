#include "common/io/hdf5_file.hpp"

#include "common/core/error.hpp"

#include <hdf5.h>
#include <type_traits>

namespace common::h5 {

static_assert(std::is_same_v<hid_t, std::int64_t>, "hid_t must be 64-bit (HDF5 >= 1.10)");

namespace {

/// Largest dataset this reader accepts [elements]: tables are ~1e6 values; a corrupt header claiming more
/// must not make the reader (or HDF5's type-conversion and chunk buffers) allocate gigabytes.
constexpr hssize_t max_elements = hssize_t{1} << 26;
/// Largest text dataset [bytes].
constexpr std::size_t max_text_bytes = std::size_t{64} << 20;

/// Silences HDF5's own error printing once: the wrapper reports errors itself.
void quiet_hdf5() {
    static const bool done = [] {
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
        return true;
    }();
    (void)done;
}

void close_id(hid_t id) {
    if (id < 0) return;
    switch (H5Iget_type(id)) {
    case H5I_FILE:
        H5Fclose(id);
        break;
    case H5I_GROUP:
        H5Gclose(id);
        break;
    case H5I_DATASET:
        H5Dclose(id);
        break;
    case H5I_DATASPACE:
        H5Sclose(id);
        break;
    case H5I_DATATYPE:
        H5Tclose(id);
        break;
    case H5I_ATTR:
        H5Aclose(id);
        break;
    case H5I_GENPROP_LST:
        H5Pclose(id);
        break;
    default:
        H5Idec_ref(id);
        break;
    }
}

/// Splits "/a/b/c" into {"a", "b", "c"}.
std::vector<std::string> split_path(const std::string& path) {
    std::vector<std::string> parts;
    std::string cur;
    for (char ch : path) {
        if (ch == '/') {
            if (!cur.empty()) parts.push_back(cur);
            cur.clear();
        } else {
            cur += ch;
        }
    }
    if (!cur.empty()) parts.push_back(cur);
    return parts;
}

std::string parent_of(const std::string& path) {
    const auto pos = path.find_last_of('/');
    if (pos == std::string::npos || pos == 0) return "/";
    return path.substr(0, pos);
}

} // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
    if (this != &o) {
        close_id(id_);
        id_ = o.id_;
        o.id_ = -1;
    }
    return *this;
}

Handle::~Handle() {
    close_id(id_);
}

void File::fail(const std::string& object, const std::string& what) const {
    throw Error("HDF5 file " + path_.string() + ": " + what + (object.empty() ? "" : " (" + object + ")"));
}

File File::create(const std::filesystem::path& path, std::size_t userblock) {
    quiet_hdf5();
    Handle fcpl(H5Pcreate(H5P_FILE_CREATE));
    if (!fcpl.valid() || (userblock > 0 && H5Pset_userblock(fcpl.get(), userblock) < 0))
        throw Error("HDF5 file " + path.string() + ": cannot set a user block of " +
                    std::to_string(userblock) + " bytes");
    const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT);
    if (id < 0)
        throw Error("HDF5 file " + path.string() +
                    ": cannot create (check the directory exists and is writable)");
    return File(Handle(id), path);
}

File File::open(const std::filesystem::path& path, Mode mode) {
    quiet_hdf5();
    if (!std::filesystem::exists(path)) throw Error("HDF5 file " + path.string() + ": does not exist");
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw Error("HDF5 file " + path.string() + ": not an HDF5 file (or truncated/corrupt)");
    const hid_t id =
        H5Fopen(path.c_str(), mode == Mode::read_only ? H5F_ACC_RDONLY : H5F_ACC_RDWR, H5P_DEFAULT);
    if (id < 0) throw Error("HDF5 file " + path.string() + ": cannot open (corrupt or locked)");
    return File(Handle(id), path);
}

void File::flush() {
    if (H5Fflush(h_.get(), H5F_SCOPE_GLOBAL) < 0) fail("", "flush failed");
}

bool File::exists(const std::string& path) const {
    std::string cur;
    for (const auto& part : split_path(path)) {
        cur += "/" + part;
        const htri_t r = H5Lexists(h_.get(), cur.c_str(), H5P_DEFAULT);
        if (r < 0) fail(cur, "link lookup failed");
        if (r == 0) return false;
    }
    return true;
}

void File::create_group(const std::string& path) {
    std::string cur;
    for (const auto& part : split_path(path)) {
        cur += "/" + part;
        const htri_t r = H5Lexists(h_.get(), cur.c_str(), H5P_DEFAULT);
        if (r < 0) fail(cur, "link lookup failed");
        if (r == 0) {
            Handle g(H5Gcreate2(h_.get(), cur.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
            if (!g.valid()) fail(cur, "cannot create group");
        }
    }
}

Handle File::open_object(const std::string& path) const {
    if (!exists(path)) fail(path, "missing object");
    Handle o(H5Oopen(h_.get(), path.c_str(), H5P_DEFAULT));
    if (!o.valid()) fail(path, "cannot open object");
    return o;
}

void File::write_raw(const std::string& path, std::int64_t mem_type, const void* data, std::size_t count,
                     const std::vector<std::size_t>& dims) {
    std::size_t n = 1;
    std::vector<hsize_t> hd;
    for (auto d : dims) {
        n *= d;
        hd.push_back(static_cast<hsize_t>(d));
    }
    if (n != count) fail(path, "dataset dimensions do not match the data size");
    create_group(parent_of(path));
    if (exists(path)) {
        if (H5Ldelete(h_.get(), path.c_str(), H5P_DEFAULT) < 0) fail(path, "cannot replace dataset");
    }
    Handle space(H5Screate_simple(static_cast<int>(hd.size()), hd.data(), nullptr));
    if (!space.valid()) fail(path, "cannot create dataspace");
    Handle ds(
        H5Dcreate2(h_.get(), path.c_str(), mem_type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    if (!ds.valid()) fail(path, "cannot create dataset");
    if (count > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
        fail(path, "cannot write dataset");
}

void File::write(const std::string& path, std::span<const double> data,
                 const std::vector<std::size_t>& dims) {
    write_raw(path, H5T_NATIVE_DOUBLE, data.data(), data.size(), dims);
}
void File::write(const std::string& path, std::span<const std::int32_t> data,
                 const std::vector<std::size_t>& dims) {
    write_raw(path, H5T_NATIVE_INT32, data.data(), data.size(), dims);
}

void File::write_text(const std::string& path, const std::string& text) {
    create_group(parent_of(path));
    if (exists(path) && H5Ldelete(h_.get(), path.c_str(), H5P_DEFAULT) < 0)
        fail(path, "cannot replace dataset");
    Handle type(H5Tcopy(H5T_C_S1));
    if (!type.valid() || H5Tset_size(type.get(), text.empty() ? 1 : text.size()) < 0 ||
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
        fail(path, "cannot build string type");
    Handle space(H5Screate(H5S_SCALAR));
    Handle ds(
        H5Dcreate2(h_.get(), path.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
    const char zero = '\0';
    if (!ds.valid() ||
        H5Dwrite(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.empty() ? &zero : text.data()) < 0)
        fail(path, "cannot write text dataset");
}

void File::check_storage(const std::string& path, std::int64_t dataset, bool single_element) const {
    // Layouts this program writes (contiguous; compact from other writers): no chunk or filter buffers
    // sized by the file's own (possibly corrupt) header.
    Handle dcpl(H5Dget_create_plist(dataset));
    if (!dcpl.valid()) fail(path, "cannot read the dataset creation properties");
    const H5D_layout_t layout = H5Pget_layout(dcpl.get());
    if (layout != H5D_CONTIGUOUS && layout != H5D_COMPACT)
        fail(path,
             "unsupported storage layout (chunked or virtual datasets are not written by this program)");
    Handle space(H5Dget_space(dataset));
    if (!space.valid()) fail(path, "cannot read dataspace");
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) fail(path, "cannot read the number of elements");
    if (single_element && n != 1)
        fail(path, "text dataset with " + std::to_string(n) + " elements (expected 1)");
    if (n > max_elements)
        fail(path,
             std::to_string(n) + " elements exceed the reader's limit of " + std::to_string(max_elements));
}

std::string File::read_text(const std::string& path) const {
    Handle ds = open_object(path);
    if (H5Iget_type(ds.get()) != H5I_DATASET) fail(path, "not a dataset");
    Handle type(H5Dget_type(ds.get()));
    if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING) fail(path, "dataset is not text");
    check_storage(path, ds.get(), true);
    if (H5Tis_variable_str(type.get()) > 0) {
        char* buf = nullptr;
        Handle mem(H5Tcopy(H5T_C_S1));
        if (!mem.valid() || H5Tset_size(mem.get(), H5T_VARIABLE) < 0 ||
            H5Tset_cset(mem.get(), H5Tget_cset(type.get())) < 0 ||
            H5Dread(ds.get(), mem.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &buf) < 0)
            fail(path, "cannot read text dataset");
        std::string t = buf ? buf : "";
        H5free_memory(buf);
        return t;
    }
    const std::size_t n = H5Tget_size(type.get());
    if (n > max_text_bytes)
        fail(path, "text dataset of " + std::to_string(n) + " bytes exceeds the reader's limit");
    std::string t(n, '\0');
    if (n > 0 && H5Dread(ds.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, t.data()) < 0)
        fail(path, "cannot read text dataset (truncated or corrupt file?)");
    const auto end = t.find('\0');
    if (end != std::string::npos) t.resize(end);
    return t;
}

std::vector<std::size_t> File::dims(const std::string& path) const {
    Handle ds = open_object(path);
    if (H5Iget_type(ds.get()) != H5I_DATASET) fail(path, "not a dataset");
    Handle space(H5Dget_space(ds.get()));
    if (!space.valid()) fail(path, "cannot read dataspace");
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (rank < 0) fail(path, "cannot read rank");
    std::vector<hsize_t> hd(static_cast<std::size_t>(rank));
    if (rank > 0 && H5Sget_simple_extent_dims(space.get(), hd.data(), nullptr) < 0)
        fail(path, "cannot read dims");
    return {hd.begin(), hd.end()};
}

void File::read_raw(const std::string& path, std::int64_t mem_type, std::int64_t class_id, void* out,
                    std::size_t count) const {
    Handle ds = open_object(path);
    if (H5Iget_type(ds.get()) != H5I_DATASET) fail(path, "not a dataset");
    Handle type(H5Dget_type(ds.get()));
    if (!type.valid()) fail(path, "cannot read datatype");
    if (H5Tget_class(type.get()) != static_cast<H5T_class_t>(class_id))
        fail(path, class_id == H5T_FLOAT ? "dataset is not floating point" : "dataset is not integer");
    if (H5Tget_size(type.get()) == 0 || H5Tget_size(type.get()) > 16)
        fail(path, "element size " + std::to_string(H5Tget_size(type.get())) + " bytes is not a number type");
    check_storage(path, ds.get(), false);
    if (count > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
        fail(path, "cannot read dataset (truncated or corrupt file?)");
}

template <class T>
Array<T> File::read_array(const std::string& path, std::int64_t mem_type, std::int64_t class_id) const {
    Array<T> a;
    a.dims = dims(path);
    std::size_t n = 1;
    for (auto d : a.dims) {
        if (d != 0 && n > static_cast<std::size_t>(max_elements) / d)
            fail(path,
                 "dimensions exceed the reader's limit of " + std::to_string(max_elements) + " elements");
        n *= d;
    }
    a.data.resize(n);
    read_raw(path, mem_type, class_id, a.data.data(), n);
    return a;
}

Array<double> File::read_double(const std::string& path) const {
    return read_array<double>(path, H5T_NATIVE_DOUBLE, H5T_FLOAT);
}
Array<std::int32_t> File::read_int32(const std::string& path) const {
    return read_array<std::int32_t>(path, H5T_NATIVE_INT32, H5T_INTEGER);
}

void File::replace_attribute(std::int64_t obj, const std::string& name) {
    const htri_t r = H5Aexists(obj, name.c_str());
    if (r < 0) fail(name, "attribute lookup failed");
    if (r > 0 && H5Adelete(obj, name.c_str()) < 0) fail(name, "cannot replace attribute");
}

void File::set_attribute(const std::string& path, const std::string& name, double value) {
    set_attribute(path, name, std::vector<double>{value});
}

void File::set_attribute(const std::string& path, const std::string& name, std::int64_t value) {
    Handle o = open_object(path);
    replace_attribute(o.get(), name);
    Handle space(H5Screate(H5S_SCALAR));
    Handle a(H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_INT64, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (!a.valid() || H5Awrite(a.get(), H5T_NATIVE_INT64, &value) < 0)
        fail(path + "@" + name, "cannot write attribute");
}

void File::set_attribute(const std::string& path, const std::string& name, const std::string& value) {
    Handle o = open_object(path);
    replace_attribute(o.get(), name);
    Handle type(H5Tcopy(H5T_C_S1));
    if (!type.valid() || H5Tset_size(type.get(), value.empty() ? 1 : value.size()) < 0 ||
        H5Tset_strpad(type.get(), H5T_STR_NULLPAD) < 0 || H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
        fail(path + "@" + name, "cannot build string type");
    Handle space(H5Screate(H5S_SCALAR));
    Handle a(H5Acreate2(o.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT));
    const char zero = '\0';
    if (!a.valid() || H5Awrite(a.get(), type.get(), value.empty() ? &zero : value.data()) < 0)
        fail(path + "@" + name, "cannot write attribute");
}

void File::set_attribute(const std::string& path, const std::string& name, const std::vector<double>& value) {
    Handle o = open_object(path);
    replace_attribute(o.get(), name);
    Handle space;
    if (value.size() == 1) {
        space = Handle(H5Screate(H5S_SCALAR));
    } else {
        const hsize_t n = value.size();
        space = Handle(H5Screate_simple(1, &n, nullptr));
    }
    Handle a(H5Acreate2(o.get(), name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT, H5P_DEFAULT));
    if (!a.valid() || (!value.empty() && H5Awrite(a.get(), H5T_NATIVE_DOUBLE, value.data()) < 0))
        fail(path + "@" + name, "cannot write attribute");
}

bool File::has_attribute(const std::string& path, const std::string& name) const {
    if (!exists(path)) return false;
    Handle o = open_object(path);
    const htri_t r = H5Aexists(o.get(), name.c_str());
    if (r < 0) fail(path + "@" + name, "attribute lookup failed");
    return r > 0;
}

Handle File::open_attribute(const std::string& path, const std::string& name) const {
    if (!has_attribute(path, name)) fail(path + "@" + name, "missing attribute");
    Handle o = open_object(path);
    Handle a(H5Aopen(o.get(), name.c_str(), H5P_DEFAULT));
    if (!a.valid()) fail(path + "@" + name, "cannot open attribute");
    return a;
}

std::vector<double> File::attribute_doubles(const std::string& path, const std::string& name) const {
    Handle a = open_attribute(path, name);
    Handle type(H5Aget_type(a.get()));
    if (H5Tget_class(type.get()) != H5T_FLOAT && H5Tget_class(type.get()) != H5T_INTEGER)
        fail(path + "@" + name, "attribute is not numeric");
    Handle space(H5Aget_space(a.get()));
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (n < 0) fail(path + "@" + name, "cannot read attribute size");
    std::vector<double> v(static_cast<std::size_t>(n));
    if (n > 0 && H5Aread(a.get(), H5T_NATIVE_DOUBLE, v.data()) < 0)
        fail(path + "@" + name, "cannot read attribute");
    return v;
}

double File::attribute_double(const std::string& path, const std::string& name) const {
    const auto v = attribute_doubles(path, name);
    if (v.size() != 1) fail(path + "@" + name, "attribute is not a scalar");
    return v[0];
}

std::int64_t File::attribute_int(const std::string& path, const std::string& name) const {
    Handle a = open_attribute(path, name);
    Handle type(H5Aget_type(a.get()));
    if (H5Tget_class(type.get()) != H5T_INTEGER) fail(path + "@" + name, "attribute is not an integer");
    Handle space(H5Aget_space(a.get()));
    if (H5Sget_simple_extent_npoints(space.get()) != 1) fail(path + "@" + name, "attribute is not a scalar");
    std::int64_t v = 0;
    if (H5Aread(a.get(), H5T_NATIVE_INT64, &v) < 0) fail(path + "@" + name, "cannot read attribute");
    return v;
}

std::string File::attribute_string(const std::string& path, const std::string& name) const {
    Handle a = open_attribute(path, name);
    Handle type(H5Aget_type(a.get()));
    if (H5Tget_class(type.get()) != H5T_STRING) fail(path + "@" + name, "attribute is not a string");
    if (H5Tis_variable_str(type.get()) > 0) {
        char* buf = nullptr;
        Handle mem(H5Tcopy(H5T_C_S1));
        if (!mem.valid() || H5Tset_size(mem.get(), H5T_VARIABLE) < 0 ||
            H5Tset_cset(mem.get(), H5Tget_cset(type.get())) < 0)
            fail(path + "@" + name, "cannot build string type");
        if (H5Aread(a.get(), mem.get(), &buf) < 0) fail(path + "@" + name, "cannot read attribute");
        std::string s = buf ? buf : "";
        H5free_memory(buf);
        return s;
    }
    const std::size_t n = H5Tget_size(type.get());
    if (n > max_text_bytes)
        fail(path, "text dataset of " + std::to_string(n) + " bytes exceeds the reader's limit");
    std::string s(n, '\0');
    if (n > 0 && H5Aread(a.get(), type.get(), s.data()) < 0) fail(path + "@" + name, "cannot read attribute");
    const auto end = s.find('\0');
    if (end != std::string::npos) s.resize(end);
    return s;
}

} // namespace common::h5
