// libFuzzer target for the job input (see fuzz_entries.h); built with REEL_FUZZ=ON only.

#include "tests/fuzz/fuzz_entries.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    reel::fuzz::job_input(data, size);
    return 0;
}
