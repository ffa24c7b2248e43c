#pragma once
/// RAII access to HDF5 files. Every HDF5 return code is checked; a failure throws
/// common::Error naming the file, the object path and the operation. hdf5.h stays out of this header.
///
/// Datasets are contiguous row-major arrays of double or int32 with explicit dimensions;
/// attributes are scalars, strings or double vectors on any object ("/" is the root group).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace common::h5 {

/// Owning HDF5 identifier (closed with the right H5*close in the destructor). Move-only.
class Handle {
public:
    Handle() = default;
    explicit Handle(std::int64_t id) : id_(id) {}
    Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle();
    std::int64_t get() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    std::int64_t id_ = -1;
};

/// A double or int32 array read from a dataset, with its dimensions.
template <class T>
struct Array {
    std::vector<T> data;
    std::vector<std::size_t> dims;
    std::size_t size() const { return data.size(); }
};

/// An open HDF5 file.
class File {
public:
    enum class Mode { read_only, read_write };

    /// Creates (truncates) a file; `userblock` bytes [0 or a power of two >= 512] are reserved at its start.
    static File create(const std::filesystem::path& path, std::size_t userblock = 0);
    /// Opens an existing file; throws if it is missing or not an HDF5 file.
    static File open(const std::filesystem::path& path, Mode mode = Mode::read_only);

    const std::filesystem::path& path() const { return path_; }
    /// Flushes buffers to the OS (H5Fflush).
    void flush();

    /// True if the object (group or dataset) at `path` exists; every parent is checked too.
    bool exists(const std::string& path) const;
    /// Creates a group and any missing parents.
    void create_group(const std::string& path);

    /// Writes a dataset (parents are created); dims must multiply to data.size().
    void write(const std::string& path, std::span<const double> data, const std::vector<std::size_t>& dims);
    void write(const std::string& path, std::span<const std::int32_t> data,
               const std::vector<std::size_t>& dims);
    /// One-dimensional convenience overloads.
    void write(const std::string& path, const std::vector<double>& data) { write(path, data, {data.size()}); }

    /// Writes a text of any length as a scalar string dataset (attributes are limited to 64 KiB).
    void write_text(const std::string& path, const std::string& text);
    /// Reads a scalar string dataset.
    std::string read_text(const std::string& path) const;

    Array<double> read_double(const std::string& path) const;
    Array<std::int32_t> read_int32(const std::string& path) const;
    /// Dimensions of a dataset.
    std::vector<std::size_t> dims(const std::string& path) const;

    void set_attribute(const std::string& path, const std::string& name, double value);
    void set_attribute(const std::string& path, const std::string& name, std::int64_t value);
    void set_attribute(const std::string& path, const std::string& name, const std::string& value);
    void set_attribute(const std::string& path, const std::string& name, const char* value) {
        set_attribute(path, name, std::string(value));
    }
    void set_attribute(const std::string& path, const std::string& name, const std::vector<double>& value);

    bool has_attribute(const std::string& path, const std::string& name) const;
    double attribute_double(const std::string& path, const std::string& name) const;
    std::int64_t attribute_int(const std::string& path, const std::string& name) const;
    std::string attribute_string(const std::string& path, const std::string& name) const;
    std::vector<double> attribute_doubles(const std::string& path, const std::string& name) const;

private:
    File(Handle h, std::filesystem::path p) : h_(std::move(h)), path_(std::move(p)) {}
    [[noreturn]] void fail(const std::string& object, const std::string& what) const;
    Handle open_object(const std::string& path) const;
    /// Refuses datasets whose reading would let a corrupt header size the buffers: layouts other than
    /// contiguous/compact, more than the reader's element limit, or (text) more than one element.
    void check_storage(const std::string& path, std::int64_t dataset, bool single_element) const;
    void write_raw(const std::string& path, std::int64_t mem_type, const void* data, std::size_t count,
                   const std::vector<std::size_t>& dims);
    void read_raw(const std::string& path, std::int64_t mem_type, std::int64_t class_id, void* out,
                  std::size_t count) const;
    template <class T>
    Array<T> read_array(const std::string& path, std::int64_t mem_type, std::int64_t class_id) const;
    Handle open_attribute(const std::string& path, const std::string& name) const;
    void replace_attribute(std::int64_t obj, const std::string& name);

    Handle h_;
    std::filesystem::path path_;
};

} // namespace common::h5
