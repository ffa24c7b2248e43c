// The damping section of the table sweep: [damping] config keys, damping jobs, their journal
// records and the /damping/* part of the assembled table. (The transient runs themselves:
// test_ehl_transient.)
#include "common/core/error.hpp"
#include "common/physics/contact_law.hpp"
#include "common/table/table_interpolator.hpp"
#include "common/table/table_schema.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"
#include "ehl_tables/sweep/sweep_journal.hpp"
#include "ehl_tables/sweep/sweep_runner.hpp"
#include "sweep_test_support.hpp"

#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>

using namespace ehl;
namespace fs = std::filesystem;

namespace {
const std::string axes =
    "[axes]\nM = [10.0, 20.0, 40.0]\nL = [2.5, 10.0]\nkappa = [0.5, 1.0]\n[solver]\ngrid = 33\n";

std::string error_of(const std::string& text) {
    return test::sweep_config_error(text);
}
} // namespace

TEST(SweepDamping, DisabledSectionKeepsTheStiffnessOnlyConfig) {
    const SweepConfig c = parse_sweep_config(axes, "s");
    EXPECT_FALSE(c.damping.enabled);
    EXPECT_EQ(c.cases(), c.stiffness_cases());
    EXPECT_EQ(c.effective_toml.find("[damping]"), std::string::npos);
    // keys given with enabled = false change nothing, not even the fingerprint
    const SweepConfig d = parse_sweep_config(axes + "[damping]\nenabled = false\nomega = 2.5\n", "s");
    EXPECT_EQ(sweep_fingerprint(c), sweep_fingerprint(d));
    EXPECT_EQ(c.effective_toml.back(), '\n');
}

TEST(SweepDamping, JobsAndErrors) {
    const SweepConfig c = parse_sweep_config(
        axes + "[damping]\nenabled = true\nkappa = [1.0]\nM_max = 20.0\nomega = 2.5\n", "s");
    ASSERT_TRUE(c.damping.enabled);
    EXPECT_DOUBLE_EQ(c.damping.omega, 2.5);
    ASSERT_EQ(c.damping_cases.size(), 4u); // kappa = 1: 2 L x M in {10, 20}
    EXPECT_EQ(c.cases(), 12u + 4u);
    EXPECT_NE(c.effective_toml.find("[damping]"), std::string::npos);
    EXPECT_NE(sweep_fingerprint(c), sweep_fingerprint(parse_sweep_config(axes, "s")));
    const auto jobs = enumerate_cases(c);
    ASSERT_EQ(jobs.size(), 16u);
    for (std::size_t i = 0; i < 12; ++i) {
        EXPECT_EQ(jobs[i].kind, CaseKind::stiffness);
        EXPECT_EQ(jobs[i].table_index, i);
    }
    const CaseSpec& j = jobs[13]; // second damping job: kappa = 1, L = 2.5, M = 20
    EXPECT_EQ(j.kind, CaseKind::damping);
    EXPECT_EQ(j.index, 13u);
    EXPECT_EQ(j.ik, 1u);
    EXPECT_EQ(j.iL, 0u);
    EXPECT_EQ(j.iM, 1u);
    EXPECT_DOUBLE_EQ(j.M, 20.0);
    EXPECT_DOUBLE_EQ(j.kappa, 1.0);
    EXPECT_EQ(j.table_index, (1u * 2u + 0u) * 3u + 1u);
    std::vector<std::size_t> all(16);
    for (std::size_t i = 0; i < 16; ++i)
        all[i] = i;
    const auto order = schedule_order(c, all);
    for (std::size_t k = 0; k < 4; ++k)
        EXPECT_EQ(jobs[order[k]].kind, CaseKind::damping) << k;

    const std::string on = axes + "[damping]\nenabled = true\n";
    EXPECT_NE(error_of(on + "kappa = [0.22]\n").find("damping.kappa"), std::string::npos);
    EXPECT_NE(error_of(on + "coarse_grid = 33\n").find("damping.coarse_grid"), std::string::npos);
    EXPECT_NE(error_of(on + "grid = 100\n").find("damping.grid"), std::string::npos);
    EXPECT_NE(error_of(on + "M_min = 100.0\n").find("damping.enabled"), std::string::npos);
    EXPECT_NE(error_of(on + "omega = -1.0\n").find("damping.omega"), std::string::npos);
    EXPECT_NE(error_of(on + "dt_ratio = 1.5\n").find("damping.dt_ratio"), std::string::npos);
    EXPECT_NE(error_of(on + "omgea = 2.0\n").find("unknown key 'damping.omgea'"), std::string::npos);
}

