#include "common/core/error.hpp"
#include "common/io/hdf5_file.hpp"
#include "common/io/output.hpp"
#include "common/physics/contact_law.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/physics/ehl_spring.hpp"
#include "common/physics/moes.hpp"
#include "common/table/ehl_table.hpp"
#include "common/table/interpolation.hpp"
#include "common/table/table_contact_law.hpp"
#include "common/table/table_impedance.hpp"
#include "common/table/table_interpolator.hpp"
#include "common/table/table_seal.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

using namespace common;
namespace fs = std::filesystem;

namespace {

std::vector<double> logspace(double a, double b, int n) {
    std::vector<double> v;
    for (int i = 0; i < n; ++i)
        v.push_back(a * std::pow(b / a, static_cast<double>(i) / (n - 1)));
    return v;
}

/// A table filled from the paper's fits (an analytic stand-in for solver output).
EhlTable fit_table(int nM = 31) {
    EhlTable t(logspace(5, 2e4, nM), {0, 1, 2.5, 5, 7.5, 10, 15, 20, 25}, logspace(0.05, 1.0, 7));
    for (std::size_t ik = 0; ik < t.kappa().size(); ++ik)
        for (std::size_t iL = 0; iL < t.L().size(); ++iL)
            for (std::size_t iM = 0; iM < t.M().size(); ++iM) {
                const std::size_t i = t.index(ik, iL, iM);
                t.delta_inf[i] = delta_inf_fit(t.M()[iM], t.L()[iL], t.kappa()[ik], MRange::power_law).value;
                t.hc[i] = 1.0 - t.delta_inf[i];
                t.hmin[i] = 0.7 * t.hc[i];
                t.pmax[i] = 1.1;
                t.status[i] = 0;
            }
    t.meta.grid = 129;
    t.meta.viscosity = "roelands";
    t.meta.density = "dowson-higginson";
    t.meta.z = 0.67;
    t.meta.p0 = 1.96e8;
    t.meta.alpha_ref = 1e-8;
    t.meta.sweep_config = "[axes]\n";
    return t;
}

/// A smooth stand-in for solver output: the eq 6 form with a smooth kappa dependence,
/// Delta = 1 - p(L) kappa^-0.7 M^q(L).
double smooth_delta(double M, double L, double kappa, double* dlnM = nullptr) {
    const PowerLaw pl = delta_inf_fit_kappa_1(L);
    const double pm = pl.p * std::pow(kappa, -0.7) * std::pow(M, pl.q);
    if (dlnM) *dlnM = -pl.q * pm;
    return 1.0 - pm;
}

EhlTable smooth_table(int nM = 31) {
    EhlTable t = fit_table(nM);
    for (std::size_t ik = 0; ik < t.kappa().size(); ++ik)
        for (std::size_t iL = 0; iL < t.L().size(); ++iL)
            for (std::size_t iM = 0; iM < t.M().size(); ++iM)
                t.delta_inf[t.index(ik, iL, iM)] = smooth_delta(t.M()[iM], t.L()[iL], t.kappa()[ik]);
    return t;
}

fs::path temp(const std::string& name) {
    const fs::path d = fs::temp_directory_path() / "ehlb_test_table";
    fs::create_directories(d);
    return d / name;
}

} // namespace

TEST(Interpolation, HermiteWeightsReproduceCubicsAndAreC1) {
    const std::vector<double> x{0.0, 0.7, 1.5, 3.0, 3.4, 5.0};
    // Three-point slopes are exact for quadratics, so the Hermite interpolant reproduces them.
    auto f = [](double t) { return 1.0 - 2.0 * t + 0.5 * t * t; };
    std::vector<double> y;
    for (double t : x)
        y.push_back(f(t));
    for (double t = 0.0; t <= 5.0; t += 0.173) {
        const HermiteWeights w = hermite_weights(x, t);
        double v = 0.0, sum = 0.0;
        for (int k = 0; k < w.count; ++k) {
            v += w.w[k] * y[w.first + k];
            sum += w.w[k];
        }
        EXPECT_NEAR(v, f(t), 1e-12) << t;
        EXPECT_NEAR(sum, 1.0, 1e-12);
    }
}

TEST(Interpolation, PchipIsMonotone) {
    const std::vector<double> x{0, 1, 2, 3, 4, 5};
    const std::vector<double> y{0, 0.1, 0.11, 0.9, 0.95, 1.0};
    std::vector<double> d(6);
    pchip_slopes(x, y, d);
    double prev = -1.0;
    for (double t = 0.0; t <= 5.0; t += 0.01) {
        const int j = find_interval(x, t);
        const double v = hermite_segment(x[j], x[j + 1], y[j], y[j + 1], d[j], d[j + 1], t).value;
        EXPECT_GE(v, prev - 1e-15);
        prev = v;
    }
}

