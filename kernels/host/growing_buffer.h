#pragma once
// A device buffer reused from frame to frame: reallocated only when a frame needs more than it
// holds, and then by half again as much, so that a slowly growing animation reallocates rarely.

#include <cstddef>

#include "kernels/host/context.h"

namespace reel {

class GrowingBuffer {
  public:
    // At least `bytes` (and at least 16: OpenCL has no empty buffers). What it held is gone
    // when it had to grow.
    const cl::Buffer& reserve(ClContext& cl, std::size_t bytes);

    // reserve(), then a blocking write of `bytes` from `data`. `what` names the data in the
    // error of a failed write.
    const cl::Buffer& upload(ClContext& cl, const void* data, std::size_t bytes, const char* what);

    const cl::Buffer& buffer() const { return buffer_; }
    std::size_t capacity() const { return capacity_; }  // bytes allocated; 0 before the first use

  private:
    cl::Buffer buffer_;
    std::size_t capacity_ = 0;
};

}  // namespace reel