TEST(SweepDamping, LMinPerKappaSelectsOnlyThoseJobs) {
    const std::string on = axes + "[damping]\nenabled = true\nkappa = [0.5, 1.0]\n";
    const SweepConfig all = parse_sweep_config(on, "s");
    EXPECT_EQ(all.damping_cases.size(), 12u); // 2 kappa x 2 L x 3 M
    // kappa = 0.5 only at L = 10 (its L = 2.5 line skipped), kappa = 1 on both L
    const SweepConfig some = parse_sweep_config(on + "L_min = [5.0, 0.0]\n", "s");
    ASSERT_EQ(some.damping_cases.size(), 9u);
    for (std::size_t ti : some.damping_cases) {
        const std::size_t ik = ti / 6, iL = (ti % 6) / 3;
        EXPECT_TRUE(ik == 1 || iL == 1) << ti;
    }
    EXPECT_EQ(parse_sweep_config(on + "L_min = [5.0]\n", "s").damping_cases.size(), 6u); // one for all
    EXPECT_NE(error_of(on + "L_min = [0.0, 1.0, 2.0]\n").find("damping.L_min"), std::string::npos);
    EXPECT_NE(error_of(on + "L_min = [-1.0]\n").find("damping.L_min"), std::string::npos);
    EXPECT_NE(error_of(on + "L_min = [20.0]\n").find("damping.enabled"), std::string::npos); // no job left
    // the selection is not a run setting: tables made with other L_min share their damping jobs
    EXPECT_EQ(damping_run_settings_difference(all.effective_toml, some.effective_toml), "");
}

TEST(SweepDamping, JournalRecordsRoundTripAndAssemble) {
    const SweepConfig c = parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [1.0]\n", "s");
    const auto jobs = enumerate_cases(c);
    CaseRecord r;
    r.spec = jobs[12 + 2]; // kappa = 1, L = 2.5, M = 40
    r.status = static_cast<std::int32_t>(common::table::CaseStatus::flagged);
    r.C = 0.1 + 0.2;
    r.numerical_error = 1.0 / 3.0;
    r.time_part = 1e-4 / 3.0;
    r.space_part = -2.0 / 7.0;
    r.fit_rms = 1.0 / 9.0;
    r.space_grid = 257;
    r.reason = "estimated numerical part exceeds 20 %";
    r.attempts = 1;
    CaseRecord b;
    ASSERT_TRUE(from_json_line(to_json_line(r), b));
    EXPECT_EQ(b.spec.kind, CaseKind::damping);
    EXPECT_EQ(b.spec.index, r.spec.index);
    EXPECT_EQ(b.spec.table_index, r.spec.table_index);
    EXPECT_EQ(b.C, r.C);
    EXPECT_EQ(b.numerical_error, r.numerical_error);
    EXPECT_EQ(b.time_part, r.time_part);
    EXPECT_EQ(b.space_part, r.space_part);
    EXPECT_EQ(b.fit_rms, r.fit_rms);
    EXPECT_EQ(b.space_grid, 257);
    EXPECT_EQ(b.reason, r.reason);
    // a damping line of an earlier journal (no space_grid) reads back with 0
    std::string old = to_json_line(r);
    old.erase(old.find(",\"space_grid\":257"), std::string(",\"space_grid\":257").size());
    ASSERT_TRUE(from_json_line(old, b));
    EXPECT_EQ(b.space_grid, 0);
    // a stiffness line has no damping keys (the format of earlier journals) and reads back as stiffness
    CaseRecord s;
    s.spec = jobs[3];
    s.status = 0;
    s.delta_inf = 0.5;
    const std::string line = to_json_line(s);
    EXPECT_EQ(line.find("kind"), std::string::npos);
    CaseRecord sb;
    ASSERT_TRUE(from_json_line(line, sb));
    EXPECT_EQ(sb.spec.kind, CaseKind::stiffness);
    EXPECT_EQ(sb.spec.table_index, 3u);
    // an unknown kind is not a record
    std::string bad = to_json_line(r);
    bad.replace(bad.find("\"damping\""), 9, "\"dampinx\"");
    EXPECT_FALSE(from_json_line(bad, sb));

    const common::EhlTable t = assemble_table(c, {s, r});
    ASSERT_TRUE(t.damping.has_value());
    EXPECT_DOUBLE_EQ(t.damping->omega, c.damping.omega);
    const std::size_t i = r.spec.table_index;
    EXPECT_EQ(t.damping->C[i], r.C);
    EXPECT_EQ(t.damping->numerical_error[i], r.numerical_error);
    EXPECT_EQ(t.damping->fit_rms[i], r.fit_rms);
    EXPECT_EQ(t.damping->status[i], r.status);
    EXPECT_EQ(t.damping->estimate_grid[i], 257);
    EXPECT_EQ(t.damping->status[0], -1);
    EXPECT_EQ(t.status[3], 0);
    EXPECT_EQ(t.status[i], -1); // the stiffness case of that entry was not in the records
    EXPECT_NE(t.meta.failures.find("damping: M = 40"), std::string::npos);
    // write and read back through the schema
    const fs::path dir = fs::temp_directory_path() / "ehlb_test_sweep_damping";
    fs::create_directories(dir);
    t.write(dir / "t.h5");
    const common::EhlTable u = common::EhlTable::read(dir / "t.h5");
    ASSERT_TRUE(u.damping.has_value());
    EXPECT_EQ(u.damping->C[i], r.C);
    EXPECT_EQ(u.damping->status[i], r.status);
    fs::remove_all(dir);
}

