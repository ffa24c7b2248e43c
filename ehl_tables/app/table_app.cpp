#include "ehl_tables/app/table_app.hpp"

#include "common/core/error.hpp"
#include "common/io/output.hpp"
#include "common/physics/ehl_fits.hpp"
#include "common/table/ehl_table.hpp"
#include "common/table/table_contact_law.hpp"
#include "ehl_tables/sweep/sweep_config.hpp"
#include "ehl_tables/sweep/sweep_mpi.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace ehl {

namespace t = common::table;

namespace {

/// Inputs of `info`.
struct InfoInputs {
    std::string path; ///< table (HDF5)
    bool json = false;
};

/// Inputs of `fit`.
struct FitInputs {
    std::string path;                   ///< table (HDF5)
    double M_min = 5.0, M_max = 2000.0; ///< M range of the fits [-]
};

/// Inputs of `lookup`.
struct LookupInputs {
    std::string path;                     ///< table (HDF5)
    double M = 0.0, L = 0.0, kappa = 1.0; ///< state [-]
    std::vector<double> w;                ///< impedance frequencies [-]
    bool json = false;
};

CLI::App* add_sweep_command(CLI::App& app, SweepOptions& o) {
    CLI::App* c = app.add_subcommand(
        "sweep",
        "fill an HDF5 contact table (the bearing simulator's contact law) from steady EHL solves over the "
        "config's (M, L, kappa) axes, plus transient damping and forced-oscillation impedance jobs where "
        "the config enables [damping] / [impedance]; run as `mpirun -n N ehl_tables sweep ...` or alone; "
        "finished cases are journaled (<out>.journal/) and --resume continues an interrupted run");
    c->add_option("config", o.config, "sweep config (TOML), e.g. configs/sweep_default.toml")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--out", o.out, "table to write (HDF5), e.g. configs/tables/ehl_default.h5")->required();
    c->add_flag("--resume", o.resume, "continue an interrupted sweep from its journal");
    c->add_option("--stiffness-from", o.stiffness_from,
                  "reuse the stiffness cases of this finished table (made with the same config without "
                  "[damping]) and compute only the damping jobs; may equal --out")
        ->check(CLI::ExistingFile);
    c->add_option(
         "--damping-from", o.damping_from,
         "reuse the damping jobs this finished table holds (same axes, solver and [damping] run "
         "settings; kappa, M_min, M_max, L_min, L_max may change) and compute only the new ones; with "
         "--stiffness-from, a run that adds damping values; may equal --out")
        ->check(CLI::ExistingFile);
    c->add_option("--impedance-from", o.impedance_from,
                  "reuse the impedance jobs (k, C at each w) this finished table holds (same axes, solver "
                  "and [impedance] grid, amplitude and fit_periods; kappa, w and the M, L ranges may "
                  "change) and compute only the new ones; may equal --out")
        ->check(CLI::ExistingFile);
    c->add_option("--retry-failed", o.retry_failed,
                  "with --stiffness-from / --damping-from / --impedance-from: do not reuse the failed cases "
                  "of this kind (stiffness | damping | impedance | all) but compute them again, e.g. after "
                  "a solver improvement")
        ->check(CLI::IsMember({"stiffness", "damping", "impedance", "all"}));
    c->add_option("--set", o.overrides, "override a config key: --set solver.grid=65 (repeatable)")
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    c->footer("Exit code: 0 complete (cases that failed are recorded in the table: `ehl_tables info "
              "<out>`), 1 invalid input or error.\n\nConfig keys (TOML sections [axes], [solver], [sweep], "
              "[damping], [impedance]; --set section.key=value):\n" +
              sweep_schema().describe());
    return c;
}

CLI::App* add_info_command(CLI::App& app, InfoInputs& in) {
    CLI::App* c = app.add_subcommand("info", "print a contact table's axes, coverage per kappa, damping and "
                                             "impedance sections, failures and provenance (text or --json)");
    c->add_option("table", in.path, "contact table (HDF5) written by `ehl_tables sweep`")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_flag("--json", in.json, "print as JSON");
    return c;
}

CLI::App* add_fit_command(CLI::App& app, FitInputs& in) {
    CLI::App* c = app.add_subcommand(
        "fit", "fit Delta_inf = 1 - p M^q to a contact table per (kappa, L) and print p, q "
               "beside the paper's corrected fits (eqs 6, 23-26) and their largest "
               "difference from the table");
    c->add_option("table", in.path, "contact table (HDF5) written by `ehl_tables sweep`")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--M-min", in.M_min, "smallest M used in the fits")->capture_default_str();
    c->add_option("--M-max", in.M_max, "largest M used in the fits")->capture_default_str();
    return c;
}

CLI::App* add_lookup_command(CLI::App& app, LookupInputs& in) {
    CLI::App* c = app.add_subcommand(
        "lookup",
        "interpolate a table at one (M, L, kappa) as the bearing simulator does: Delta_inf, "
        "d Delta_inf/d ln M, the damping C where the table has it, the impedance k(w)/k(0), C(w) at "
        "--w, and the flags (text or --json)");
    c->add_option("table", in.path, "contact table (HDF5) written by `ehl_tables sweep`")
        ->required()
        ->check(CLI::ExistingFile);
    c->add_option("--M", in.M, "Moes load parameter M [-]")->required();
    c->add_option("--L", in.L, "Moes lubricant parameter L [-]")->required();
    c->add_option("--kappa", in.kappa, "ellipticity a/b [-]")->required();
    c->add_option("--w", in.w,
                  "angular frequencies w = omega 2a/u_s [-] at which to interpolate the impedance section "
                  "(list)")
        ->delimiter(',');
    c->add_flag("--json", in.json, "print one JSON object");
    return c;
}

} // namespace

