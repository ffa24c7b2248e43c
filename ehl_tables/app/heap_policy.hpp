#pragma once
/// Process-wide heap policy of the EHL programs.

#include <cstddef>

namespace ehl {

/// Address space [bytes] of the heap that keep_freed_heap_memory() prepares for transparent huge pages.
inline constexpr std::size_t huge_page_heap_bytes = std::size_t{256} << 20;

/// Keeps freed heap memory in the process instead of returning it to the kernel (glibc mallopt: no mmap
/// for large blocks, no trimming), and asks the kernel to back the next huge_page_heap_bytes of the heap
/// with 2 MiB transparent huge pages (madvise MADV_HUGEPAGE; the memory is not touched here). A solve
/// allocates its grid hierarchy afresh; with 4 KiB pages a cold 257^2 solve first-touches ~6500 pages at
/// ~15 us each on the 2-vCPU VM of the benchmarks (~0.1 s), and without the no-trim policy every case of a
/// sweep pays them again. Call once at the start of main(), before any large allocation; a no-op where the
/// allocator or the kernel has no such options.
void keep_freed_heap_memory();

} // namespace ehl
