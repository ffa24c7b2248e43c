#include "common/io/config.hpp"

#include "common/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace common {

namespace {

const char* type_name(KeyType t) {
    switch (t) {
    case KeyType::real:
        return "a number";
    case KeyType::integer:
        return "an integer";
    case KeyType::boolean:
        return "a boolean";
    case KeyType::string:
        return "a string";
    case KeyType::real_list:
        return "a list of numbers";
    }
    return "?";
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

std::string suggestion(const ConfigSchema& schema, const std::string& key) {
    std::string best;
    std::size_t best_d = 4;
    auto consider = [&](const std::string& name) {
        const std::size_t d = edit_distance(name, key);
        if (d < best_d) {
            best_d = d;
            best = name;
        }
    };
    for (const auto& k : schema.keys()) {
        consider(k.key);
        for (auto dot = k.key.find('.'); dot != std::string::npos; dot = k.key.find('.', dot + 1))
            consider(k.key.substr(0, dot));
    }
    return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string position(const std::string& source, const toml::source_region& r) {
    std::string s = source;
    if (r.begin.line > 0) s += ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
    return s;
}

std::string range_text(const KeySpec& k) {
    std::string lo = std::isinf(k.min) ? "" : (k.min_exclusive ? "> " : ">= ") + format_value(k.min);
    std::string hi = std::isinf(k.max) ? "" : "<= " + format_value(k.max);
    if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
    return lo + hi;
}

/// Checks a number against the key's bounds; returns an error text or "".
std::string check_number(const KeySpec& k, double v) {
    if (!std::isfinite(v)) return "is not a finite number";
    const bool lo_ok = k.min_exclusive ? v > k.min : v >= k.min;
    if (!lo_ok || v > k.max) return "is out of range (must be " + range_text(k) + ")";
    return "";
}

/// Converts and validates one TOML node for a key; throws with `where`.
ConfigValue convert(const KeySpec& k, const toml::node& node, const std::string& where) {
    auto bad_type = [&](const std::string& got) -> ConfigValue {
        throw Error(where + ": " + k.key + ": expected " + type_name(k.type) + ", got " + got);
    };
    auto node_kind = [](const toml::node& n) -> std::string {
        switch (n.type()) {
        case toml::node_type::string:
            return "a string";
        case toml::node_type::integer:
            return "an integer";
        case toml::node_type::floating_point:
            return "a number";
        case toml::node_type::boolean:
            return "a boolean";
        case toml::node_type::array:
            return "an array";
        case toml::node_type::table:
            return "a table";
        default:
            return "a date/time";
        }
    };
    ConfigValue out;
    switch (k.type) {
    case KeyType::real: {
        if (node.is_floating_point())
            out = node.as_floating_point()->get();
        else if (node.is_integer())
            out = static_cast<double>(node.as_integer()->get());
        else
            return bad_type(node_kind(node));
        break;
    }
    case KeyType::integer:
        if (!node.is_integer()) return bad_type(node_kind(node));
        out = node.as_integer()->get();
        break;
    case KeyType::boolean:
        if (!node.is_boolean()) return bad_type(node_kind(node));
        out = node.as_boolean()->get();
        break;
    case KeyType::string:
        if (!node.is_string()) return bad_type(node_kind(node));
        out = node.as_string()->get();
        break;
    case KeyType::real_list: {
        if (!node.is_array()) return bad_type(node_kind(node));
        std::vector<double> v;
        for (const auto& e : *node.as_array()) {
            if (e.is_floating_point())
                v.push_back(e.as_floating_point()->get());
            else if (e.is_integer())
                v.push_back(static_cast<double>(e.as_integer()->get()));
            else
                throw Error(where + ": " + k.key + ": list entries must be numbers, got " + node_kind(e));
        }
        out = v;
        break;
    }
    }
    return out;
}

void validate_value(const KeySpec& k, const ConfigValue& v, const std::string& where) {
    std::string err;
    if (const double* d = std::get_if<double>(&v)) err = check_number(k, *d);
    if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) err = check_number(k, static_cast<double>(*i));
    if (const std::vector<double>* l = std::get_if<std::vector<double>>(&v)) {
        if (l->empty() && !k.allow_empty) err = "must not be empty";
        for (double d : *l) {
            if (!err.empty()) break;
            err = check_number(k, d);
            if (!err.empty()) err = "has entry " + format_value(d) + " that " + err;
        }
    }
    if (const std::string* s = std::get_if<std::string>(&v)) {
        if (!k.choices.empty() && std::find(k.choices.begin(), k.choices.end(), *s) == k.choices.end()) {
            err = "is not one of:";
            for (const auto& c : k.choices)
                err += " " + c;
        }
    }
    if (!err.empty()) {
        std::string unit = k.unit.empty() ? "" : " " + k.unit;
        throw Error(where + ": " + k.key + " = " + to_toml_value(v) + unit + " " + err);
    }
}

} // namespace

std::string to_toml_value(const ConfigValue& v) {
    std::ostringstream os;
    std::visit(
        [&](const auto& x) {
            using T = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<T, double>) {
                std::string s = format_value(x);
                if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
                os << s;
            } else if constexpr (std::is_same_v<T, std::int64_t>) {
                os << x;
            } else if constexpr (std::is_same_v<T, bool>) {
                os << (x ? "true" : "false");
            } else if constexpr (std::is_same_v<T, std::string>) {
                os << '"';
                for (char ch : x) {
                    if (ch == '"' || ch == '\\') os << '\\';
                    os << ch;
                }
                os << '"';
            } else {
                os << '[';
                for (std::size_t i = 0; i < x.size(); ++i)
                    os << (i ? ", " : "") << format_value(x[i]);
                os << ']';
            }
        },
        v);
    return os.str();
}