TEST(EhlTable, SchemaRoundTrip) {
    EhlTable t = fit_table(8);
    t.status[3] = 2;
    t.delta_inf[3] = NAN; // a failed case may hold garbage: written as 0 with its status
    TableDamping d;
    d.omega = 5.13;
    d.C.assign(t.size(), 0.01);
    d.status.assign(t.size(), 0);
    d.numerical_error.assign(t.size(), 1e-4);
    d.fit_rms.assign(t.size(), 1e-3);
    d.estimate_grid.assign(t.size(), 65);
    d.estimate_grid[7] = 257;
    t.damping = d;
    const fs::path p = temp("roundtrip.h5");
    t.write(p);
    EXPECT_FALSE(fs::exists(temporary_path_for(p)));
    const EhlTable r = EhlTable::read(p);
    EXPECT_EQ(r.M(), t.M());
    EXPECT_EQ(r.L(), t.L());
    EXPECT_EQ(r.kappa(), t.kappa());
    EXPECT_EQ(r.status, t.status);
    EXPECT_EQ(r.delta_inf[3], 0.0);
    EXPECT_DOUBLE_EQ(r.delta_inf[10], t.delta_inf[10]);
    EXPECT_EQ(r.meta.grid, 129);
    EXPECT_EQ(r.meta.viscosity, "roelands");
    EXPECT_DOUBLE_EQ(r.meta.alpha_ref, 1e-8);
    ASSERT_TRUE(r.damping.has_value());
    EXPECT_DOUBLE_EQ(r.damping->omega, 5.13);
    EXPECT_EQ(r.damping->estimate_grid, d.estimate_grid);
    EXPECT_EQ(r.converged_count(), t.size() - 1);
}

TEST(EhlTable, RefusesNonFiniteConvergedValues) {
    EhlTable t = fit_table(6);
    t.delta_inf[5] = NAN;
    const fs::path p = temp("nan.h5");
    fs::remove(p);
    EXPECT_THROW(t.write(p), Error);
    EXPECT_FALSE(fs::exists(p));
}

