// The impedance section of the table sweep: [impedance] config keys, the impedance jobs (one per
// (kappa, L, M, w), w = 0 the steady limit), their journal records, the /impedance/* part of the assembled
// table and its interpolation (common/table/table_impedance); with [damping] too: the fingerprint, resume and the
// reuse of each kind of job by its own settings. The forced runs themselves: test_contact_impedance.
#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"
#include "common/table/table_impedance.hpp"
#include "common/table/table_schema.hpp"
#include "ehl_tables/impedance/contact_impedance.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"
#include "ehl_tables/sweep/sweep_journal.hpp"
#include "ehl_tables/sweep/sweep_runner.hpp"
#include "sweep_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace ehl;
namespace fs = std::filesystem;

namespace {
const std::string axes =
    "[axes]\nM = [10.0, 20.0, 40.0]\nL = [2.5, 10.0]\nkappa = [0.5, 1.0]\n[solver]\ngrid = 33\n";
const std::string section = "[impedance]\nenabled = true\nw = [1.0, 2.0]\nkappa = [1.0]\nM_max = 20.0\n";

std::string error_of(const std::string& text) {
    return test::sweep_config_error(text);
}

fs::path fresh(const std::string& name) {
    return test::fresh_directory("ehlb_test_sweep_impedance", name);
}
} // namespace

TEST(SweepImpedance, DisabledSectionKeepsTheFingerprint) {
    const SweepConfig c = parse_sweep_config(axes, "s");
    const SweepConfig d = parse_sweep_config(axes + "[impedance]\nenabled = false\nw = [3.0]\n", "s");
    EXPECT_EQ(sweep_fingerprint(c), sweep_fingerprint(d));
    EXPECT_EQ(d.effective_toml.find("[impedance]"), std::string::npos);
    EXPECT_EQ(d.cases(), d.stiffness_cases());
}

TEST(SweepImpedance, JobsScheduleAndErrors) {
    const SweepConfig c = parse_sweep_config(axes + section, "s");
    ASSERT_TRUE(c.impedance.enabled);
    ASSERT_EQ(c.impedance_cases.size(), 4u); // kappa = 1: 2 L x M in {10, 20}
    EXPECT_EQ(c.impedance_jobs(), 12u);      // w = 0, 1, 2
    EXPECT_EQ(c.cases(), 12u + 12u);
    EXPECT_NE(c.effective_toml.find("[impedance]"), std::string::npos);
    EXPECT_EQ(c.stiffness_toml.find("[impedance]"), std::string::npos);
    EXPECT_EQ(c.stiffness_toml, parse_sweep_config(axes, "s").effective_toml);
    const auto jobs = enumerate_cases(c);
    ASSERT_EQ(jobs.size(), 24u);
    const CaseSpec& j = jobs[12 + 4]; // second impedance case (kappa 1, L 2.5, M 20), w index 1
    EXPECT_EQ(j.kind, CaseKind::impedance);
    EXPECT_EQ(j.table_index, 6u + 1u);
    EXPECT_EQ(j.iw, 1u);
    EXPECT_DOUBLE_EQ(j.w, 1.0);
    EXPECT_DOUBLE_EQ(j.M, 20.0);
    // impedance jobs before the stiffness cases, the long low-frequency runs first, steady limits last
    std::vector<std::size_t> all(jobs.size());
    for (std::size_t i = 0; i < all.size(); ++i)
        all[i] = i;
    const auto order = schedule_order(c, all);
    for (std::size_t i = 0; i < 12; ++i)
        EXPECT_EQ(jobs[order[i]].kind, CaseKind::impedance) << i;
    EXPECT_EQ(jobs[order[0]].iw, 1u);
    EXPECT_EQ(jobs[order[11]].iw, 0u);

    EXPECT_NE(error_of(axes + "[impedance]\nenabled = true\nkappa = [0.7]\n").find("impedance.kappa"),
              std::string::npos);
    EXPECT_NE(
        error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\nw = [2.0, 1.0]\n").find("impedance.w"),
        std::string::npos);
    EXPECT_NE(error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\nw = []\n").find("impedance.w"),
              std::string::npos);
    EXPECT_NE(error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\nM_min = 100.0\n")
                  .find("impedance.enabled = true: no (kappa, L, M) case lies in the impedance ranges"),
              std::string::npos);
    // too few time steps per period on the run's grid: refused before any job runs, naming the key
    const std::string infeasible =
        error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\nw = [50.0]\n");
    EXPECT_NE(infeasible.find("impedance.w"), std::string::npos) << infeasible;
    EXPECT_NE(infeasible.find("fewer than 8 time steps"), std::string::npos) << infeasible;
    EXPECT_NE(
        error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\ngrid = 40\n").find("impedance.grid"),
        std::string::npos);
    EXPECT_NE(
        error_of(axes + "[impedance]\nenabled = true\nkappa = [1.0]\nfrequency = 2\n").find("frequency"),
        std::string::npos);
}

