#pragma once
// What every Embree anchor of renderer/bench sets up alike: an RTCDevice, the float modes
// Embree wants on each calling thread, and one-line errors from the device's error code.
// Included only by .cpp files built with Embree (REEL_WITH_EMBREE); the anchors' own headers
// keep Embree out of their includers.

#include <embree3/rtcore.h>

#include <string>

namespace reel {

// DESIGN.md: Embree wants flush-to-zero and denormals-are-zero on every calling thread.
void set_embree_float_modes();

// Throws Error "embree: WHAT failed (error N)" when the device holds an error.
void check_embree(RTCDevice device, const std::string& what);

// An Embree device with `threads` threads (0: Embree's default, every hardware thread),
// released with this object. Throws Error when rtcNewDevice fails.
class EmbreeDevice {
  public:
    explicit EmbreeDevice(int threads);
    ~EmbreeDevice();
    EmbreeDevice(const EmbreeDevice&) = delete;
    EmbreeDevice& operator=(const EmbreeDevice&) = delete;

    RTCDevice get() const { return device_; }

  private:
    RTCDevice device_ = nullptr;
};

}  // namespace reel
