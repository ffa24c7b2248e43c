#include "ehl_tables/heap_policy.hpp"

#include <cstddef> // defines __GLIBC__ through <features.h> on glibc systems
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace ehl {

void keep_freed_heap_memory() {
#if defined(__GLIBC__)
    // large blocks from the heap up to glibc's maximum threshold (32 MiB on 64-bit; larger ones are still
    // mapped one by one), and the top of the heap never trimmed
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, -1);
#endif
}

} // namespace ehl
