#include "kernels/host/device_choice.h"

#include <gtest/gtest.h>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

DeviceDescription device(const char* platform, const char* name, bool gpu) {
    DeviceDescription d;
    d.platform = platform;
    d.name = name;
    d.is_gpu = gpu;
    d.is_cpu = !gpu;
    return d;
}

const std::vector<DeviceDescription> kCpuThenGpu = {
    device("Portable Computing Language", "pthread-cpu", false),
    device("NVIDIA CUDA", "NVIDIA H100", true)};

TEST(DeviceChoice, AnyPrefersGpu) {
    EXPECT_EQ(choose_device(kCpuThenGpu, DeviceType::any, std::nullopt).index, 1u);
}

TEST(DeviceChoice, CpuPicksCpu) {
    const DeviceChoice c = choose_device(kCpuThenGpu, DeviceType::cpu, std::nullopt);
    EXPECT_EQ(c.index, 0u);
    EXPECT_TRUE(c.warning.empty());
}

TEST(DeviceChoice, MissingGpuFallsBackWithWarning) {
    const std::vector<DeviceDescription> cpu_only = {kCpuThenGpu[0]};
    const DeviceChoice c = choose_device(cpu_only, DeviceType::gpu, std::nullopt);
    EXPECT_EQ(c.index, 0u);
    EXPECT_NE(c.warning.find("no OpenCL gpu device"), std::string::npos);
}

TEST(DeviceChoice, OverrideMatchesSubstringCaseInsensitively) {
    EXPECT_EQ(choose_device(kCpuThenGpu, DeviceType::gpu, std::string("portable")).index, 0u);
    EXPECT_EQ(choose_device(kCpuThenGpu, DeviceType::cpu, std::string("h100")).index, 1u);
}

TEST(DeviceChoice, OverrideWithoutMatchNamesRequestAndListsDevices) {
    const std::string what = test::error_text(
        [] { choose_device(kCpuThenGpu, DeviceType::any, std::string("nonexistent")); });
    EXPECT_NE(what.find("REEL_DEVICE='nonexistent'"), std::string::npos) << what;
    EXPECT_NE(what.find("pthread-cpu"), std::string::npos) << what;
    EXPECT_NE(what.find("NVIDIA H100"), std::string::npos) << what;
}

TEST(DeviceChoice, NoDevicesIsAnError) {
    EXPECT_THROW(choose_device({}, DeviceType::any, std::nullopt), Error);
}

TEST(DeviceChoice, ParsesDeviceTypes) {
    EXPECT_EQ(parse_device_type("gpu"), DeviceType::gpu);
    EXPECT_EQ(parse_device_type("cpu"), DeviceType::cpu);
    EXPECT_EQ(parse_device_type("any"), DeviceType::any);
    EXPECT_THROW(parse_device_type("fpga"), Error);
}

}  // namespace
}  // namespace reel