KeySpec& ConfigSchema::add(KeySpec spec) {
    if (find(spec.key)) throw Error("config schema: duplicate key " + spec.key);
    if (spec.default_value) validate_value(spec, *spec.default_value, "schema default");
    keys_.push_back(std::move(spec));
    return keys_.back();
}

KeySpec& ConfigSchema::real(const std::string& key, std::optional<double> def, const std::string& unit,
                            const std::string& doc, double min, double max, bool min_exclusive) {
    KeySpec k{key, KeyType::real, std::nullopt, unit, doc, min, max, min_exclusive, {}};
    if (def) k.default_value = *def;
    return add(std::move(k));
}

KeySpec& ConfigSchema::integer(const std::string& key, std::optional<std::int64_t> def,
                               const std::string& doc, double min, double max) {
    KeySpec k{key, KeyType::integer, std::nullopt, "", doc, min, max, false, {}};
    if (def) k.default_value = *def;
    return add(std::move(k));
}

KeySpec& ConfigSchema::boolean(const std::string& key, std::optional<bool> def, const std::string& doc) {
    KeySpec k;
    k.key = key;
    k.type = KeyType::boolean;
    k.doc = doc;
    if (def) k.default_value = *def;
    return add(std::move(k));
}

KeySpec& ConfigSchema::string(const std::string& key, std::optional<std::string> def, const std::string& doc,
                              std::vector<std::string> choices) {
    KeySpec k;
    k.key = key;
    k.type = KeyType::string;
    k.doc = doc;
    k.choices = std::move(choices);
    if (def) k.default_value = *def;
    return add(std::move(k));
}

KeySpec& ConfigSchema::real_list(const std::string& key, std::optional<std::vector<double>> def,
                                 const std::string& unit, const std::string& doc, double min, double max,
                                 bool min_exclusive, bool allow_empty) {
    KeySpec k{key, KeyType::real_list, std::nullopt, unit, doc, min, max, min_exclusive, {}};
    k.allow_empty = allow_empty;
    if (def) k.default_value = *def;
    return add(std::move(k));
}

