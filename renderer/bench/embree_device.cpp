#include "renderer/bench/embree_device.h"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include "kernels/host/error.h"

namespace reel {

void set_embree_float_modes() {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

void check_embree(RTCDevice device, const std::string& what) {
    const RTCError error = rtcGetDeviceError(device);
    if (error != RTC_ERROR_NONE)
        throw Error("embree: " + what + " failed (error " + std::to_string(error) + ")");
}

EmbreeDevice::EmbreeDevice(int threads) {
    set_embree_float_modes();
    const std::string config = threads > 0 ? "threads=" + std::to_string(threads) : "";
    device_ = rtcNewDevice(config.c_str());
    if (!device_)
        throw Error("embree: rtcNewDevice failed (error " +
                    std::to_string(rtcGetDeviceError(nullptr)) + ")");
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

}  // namespace reel
