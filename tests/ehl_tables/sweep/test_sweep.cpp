#include "common/core/error.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"
#include "ehl_tables/sweep/sweep_journal.hpp"
#include "ehl_tables/sweep/sweep_runner.hpp"
#include "sweep_test_support.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace ehl;
namespace fs = std::filesystem;

namespace {
const char* tiny = "[axes]\nM = [10.0, 20.0]\nL = [2.5, 10.0]\nkappa = [0.5, 1.0]\n[solver]\ngrid = 33\n";

std::string error_of(const std::string& text) {
    return test::sweep_config_error(text);
}

fs::path fresh(const std::string& name) {
    return test::fresh_directory("ehlb_test_sweep", name);
}
} // namespace

TEST(SweepConfig, AxesAndErrors) {
    const SweepConfig c = parse_sweep_config(
        "[axes]\nM_min = 5.0\nM_max = 2e4\nM_count = 31\nL = [0, 10]\nkappa = [0.05, 0.22, 1]\n", "s");
    ASSERT_EQ(c.M.size(), 31u);
    EXPECT_DOUBLE_EQ(c.M.front(), 5.0);
    EXPECT_DOUBLE_EQ(c.M.back(), 2e4);
    EXPECT_NEAR(c.M[1] / c.M[0], std::pow(4000.0, 1.0 / 30.0), 1e-12);
    EXPECT_EQ(c.cases(), 31u * 2u * 3u);
    EXPECT_EQ(c.solver.grid, 129);
    EXPECT_NE(error_of("[axes]\nM = [1, 2]\nM_count = 3\nL = [1]\nkappa = [1]\n").find("axes.M_count"),
              std::string::npos);
    EXPECT_NE(error_of("[axes]\nL = [1, 1]\nkappa = [1]\n").find("strictly increasing"), std::string::npos);
    EXPECT_NE(error_of("[axes]\nL = [1]\nkappa = [1.2]\n").find("axes.kappa"), std::string::npos);
    EXPECT_NE(error_of("[axes]\nL = [1]\nkappa = [1]\n[solver]\ngrid = 100\n").find("2^k + 1"),
              std::string::npos);
    EXPECT_NE(
        error_of("[axes]\nL = [1]\nkappa = [1]\n[solver]\ngird = 65\n").find("unknown key 'solver.gird'"),
        std::string::npos);
    EXPECT_NE(error_of("[axes]\nkappa = [1]\n").find("missing required key 'axes.L'"), std::string::npos);
    EXPECT_NE(error_of("[axes]\nL = [nan]\nkappa = [1]\n").find("axes.L"), std::string::npos);
}

TEST(SweepRunner, CasesAndSchedule) {
    const SweepConfig c = parse_sweep_config(tiny, "s");
    const auto cases = enumerate_cases(c);
    ASSERT_EQ(cases.size(), 8u);
    EXPECT_EQ(cases[5].ik, 1u);
    EXPECT_EQ(cases[5].iL, 0u);
    EXPECT_EQ(cases[5].iM, 1u);
    EXPECT_DOUBLE_EQ(cases[5].kappa, 1.0);
    const auto order = schedule_order(c, {0, 1, 2, 3, 4, 5, 6, 7});
    EXPECT_EQ(cases[order.front()].iM, 1u); // largest M first
    EXPECT_EQ(cases[order.back()].iM, 0u);
}

TEST(SweepJournal, RecordsRoundTripExactlyAndTornLinesAreIgnored) {
    const SweepConfig c = parse_sweep_config(tiny, "s");
    const fs::path dir = fresh("journal");
    const fs::path table = dir / "t.h5";
    {
        SweepJournal j = SweepJournal::create(table, c);
        j.open_part(0);
        CaseRecord r;
        r.spec = enumerate_cases(c)[3];
        r.status = 0;
        r.delta_inf = 0.1 + 0.2; // not exactly representable: must round-trip bit for bit
        r.hc = 1.0 / 3.0;
        r.reason = "";
        r.attempts = 1;
        j.append(r);
        r.spec = enumerate_cases(c)[4];
        r.status = 2;
        r.reason = "negative \"film\"";
        j.append(r);
    }
    // A torn line as left by SIGKILL mid-write.
    std::ofstream(SweepJournal::directory_for(table) / "part-w1-p1.jsonl") << "{\"i\": 6, \"ik\": 1, \"iL\"";
    EXPECT_THROW(SweepJournal::create(table, c), common::Error);
    const SweepJournal j = SweepJournal::resume(table, c);
    const auto recs = j.read_all();
    ASSERT_EQ(recs.size(), 2u);
    EXPECT_EQ(recs[0].spec.index, 3u);
    EXPECT_EQ(recs[0].delta_inf, 0.1 + 0.2);
    EXPECT_EQ(recs[0].hc, 1.0 / 3.0);
    EXPECT_EQ(recs[1].reason, "negative \"film\"");
    const SweepConfig other = parse_sweep_config(std::string(tiny) + "max_cycles = 7\n", "s");
    EXPECT_THROW(SweepJournal::resume(table, other), common::Error);
    EXPECT_THROW(SweepJournal::resume(dir / "none.h5", c), common::Error);
}

TEST(SweepRunner, RunCaseAndAssemble) {
    const SweepConfig c = parse_sweep_config(tiny, "s");
    const auto cases = enumerate_cases(c);
    const CaseRecord r = run_case(c, cases[0]); // M = 10, L = 2.5, kappa = 0.5 at 33^2
    EXPECT_EQ(r.status, 0) << r.reason;
    EXPECT_GT(r.delta_inf, -2.0);
    EXPECT_LT(r.delta_inf, 1.0);
    EXPECT_GT(r.hc, 0.0);
    // Deterministic: the same case again gives the same numbers.
    const CaseRecord r2 = run_case(c, cases[0]);
    EXPECT_EQ(r.delta_inf, r2.delta_inf);
    const common::EhlTable t = assemble_table(c, {r});
    EXPECT_EQ(t.status[0], 0);
    EXPECT_EQ(t.status[1], -1);
    EXPECT_EQ(t.delta_inf[0], r.delta_inf);
    EXPECT_EQ(t.meta.grid, 33);
    EXPECT_EQ(t.meta.viscosity, "roelands");
    EXPECT_NE(t.meta.sweep_config.find("grid = 33"), std::string::npos);
}
