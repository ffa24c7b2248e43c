#include "ehl_tables/app/heap_policy.hpp"

#include <cstddef> // also defines __GLIBC__ (features.h), tested below
#include <cstdint>
#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace ehl {

namespace {

#if defined(__GLIBC__)
/// Grows the heap by about `bytes` of untouched address space and marks its 2 MiB-aligned part
/// MADV_HUGEPAGE, so that later first touches fault in 2 MiB pages instead of 4 KiB ones.
void reserve_huge_page_heap(std::size_t bytes) {
    constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
    // a block just below the mmap threshold cannot come from the small initial heap, so glibc extends the
    // break for it, by the top pad more; freed, it all becomes the untouched top chunk of the heap
    constexpr std::size_t probe_bytes = std::size_t{30} << 20;
    if (bytes <= probe_bytes) return;
    const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    mallopt(M_TOP_PAD, static_cast<int>(bytes - probe_bytes));
    void* const probe = malloc(probe_bytes);
    mallopt(M_TOP_PAD, 128 << 10); // glibc's default
    const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const auto start = reinterpret_cast<std::uintptr_t>(probe);
    const auto lo = (start + huge - 1) & ~(huge - 1);
    const auto hi = after & ~(huge - 1);
    // only where the block came from a heap grown by sbrk (not under sanitizers or other allocators)
    if (probe != nullptr && before != std::uintptr_t(-1) && after > before && start < after && hi > lo)
        madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE); // advice only: failure is harmless
    free(probe);
}
#endif

} // namespace

void keep_freed_heap_memory() {
#if defined(__GLIBC__)
    // large blocks from the heap up to glibc's maximum threshold (32 MiB on 64-bit; larger ones are still
    // mapped one by one), and the top of the heap never trimmed
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, -1);
    reserve_huge_page_heap(huge_page_heap_bytes);
#endif
}

} // namespace ehl
