#pragma once
// One OpenCL context (PoCL here) per test binary. Programs are cached in the context, so the
// tests of a binary share their kernel compiles instead of paying them once each.

#include "kernels/host/context.h"

namespace reel::test {

inline ClContext& shared_context() {
    static ClContext cl(DeviceType::any);
    return cl;
}

}  // namespace reel::test
