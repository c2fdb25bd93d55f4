#include "kernels/host/growing_buffer.h"

#include <algorithm>
#include <string>

namespace reel {

const cl::Buffer& GrowingBuffer::reserve(ClContext& cl, std::size_t bytes) {
    if (bytes > capacity_ || capacity_ == 0) {
        capacity_ = std::max<std::size_t>({bytes, capacity_ + capacity_ / 2, 16});
        buffer_ = cl.buffer(capacity_);
    }
    return buffer_;
}

const cl::Buffer& GrowingBuffer::upload(ClContext& cl, const void* data, std::size_t bytes,
                                        const char* what) {
    reserve(cl, bytes);
    if (bytes > 0)
        check_cl(cl.queue().enqueueWriteBuffer(buffer_, CL_TRUE, 0, bytes, data),
                 std::string("clEnqueueWriteBuffer(") + what + ")");
    return buffer_;
}

}  // namespace reel