struct TableCommands::State {
    SweepOptions sweep;
    InfoInputs info;
    FitInputs fit;
    LookupInputs lookup;
    CLI::App* sweep_cmd = nullptr;
    CLI::App* info_cmd = nullptr;
    CLI::App* fit_cmd = nullptr;
    CLI::App* lookup_cmd = nullptr;
};

TableCommands::TableCommands(CLI::App& app) : s_(std::make_unique<State>()) {
    State& s = *s_;
    s.sweep_cmd = add_sweep_command(app, s.sweep);
    s.info_cmd = add_info_command(app, s.info);
    s.fit_cmd = add_fit_command(app, s.fit);
    s.lookup_cmd = add_lookup_command(app, s.lookup);
}

TableCommands::~TableCommands() = default;

namespace {

int run_lookup(const LookupInputs& in) {
    const std::string& path = in.path;
    const double M = in.M, L = in.L, kappa = in.kappa;
    const std::vector<double>& ws = in.w;
    const bool json = in.json;
    common::require_positive("M", M);
    common::require_non_negative("L", L);
    common::require_range("kappa", kappa, 0.0, 1.0);
    for (double w : ws)
        common::require_range("--w", w, 0.0, 1e3);
    const common::EhlTableSource src(path);
    const common::ImpedanceField* z = src.impedance();
    if (!ws.empty() && !z)
        throw common::Error("--w: the table " + path +
                            (src.impedance_error().empty() ? std::string(" has no impedance section")
                                                           : ": " + src.impedance_error()));
    if (!ws.empty() && !z->covers(M, L, kappa))
        throw common::Error(
            "--w: the table's impedance section does not cover M = " + common::format_value(M) +
            ", L = " + common::format_value(L) + ", kappa = " + common::format_value(kappa));
    std::vector<common::ImpedanceSample> zs;
    for (double w : ws)
        zs.push_back(z->evaluate(M, L, kappa, w));
    const common::TableSample d = src.delta_inf().evaluate(M, L, kappa);
    const common::TableField* C = src.damping();
    const bool has_C = C != nullptr && C->covers(M, L, kappa);
    const common::TableSample c = has_C ? C->evaluate(M, L, kappa) : common::TableSample{};
    if (json) {
        nlohmann::json j{{"command", "lookup"},
                         {"table", path},
                         {"M", M},
                         {"L", L},
                         {"kappa", kappa},
                         {"delta_inf", d.value},
                         {"ddelta_dlnM", d.dlnM},
                         {"flags", d.flags},
                         {"has_C", has_C}};
        if (has_C) j["C"] = c.value;
        if (!ws.empty()) {
            j["impedance"] = nlohmann::json::array();
            for (std::size_t i = 0; i < ws.size(); ++i)
                j["impedance"].push_back({{"w", ws[i]},
                                          {"k_ratio", zs[i].k_ratio},
                                          {"has_C", zs[i].has_C},
                                          {"C", zs[i].C},
                                          {"flags", zs[i].flags}});
        }
        std::cout << j.dump() << "\n";
        return 0;
    }
    std::printf("M = %.10g, L = %.10g, kappa = %.10g: Delta_inf = %.10g, dDelta_inf/dlnM = %.6g, flags %u\n",
                M, L, kappa, d.value, d.dlnM, d.flags);
    if (has_C)
        std::printf("  C = %.6g (table damping at Omega = %g)\n", c.value, src.table().damping->omega);
    else
        std::printf("  C: no valid table value here (the bearing simulator then uses eq 11)\n");
    for (std::size_t i = 0; i < ws.size(); ++i)
        std::printf("  w = %g: k(w)/k(0) = %.6g, C(w) = %s%s%s\n", ws[i], zs[i].k_ratio,
                    zs[i].has_C ? common::format_value(zs[i].C).c_str() : "not tabulated",
                    zs[i].flags ? ", " : "", common::describe_contact_flags(zs[i].flags).c_str());
    return 0;
}

/// Cases of a table section by status.
struct StatusCounts {
    std::size_t converged = 0, flagged = 0, computed = 0;
};

StatusCounts count_status(const std::vector<std::int32_t>& status) {
    StatusCounts c;
    for (auto st : status) {
        if (st == static_cast<std::int32_t>(t::CaseStatus::converged)) ++c.converged;
        if (st == static_cast<std::int32_t>(t::CaseStatus::flagged)) ++c.flagged;
        if (st != static_cast<std::int32_t>(t::CaseStatus::not_computed)) ++c.computed;
    }
    return c;
}

/// `info --json`: axes, coverage, provenance, the damping and impedance sections, the failed cases.
void print_info_json(const common::EhlTable& tab) {
    const std::size_t nk = tab.kappa().size(), nL = tab.L().size(), nM = tab.M().size();
    nlohmann::json j;
    j["M"] = tab.M();
    j["L"] = tab.L();
    j["kappa"] = tab.kappa();
    j["cases"] = tab.size();
    j["converged"] = tab.converged_count();
    j["grid"] = tab.meta.grid;
    j["viscosity"] = tab.meta.viscosity;
    j["density"] = tab.meta.density;
    j["alpha_ref"] = tab.meta.alpha_ref;
    j["created"] = tab.meta.created;
    j["git_commit"] = tab.meta.git_commit;
    j["has_damping"] = tab.damping.has_value();
    if (tab.damping) {
        const StatusCounts c = count_status(tab.damping->status);
        j["damping"] = {{"omega", tab.damping->omega}, {"converged", c.converged}, {"flagged", c.flagged}};
    }
    j["has_impedance"] = tab.impedance.has_value();
    if (tab.impedance) {
        const StatusCounts c = count_status(tab.impedance->status);
        j["impedance"] = {{"w", tab.impedance->w},
                          {"amplitude", tab.impedance->amplitude},
                          {"grid", tab.impedance->grid},
                          {"computed", c.computed},
                          {"converged", c.converged}};
    }
    std::vector<nlohmann::json> fails;
    for (std::size_t ik = 0; ik < nk; ++ik)
        for (std::size_t iL = 0; iL < nL; ++iL)
            for (std::size_t iM = 0; iM < nM; ++iM) {
                const std::size_t i = tab.index(ik, iL, iM);
                if (tab.status[i] != 0)
                    fails.push_back({{"M", tab.M()[iM]},
                                     {"L", tab.L()[iL]},
                                     {"kappa", tab.kappa()[ik]},
                                     {"status", t::to_string(static_cast<t::CaseStatus>(tab.status[i]))}});
            }
    j["failures"] = fails;
    std::cout << j.dump(2) << "\n";
}

/// The values of an axis, comma-separated.
std::string axis_text(const std::vector<double>& a) {
    std::ostringstream os;
    for (std::size_t i = 0; i < a.size(); ++i)
        os << (i ? ", " : "") << common::format_value(a[i]);
    return os.str();
}

/// Stiffness cases per kappa: converged, not computed, failed.
void print_coverage(const common::EhlTable& tab) {
    const std::size_t nk = tab.kappa().size(), nL = tab.L().size(), nM = tab.M().size();
    common::Table cov({"kappa", "converged", "of", "not_computed", "failed"});
    for (std::size_t ik = 0; ik < nk; ++ik) {
        std::size_t ok = 0, nc = 0, bad = 0;
        for (std::size_t iL = 0; iL < nL; ++iL)
            for (std::size_t iM = 0; iM < nM; ++iM) {
                const auto st = tab.status[tab.index(ik, iL, iM)];
                (st == 0 ? ok : st < 0 ? nc : bad)++;
            }
        cov.row()
            .add(tab.kappa()[ik])
            .add(static_cast<double>(ok))
            .add(static_cast<double>(nL * nM))
            .add(static_cast<double>(nc))
            .add(static_cast<double>(bad));
    }
    std::cout << cov.pretty();
}

/// Damping jobs per kappa by status, the largest estimated numerical part of C, the refined estimates.
void print_damping_info(const common::EhlTable& tab, const common::TableDamping& d) {
    const std::size_t nk = tab.kappa().size(), nL = tab.L().size(), nM = tab.M().size();
    std::printf("  damping at Omega = %g (C with its estimated numerical part; flagged: > the config's "
                "fraction)\n",
                d.omega);
    common::Table dc({"kappa", "converged", "flagged", "failed", "not_computed", "max|num/C|_converged"});
    for (std::size_t ik = 0; ik < nk; ++ik) {
        std::size_t ok = 0, fl = 0, bad = 0, nc = 0;
        double worst = 0.0;
        for (std::size_t iL = 0; iL < nL; ++iL)
            for (std::size_t iM = 0; iM < nM; ++iM) {
                const std::size_t i = tab.index(ik, iL, iM);
                const auto st = static_cast<t::CaseStatus>(d.status[i]);
                if (st == t::CaseStatus::converged) {
                    ++ok;
                    if (d.C[i] > 0.0) worst = std::max(worst, std::fabs(d.numerical_error[i] / d.C[i]));
                } else if (st == t::CaseStatus::flagged) {
                    ++fl;
                } else if (st == t::CaseStatus::not_computed) {
                    ++nc;
                } else {
                    ++bad;
                }
            }
        dc.row()
            .add(tab.kappa()[ik])
            .add(static_cast<double>(ok))
            .add(static_cast<double>(fl))
            .add(static_cast<double>(bad))
            .add(static_cast<double>(nc))
            .add(worst);
    }
    std::cout << dc.pretty();
    if (!d.estimate_grid.empty()) {
        std::size_t refined = 0;
        for (std::size_t i = 0; i < d.estimate_grid.size(); ++i)
            if (d.estimate_grid[i] > tab.meta.grid) ++refined;
        std::printf("  spatial error estimates on the refined grid (the coarse-grid run failed): %zu\n",
                    refined);
    }
}

/// Impedance cases per kappa: with every w converged, with a failed w, the range of k(w_max)/k(0).
void print_impedance_info(const common::EhlTable& tab, const common::TableImpedance& z) {
    const std::size_t nk = tab.kappa().size(), nL = tab.L().size(), nM = tab.M().size();
    std::printf("  impedance k(w), C(w) at w = %s (0: steady limit), A = %g, %lld^2\n",
                axis_text(z.w).c_str(), z.amplitude, static_cast<long long>(z.grid));
    common::Table zc({"kappa", "(L, M) cases", "all w converged", "with failed w", "k(w_max)/k(0) range"});
    const std::size_t nw = z.w.size();
    for (std::size_t ik = 0; ik < nk; ++ik) {
        std::size_t cases = 0, ok = 0, bad = 0;
        double lo = 1e300, hi = -1e300;
        for (std::size_t iL = 0; iL < nL; ++iL)
            for (std::size_t iM = 0; iM < nM; ++iM) {
                const std::size_t i = tab.index(ik, iL, iM);
                bool any = false, all_ok = true, any_bad = false;
                for (std::size_t iw = 0; iw < nw; ++iw) {
                    const auto st = static_cast<t::CaseStatus>(z.status[z.index(i, iw)]);
                    all_ok = all_ok && st == t::CaseStatus::converged;
                    if (st == t::CaseStatus::not_computed) continue;
                    any = true;
                    any_bad = any_bad || st != t::CaseStatus::converged;
                }
                if (any) ++cases;
                if (any && all_ok) ++ok;
                if (any_bad) ++bad;
                const auto s0 = z.status[z.index(i, 0)], s1 = z.status[z.index(i, nw - 1)];
                if (s0 == 0 && s1 == 0) {
                    const double r = z.k[z.index(i, nw - 1)] / z.k[z.index(i, 0)];
                    lo = std::min(lo, r);
                    hi = std::max(hi, r);
                }
            }
        if (cases == 0) continue;
        zc.row()
            .add(tab.kappa()[ik])
            .add(static_cast<double>(cases))
            .add(static_cast<double>(ok))
            .add(static_cast<double>(bad))
            .add(lo <= hi ? common::format_value(lo) + " - " + common::format_value(hi) : "-");
    }
    std::cout << zc.pretty();
}

int run_info(const std::string& path, bool json) {
    const common::EhlTable tab = common::EhlTable::read(path);
    if (json) {
        print_info_json(tab);
        return 0;
    }
    std::printf(
        "table %s\n  created %s by ehl_tables %s (commit %s)\n  grid %lld^2, %s + %s, z = %g, p0 = %g Pa, "
        "alpha_ref = %g 1/Pa\n  domain rule: %s\n",
        path.c_str(), tab.meta.created.c_str(), tab.meta.program_version.c_str(), tab.meta.git_commit.c_str(),
        static_cast<long long>(tab.meta.grid), tab.meta.viscosity.c_str(), tab.meta.density.c_str(),
        tab.meta.z, tab.meta.p0, tab.meta.alpha_ref, tab.meta.domain_rule.c_str());
    std::printf("  M (%zu): %s\n  L (%zu): %s\n  kappa (%zu): %s\n", tab.M().size(),
                axis_text(tab.M()).c_str(), tab.L().size(), axis_text(tab.L()).c_str(), tab.kappa().size(),
                axis_text(tab.kappa()).c_str());
    std::printf("  coverage: %zu of %zu cases converged\n", tab.converged_count(), tab.size());
    print_coverage(tab);
    std::printf("  damping section: %s\n", tab.damping ? "yes" : "no");
    if (tab.damping) print_damping_info(tab, *tab.damping);
    std::printf("  impedance section: %s\n", tab.impedance ? "yes" : "no");
    if (tab.impedance) print_impedance_info(tab, *tab.impedance);
    if (!tab.meta.failures.empty()) std::printf("  failures:\n%s", tab.meta.failures.c_str());
    return 0;
}

int run_fit(const std::string& path, double M_min, double M_max) {
    const common::EhlTable tab = common::EhlTable::read(path);
    std::printf("table %s: least-squares fits of ln(1 - Delta_inf) = ln p + q ln M for M in [%g, %g]\n",
                path.c_str(), M_min, M_max);
    common::Table out(
        {"kappa", "L", "points", "p_table", "q_table", "p_paper", "q_paper", "max|dDelta|_vs_paper"});
    for (std::size_t ik = 0; ik < tab.kappa().size(); ++ik) {
        const double kappa = tab.kappa()[ik];
        double worst_kappa = 0.0;
        for (std::size_t iL = 0; iL < tab.L().size(); ++iL) {
            const double L = tab.L()[iL];
            double sx = 0, sy = 0, sxx = 0, sxy = 0, worst = 0;
            int n = 0;
            for (std::size_t iM = 0; iM < tab.M().size(); ++iM) {
                const double M = tab.M()[iM];
                const std::size_t i = tab.index(ik, iL, iM);
                if (tab.status[i] != 0 || M < M_min || M > M_max) continue;
                const double d = tab.delta_inf[i];
                const bool in_fit = L <= common::fit_domain.L_max && kappa >= common::fit_domain.kappa_min;
                if (in_fit)
                    worst = std::max(
                        worst,
                        std::fabs(d - common::delta_inf_fit(M, L, kappa, common::MRange::power_law).value));
                if (!(d < 1.0)) continue;
                const double x = std::log(M), y = std::log(1.0 - d);
                sx += x;
                sy += y;
                sxx += x * x;
                sxy += x * y;
                ++n;
            }
            worst_kappa = std::max(worst_kappa, worst);
            auto& r = out.row().add(kappa).add(L).add(static_cast<double>(n));
            if (n >= 2) {
                const double q = (n * sxy - sx * sy) / (n * sxx - sx * sx);
                r.add(std::exp((sy - q * sx) / n)).add(q);
            } else {
                r.add("-").add("-");
            }
            const bool have_paper = L <= common::fit_domain.L_max &&
                                    (std::fabs(kappa - 1.0) < 1e-9 || std::fabs(kappa - 0.22) < 1e-9 ||
                                     std::fabs(kappa - 0.05) < 1e-9);
            if (have_paper) {
                const common::PowerLaw pl = std::fabs(kappa - 1.0) < 1e-9 ? common::delta_inf_fit_kappa_1(L)
                                            : std::fabs(kappa - 0.22) < 1e-9
                                                ? common::delta_inf_fit_kappa_022(L)
                                                : common::delta_inf_fit_kappa_005(L);
                r.add(pl.p).add(pl.q);
            } else {
                r.add("-").add("-");
            }
            r.add(worst);
        }
        std::printf(
            "kappa = %g: largest |Delta_table - Delta_paper fit| = %.4f (M in [%g, %g]; paper fits ln-kappa "
            "interpolated between 1, 0.22, 0.05)\n",
            kappa, worst_kappa, M_min, M_max);
    }
    std::cout << out.pretty(4);
    return 0;
}

} // namespace

int TableCommands::run(int argc, char** argv) {
    State& s = *s_;
    if (*s.sweep_cmd) return run_sweep(argc, argv, s.sweep);
    if (*s.info_cmd) return run_info(s.info.path, s.info.json);
    if (*s.fit_cmd) return run_fit(s.fit.path, s.fit.M_min, s.fit.M_max);
    if (*s.lookup_cmd) return run_lookup(s.lookup);
    return -1;
}

} // namespace ehl