const KeySpec* ConfigSchema::find(const std::string& key) const {
    for (const auto& k : keys_)
        if (k.key == key) return &k;
    return nullptr;
}

std::string ConfigSchema::describe() const {
    std::ostringstream os;
    for (const auto& k : keys_) {
        os << "  " << k.key << " ("
           << std::string(type_name(k.type)).substr(std::string(type_name(k.type)).find(' ') + 1);
        if (!k.unit.empty()) os << ", " << k.unit;
        os << ") ";
        if (k.default_value)
            os << "default " << to_toml_value(*k.default_value);
        else
            os << "REQUIRED";
        const std::string r = range_text(k);
        if (!r.empty()) os << ", " << r;
        if (!k.choices.empty()) {
            os << ", one of:";
            for (const auto& c : k.choices)
                os << ' ' << c;
        }
        os << "\n      " << k.doc << '\n';
    }
    return os.str();
}

const Config::Entry& Config::entry(const std::string& key, KeyType type) const {
    const auto it = values_.find(key);
    const KeySpec* spec = schema_ ? schema_->find(key) : nullptr;
    if (it == values_.end() || !spec) throw Error("config: no key " + key + " in the schema");
    if (spec->type != type) throw Error(std::string("config: key ") + key + " is " + type_name(spec->type));
    return it->second;
}

double Config::real(const std::string& key) const {
    return std::get<double>(entry(key, KeyType::real).value);
}
std::int64_t Config::integer(const std::string& key) const {
    return std::get<std::int64_t>(entry(key, KeyType::integer).value);
}
bool Config::boolean(const std::string& key) const {
    return std::get<bool>(entry(key, KeyType::boolean).value);
}
const std::string& Config::string(const std::string& key) const {
    return std::get<std::string>(entry(key, KeyType::string).value);
}
const std::vector<double>& Config::real_list(const std::string& key) const {
    return std::get<std::vector<double>>(entry(key, KeyType::real_list).value);
}

bool Config::given(const std::string& key) const {
    const auto it = values_.find(key);
    return it != values_.end() && it->second.given;
}

std::string Config::where(const std::string& key) const {
    const auto it = values_.find(key);
    return it == values_.end() ? "?" : it->second.where;
}

void Config::fail(const std::string& key, const std::string& message) const {
    const auto it = values_.find(key);
    std::string v = it == values_.end() ? "?" : to_toml_value(it->second.value);
    throw Error(where(key) + ": " + key + " = " + v + ": " + message);
}

void Config::set(const std::string& key, ConfigValue value, std::string where) {
    const KeySpec* spec = schema_->find(key);
    if (!spec) throw Error(where + ": unknown key '" + key + "'" + suggestion(*schema_, key));
    // Accept an integer for a real key and a single number for a list.
    if (spec->type == KeyType::real && std::holds_alternative<std::int64_t>(value))
        value = static_cast<double>(std::get<std::int64_t>(value));
    if (spec->type == KeyType::real_list && std::holds_alternative<double>(value))
        value = std::vector<double>{std::get<double>(value)};
    const bool type_ok =
        (spec->type == KeyType::real && std::holds_alternative<double>(value)) ||
        (spec->type == KeyType::integer && std::holds_alternative<std::int64_t>(value)) ||
        (spec->type == KeyType::boolean && std::holds_alternative<bool>(value)) ||
        (spec->type == KeyType::string && std::holds_alternative<std::string>(value)) ||
        (spec->type == KeyType::real_list && std::holds_alternative<std::vector<double>>(value));
    if (!type_ok)
        throw Error(where + ": " + key + ": expected " + type_name(spec->type) + ", got " +
                    to_toml_value(value));
    validate_value(*spec, value, where);
    values_[key] = Entry{std::move(value), std::move(where), true};
}