TEST(SweepImpedance, JournalRecordRoundTrip) {
    const SweepConfig c = parse_sweep_config(axes + section, "s");
    const auto jobs = enumerate_cases(c);
    CaseRecord r;
    r.spec = jobs[12 + 5];
    r.status = 0;
    r.k = 1.4567890123456789;
    r.C = 0.0123456789012345;
    r.fit_rms = 3.5e-4;
    r.delta_inf = 0.8;
    r.wall_s = 2.5;
    r.attempts = 1;
    CaseRecord back;
    ASSERT_TRUE(from_json_line(to_json_line(r), back));
    EXPECT_EQ(back.spec.kind, CaseKind::impedance);
    EXPECT_EQ(back.spec.index, r.spec.index);
    EXPECT_EQ(back.spec.table_index, r.spec.table_index);
    EXPECT_EQ(back.spec.iw, r.spec.iw);
    EXPECT_EQ(back.spec.w, r.spec.w);
    EXPECT_EQ(back.k, r.k);
    EXPECT_EQ(back.C, r.C);
    EXPECT_EQ(back.fit_rms, r.fit_rms);
}

namespace {
/// --impedance-from: the jobs of the finished table `back` (of config c, from `records`) are reused by
/// (case, w); other forced-run settings reuse none, other axes are refused.
void expect_jobs_reused_by_case_and_w(const SweepConfig& c, const common::EhlTable& back,
                                      const std::vector<CaseRecord>& records) {
    const std::string cfg_text =
        "[axes]\nM = [10.0, 20.0]\nL = [2.5, 10.0]\nkappa = [1.0]\n[solver]\ngrid = 33\n"
        "[impedance]\nenabled = true\nkappa = [1.0]\n";
    const ImpedanceReuse same = impedance_records_from_table(c, back, "t.h5");
    EXPECT_TRUE(same.not_reused.empty()) << same.not_reused;
    ASSERT_EQ(same.records.size(), 8u);
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(same.records[i].spec.index, records[i].spec.index);
        EXPECT_EQ(same.records[i].k, records[i].k);
        EXPECT_EQ(same.records[i].C, records[i].C);
    }
    const ImpedanceReuse more = impedance_records_from_table(
        parse_sweep_config(cfg_text + "w = [1.0, 2.0, 3.0]\n", "s"), back, "t.h5");
    ASSERT_EQ(more.records.size(), 8u); // w = 0 and 2 of the four cases; w = 1 and 3 are new jobs
    for (const CaseRecord& r : more.records)
        EXPECT_TRUE(r.spec.w == 0.0 || r.spec.w == 2.0) << r.spec.w;
    const ImpedanceReuse other = impedance_records_from_table(
        parse_sweep_config(cfg_text + "w = [2.0]\namplitude = 0.01\n", "s"), back, "t.h5");
    EXPECT_TRUE(other.records.empty());
    EXPECT_NE(other.not_reused.find("impedance.amplitude"), std::string::npos);
    EXPECT_THROW(impedance_records_from_table(parse_sweep_config(axes + section, "s"), back, "t.h5"),
                 common::Error); // other axes
}
} // namespace