TEST(SweepDamping, TableFieldUsesOnlyValidDampingValues) {
    // the bearing side interpolates /damping/C where status == 0 (table_contact_law.hpp) and falls back to
    // eq 11 elsewhere: a damping section computed for kappa = 1 only must cover kappa = 1 and nothing else,
    // and a flagged value must not be used
    const SweepConfig c = parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [1.0]\n", "s");
    std::vector<CaseRecord> recs;
    for (const CaseSpec& j : enumerate_cases(c)) {
        CaseRecord r;
        r.spec = j;
        r.status = 0;
        r.delta_inf = 0.5;
        r.hc = r.hmin = 0.1;
        r.pmax = 1.0;
        if (j.kind == CaseKind::damping) {
            r.C = 0.98 * std::pow(j.M, -0.83 - j.L / 125.0);
            r.numerical_error = 0.01 * r.C;
            if (j.iM == 1 && j.iL == 1) {
                r.status = static_cast<std::int32_t>(common::table::CaseStatus::flagged);
                r.C *= 10.0; // a flagged value that would show if it were used
            }
        }
        recs.push_back(r);
    }
    const common::EhlTable t = assemble_table(c, recs);
    const common::TableField C(t, t.damping->C, t.damping->status, common::TableField::Kind::power,
                               "damping C");
    EXPECT_TRUE(C.covers(20.0, 2.5, 1.0));
    EXPECT_NEAR(C.evaluate(20.0, 2.5, 1.0).value, 0.98 * std::pow(20.0, -0.83 - 2.5 / 125.0), 1e-12);
    EXPECT_TRUE(C.covers(15.0, 2.5, 1.0));
    EXPECT_FALSE(C.covers(20.0, 2.5, 0.5));  // not computed
    EXPECT_FALSE(C.covers(20.0, 2.5, 0.75)); // stencil needs kappa = 0.5
    // the flagged interior node M = 20 of the L = 10 line is bridged by its valid neighbours (a single gap,
    // marked contact_flag_table_gap); its own value is never used: the power law through M = 10, 40 is exact
    ASSERT_TRUE(C.covers(20.0, 10.0, 1.0));
    const common::TableSample g = C.evaluate(20.0, 10.0, 1.0);
    EXPECT_NEAR(g.value, 0.98 * std::pow(20.0, -0.83 - 10.0 / 125.0), 1e-9);
    EXPECT_NE(g.flags & common::contact_flag_table_gap, 0u);
    EXPECT_EQ(C.evaluate(20.0, 2.5, 1.0).flags & common::contact_flag_table_gap, 0u);
}