std::string Config::to_toml() const {
    std::ostringstream os;
    std::string section = "\x01";
    // Top-level keys first, then sections in schema order.
    std::vector<const KeySpec*> order;
    for (const auto& k : schema_->keys())
        if (k.key.find('.') == std::string::npos) order.push_back(&k);
    for (const auto& k : schema_->keys())
        if (k.key.find('.') != std::string::npos) order.push_back(&k);
    for (const KeySpec* k : order) {
        const auto dot = k->key.find_last_of('.');
        const std::string sec = dot == std::string::npos ? "" : k->key.substr(0, dot);
        const std::string name = dot == std::string::npos ? k->key : k->key.substr(dot + 1);
        if (sec != section) {
            if (!sec.empty()) os << "\n[" << sec << "]\n";
            section = sec;
        }
        os << name << " = " << to_toml_value(values_.at(k->key).value) << '\n';
    }
    return os.str();
}

namespace {

void walk(const toml::table& table, const std::string& prefix, const ConfigSchema& schema, Config& cfg,
          const std::string& source) {
    for (const auto& [k, node] : table) {
        const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        const std::string where = position(source, k.source().begin.line ? k.source() : node.source());
        if (node.is_table()) {
            bool is_section = false;
            for (const auto& s : schema.keys())
                if (s.key.rfind(key + ".", 0) == 0) is_section = true;
            if (!is_section && !schema.find(key))
                throw Error(where + ": unknown section '" + key + "'" + suggestion(schema, key));
            walk(*node.as_table(), key, schema, cfg, source);
            continue;
        }
        const KeySpec* spec = schema.find(key);
        if (!spec) throw Error(where + ": unknown key '" + key + "'" + suggestion(schema, key));
        cfg.set(key, convert(*spec, node, where), where);
    }
}

} // namespace

Config parse_config_string(const ConfigSchema& schema, const std::string& text,
                           const std::string& source_name, const std::vector<std::string>& overrides) {
    Config cfg;
    cfg.schema_ = &schema;
    cfg.source_ = source_name;
    toml::table table;
    try {
        table = toml::parse(std::string_view(text), std::string_view(source_name));
    } catch (const toml::parse_error& e) {
        throw Error(position(source_name, e.source()) +
                    ": TOML syntax error: " + std::string(e.description()));
    }
    walk(table, "", schema, cfg, source_name);
    for (const auto& ov : overrides) {
        const auto eq = ov.find('=');
        if (eq == std::string::npos || eq == 0) throw Error("--set " + ov + ": expected key=value");
        const std::string key = ov.substr(0, eq);
        const std::string value = ov.substr(eq + 1);
        const KeySpec* spec = schema.find(key);
        const std::string where = "--set " + key;
        if (!spec) throw Error(where + ": unknown key '" + key + "'" + suggestion(schema, key));
        toml::table parsed;
        bool ok = true;
        try {
            const std::string doc = "v = " + value;
            parsed = toml::parse(std::string_view(doc), std::string_view("--set"));
        } catch (const toml::parse_error&) {
            ok = false;
        }
        if (spec->type == KeyType::string && (!ok || !parsed["v"].is_string())) {
            cfg.set(key, value, "--set");
            continue;
        }
        if (!ok) throw Error(where + ": cannot parse value '" + value + "'");
        cfg.set(key, convert(*spec, *parsed.get("v"), where), "--set");
    }
    for (const auto& k : schema.keys()) {
        if (cfg.values_.count(k.key)) continue;
        if (!k.default_value)
            throw Error(source_name + ": missing required key '" + k.key + "' (" + k.doc + ")");
        cfg.values_[k.key] = Config::Entry{*k.default_value, "default", false};
    }
    return cfg;
}

Config parse_config_file(const ConfigSchema& schema, const std::filesystem::path& path,
                         const std::vector<std::string>& overrides) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path.string() + ": cannot open config file");
    std::ostringstream os;
    os << in.rdbuf();
    return parse_config_string(schema, os.str(), path.string(), overrides);
}

} // namespace common