TEST(SweepImpedance, JobsEqualTheDirectMeasurementAndFillTheTable) {
    // Four cases (kappa 1, L 2.5 and 10, M 10 and 20) on 33^2 at w = 0 (steady limit) and w = 2.
    const SweepConfig c =
        parse_sweep_config("[axes]\nM = [10.0, 20.0]\nL = [2.5, 10.0]\nkappa = [1.0]\n[solver]\ngrid = 33\n"
                           "[impedance]\nenabled = true\nw = [2.0]\nkappa = [1.0]\n",
                           "s");
    ASSERT_EQ(c.impedance_cases.size(), 4u);
    const auto jobs = enumerate_cases(c);
    std::vector<CaseRecord> records;
    for (const CaseSpec& j : jobs)
        if (j.kind == CaseKind::impedance) records.push_back(run_case(c, j));
    ASSERT_EQ(records.size(), 8u);
    for (const CaseRecord& r : records)
        ASSERT_EQ(r.status, 0) << r.reason;
    const CaseRecord& r0 = records[6]; // M = 20, L = 10, w = 0
    const CaseRecord& r2 = records[7]; // M = 20, L = 10, w = 2
    ASSERT_DOUBLE_EQ(r2.spec.M, 20.0);
    ASSERT_DOUBLE_EQ(r2.spec.L, 10.0);
    ASSERT_EQ(r0.status, 0) << r0.reason;
    ASSERT_EQ(r2.status, 0) << r2.reason;

    ImpedanceSettings st;
    st.run.steady = c.solver;
    st.run.steady.M = 20.0;
    st.run.steady.L = 10.0;
    st.run.steady.kappa = 1.0;
    st.run.tol_force = impedance_tol_force;
    st.run.tol_residual = impedance_tol_residual;
    st.run.lift = 0.0;
    st.w = 2.0;
    const ImpedancePoint direct = measure_impedance(st);
    const LowFrequencyResponse lf = low_frequency_response(st.run);
    EXPECT_EQ(r2.k, direct.k); // deterministic: the same computation
    EXPECT_EQ(r2.C, direct.C);
    EXPECT_EQ(r0.k, lf.k0);
    EXPECT_EQ(r0.C, lf.C0);
    EXPECT_GT(r2.k, r0.k); // the dynamic contact is stiffer than the static spring
    EXPECT_LT(r2.C, r0.C); // and damps less

    const common::EhlTable tab = assemble_table(c, records);
    ASSERT_TRUE(tab.impedance);
    const fs::path out = fresh("table") / "t.h5";
    tab.write(out);
    const common::EhlTable back = common::EhlTable::read(out);
    ASSERT_TRUE(back.impedance);
    EXPECT_EQ(back.impedance->w, (std::vector<double>{0.0, 2.0}));
    EXPECT_EQ(back.impedance->grid, 33);
    const std::size_t ti = r2.spec.table_index;
    EXPECT_EQ(back.impedance->k[back.impedance->index(ti, 1)], r2.k);
    EXPECT_EQ(back.impedance->status[back.impedance->index(ti, 0)], 0);
    const common::ImpedanceField f(back);
    ASSERT_TRUE(f.covers(20.0, 10.0, 1.0));
    const common::ImpedanceSample s = f.evaluate(20.0, 10.0, 1.0, 2.0);
    EXPECT_NEAR(s.k_ratio, r2.k / r0.k, 1e-12);
    EXPECT_NEAR(s.C, r2.C, 1e-12 * r2.C);
    EXPECT_NEAR(f.evaluate(20.0, 10.0, 1.0, 1.0).k_ratio, 0.5 * (1.0 + r2.k / r0.k), 1e-12);
    EXPECT_TRUE(f.evaluate(20.0, 10.0, 1.0, 5.0).flags & common::contact_flag_impedance_w_clamped);
    expect_jobs_reused_by_case_and_w(c, back, records);
    EXPECT_FALSE(f.covers(20.0, 12.0, 1.0)); // outside the L axis
    EXPECT_THROW(f.evaluate(20.0, 12.0, 1.0, 1.0), common::Error);
}

