// The allocator's thresholds (renderer/util/heap_tuning.h): fixed where the user has not tuned
// malloc, left alone where they have.

#include "renderer/util/heap_tuning.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace reel {
namespace {

// Sets GLIBC_TUNABLES for one test and restores what it was.
class ScopedTunables {
  public:
    explicit ScopedTunables(const char* value) {
        if (const char* old = std::getenv("GLIBC_TUNABLES")) old_ = old, had_ = true;
        if (value)
            setenv("GLIBC_TUNABLES", value, 1);
        else
            unsetenv("GLIBC_TUNABLES");
    }
    ~ScopedTunables() {
        if (had_)
            setenv("GLIBC_TUNABLES", old_.c_str(), 1);
        else
            unsetenv("GLIBC_TUNABLES");
    }

  private:
    std::string old_;
    bool had_ = false;
};

// AddressSanitizer replaces malloc, and its mallopt changes nothing (.ci/sanitize).
#if defined(__SANITIZE_ADDRESS__)
#define REEL_GLIBC_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REEL_GLIBC_MALLOC 0
#endif
#endif
#ifndef REEL_GLIBC_MALLOC
#define REEL_GLIBC_MALLOC 1
#endif

#if defined(__GLIBC__)
TEST(HeapTuning, FixesTheThresholdsWhereTheUserDidNot) {
    if (!REEL_GLIBC_MALLOC) GTEST_SKIP() << "malloc is the sanitizer's, not glibc's";
    {
        const ScopedTunables none(nullptr);
        EXPECT_TRUE(keep_freed_memory_for_reuse());
    }
    {
        const ScopedTunables other("glibc.rtld.nns=4");  // not malloc's
        EXPECT_TRUE(keep_freed_memory_for_reuse());
    }
}

TEST(HeapTuning, LeavesTheUsersMallocTunablesAlone) {
    const ScopedTunables mine("glibc.malloc.trim_threshold=1048576");
    EXPECT_FALSE(keep_freed_memory_for_reuse());
}
#endif

}  // namespace
}  // namespace reel