TEST(SweepDamping, StiffnessFromAFinishedTableIsReproducedExactly) {
    // `ehl_tables sweep --stiffness-from`: a damping run reuses a finished stiffness table; the stiffness
    // section (values, status, failure reasons) of the combined table equals the original one
    const SweepConfig plain = parse_sweep_config(axes, "s");
    std::vector<CaseRecord> recs;
    for (const CaseSpec& j : enumerate_cases(plain)) {
        CaseRecord r;
        r.spec = j;
        r.status =
            j.table_index % 5 == 3 ? static_cast<std::int32_t>(common::table::CaseStatus::max_cycles) : 0;
        r.reason = r.status ? "stagnated (case " + std::to_string(j.table_index) + ")" : "";
        r.delta_inf = 0.1 + 1e-3 * j.table_index;
        r.hc = 0.2 + 1e-3 * j.table_index;
        r.hmin = 0.15;
        r.pmax = 1.1;
        r.residual = 1e-6 * (1 + j.table_index);
        r.wall_s = 0.5 * j.table_index;
        recs.push_back(r);
    }
    const common::EhlTable original = assemble_table(plain, recs);
    const SweepConfig with_damping =
        parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [1.0]\n", "s");
    const std::vector<CaseRecord> seed = stiffness_records_from_table(with_damping, original, "t.h5");
    ASSERT_EQ(seed.size(), original.size());
    const common::EhlTable combined = assemble_table(with_damping, seed);
    EXPECT_EQ(combined.delta_inf, original.delta_inf);
    EXPECT_EQ(combined.hc, original.hc);
    EXPECT_EQ(combined.residual, original.residual);
    EXPECT_EQ(combined.wall_s, original.wall_s);
    EXPECT_EQ(combined.status, original.status);
    EXPECT_EQ(combined.meta.failures, original.meta.failures);
    EXPECT_NE(original.meta.failures.find("stagnated (case 3)"), std::string::npos);
    // a table that already has a damping section seeds a new damping run (other damping settings) too
    const SweepConfig redo =
        parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [1.0]\nrefine_estimate = false\n", "s");
    const std::vector<CaseRecord> again = stiffness_records_from_table(redo, combined, "combined.h5");
    EXPECT_EQ(assemble_table(redo, again).delta_inf, original.delta_inf);
    // a table made with other solver settings is refused, naming the option and the file
    const SweepConfig other = parse_sweep_config(
        "[axes]\nM = [10.0, 20.0, 40.0]\nL = [2.5, 10.0]\nkappa = [0.5, 1.0]\n[solver]\ngrid = 65\n"
        "[damping]\nenabled = true\n",
        "s");
    try {
        stiffness_records_from_table(other, original, "t.h5");
        FAIL() << "a table of another grid was accepted";
    } catch (const common::Error& e) {
        EXPECT_NE(std::string(e.what()).find("--stiffness-from t.h5"), std::string::npos) << e.what();
    }
}

namespace {
/// Records of every job of `cfg` without solver runs; the damping job at (iM 0, iL 1) failed with a reason.
std::vector<CaseRecord> synthetic_records(const SweepConfig& cfg) {
    std::vector<CaseRecord> recs;
    for (const CaseSpec& j : enumerate_cases(cfg)) {
        CaseRecord r;
        r.spec = j;
        r.status = 0;
        r.delta_inf = 0.5;
        r.hc = r.hmin = 0.1;
        r.pmax = 1.0;
        if (j.kind == CaseKind::damping) {
            r.C = 0.01 + 1e-4 * j.table_index;
            r.numerical_error = 0.05 * r.C;
            r.fit_rms = 1e-3;
            r.space_grid = j.iM == 2 ? 129 : 33;
            if (j.iM == 0 && j.iL == 1) {
                r.status = static_cast<std::int32_t>(common::table::CaseStatus::max_cycles);
                r.reason = "step 12 stalled";
            }
        }
        recs.push_back(r);
    }
    return recs;
}
} // namespace

