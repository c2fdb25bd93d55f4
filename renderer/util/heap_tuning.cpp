#include "renderer/util/heap_tuning.h"

#include <climits>
#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace reel {

bool keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables && std::strstr(tunables, "glibc.malloc.")) return false;
    // glibc caps the mmap threshold at half its heap size (32 MB on 64-bit) and refuses larger
    // values; setting either threshold also stops both from moving.
    const int mmap_set = mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    const int trim_set = mallopt(M_TRIM_THRESHOLD, INT_MAX);
    return mmap_set == 1 && trim_set == 1;
#else
    return false;
#endif
}

}  // namespace reel
