#include "ehl_tables/sweep/sweep_mpi.hpp"

#include "common/core/error.hpp"
#include "common/io/output.hpp"
#include "common/table/table_schema.hpp"
#include "ehl_tables/sweep/sweep_journal.hpp"
#include "ehl_tables/sweep/sweep_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mpi.h>
#include <mutex>
#include <set>
#include <thread>
#include <unistd.h>

namespace ehl {

namespace {

constexpr int tag_request = 1; ///< worker -> master: a case, please (request_idle or request_busy)
constexpr int tag_assign = 2;  ///< master -> worker: case index, or -1 = stop

/// MPI_Init_thread / MPI_Finalize.
class MpiEnvironment {
public:
    MpiEnvironment(int argc, char** argv) {
        int provided = 0;
        MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
        threads_ = provided >= MPI_THREAD_SERIALIZED;
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiEnvironment() { MPI_Finalize(); }
    MpiEnvironment(const MpiEnvironment&) = delete;
    MpiEnvironment& operator=(const MpiEnvironment&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }
    bool threads() const { return threads_; }

private:
    int rank_ = 0, size_ = 1;
    bool threads_ = false;
};

/// Broadcasts rank 0's error message (empty = ok) so every rank stops together.
std::string agree(const std::string& msg) {
    int n = static_cast<int>(msg.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    std::string s(static_cast<std::size_t>(n), '\0');
    if (n > 0) {
        if (!msg.empty()) s = msg;
        MPI_Bcast(s.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
    }
    return s;
}

/// Fault injection: SIGKILL after `n` journaled cases.
struct KillSwitch {
    long after = -1;
    long done = 0;
    explicit KillSwitch(int rank) {
        if (const char* a = std::getenv("EHLB_SWEEP_KILL_AFTER")) {
            const char* r = std::getenv("EHLB_SWEEP_KILL_RANK");
            if (!r || std::atoi(r) == rank) after = std::atol(a);
        }
    }
    void tick() {
        if (after >= 0 && ++done >= after) std::raise(SIGKILL);
    }
};

/// Progress lines on stderr (rank 0).
class Progress {
public:
    Progress(std::size_t total, std::size_t already) : total_(total), done_(already), start_done_(already) {
        tty_ = ::isatty(2) != 0;
        t0_ = std::chrono::steady_clock::now();
        last_ = t0_;
    }
    void finished(std::int32_t status) {
        const std::lock_guard<std::mutex> lock(m_);
        ++done_;
        if (status != 0) ++failed_;
        print(false);
    }
    /// Prints a line (throttled to one per 2 s, always for the last case); force: print unless the final
    /// line was already printed.
    void print(bool force) {
        const auto now = std::chrono::steady_clock::now();
        if (force && final_printed_) return;
        if (!force && now - last_ < std::chrono::seconds(2) && done_ < total_) return;
        final_printed_ = done_ >= total_;
        last_ = now;
        const double el = std::chrono::duration<double>(now - t0_).count();
        const double rate = el > 0 ? (done_ - start_done_) / el : 0.0;
        const double eta = rate > 0 ? (total_ - done_) / rate : 0.0;
        std::fprintf(stderr,
                     "%ssweep: %zu/%zu done, %zu failed, %.1f cases/min, elapsed %.0f s, ETA %.0f s%s",
                     tty_ ? "\r" : "", done_, total_, failed_, 60.0 * rate, el, eta,
                     tty_ && done_ < total_ ? "" : "\n");
        std::fflush(stderr);
    }

private:
    std::mutex m_;
    std::size_t total_, done_, start_done_, failed_ = 0;
    bool tty_ = false;
    bool final_printed_ = false;
    std::chrono::steady_clock::time_point t0_, last_;
};

/// Shared queue of case indices (rank 0: master thread and local worker).
class Queue {
public:
    explicit Queue(std::vector<std::size_t> order) : order_(std::move(order)) {}
    /// Next case or -1 when empty.
    long long next() {
        const std::lock_guard<std::mutex> lock(m_);
        return pos_ < order_.size() ? static_cast<long long>(order_[pos_++]) : -1;
    }
    /// Cases not yet handed out.
    std::size_t remaining() {
        const std::lock_guard<std::mutex> lock(m_);
        return order_.size() - pos_;
    }

private:
    std::mutex m_;
    std::vector<std::size_t> order_;
    std::size_t pos_ = 0;
};

/// Time a rank spends per case outside the solver (journal write + fsync, scheduling messages) [s].
struct OverheadClock {
    double outside_s = 0.0; ///< sum over cases of (loop iteration - run_case) [s]
    double solve_s = 0.0;   ///< sum of run_case times [s]
    long long cases = 0;
};

/// Runs one case and journals it; accumulates the time spent outside run_case.
template <class AfterJournal>
void run_and_journal(const SweepConfig& cfg, const CaseSpec& spec, SweepJournal& j, KillSwitch& kill,
                     OverheadClock& clock, AfterJournal&& after) {
    const auto t0 = std::chrono::steady_clock::now();
    const CaseRecord r = run_case(cfg, spec);
    const auto t1 = std::chrono::steady_clock::now();
    j.append(r);
    kill.tick();
    after(r.status);
    const auto t2 = std::chrono::steady_clock::now();
    clock.solve_s += std::chrono::duration<double>(t1 - t0).count();
    clock.outside_s += std::chrono::duration<double>(t2 - t1).count();
    ++clock.cases;
}

void work_locally(const SweepConfig& cfg, const std::vector<CaseSpec>& cases, Queue& q, SweepJournal& j,
                  Progress* progress, KillSwitch& kill, OverheadClock& clock) {
    for (long long i = q.next(); i >= 0; i = q.next())
        run_and_journal(cfg, cases[static_cast<std::size_t>(i)], j, kill, clock, [&](std::int32_t status) {
            if (progress) progress->finished(status);
        });
}

// Protocol between rank 0's master thread and the workers on ranks 1..size-1. A worker asks for its next
// case (tag_request) when it starts the current one, so the answer is waiting when the current case is
// journaled: the master's polling latency stays off the critical path. It reports each journaled case
// (tag_report). Near the end of the queue the master holds an early request back until that worker's
// report, so that the last cases go to ranks that are free rather than to a busy one.
constexpr int tag_report = 3;
constexpr long long request_idle = 0; ///< the worker waits for the answer
constexpr long long request_busy = 1; ///< the worker is computing a case and asks ahead

/// Master loop on rank 0: serves requests until every worker has been told to stop and has reported all
/// its cases.
void serve(int size, Queue& q, Progress& progress) {
    int active = size - 1;
    long long outstanding = 0;                                 // assigned, not yet reported
    std::vector<char> held(static_cast<std::size_t>(size), 0); // an early request held back
    auto answer = [&](int dest) {
        long long next = q.next();
        MPI_Send(&next, 1, MPI_LONG_LONG, dest, tag_assign, MPI_COMM_WORLD);
        if (next < 0)
            --active;
        else
            ++outstanding;
    };
    while (active > 0 || outstanding > 0) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        const int src = st.MPI_SOURCE;
        if (st.MPI_TAG == tag_report) {
            long long msg[2];
            MPI_Recv(msg, 2, MPI_LONG_LONG, src, tag_report, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            progress.finished(static_cast<std::int32_t>(msg[1]));
            --outstanding;
            if (held[static_cast<std::size_t>(src)]) {
                held[static_cast<std::size_t>(src)] = 0;
                answer(src);
            }
        } else {
            long long kind = request_idle;
            MPI_Recv(&kind, 1, MPI_LONG_LONG, src, tag_request, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            if (kind == request_busy && q.remaining() < static_cast<std::size_t>(size))
                held[static_cast<std::size_t>(src)] = 1;
            else
                answer(src);
        }
    }
}

void work_remotely(const SweepConfig& cfg, const std::vector<CaseSpec>& cases, SweepJournal& j,
                   KillSwitch& kill, OverheadClock& clock) {
    long long kind = request_idle;
    MPI_Send(&kind, 1, MPI_LONG_LONG, 0, tag_request, MPI_COMM_WORLD);
    long long next = -1;
    MPI_Recv(&next, 1, MPI_LONG_LONG, 0, tag_assign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    while (next >= 0) {
        kind = request_busy;
        MPI_Send(&kind, 1, MPI_LONG_LONG, 0, tag_request, MPI_COMM_WORLD);
        const long long current = next;
        run_and_journal(
            cfg, cases[static_cast<std::size_t>(current)], j, kill, clock, [&](std::int32_t status) {
                long long msg[2] = {current, status};
                MPI_Send(msg, 2, MPI_LONG_LONG, 0, tag_report, MPI_COMM_WORLD);
                MPI_Recv(&next, 1, MPI_LONG_LONG, 0, tag_assign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            });
    }
}

/// Sums every rank's overhead clock on rank 0 and prints the per-case overhead.
void report_overhead(const OverheadClock& c, int rank) {
    double mine[3] = {c.outside_s, c.solve_s, static_cast<double>(c.cases)};
    double sum[3] = {0.0, 0.0, 0.0};
    MPI_Reduce(mine, sum, 3, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
    if (rank != 0 || sum[2] < 1.0) return;
    const double per_case = sum[0] / sum[2], mean_case = sum[1] / sum[2];
    std::fprintf(
        stderr,
        "sweep: time outside the solver per case (journal, scheduling): %.3f ms = %.2f %% of the mean "
        "case time %.3f s\n",
        1e3 * per_case, mean_case > 0 ? 100.0 * per_case / mean_case : 0.0, mean_case);
}

/// False when the MPI launcher's variables say this process is not the first rank (read before MPI starts).
bool first_rank_by_launcher() {
    for (const char* v : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
        if (const char* r = std::getenv(v); r != nullptr && std::string(r) != "0") return false;
    return true;
}

/// Fails unless the table's directory exists (it is created) and accepts a file.
void check_output_writable(const std::filesystem::path& out) {
    const std::filesystem::path dir =
        out.parent_path().empty() ? std::filesystem::path(".") : out.parent_path();
    common::ensure_output_directory(dir);
    common::write_text_atomic(common::temporary_path_for(out).string() + ".probe", "probe\n");
    std::filesystem::remove(common::temporary_path_for(out).string() + ".probe");
}

/// The options that reuse finished tables (--*-from, --retry-failed) must fit together.
void check_reuse_options(const SweepOptions& o) {
    const bool seeded = !o.stiffness_from.empty() || !o.damping_from.empty() || !o.impedance_from.empty();
    if (o.resume && seeded)
        throw common::Error(std::string(!o.stiffness_from.empty() ? "--stiffness-from"
                                        : !o.damping_from.empty() ? "--damping-from"
                                                                  : "--impedance-from") +
                            " is for a new sweep; --resume continues from the journal");
    if (!o.retry_failed.empty() && !seeded)
        throw common::Error("--retry-failed " + o.retry_failed +
                            ": needs --stiffness-from, --damping-from or --impedance-from (the table "
                            "whose failed cases are recomputed)");
}

/// Cases taken from finished tables (--stiffness-from, --damping-from, --impedance-from).
struct Seed {
    std::vector<CaseRecord> records;
    std::size_t stiffness = 0; ///< stiffness cases among them
    std::size_t retried = 0;   ///< failed cases left out to be recomputed (--retry-failed)
};

/// The records of the finished tables named by the options, less the failed ones of the kinds to retry;
/// reports on stderr how many damping and impedance jobs were taken.
Seed seed_from_tables(const SweepConfig& cfg, const SweepOptions& o) {
    Seed seed;
    const bool retry_stiffness = o.retry_failed == "stiffness" || o.retry_failed == "all";
    const bool retry_damping = o.retry_failed == "damping" || o.retry_failed == "all";
    const bool retry_impedance = o.retry_failed == "impedance" || o.retry_failed == "all";
    // a failed case (not converged and not flagged: flagged values are computed, their quality flag would
    // not change) is left out of the seed, so the sweep computes it again
    auto failed = [](const CaseRecord& r) {
        return r.status != static_cast<std::int32_t>(common::table::CaseStatus::converged) &&
               r.status != static_cast<std::int32_t>(common::table::CaseStatus::flagged);
    };
    std::vector<CaseRecord>& records = seed.records;
    if (!o.stiffness_from.empty()) {
        records =
            stiffness_records_from_table(cfg, common::EhlTable::read(o.stiffness_from), o.stiffness_from);
        if (retry_stiffness) {
            const std::size_t n = records.size();
            records.erase(std::remove_if(records.begin(), records.end(), failed), records.end());
            seed.retried += n - records.size();
        }
        seed.stiffness = records.size();
    }
    // the reused jobs of one kind, less the failed ones when they are to be recomputed
    auto take = [&](JobReuse reuse, bool retry, const char* kind, const std::string& from, std::size_t jobs) {
        if (retry) {
            const std::size_t n = reuse.records.size();
            reuse.records.erase(std::remove_if(reuse.records.begin(), reuse.records.end(), failed),
                                reuse.records.end());
            seed.retried += n - reuse.records.size();
        }
        if (!reuse.not_reused.empty())
            std::fprintf(stderr, "sweep: no %s jobs taken from %s: %s\n", kind, from.c_str(),
                         reuse.not_reused.c_str());
        else
            std::fprintf(stderr, "sweep: %zu of %zu %s jobs taken from %s\n", reuse.records.size(), jobs,
                         kind, from.c_str());
        records.insert(records.end(), std::make_move_iterator(reuse.records.begin()),
                       std::make_move_iterator(reuse.records.end()));
    };
    if (!o.damping_from.empty())
        take(damping_records_from_table(cfg, common::EhlTable::read(o.damping_from), o.damping_from),
             retry_damping, "damping", o.damping_from, cfg.damping_cases.size());
    if (!o.impedance_from.empty())
        take(impedance_records_from_table(cfg, common::EhlTable::read(o.impedance_from), o.impedance_from),
             retry_impedance, "impedance", o.impedance_from, cfg.impedance_jobs());
    return seed;
}

/// What rank 0 sets up before the cases run.
struct SweepPlan {
    SweepConfig cfg;
    std::vector<std::size_t> pending; ///< cases still to run
    std::size_t already = 0;          ///< cases journaled before this run
};

/// Setup on rank 0: config, output check, journal (new, resumed, or new with the cases of finished tables),
/// the cases still to run. Throws common::Error for bad input.
SweepPlan prepare(const SweepOptions& o) {
    if (o.out.empty()) throw common::Error("--out: a table path is required");
    SweepPlan plan;
    plan.cfg = load_sweep_config(o.config, o.overrides);
    const SweepConfig& cfg = plan.cfg;
    const std::filesystem::path out(o.out);
    check_output_writable(out);
    check_reuse_options(o);
    const Seed seed = seed_from_tables(cfg, o);
    SweepJournal j = o.resume ? SweepJournal::resume(out, cfg) : SweepJournal::create(out, cfg);
    if (!seed.records.empty()) { // journaled like finished cases, so a killed run resumes normally
        j.open_part(-1);
        for (const CaseRecord& r : seed.records)
            j.append(r);
        j.close_part();
    }
    if (!o.stiffness_from.empty())
        std::fprintf(stderr, "sweep: %zu stiffness cases taken from %s\n", seed.stiffness,
                     o.stiffness_from.c_str());
    if (!o.retry_failed.empty())
        std::fprintf(stderr, "sweep: %zu failed cases (%s) not taken: recomputed\n", seed.retried,
                     o.retry_failed.c_str());
    std::set<std::size_t> done;
    for (const CaseRecord& r : j.read_all())
        done.insert(r.spec.index);
    plan.already = done.size();
    for (std::size_t i = 0; i < cfg.cases(); ++i)
        if (!done.count(i)) plan.pending.push_back(i);
    return plan;
}

/// Rank 0's part of the run: the master thread serves the other ranks while the main thread computes cases
/// too (without thread support rank 0 only schedules; alone it computes everything); progress on stderr.
void run_rank0(const MpiEnvironment& mpi, const SweepPlan& plan, const std::vector<CaseSpec>& cases,
               SweepJournal& journal, KillSwitch& kill, OverheadClock& clock) {
    const SweepConfig& cfg = plan.cfg;
    const int size = mpi.size();
    std::fprintf(stderr,
                 "sweep: %zu cases (%zu M x %zu L x %zu kappa), %zu already journaled, %zu to run on %d "
                 "rank%s, grids %s\n",
                 cfg.cases(), cfg.M.size(), cfg.L.size(), cfg.kappa.size(), plan.already, plan.pending.size(),
                 size, size > 1 ? "s" : "", cfg.grid_rule().c_str());
    Progress progress(cfg.cases(), plan.already);
    Queue queue(schedule_order(cfg, plan.pending));
    if (size > 1 && mpi.threads()) {
        std::thread master([&] { serve(size, queue, progress); });
        try {
            work_locally(cfg, cases, queue, journal, &progress, kill, clock);
        } catch (...) {
            std::fprintf(stderr, "sweep: rank 0 failed; aborting the job (finished cases are journaled)\n");
            MPI_Abort(MPI_COMM_WORLD, 1);
        }
        master.join();
    } else if (size > 1) {
        serve(size, queue, progress); // no thread support: rank 0 only schedules
    } else {
        work_locally(cfg, cases, queue, journal, &progress, kill, clock);
    }
    progress.print(true);
}

/// Rank 0 at the end: the table from the journal, written to `out`; the journal removed.
void write_table(const SweepConfig& cfg, SweepJournal& journal, const std::string& out) {
    const std::vector<CaseRecord> records = journal.read_all();
    const common::EhlTable table = assemble_table(cfg, records);
    table.write(out);
    journal.remove();
    std::size_t failed = 0;
    for (const CaseRecord& r : records)
        if (r.status != 0) ++failed;
    std::fprintf(stderr, "sweep: wrote %s: %zu cases, %zu converged, %zu failed (see `ehl_tables info %s`)\n",
                 out.c_str(), records.size(), records.size() - failed, failed, out.c_str());
}

} // namespace

int run_sweep(int argc, char** argv, const SweepOptions& o) {
    // Bad command lines and configs fail before MPI starts (fast, and without an MPI runtime at all); under
    // mpirun only the first rank reports (the launcher's rank variables are read for that alone).
    try {
        if (o.out.empty()) throw common::Error("--out: a table path is required");
        (void)load_sweep_config(o.config, o.overrides);
    } catch (const common::Error&) {
        if (!first_rank_by_launcher()) return 1;
        throw;
    }
    MpiEnvironment mpi(argc, argv);
    const int rank = mpi.rank();

    // Setup on rank 0, then everyone agrees to go on or to stop.
    SweepPlan plan;
    std::string error;
    if (rank == 0) {
        try {
            plan = prepare(o);
        } catch (const common::Error& e) {
            error = e.what();
        }
    }
    error = agree(error);
    if (!error.empty()) {
        if (rank == 0) throw common::Error(error);
        return 1;
    }
    if (rank != 0) plan.cfg = load_sweep_config(o.config, o.overrides);
    const std::vector<CaseSpec> cases = enumerate_cases(plan.cfg);
    SweepJournal journal = SweepJournal::attach(o.out);
    journal.open_part(rank);
    KillSwitch kill(rank);
    OverheadClock clock;
    if (rank == 0) {
        run_rank0(mpi, plan, cases, journal, kill, clock);
    } else {
        try {
            work_remotely(plan.cfg, cases, journal, kill, clock);
        } catch (const std::exception& e) {
            std::fprintf(stderr,
                         "sweep: rank %d failed: %s; aborting the job (finished cases are journaled)\n", rank,
                         e.what());
            MPI_Abort(MPI_COMM_WORLD, 1);
        }
    }
    journal.close_part();
    report_overhead(clock, rank);
    if (rank == 0) write_table(plan.cfg, journal, o.out);
    return 0;
}

} // namespace ehl