TEST(EhlTable, ForeignAndCorruptFilesGiveClearErrors) {
    auto message = [](const fs::path& p) {
        try {
            EhlTable::read(p);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    // an HDF5 file without the seal (foreign or older), then the same sealed: the format check
    const fs::path foreign = temp("foreign.h5");
    {
        h5::File f = h5::File::create(foreign);
        f.write("/x", std::vector<double>{1.0});
    }
    EXPECT_NE(message(foreign).find("no integrity seal"), std::string::npos) << message(foreign);
    {
        h5::File f = h5::File::create(foreign, table::seal_block);
        f.write("/x", std::vector<double>{1.0});
    }
    seal_table_file(foreign);
    EXPECT_NE(message(foreign).find("not an EHL contact table"), std::string::npos) << message(foreign);
    // a table changed behind the writer's back is refused by the seal; resealed, by the version check
    const fs::path p = temp("version.h5");
    fit_table(6).write(p);
    {
        h5::File f = h5::File::open(p, h5::File::Mode::read_write);
        f.set_attribute("/", table::attr_schema_version, std::int64_t{99});
    }
    EXPECT_NE(message(p).find("does not match its integrity seal"), std::string::npos) << message(p);
    seal_table_file(p);
    EXPECT_NE(message(p).find("schema_version = 99 is not supported"), std::string::npos) << message(p);
    // truncated, and one flipped byte in the data
    const fs::path cut = temp("cut.h5");
    fit_table(6).write(cut);
    const auto size = fs::file_size(cut);
    fs::resize_file(cut, size / 2);
    EXPECT_NE(message(cut).find("truncated"), std::string::npos) << message(cut);
    const fs::path flip = temp("flip.h5");
    fit_table(6).write(flip);
    {
        std::fstream f(flip, std::ios::binary | std::ios::in | std::ios::out);
        f.seekg(static_cast<std::streamoff>(size - 100));
        const char c = static_cast<char>(f.get());
        f.seekp(static_cast<std::streamoff>(size - 100));
        f.put(static_cast<char>(c ^ 0x10));
    }
    EXPECT_NE(message(flip).find("does not match its integrity seal"), std::string::npos) << message(flip);
}

TEST(TableField, ExactAtNodesAndAccurateBetween) {
    const EhlTable t = smooth_table(31);
    const TableField f(t, t.delta_inf, t.status, TableField::Kind::approach, "delta_inf");
    for (std::size_t ik = 0; ik < t.kappa().size(); ik += 3)
        for (std::size_t iL = 0; iL < t.L().size(); iL += 2)
            for (std::size_t iM = 0; iM < t.M().size(); iM += 5)
                EXPECT_NEAR(f.evaluate(t.M()[iM], t.L()[iL], t.kappa()[ik]).value,
                            t.delta_inf[t.index(ik, iL, iM)], 1e-13);
    // Between nodes against the smooth function the table was made from (Delta from -7 to 1):
    // relative error of the film-like part 1 - Delta, and absolute error where Delta > 0.
    double worst_rel = 0.0, worst_abs = 0.0;
    for (double kappa : {0.07, 0.1, 0.15, 0.3, 0.6}) {
        for (double L : {0.5, 3.3, 8.0, 12.2, 17.0}) {
            for (double M = 6.0; M < 1.9e4; M *= 1.37) {
                const double ref = smooth_delta(M, L, kappa);
                const double err = std::fabs(f.evaluate(M, L, kappa).value - ref);
                worst_rel = std::max(worst_rel, err / (1.0 - ref));
                if (ref > 0.0) worst_abs = std::max(worst_abs, err);
            }
        }
    }
    // Target: within 0.005 of the underlying solution between nodes. Measured: 0.0028 abs,
    // 0.8 % of 1 - Delta (L-interpolation of q(L) near L = 0, amplified by ln M at the top of the table).
    EXPECT_LT(worst_rel, 0.01);
    EXPECT_LT(worst_abs, 0.005);
}

TEST(TableField, C1AndMonotoneInM) {
    const EhlTable t = fit_table(31);
    const TableField f(t, t.delta_inf, t.status, TableField::Kind::approach, "delta_inf");
    double prev = -1e300;
    for (double M = 1.0; M < 1e6; M *= 1.01) {
        const TableSample s = f.evaluate(M, 7.0, 0.12);
        EXPECT_GT(s.value, prev);
        prev = s.value;
        const double h = 1e-6;
        const double fd =
            (f.evaluate(M * std::exp(h), 7.0, 0.12).value - f.evaluate(M * std::exp(-h), 7.0, 0.12).value) /
            (2 * h);
        EXPECT_NEAR(s.dlnM, fd, 1e-5 * std::fabs(fd) + 1e-9) << M;
    }
    // Beyond the table: power-law tails, flagged.
    EXPECT_TRUE(f.evaluate(1e6, 7.0, 0.12).flags & contact_flag_M_above_fit);
    EXPECT_TRUE(f.evaluate(2.0, 7.0, 0.12).flags & contact_flag_M_below_fit);
    EXPECT_NEAR(f.evaluate(1e12, 7.0, 0.12).value, 1.0, 1e-5);
}

TEST(TableField, RangeErrorsAndFailedCases) {
    EhlTable t = fit_table(12);
    EXPECT_THROW(TableField(t, t.delta_inf, t.status, TableField::Kind::approach, "d").evaluate(100, 30, 0.5),
                 Error);
    EXPECT_THROW(TableField(t, t.delta_inf, t.status, TableField::Kind::approach, "d").evaluate(100, 5, 0.03),
                 Error);
    TableRangePolicy clamp;
    clamp.clamp_L = true;
    const TableField fc(t, t.delta_inf, t.status, TableField::Kind::approach, "d", clamp);
    EXPECT_NEAR(fc.evaluate(100, 30, 0.5).value, fc.evaluate(100, 25, 0.5).value, 1e-15);
    // A failed case is never used: a single one is bridged by its neighbours (flagged), two in a row
    // are an error.
    const std::size_t bad = t.index(6, 5, 6);
    t.status[bad] = 2;
    t.delta_inf[bad] = -99.0;
    const TableField fb(t, t.delta_inf, t.status, TableField::Kind::approach, "d");
    const double Mbad = std::sqrt(t.M()[6] * t.M()[7]);
    const TableSample sb = fb.evaluate(Mbad, t.L()[5], 1.0);
    EXPECT_TRUE(sb.flags & contact_flag_table_gap);
    EXPECT_NEAR(sb.value, delta_inf_fit(Mbad, t.L()[5], 1.0).value, 1e-9); // power-law data: exact in ln(1-D)
    EXPECT_TRUE(fb.covers(t.M()[2], t.L()[5], 1.0));
    t.status[t.index(6, 5, 7)] = 2;
    const TableField fb2(t, t.delta_inf, t.status, TableField::Kind::approach, "d");
    EXPECT_THROW(fb2.evaluate(Mbad, t.L()[5], 1.0), Error);
    EXPECT_FALSE(fb2.covers(Mbad, t.L()[5], 1.0));
    // Failed cases at the top of a line: the tail starts at the last valid case (flagged).
    EhlTable u = fit_table(12);
    for (std::size_t iM = 9; iM < 12; ++iM)
        u.status[u.index(6, 5, iM)] = 1;
    const TableField fu(u, u.delta_inf, u.status, TableField::Kind::approach, "d");
    const double Mtop = u.M()[10];
    const TableSample st = fu.evaluate(Mtop, u.L()[5], 1.0);
    EXPECT_TRUE(st.flags & contact_flag_M_above_fit);
    EXPECT_NEAR(st.value, delta_inf_fit(Mtop, u.L()[5], 1.0, MRange::power_law).value,
                1e-12); // eq 6 is a power law: exact tail
}

TEST(TableField, PartialStencilNeedsOnlyTheBracketingLines) {
    // Damping-like field ln C = a + b L + c L^2 + s ln M - ln kappa + 0.3 (ln kappa)^2, valid only at
    // kappa = 0.15, 0.22 (axis 0.05 .. 1) and L >= 5 (axis 0 .. 25).
    EhlTable t(logspace(20, 600, 13), {0, 1, 2.5, 5, 7.5, 10, 15, 20, 25},
               {0.05, 0.11, 0.15, 0.22, 0.4, 1.0});
    auto lnC = [](double M, double L, double k) {
        return -0.5 - 0.05 * L + 0.002 * L * L - 0.85 * std::log(M) - std::log(k) +
               0.3 * std::pow(std::log(k), 2);
    };
    std::vector<double> C(t.size());
    std::vector<std::int32_t> full(t.size(), 0), part(t.size(), 3);
    for (std::size_t ik = 0; ik < t.kappa().size(); ++ik)
        for (std::size_t iL = 0; iL < t.L().size(); ++iL)
            for (std::size_t iM = 0; iM < t.M().size(); ++iM) {
                const std::size_t i = t.index(ik, iL, iM);
                C[i] = std::exp(lnC(t.M()[iM], t.L()[iL], t.kappa()[ik]));
                const double k = t.kappa()[ik];
                if ((k == 0.15 || k == 0.22) && t.L()[iL] >= 5.0) part[i] = 0;
            }
    TableRangePolicy partial;
    partial.partial_stencil = true;
    const TableField strict(t, C, full, TableField::Kind::power, "C");
    const TableField all(t, C, full, TableField::Kind::power, "C", partial);
    const TableField some(t, C, part, TableField::Kind::power, "C", partial);
    // Where every line is valid the partial stencil is the full one.
    for (double L : {0.3, 4.0, 6.2, 12.0, 17.0, 24.0})
        for (double k : {0.06, 0.12, 0.18, 0.3, 0.7}) {
            const TableSample a = strict.evaluate(77.0, L, k), b = all.evaluate(77.0, L, k);
            EXPECT_NEAR(b.value, a.value, 1e-13 * a.value);
            EXPECT_NEAR(b.dlnM, a.dlnM, 1e-12 * std::fabs(a.dlnM));
        }
    // Bracketed by valid lines: covered, with the interpolation error of the stencil actually available.
    for (double L : {5.0, 6.2, 12.0, 17.0, 24.0}) {
        const double M = 150.0, k = 0.18;
        ASSERT_TRUE(some.covers(M, L, k)) << L;
        const TableSample s = some.evaluate(M, L, k);
        // two kappa lines: linear in ln kappa, whose error for the quadratic is c (x - x0)(x1 - x);
        // L: three or more lines, quadratics exact even with L = 2.5 missing (one-sided slope at L = 5)
        const double lin_err = 0.3 * std::log(k / 0.15) * std::log(0.22 / k);
        EXPECT_NEAR(std::log(s.value), lnC(M, L, k) + lin_err, 1e-9) << L;
        EXPECT_NEAR(s.dlnM / s.value, -0.85, 1e-9);
        EXPECT_NEAR(some.evaluate(M, L, 0.15).value, std::exp(lnC(M, L, 0.15)), 1e-12);
    }
    // A bracketing line missing: not covered, and the error names it.
    EXPECT_FALSE(some.covers(150.0, 4.0, 0.18));  // L = 2.5 missing
    EXPECT_FALSE(some.covers(150.0, 12.0, 0.12)); // kappa = 0.11 missing
    try {
        some.evaluate(150.0, 12.0, 0.12);
        ADD_FAILURE() << "no throw";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("kappa = 0.11"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(TableField(t, C, part, TableField::Kind::power, "C")
                     .covers(150.0, 12.0, 0.18)); // strict needs 0.11, 0.4
    EXPECT_THROW(TableField(t, C, full, TableField::Kind::approach, "d", partial), Error);
}

TEST(TableContactLaw, AgreesWithTheFitItWasMadeFrom) {
    // kappa = 1 is a table node, so only the M and L interpolation differs from eq 6.
    const double ep = 2.2637e11;
    const Lubricant oil{0.1, 1e-8};
    auto src = std::make_shared<const EhlTableSource>(fit_table(31));
    {
        const HertzGeometry g = hertz_geometry(2.3e-3, 2.3e-3, ep);
        const double Ry = g.Ry;
        const TableContactLaw tab(g, oil, src, TableContactLaw::Damping::eq11);
        const EhlFitLaw fit(g, oil);
        for (double us : {0.5, 5.0, 14.0}) {
            for (double f : {5.0, 40.0, 200.0}) {
                const double d = fit.approach_from_load(f, us);
                const ContactResponse a = tab.evaluate(d, 0.0, us);
                const ContactResponse b = fit.evaluate(d, 0.0, us);
                EXPECT_NEAR(a.force, b.force, 0.01 * b.force) << Ry << " " << us << " " << f;
                EXPECT_NEAR(a.stiffness, b.stiffness, 0.03 * b.stiffness);
                EXPECT_NEAR(tab.approach_from_load(a.force, us), d, 1e-9 * std::fabs(d) + 1e-15);
                EXPECT_NEAR(a.damping, b.damping, 0.02 * b.damping);
            }
        }
    }
}

TEST(TableContactLaw, EllipticalSpringMatchesDirectInversion) {
    // Elliptical contact (kappa ~ 0.1): the table law against solve_ehl_spring on the smooth function.
    const double ep = 2.2637e11;
    const Lubricant oil{0.1, 1e-8};
    auto src = std::make_shared<const EhlTableSource>(smooth_table(31));
    const HertzGeometry g = hertz_geometry(2.3e-3, 7.7e-2, ep);
    ASSERT_NEAR(g.kappa, 0.1, 0.01);
    const TableContactLaw law(g, oil, src, TableContactLaw::Damping::none);
    for (double us : {0.3, 3.0, 14.0}) {
        const MoesParameters unit = moes_parameters(1.0, ep, g.Rx, oil.eta0, oil.alpha, us);
        for (double d : {-1e-6, 2e-7, 1.5e-6}) {
            const SpringSolution ref = solve_ehl_spring(d, unit.M, g.k_hertz, [&](double M) {
                double dl = 0.0;
                const double v = smooth_delta(M, unit.L, g.kappa, &dl);
                return DeltaInfSample{v, dl};
            });
            const ContactResponse r = law.evaluate(d, 0.0, us);
            // Far into the film (d < 0, force down to 1e-7 N) the relative error of 1 - Delta carries over.
            EXPECT_NEAR(r.force, ref.force, 0.03 * ref.force) << us << " " << d;
            EXPECT_NEAR(r.stiffness, ref.stiffness, 0.03 * ref.stiffness) << us << " " << d;
            EXPECT_EQ(r.damping, 0.0);
        }
    }
}

namespace {

const double ep_steel = 2.2637e11;      ///< E' of the damping tests [Pa]
const Lubricant damping_oil{0.1, 1e-8}; ///< eta0 [Pa s], alpha [1/Pa] of the damping tests
/// Flags that describe where a damping value came from.
const unsigned damping_bits = contact_flag_damping_fallback | contact_flag_damping_tail |
                              contact_flag_damping_gap | contact_flag_damping_noncircular;

/// fit_table(31) with a damping section valid only at kappa = 1 (the last kappa) for M in [20, 600] (every
/// L), C = 2 x eq 11 so that table values and the eq 11 fallback are told apart; the case near M = 100 at
/// L = 5 is flagged (bridged by the interpolation). gap: its table index (0 if there is none).
EhlTable table_with_circular_damping(std::size_t& gap) {
    EhlTable t = fit_table(31);
    TableDamping d;
    d.omega = 5.13;
    d.C.assign(t.size(), 0.0);
    d.status.assign(t.size(), static_cast<std::int32_t>(table::CaseStatus::max_cycles));
    d.numerical_error.assign(t.size(), 0.0);
    d.fit_rms.assign(t.size(), 0.0);
    const std::size_t ik1 = t.kappa().size() - 1;
    for (std::size_t iL = 0; iL < t.L().size(); ++iL)
        for (std::size_t iM = 0; iM < t.M().size(); ++iM) {
            const double M = t.M()[iM];
            if (M < 20.0 || M > 600.0) continue;
            const std::size_t i = t.index(ik1, iL, iM);
            d.C[i] = 2.0 * eq11_damping(M, t.L()[iL], MRange::power_law).value;
            d.status[i] = 0;
        }
    gap = 0;
    for (std::size_t iM = 0; iM < t.M().size(); ++iM)
        if (t.M()[iM] > 80.0 && t.M()[iM] < 130.0) gap = t.index(ik1, 3, iM); // L = 5
    if (gap != 0) d.status[gap] = static_cast<std::int32_t>(table::CaseStatus::flagged);
    t.damping = d;
    return t;
}

} // namespace

TEST(TableContactLaw, DampingFromTheTableInsideAndBeyondItsMRangeAndAcrossAGap) {
    std::size_t gap = 0;
    const EhlTable t = table_with_circular_damping(gap);
    ASSERT_EQ(t.kappa().back(), 1.0);
    ASSERT_NE(gap, 0u);
    auto src = std::make_shared<const EhlTableSource>(t);
    const HertzGeometry gc = hertz_geometry(2.3e-3, 2.3e-3, ep_steel);
    const TableContactLaw circ(gc, damping_oil, src, TableContactLaw::Damping::table);
    struct Case {
        double load, u_s;
        double M_lo, M_hi; ///< expected M bracket
        unsigned bits;     ///< expected damping flags
        double factor;     ///< C / eq 11
        double tol;        ///< relative
    };
    const Case cases[] = {
        {40.0, 5.0, 150.0, 250.0, 0u, 2.0, 0.01},                         // inside: the table's C
        {40.0, 0.5, 800.0, 1500.0, contact_flag_damping_tail, 2.0, 0.01}, // beyond M = 600: the table's tail
    };
    for (const Case& c : cases) {
        const double delta = circ.approach_from_load(c.load, c.u_s);
        const ContactResponse r = circ.evaluate(delta, 0.0, c.u_s);
        ASSERT_GT(r.M, c.M_lo);
        ASSERT_LT(r.M, c.M_hi);
        EXPECT_EQ(r.flags & damping_bits, c.bits) << describe_contact_flags(r.flags);
        const double C = c.factor * eq11_damping(r.M, r.L, MRange::power_law).value;
        EXPECT_NEAR(r.damping, damping_dimensional(gc, r.force, c.u_s, C), c.tol * r.damping)
            << r.M << " " << r.L;
    }
    // The bridged case: near M = 100 on the L = 5 line.
    const MoesParameters unit =
        moes_parameters(1.0, ep_steel, gc.Rx, damping_oil.eta0, damping_oil.alpha, 1.0);
    const double u_s = std::pow(5.0 / unit.L, 4.0); // L ~ u_s^(1/4): L = 5
    const MoesParameters m1 = moes_parameters(1.0, ep_steel, gc.Rx, damping_oil.eta0, damping_oil.alpha, u_s);
    ASSERT_NEAR(m1.L, 5.0, 1e-9);
    const double M_gap = t.M()[gap % t.M().size()];
    const double delta = circ.approach_from_load(M_gap / m1.M, u_s);
    const ContactResponse r = circ.evaluate(delta, 0.0, u_s);
    ASSERT_NEAR(r.M, M_gap, 1e-6 * M_gap);
    EXPECT_EQ(r.flags & damping_bits, contact_flag_damping_gap) << describe_contact_flags(r.flags);
    const double C = 2.0 * eq11_damping(r.M, r.L, MRange::power_law).value;
    EXPECT_NEAR(r.damping, damping_dimensional(gc, r.force, u_s, C), 0.01 * r.damping);
}

TEST(TableContactLaw, DampingElseEq11AndSaysWhich) {
    std::size_t gap = 0;
    auto src = std::make_shared<const EhlTableSource>(table_with_circular_damping(gap));
    // Elliptical contact (kappa ~ 0.1): no damping line there, so eq 11, flagged as a fallback.
    const HertzGeometry ge = hertz_geometry(2.3e-3, 7.7e-2, ep_steel);
    const TableContactLaw ell(ge, damping_oil, src, TableContactLaw::Damping::table);
    const ContactResponse r = ell.evaluate(ell.approach_from_load(40.0, 5.0), 0.0, 5.0);
    EXPECT_EQ(r.flags & damping_bits, contact_flag_damping_fallback | contact_flag_damping_noncircular)
        << describe_contact_flags(r.flags);
    EXPECT_NEAR(r.damping,
                damping_dimensional(ge, r.force, 5.0, eq11_damping(r.M, r.L, MRange::power_law).value),
                1e-9 * r.damping);
    EXPECT_NE(describe_contact_flags(r.flags).find("no valid table value"), std::string::npos);
    // Damping::eq11 never consults the table and raises no fallback flag.
    const HertzGeometry gc = hertz_geometry(2.3e-3, 2.3e-3, ep_steel);
    const TableContactLaw circ11(gc, damping_oil, src, TableContactLaw::Damping::eq11);
    const ContactResponse r11 = circ11.evaluate(circ11.approach_from_load(40.0, 5.0), 0.0, 5.0);
    EXPECT_EQ(r11.flags & damping_bits, 0u);
    EXPECT_NEAR(r11.damping,
                damping_dimensional(gc, r11.force, 5.0, eq11_damping(r11.M, r11.L, MRange::power_law).value),
                1e-9 * r11.damping);
}

namespace {
/// Impedance section on kappa = 0.0824, 0.136, 0.224 (fit_table's axis), L >= 5, M 20-600: per w node
/// k/k0 = (1 + 0.05 w) (M/100)^(0.02 w) kappa^(0.01 w) and C = 0.1 M^-0.5 kappa^-0.3/(1 + w), forms that the
/// interpolation in (ln M, L, ln kappa) reproduces exactly at each node.
double ratio_form(double M, double kappa, double w) {
    return (1.0 + 0.05 * w) * std::pow(M / 100.0, 0.02 * w) * std::pow(kappa, 0.01 * w);
}
double C_form(double M, double kappa, double w) {
    return 0.1 / std::sqrt(M) * std::pow(kappa, -0.3) / (1.0 + w);
}

EhlTable impedance_table() {
    EhlTable t = fit_table();
    TableImpedance z;
    z.amplitude = 0.02;
    z.grid = 65;
    z.w = {0.0, 0.5, 1.0, 3.0};
    z.k.assign(t.size() * z.w.size(), 0.0);
    z.C.assign(t.size() * z.w.size(), 0.0);
    z.status.assign(t.size() * z.w.size(), -1);
    for (std::size_t ik = 1; ik <= 3; ++ik)
        for (std::size_t iL = 0; iL < t.L().size(); ++iL)
            for (std::size_t iM = 0; iM < t.M().size(); ++iM) {
                const double M = t.M()[iM], L = t.L()[iL], k = t.kappa()[ik];
                if (L < 5.0 || M < 20.0 || M > 600.0) continue;
                const std::size_t i = t.index(ik, iL, iM);
                const double k0 = 1.3 + 0.01 * std::log(M) + 0.002 * L; // only the ratio is used
                for (std::size_t j = 0; j < z.w.size(); ++j) {
                    z.k[z.index(i, j)] = k0 * ratio_form(M, k, z.w[j]);
                    z.C[z.index(i, j)] = C_form(M, k, z.w[j]);
                    z.status[z.index(i, j)] = 0;
                }
            }
    t.impedance = std::move(z);
    return t;
}
} // namespace

TEST(TableImpedance, InterpolatesNodesExactlyAndLinearlyInW) {
    const EhlTable t = impedance_table();
    const ImpedanceField f(t);
    for (double M : {30.0, 77.0, 310.0}) // inside the valid M range 26.3-549: no tail
        for (double L : {5.0, 8.3, 12.0, 19.0})
            for (double k : {0.09, 0.136, 0.2}) {
                ASSERT_TRUE(f.covers(M, L, k)) << M << " " << L << " " << k;
                EXPECT_EQ(f.evaluate(M, L, k, 0.0).k_ratio, 1.0);
                for (double w : {0.5, 1.0, 3.0}) {
                    const ImpedanceSample s = f.evaluate(M, L, k, w);
                    EXPECT_NEAR(s.k_ratio, ratio_form(M, k, w), 1e-12)
                        << M << " " << L << " " << k << " " << w;
                    EXPECT_NEAR(s.C, C_form(M, k, w), 1e-12 * s.C);
                    EXPECT_EQ(s.flags, 0u);
                }
                // between the nodes: linear in w
                const double w = 1.8, a = (3.0 - w) / 2.0;
                const ImpedanceSample s = f.evaluate(M, L, k, w);
                EXPECT_NEAR(s.k_ratio, a * ratio_form(M, k, 1.0) + (1 - a) * ratio_form(M, k, 3.0), 1e-12);
                EXPECT_NEAR(s.C, a * C_form(M, k, 1.0) + (1 - a) * C_form(M, k, 3.0), 1e-12);
                const ImpedanceSample hi = f.evaluate(M, L, k, 7.0); // above the last node: clamped
                EXPECT_NEAR(hi.k_ratio, ratio_form(M, k, 3.0), 1e-12);
                EXPECT_TRUE(hi.flags & contact_flag_impedance_w_clamped);
            }
    EXPECT_FALSE(f.covers(25.0, 8.0, 0.136));  // below the computed M range (26.3-549): no tail
    EXPECT_FALSE(f.covers(700.0, 8.0, 0.136)); // above it
    EXPECT_FALSE(f.covers(77.0, 3.0, 0.136));  // the L = 2.5 line has no impedance
    EXPECT_FALSE(f.covers(77.0, 8.0, 0.5));    // nor kappa 0.368 / 0.607
    EXPECT_THROW(f.evaluate(77.0, 8.0, 0.5, 1.0), Error);
    EXPECT_THROW(f.evaluate(77.0, 8.0, 0.136, -1.0), Error);
    EXPECT_THROW(ImpedanceField{fit_table()}, Error); // no section
    // k is covered where C is not (C <= 0 cannot be interpolated as ln C): k from the table, no C
    EhlTable t2 = impedance_table();
    for (std::size_t i = 0; i < t2.size(); ++i)
        t2.impedance->C[t2.impedance->index(i, 2)] = -1e-3;
    const ImpedanceField f2(t2);
    ASSERT_TRUE(f2.covers(77.0, 8.0, 0.136));
    const ImpedanceSample s2 = f2.evaluate(77.0, 8.0, 0.136, 0.7);
    EXPECT_NEAR(s2.k_ratio, f.evaluate(77.0, 8.0, 0.136, 0.7).k_ratio, 1e-15);
    EXPECT_FALSE(s2.has_C);
    EXPECT_EQ(s2.C, 0.0);
    EXPECT_TRUE(f2.evaluate(77.0, 8.0, 0.136, 0.3).has_C); // between w = 0 and 0.5: both C valid
}

TEST(TableImpedance, RoundTripAndContactLawResponse) {
    const fs::path p = temp("impedance.h5");
    const EhlTable t = impedance_table();
    t.write(p);
    const EhlTable back = EhlTable::read(p);
    ASSERT_TRUE(back.impedance);
    EXPECT_EQ(back.impedance->w, t.impedance->w);
    // the reader refuses a w axis without the steady node and converged cases with k <= 0
    EhlTable bad = t;
    bad.impedance->w = {0.1, 0.5, 1.0, 3.0};
    bad.write(temp("impedance_bad_w.h5"));
    EXPECT_THROW(EhlTable::read(temp("impedance_bad_w.h5")), Error);
    bad = t;
    bad.impedance->k[bad.impedance->index(bad.index(2, 5, 10), 1)] = 0.0;
    bad.write(temp("impedance_bad_k.h5"));
    EXPECT_THROW(EhlTable::read(temp("impedance_bad_k.h5")), Error);
    // a table whose impedance section is unusable still serves its static uses, and says why
    bad = t;
    for (auto& st : bad.impedance->status)
        st = 1;
    const EhlTableSource broken(bad);
    EXPECT_EQ(broken.impedance(), nullptr);
    EXPECT_NE(broken.impedance_error().find("no case has a valid k"), std::string::npos);
    EXPECT_GT(broken.delta_inf().evaluate(90.0, 12.0, 0.136).value, 0.0);
    EXPECT_EQ(back.impedance->k, t.impedance->k);
    EXPECT_EQ(back.impedance->C, t.impedance->C);
    EXPECT_EQ(back.impedance->status, t.impedance->status);
    EXPECT_EQ(back.impedance->grid, 65);
    EXPECT_EQ(back.impedance->amplitude, 0.02);
    {
        const h5::File f = h5::File::open(p);
        EXPECT_EQ(f.attribute_string(table::impedance_k, table::attr_meaning).find("dynamic stiffness"), 0u);
    }
    // the table law answers from the section at its own kappa; the fits and dry Hertz have no response
    const HertzGeometry g = hertz_geometry(4.0e-3, 60.0e-3, 2.27e11);
    ASSERT_GT(g.kappa, 0.0824);
    ASSERT_LT(g.kappa, 0.224);
    const Lubricant lub{0.1, 1e-8};
    const auto src = std::make_shared<const EhlTableSource>(back);
    const TableContactLaw law(g, lub, src, TableContactLaw::Damping::none);
    DynamicResponse d;
    ASSERT_TRUE(law.dynamic_response(90.0, 12.0, 0.7, d));
    const ImpedanceSample s = src->impedance()->evaluate(90.0, 12.0, g.kappa, 0.7);
    EXPECT_EQ(d.k_ratio, s.k_ratio);
    EXPECT_EQ(d.C, s.C);
    EXPECT_GT(d.k_ratio, 1.0);
    EXPECT_FALSE(law.dynamic_response(90.0, 3.0, 0.7, d)); // not covered
    const TableContactLaw plain(g, lub, std::make_shared<const EhlTableSource>(fit_table()),
                                TableContactLaw::Damping::none);
    EXPECT_FALSE(plain.dynamic_response(90.0, 12.0, 0.7, d));
    EXPECT_FALSE(EhlFitLaw(g, lub).dynamic_response(90.0, 12.0, 0.7, d));
    EXPECT_FALSE(DryHertzLaw(g).dynamic_response(90.0, 12.0, 0.7, d));
}