TEST(SweepDamping, DampingFromATableReusesOnlyMatchingJobs) {
    // `ehl_tables sweep --damping-from`: a sweep that adds kappa values to a damping section takes the jobs
    // the table holds (values, status, failure reasons exactly) and computes only the new ones; a table whose
    // damping runs used other settings gives none, naming the differing key
    const SweepConfig one = parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [1.0]\n", "s");
    const std::vector<CaseRecord> recs = synthetic_records(one);
    const common::EhlTable original = assemble_table(one, recs);
    const SweepConfig two = parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [0.5, 1.0]\n", "s");
    const DampingReuse reuse = damping_records_from_table(two, original, "t.h5");
    EXPECT_EQ(reuse.not_reused, "");
    ASSERT_EQ(reuse.records.size(), one.damping_cases.size());
    ASSERT_EQ(two.damping_cases.size(), 2 * one.damping_cases.size());
    std::vector<CaseRecord> seed = stiffness_records_from_table(two, original, "t.h5");
    std::size_t new_jobs = 0;
    for (const CaseSpec& j : enumerate_cases(two)) { // the jobs the sweep would still run: kappa = 0.5
        if (j.kind != CaseKind::damping) continue;
        bool reused = false;
        for (const CaseRecord& r : reuse.records)
            reused = reused || r.spec.index == j.index;
        if (reused) continue;
        EXPECT_EQ(j.kappa, 0.5);
        CaseRecord r;
        r.spec = j;
        r.status = 0;
        r.C = 0.02;
        seed.push_back(r);
        ++new_jobs;
    }
    EXPECT_EQ(new_jobs, one.damping_cases.size());
    seed.insert(seed.end(), reuse.records.begin(), reuse.records.end());
    const common::EhlTable combined = assemble_table(two, seed);
    ASSERT_TRUE(combined.damping.has_value());
    const std::size_t half = combined.size() / 2; // kappa = 1 is the second half (kappa slowest)
    for (std::size_t i = half; i < combined.size(); ++i) {
        EXPECT_EQ(combined.damping->C[i], original.damping->C[i]);
        EXPECT_EQ(combined.damping->status[i], original.damping->status[i]);
        EXPECT_EQ(combined.damping->numerical_error[i], original.damping->numerical_error[i]);
        EXPECT_EQ(combined.damping->fit_rms[i], original.damping->fit_rms[i]);
        EXPECT_EQ(combined.damping->estimate_grid[i], original.damping->estimate_grid[i]);
    }
    for (std::size_t i = 0; i < half; ++i)
        EXPECT_EQ(combined.damping->C[i], combined.damping->status[i] == 0 ? 0.02 : 0.0);
    EXPECT_EQ(combined.meta.failures, original.meta.failures); // the damping failure line with its reason
    EXPECT_NE(original.meta.failures.find("damping: "), std::string::npos);
    EXPECT_NE(original.meta.failures.find("step 12 stalled"), std::string::npos);
    // other run settings: nothing reused, the key named
    const SweepConfig other =
        parse_sweep_config(axes + "[damping]\nenabled = true\nkappa = [0.5, 1.0]\nlift = 0.02\n", "s");
    const DampingReuse none = damping_records_from_table(other, original, "t.h5");
    EXPECT_TRUE(none.records.empty());
    EXPECT_NE(none.not_reused.find("damping.lift"), std::string::npos) << none.not_reused;
    // a table without damping gives none; one of other solver settings is refused
    const DampingReuse empty =
        damping_records_from_table(two, assemble_table(parse_sweep_config(axes, "s"), {}), "p.h5");
    EXPECT_TRUE(empty.records.empty());
    EXPECT_FALSE(empty.not_reused.empty());
    std::string axes65 = axes;
    axes65.replace(axes65.find("grid = 33"), 9, "grid = 65");
    const SweepConfig grid65 = parse_sweep_config(axes65 + "[damping]\nenabled = true\n", "s");
    EXPECT_THROW(damping_records_from_table(grid65, original, "t.h5"), common::Error);
    // and so is a config without damping
    EXPECT_THROW(damping_records_from_table(parse_sweep_config(axes, "s"), original, "t.h5"), common::Error);
}
