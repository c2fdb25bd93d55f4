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
    // Blocks below 1 GB come from the heap (a frame's arrays at 10M triangles are 480 MB), and
    // the heap is never trimmed; setting either threshold also stops both from moving.
    const int mmap_set = mallopt(M_MMAP_THRESHOLD, 1 << 30);
    const int trim_set = mallopt(M_TRIM_THRESHOLD, INT_MAX);
    return mmap_set == 1 && trim_set == 1;
#else
    return false;
#endif
}

}  // namespace reel
