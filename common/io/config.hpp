#pragma once
/// Strict TOML configuration: a schema lists every key once, with its type, unit,
/// default (or "required"), allowed range and a one-line doc. Parsing a file against it rejects unknown
/// keys, wrong types, missing required keys, non-finite numbers and out-of-range values with a message
/// naming the key and its file position; `--set key=value` overrides are applied on top.
/// Applications then build their typed structs from the validated Config.

#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace common {

/// Type of a configuration value.
enum class KeyType { real, integer, boolean, string, real_list };

/// A configuration value.
using ConfigValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;

/// One documented key of a schema.
struct KeySpec {
    std::string key; ///< dotted path, e.g. "geometry.ball_diameter"
    KeyType type = KeyType::real;
    std::optional<ConfigValue> default_value; ///< empty: the key is required
    std::string unit;                         ///< unit of a number, e.g. "m", "rpm" (empty: dimensionless)
    std::string doc;                          ///< one-line description
    double min = -std::numeric_limits<double>::infinity(); ///< lower bound of numbers / list entries
    double max = std::numeric_limits<double>::infinity();  ///< upper bound of numbers / list entries
    bool min_exclusive = false;                            ///< true: value > min; false: value >= min
    std::vector<std::string> choices;                      ///< allowed values of a string (empty: any)
    bool allow_empty = false;                              ///< a list may be empty (e.g. "not given")
};

/// The list of keys of one configuration format.
class ConfigSchema {
public:
    /// Adds a key (keys must be unique); returns it for further settings.
    KeySpec& add(KeySpec spec);
    /// Shorthands.
    KeySpec& real(const std::string& key, std::optional<double> def, const std::string& unit,
                  const std::string& doc, double min = -std::numeric_limits<double>::infinity(),
                  double max = std::numeric_limits<double>::infinity(), bool min_exclusive = false);
    KeySpec& integer(const std::string& key, std::optional<std::int64_t> def, const std::string& doc,
                     double min = -std::numeric_limits<double>::infinity(),
                     double max = std::numeric_limits<double>::infinity());
    KeySpec& boolean(const std::string& key, std::optional<bool> def, const std::string& doc);
    KeySpec& string(const std::string& key, std::optional<std::string> def, const std::string& doc,
                    std::vector<std::string> choices = {});
    KeySpec& real_list(const std::string& key, std::optional<std::vector<double>> def,
                       const std::string& unit, const std::string& doc,
                       double min = -std::numeric_limits<double>::infinity(),
                       double max = std::numeric_limits<double>::infinity(), bool min_exclusive = false,
                       bool allow_empty = false);

    const KeySpec* find(const std::string& key) const;
    const std::vector<KeySpec>& keys() const { return keys_; }
    /// Human-readable table of every key (type, default, unit, range, doc), for --help output.
    std::string describe() const;

private:
    std::vector<KeySpec> keys_;
};

/// A validated configuration: every schema key has a value (given or default).
class Config {
public:
    double real(const std::string& key) const;
    std::int64_t integer(const std::string& key) const;
    bool boolean(const std::string& key) const;
    const std::string& string(const std::string& key) const;
    const std::vector<double>& real_list(const std::string& key) const;
    /// True if the value came from the file or --set (not a default).
    bool given(const std::string& key) const;

    /// Where a value came from: "file.toml:12:5", "--set", or "default".
    std::string where(const std::string& key) const;
    /// Throws common::Error "<where>: <key> = <value>: <message>" (for cross-key checks by applications).
    [[noreturn]] void fail(const std::string& key, const std::string& message) const;

    /// The effective configuration as TOML text (every key, sections in schema order).
    std::string to_toml() const;
    /// Name of the source file ("" if parsed from a string without name).
    const std::string& source() const { return source_; }

    /// Sets a value after validation against the schema (used by --set and by sweeps).
    void set(const std::string& key, ConfigValue value, std::string where);

private:
    friend Config parse_config_string(const ConfigSchema&, const std::string&, const std::string&,
                                      const std::vector<std::string>&);
    struct Entry {
        ConfigValue value;
        std::string where;
        bool given = false;
    };
    const Entry& entry(const std::string& key, KeyType type) const;
    const ConfigSchema* schema_ = nullptr;
    std::map<std::string, Entry> values_;
    std::string source_;
};

/// Parses TOML text against the schema, then applies "key=value" overrides (the value is a TOML value;
/// strings may be given without quotes). Throws common::Error naming key and position on any problem.
Config parse_config_string(const ConfigSchema& schema, const std::string& text,
                           const std::string& source_name, const std::vector<std::string>& overrides = {});

/// Reads and parses a TOML file (see parse_config_string). The schema must outlive the Config.
Config parse_config_file(const ConfigSchema& schema, const std::filesystem::path& path,
                         const std::vector<std::string>& overrides = {});

/// Text of a ConfigValue as TOML.
std::string to_toml_value(const ConfigValue& v);

} // namespace common
