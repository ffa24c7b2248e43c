#pragma once
/// Process-wide heap policy of the EHL programs.

namespace ehl {

/// Keeps freed heap memory in the process instead of returning it to the kernel (glibc mallopt: no mmap
/// for large blocks, no trimming). A solve allocates its grid hierarchy afresh; without this, every case of
/// a sweep touches ~1000 new pages (129^2) and pays their page faults again, which costs 15 us each on the
/// 2-vCPU VM of the benchmarks (~7 % of a 129^2 case). Call once at the start of main(); a no-op where the
/// allocator has no such options.
void keep_freed_heap_memory();

} // namespace ehl
