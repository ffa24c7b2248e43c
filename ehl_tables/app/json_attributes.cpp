#include "ehl_tables/app/json_attributes.hpp"

#include <cstdint>

namespace ehl {

void write_json_attributes(common::h5::File& f, const std::string& path, const nlohmann::json& j) {
    for (const auto& [k, v] : j.items()) {
        if (v.is_boolean())
            f.set_attribute(path, k, static_cast<std::int64_t>(v.get<bool>() ? 1 : 0));
        else if (v.is_number_integer())
            f.set_attribute(path, k, v.get<std::int64_t>());
        else if (v.is_number())
            f.set_attribute(path, k, v.get<double>());
        else if (v.is_string())
            f.set_attribute(path, k, v.get<std::string>());
    }
}

} // namespace ehl
