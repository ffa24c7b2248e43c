#pragma once
/// Wall and CPU clocks of the solvers' run summaries.

#include <chrono>
#include <ctime>

namespace ehl {

using Clock = std::chrono::steady_clock;

/// Wall time since t0 [s].
inline double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of the calling thread [s].
inline double thread_cpu_s() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

} // namespace ehl
