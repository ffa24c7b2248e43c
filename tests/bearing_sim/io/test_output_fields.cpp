// The table of output fields (bearing_sim/io/output_fields.hpp): one name per quantity, names that end in
// their unit, HDF5 names that follow the rule stated there, and a `bearing_sim fields` listing of it all.
#include "bearing_sim/io/output_fields.hpp"

#include <array>
#include <cstdio>
#include <gtest/gtest.h>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>

namespace {

using bearing::OutputField;

bool ends_with(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

/// The name suffix of each unit that names spell.
const std::map<std::string, std::string>& unit_suffixes() {
    static const std::map<std::string, std::string> m{
        {"N", "_N"},         {"m", "_m"},       {"N/m", "_N_per_m"}, {"N s/m", "_Ns_per_m"},
        {"m/s", "_m_per_s"}, {"Hz", "_hz"},     {"deg", "_deg"},     {"rpm", "_rpm"},
        {"s", "_s"},         {"1/s", "_per_s"}, {"Pa", "_Pa"},       {"m/(N s)", "_m_per_Ns"},
    };
    return m;
}

/// HDF5 arrays of signals, spectra and matrices, named by their quantity (unit in a `unit` attribute), and
/// the modal participation, whose unit 1/sqrt(kg) has no suffix spelling.
const std::set<std::string>& unsuffixed_arrays() {
    static const std::set<std::string> s{"x",         "time",           "force",        "eta",
                                         "eta_dot",   "drive_velocity", "suu",          "mass",
                                         "stiffness", "damping",        "participation"};
    return s;
}

TEST(OutputFields, NamesAreUnique) {
    std::set<std::string> names;
    for (const OutputField* f : bearing::output_fields())
        EXPECT_TRUE(names.insert(f->name).second) << "two fields named " << f->name;
}

TEST(OutputFields, TableListsEveryFieldOnce) {
    std::set<const OutputField*> seen;
    for (const OutputField* f : bearing::output_fields())
        EXPECT_TRUE(seen.insert(f).second) << f->name << " listed twice";
    EXPECT_GT(seen.size(), 100u);
}

TEST(OutputFields, HdfNamesAreUnique) {
    // Every HDF5 name is used at most once in the whole table, so at most once in any one group.
    std::map<std::string, std::string> h5;
    for (const OutputField* f : bearing::output_fields()) {
        const auto [at, inserted] = h5.emplace(f->h5_name(), f->name);
        EXPECT_TRUE(inserted) << f->name << " and " << at->second << " share the HDF5 name " << f->h5_name();
    }
}

TEST(OutputFields, NamesEndInTheirUnit) {
    for (const OutputField* f : bearing::output_fields()) {
        const std::string name = f->name, unit = f->unit;
        if (unit.empty()) continue;
        if (unsuffixed_arrays().count(name)) continue;
        const auto s = unit_suffixes().find(unit);
        ASSERT_NE(s, unit_suffixes().end()) << name << ": unit [" << unit << "] has no suffix spelling";
        EXPECT_TRUE(ends_with(name, s->second)) << name << " does not end in " << s->second;
    }
}

TEST(OutputFields, UnsuffixedNamesAreDimensionlessOrArrays) {
    // A field without unit must not end in a unit suffix: its name would claim one.
    for (const OutputField* f : bearing::output_fields()) {
        if (*f->unit) continue;
        for (const auto& [unit, suffix] : unit_suffixes())
            EXPECT_FALSE(ends_with(f->name, suffix))
                << f->name << " ends in " << suffix << " but has no unit";
    }
}

TEST(OutputFields, HdfNameIsTheNameExceptAnglesInRadians) {
    for (const OutputField* f : bearing::output_fields()) {
        const std::string name = f->name, h5 = f->h5_name(), unit = f->unit, h5_unit = f->h5_unit_name();
        if (unit == "deg") {
            EXPECT_EQ(h5 + "_deg", name) << "angle " << name << ": HDF5 name without _deg";
            EXPECT_EQ(h5_unit, "rad") << "angle " << name << ": HDF5 unit";
        } else {
            EXPECT_EQ(h5, name) << name << ": HDF5 name differs";
            EXPECT_EQ(h5_unit, unit) << name << ": HDF5 unit differs";
        }
    }
}

TEST(OutputFields, PerModeNamesAndColumnKeys) {
    EXPECT_EQ(bearing::per_mode(bearing::field::f_mode, "axial_1"), "f_axial_1_hz");
    EXPECT_EQ(bearing::per_mode(bearing::field::mobility_re, "mode2_tilting"), "mode2_tilting_re_s");
    EXPECT_EQ(bearing::column_key("flexural in-plane 1"), "flexural_in_plane_1");
}

TEST(OutputFields, FieldsCommandListsTheTable) {
    const std::string cmd = std::string(EHLB_BINARY_DIR) + "/bearing_sim/bearing_sim fields";
    std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
    ASSERT_TRUE(p) << cmd;
    std::set<std::string> listed;
    std::array<char, 4096> line{};
    while (fgets(line.data(), static_cast<int>(line.size()), p.get())) {
        const std::string l = line.data();
        if (l.rfind("  ", 0) != 0 || l.rfind("      ", 0) == 0) continue;
        const std::size_t end = l.find_first_of(" \n", 2);
        listed.insert(l.substr(2, end - 2));
    }
    EXPECT_EQ(pclose(p.release()), 0) << cmd;
    for (const OutputField* f : bearing::output_fields())
        EXPECT_TRUE(listed.count(f->name)) << "`bearing_sim fields` does not list " << f->name;
    EXPECT_EQ(listed.size(), bearing::output_fields().size());
}

} // namespace
