#pragma once
/// The scalar members of a run summary (the --json object of `ehl_tables solve | transient`) as HDF5
/// attributes of one object, so that an output file records what the run printed.

#include "common/io/hdf5_file.hpp"

#include <nlohmann/json.hpp>
#include <string>

namespace ehl {

/// Writes every boolean (as 0/1), integer, floating-point and string member of `j` as an attribute of
/// `path` in `f`; arrays and objects are skipped (the caller stores them as datasets or as text).
void write_json_attributes(common::h5::File& f, const std::string& path, const nlohmann::json& j);

} // namespace ehl