namespace {
// A sweep with both optional sections: damping (kappa 1, M <= 20) and impedance (kappa 1, M <= 20, w 1, 2).
std::string damping_of(const std::string& keys) {
    return "[damping]\nenabled = true\nkappa = [1.0]\n" + keys;
}
std::string impedance_of(const std::string& keys) {
    return "[impedance]\nenabled = true\nkappa = [1.0]\n" + keys;
}
const std::string damping_keys = "M_max = 20.0\nomega = 2.5\n";
const std::string impedance_keys = "w = [1.0, 2.0]\nM_max = 20.0\n";
const std::string both = axes + damping_of(damping_keys) + impedance_of(impedance_keys);

/// Variants of `both` with one setting of one section changed (name -> config text).
std::vector<std::pair<std::string, std::string>> changed_variants() {
    return {
        {"impedance.w", axes + damping_of(damping_keys) + impedance_of("w = [1.0, 3.0]\nM_max = 20.0\n")},
        {"impedance.M_max", axes + damping_of(damping_keys) + impedance_of("w = [1.0, 2.0]\nM_max = 40.0\n")},
        {"impedance.amplitude",
         axes + damping_of(damping_keys) + impedance_of(impedance_keys + "amplitude = 0.01\n")},
        {"impedance.fit_periods",
         axes + damping_of(damping_keys) + impedance_of(impedance_keys + "fit_periods = 3\n")},
        {"damping.omega", axes + damping_of("M_max = 20.0\nomega = 3.0\n") + impedance_of(impedance_keys)},
        {"damping.t_end", axes + damping_of(damping_keys + "t_end = 2.0\n") + impedance_of(impedance_keys)},
        {"damping.M_max", axes + damping_of("M_max = 40.0\nomega = 2.5\n") + impedance_of(impedance_keys)},
        {"impedance disabled", axes + damping_of(damping_keys) + "[impedance]\nenabled = false\n"},
        {"damping disabled", axes + "[damping]\nenabled = false\n" + impedance_of(impedance_keys)},
        {"solver.grid",
         "[axes]\nM = [10.0, 20.0, 40.0]\nL = [2.5, 10.0]\nkappa = [0.5, 1.0]\n[solver]\ngrid = 65\n" +
             damping_of(damping_keys) + impedance_of(impedance_keys)},
    };
}

/// The message of resuming the journal of `table` with config text `text` ("" if it is accepted).
std::string resume_error(const fs::path& table, const std::string& text) {
    try {
        SweepJournal::resume(table, parse_sweep_config(text, "s"));
    } catch (const common::Error& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(SweepImpedance, BothSectionsEnterTheFingerprint) {
    const SweepConfig c = parse_sweep_config(both, "s");
    ASSERT_TRUE(c.damping.enabled);
    ASSERT_TRUE(c.impedance.enabled);
    const auto at_damping = c.effective_toml.find("\n[damping]\n");
    const auto at_impedance = c.effective_toml.find("\n[impedance]\n");
    ASSERT_NE(at_damping, std::string::npos);
    ASSERT_NE(at_impedance, std::string::npos);
    EXPECT_LT(at_damping, at_impedance);
    EXPECT_EQ(c.stiffness_toml, parse_sweep_config(axes, "s").effective_toml);
    // the fingerprint of both sections is neither that of one of them nor of none
    const std::string fp = sweep_fingerprint(c);
    EXPECT_NE(fp, sweep_fingerprint(parse_sweep_config(axes, "s")));
    EXPECT_NE(fp, sweep_fingerprint(parse_sweep_config(axes + damping_of(damping_keys), "s")));
    EXPECT_NE(fp, sweep_fingerprint(parse_sweep_config(axes + impedance_of(impedance_keys), "s")));
    // every changed setting of either section changes it, and to a value of its own
    std::set<std::string> seen{fp};
    for (const auto& [name, text] : changed_variants()) {
        const SweepConfig v = parse_sweep_config(text, "s");
        const std::string f = sweep_fingerprint(v);
        EXPECT_NE(f, fp) << name;
        EXPECT_TRUE(seen.insert(f).second) << name << ": fingerprint equal to another variant's";
        if (name != "solver.grid") {
            EXPECT_EQ(v.stiffness_toml, c.stiffness_toml) << name;
        }
    }
    // a section given with enabled = false is cut: the fingerprint is that of the other section alone
    EXPECT_EQ(sweep_fingerprint(parse_sweep_config(
                  axes + damping_of(damping_keys) + "[impedance]\nenabled = false\nw = [3.0]\n", "s")),
              sweep_fingerprint(parse_sweep_config(axes + damping_of(damping_keys), "s")));
    EXPECT_EQ(sweep_fingerprint(parse_sweep_config(
                  axes + "[damping]\nenabled = false\nomega = 3.0\n" + impedance_of(impedance_keys), "s")),
              sweep_fingerprint(parse_sweep_config(axes + impedance_of(impedance_keys), "s")));
    // the effective text is canonical: key order, section order and default values given explicitly do not
    // matter
    const std::string reordered = axes +
                                  "[impedance]\nM_max = 20.0\nw = [1.0, 2.0]\nkappa = [1.0]\n"
                                  "enabled = true\namplitude = 0.02\nfit_periods = 2\n" +
                                  "[damping]\nomega = 2.5\nenabled = true\nM_max = 20.0\nkappa = [1.0]\n";
    EXPECT_EQ(sweep_fingerprint(parse_sweep_config(reordered, "s")), fp);
    EXPECT_EQ(parse_sweep_config(reordered, "s").effective_toml, c.effective_toml);
}

TEST(SweepImpedance, ResumeWithBothSectionsRefusesAChangedConfig) {
    const fs::path table = fresh("resume_both") / "t.h5";
    { const SweepJournal j = SweepJournal::create(table, parse_sweep_config(both, "s")); }
    EXPECT_EQ(resume_error(table, both), "");
    for (const auto& [name, text] : changed_variants()) {
        const std::string e = resume_error(table, text);
        EXPECT_NE(e.find("--resume"), std::string::npos) << name << ": " << e;
        EXPECT_NE(e.find("different sweep config"), std::string::npos) << name << ": " << e;
    }
    // neither one section alone nor the stiffness-only config may continue it
    for (const std::string& text :
         {axes, axes + damping_of(damping_keys), axes + impedance_of(impedance_keys)})
        EXPECT_NE(resume_error(table, text).find("different sweep config"), std::string::npos) << text;
    EXPECT_THROW(SweepJournal::create(table, parse_sweep_config(both, "s")), common::Error); // it exists
}

/// A table of the config with both sections from synthetic records (no solver runs), written and read back,
/// and the configs of changed_variants().
class SweepBothSections : public ::testing::Test {
protected:
    void SetUp() override {
        for (const CaseSpec& j : enumerate_cases(c)) {
            CaseRecord r;
            r.spec = j;
            r.status = 0;
            r.attempts = 1;
            r.delta_inf = 0.5 + 0.001 * static_cast<double>(j.table_index);
            r.hc = r.hmin = r.pmax = 0.5;
            r.k = 1.0 + 0.01 * static_cast<double>(j.index);
            r.C = 0.1 / (1.0 + static_cast<double>(j.index));
            records.push_back(r);
        }
        // one directory per test: ctest runs the tests of the fixture in parallel processes
        const fs::path path = fresh(std::string("both_sections_") +
                                    ::testing::UnitTest::GetInstance()->current_test_info()->name()) /
                              "t.h5";
        assemble_table(c, records).write(path);
        tab = common::EhlTable::read(path);
        ASSERT_TRUE(tab.damping);
        ASSERT_TRUE(tab.impedance);
        EXPECT_EQ(tab.meta.sweep_config, c.effective_toml);
        for (const auto& [name, text] : changed_variants())
            v.emplace(name, parse_sweep_config(text, "s"));
    }

    const SweepConfig c = parse_sweep_config(both, "s");
    std::vector<CaseRecord> records;
    common::EhlTable tab;
    std::map<std::string, SweepConfig> v;
};

TEST_F(SweepBothSections, StiffnessIsTakenForEveryVariantOfTheOptionalSections) {
    // refused only for other solver settings
    for (const auto& [name, cfg] : v) {
        if (name == "solver.grid") {
            EXPECT_THROW(stiffness_records_from_table(cfg, tab, "t.h5"), common::Error);
            continue;
        }
        const auto s = stiffness_records_from_table(cfg, tab, "t.h5");
        ASSERT_EQ(s.size(), c.stiffness_cases()) << name;
        for (const CaseRecord& r : s)
            EXPECT_EQ(r.delta_inf, records[r.spec.index].delta_inf) << name;
    }
    EXPECT_EQ(stiffness_records_from_table(parse_sweep_config(axes, "s"), tab, "t.h5").size(),
              c.stiffness_cases());
}

TEST_F(SweepBothSections, DampingJobsAreTakenByTheirOwnSettings) {
    // impedance settings do not concern them; a damping run setting does
    EXPECT_EQ(damping_run_settings_difference(c.effective_toml, v.at("impedance.amplitude").effective_toml),
              "");
    EXPECT_EQ(damping_run_settings_difference(c.effective_toml, v.at("impedance.fit_periods").effective_toml),
              "");
    for (const char* name :
         {"impedance.w", "impedance.amplitude", "impedance.fit_periods", "impedance disabled"}) {
        const DampingReuse d = damping_records_from_table(v.at(name), tab, "t.h5");
        EXPECT_EQ(d.not_reused, "") << name;
        EXPECT_EQ(d.records.size(), c.damping_cases.size()) << name;
    }
    EXPECT_EQ(damping_records_from_table(v.at("damping.M_max"), tab, "t.h5").records.size(),
              c.damping_cases.size()); // a selection key: the table's jobs are taken, the new ones computed
    const DampingReuse omega = damping_records_from_table(v.at("damping.omega"), tab, "t.h5");
    EXPECT_TRUE(omega.records.empty());
    EXPECT_NE(omega.not_reused.find("damping.omega"), std::string::npos) << omega.not_reused;
    EXPECT_EQ(omega.not_reused.find("impedance"), std::string::npos) << omega.not_reused;
    const DampingReuse t_end = damping_records_from_table(v.at("damping.t_end"), tab, "t.h5");
    EXPECT_TRUE(t_end.records.empty());
    EXPECT_NE(t_end.not_reused.find("damping.t_end"), std::string::npos) << t_end.not_reused;
}

TEST_F(SweepBothSections, ImpedanceJobsAreTakenByTheirOwnSettings) {
    // damping settings do not concern them; the forced-run settings do
    for (const char* name : {"damping.omega", "damping.t_end", "damping.M_max", "damping disabled"}) {
        const ImpedanceReuse z = impedance_records_from_table(v.at(name), tab, "t.h5");
        EXPECT_EQ(z.not_reused, "") << name;
        ASSERT_EQ(z.records.size(), c.impedance_jobs()) << name;
        for (const CaseRecord& r : z.records) { // job indices differ between the configs: by (case, w)
            const auto it = std::find_if(records.begin(), records.end(), [&](const CaseRecord& a) {
                return a.spec.kind == CaseKind::impedance && a.spec.table_index == r.spec.table_index &&
                       a.spec.w == r.spec.w;
            });
            ASSERT_NE(it, records.end()) << name;
            EXPECT_EQ(r.k, it->k) << name;
            EXPECT_EQ(r.C, it->C) << name;
        }
    }
    EXPECT_EQ(impedance_records_from_table(v.at("impedance.w"), tab, "t.h5").records.size(),
              2u * c.impedance_cases.size()); // w = 0 and 1 are in the table, w = 3 is new
    for (const char* name : {"impedance.amplitude", "impedance.fit_periods"}) {
        const ImpedanceReuse z = impedance_records_from_table(v.at(name), tab, "t.h5");
        EXPECT_TRUE(z.records.empty()) << name;
        EXPECT_NE(z.not_reused.find(name), std::string::npos) << name << ": " << z.not_reused;
        EXPECT_EQ(z.not_reused.find("damping"), std::string::npos) << z.not_reused;
    }
}
