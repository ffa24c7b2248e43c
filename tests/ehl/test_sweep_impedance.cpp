// The impedance section of the table sweep: [impedance] config keys, the impedance jobs (one per
// (kappa, L, M, w), w = 0 the steady limit), their journal records, the /impedance/* part of the assembled
// table and its interpolation (common/table_impedance). The forced runs themselves: test_contact_impedance.
#include "common/contact_law.hpp"
#include "common/error.hpp"
#include "common/table_impedance.hpp"
#include "common/table_schema.hpp"
#include "ehl_tables/contact_impedance.hpp"
#include "ehl_tables/sweep_config.hpp"
#include "ehl_tables/sweep_journal.hpp"
#include "ehl_tables/sweep_runner.hpp"
#include "sweep_test_support.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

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
    // --impedance-from: the finished table's jobs are reused by (case, w); other forced-run settings: none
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

    EXPECT_FALSE(f.covers(20.0, 12.0, 1.0)); // outside the L axis
    EXPECT_THROW(f.evaluate(20.0, 12.0, 1.0, 1.0), common::Error);
}
