#include "kernels/host/device_choice.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

DeviceDescription device(const char* platform, const char* name, bool gpu, bool cpu = false,
                         const char* vendor = "", const char* icd = "") {
    DeviceDescription d;
    d.platform = platform;
    d.vendor = vendor;
    d.icd_file = icd;
    d.name = name;
    d.is_gpu = gpu;
    d.is_cpu = cpu || !gpu;
    d.opencl_c_version = "OpenCL C 1.2 ";
    return d;
}

const DeviceDescription kPocl = device("Portable Computing Language", "pthread-cpu", false, true,
                                       "The pocl project", "pocl.icd");
const DeviceDescription kRusticl =
    device("rusticl", "llvmpipe (LLVM 15.0.6, 256 bits)", false, true, "Mesa/X.org", "rusticl.icd");
const DeviceDescription kOclgrind =
    device("Oclgrind", "Oclgrind Simulator", true, true, "University of Bristol", "oclgrind.icd");
const DeviceDescription kNvidia = device("NVIDIA CUDA", "NVIDIA H100", true, false, "NVIDIA");

DeviceDescription clover() {
    DeviceDescription d =
        device("Clover", "AMD TURKS (DRM 2.50.0)", true, false, "Mesa", "mesa.icd");
    d.opencl_c_version = "OpenCL C 1.1 ";
    return d;
}

std::size_t chosen(const std::vector<DeviceDescription>& devices, DeviceRequest request = {}) {
    return choose_device(devices, request, std::nullopt).index;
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

TEST(DeviceChoice, DefaultOrderIsGpuThenPoclThenRusticlThenTheRest) {
    const DeviceDescription other = device("Some CPU Runtime", "cpu", false);
    // Every permutation of the list gives the same device: the order is not the loader's.
    std::vector<DeviceDescription> all = {other, kRusticl, kPocl, clover(), kNvidia};
    std::sort(all.begin(), all.end(),
              [](const auto& a, const auto& b) { return a.platform < b.platform; });
    do {
        EXPECT_EQ(all[chosen(all)].name, "NVIDIA H100");
    } while (std::next_permutation(all.begin(), all.end(), [](const auto& a, const auto& b) {
        return a.platform < b.platform;
    }));
    EXPECT_EQ(chosen({other, kRusticl, kPocl}), 2u);
    EXPECT_EQ(chosen({other, kRusticl}), 1u);
    EXPECT_EQ(chosen({other}), 0u);
    const DeviceChoice c = choose_device({kRusticl, kPocl}, {}, std::nullopt);
    EXPECT_EQ(c.index, 1u);
    EXPECT_NE(c.reason.find("PoCL"), std::string::npos) << c.reason;
}

TEST(DeviceChoice, TiesGoByPlatformNameThenDeviceIndex) {
    const DeviceDescription a1 = device("B runtime", "first", false),
                            a2 = device("B runtime", "second", false),
                            b = device("A runtime", "only", false);
    EXPECT_EQ(chosen({a1, a2, b}), 2u);
    EXPECT_EQ(chosen({a1, a2}), 0u);
    EXPECT_EQ(chosen({a2, a1}), 0u);  // the list's order within one platform
}

TEST(DeviceChoice, OclgrindOnlyWhenNamedOrAlone) {
    // It is a GPU and a CPU at once: neither rule 1 nor device.type picks it.
    EXPECT_EQ(chosen({kOclgrind, kPocl}), 1u);
    EXPECT_EQ(chosen({kOclgrind, kPocl}, DeviceType::gpu), 1u);
    EXPECT_EQ(chosen({kOclgrind, kPocl}, {DeviceType::any, "oclgrind"}), 0u);
    EXPECT_EQ(chosen({kOclgrind, kPocl}, {DeviceType::gpu, "OCLGRIND"}), 0u);
    // Under the oclgrind wrapper it is the only platform there is.
    EXPECT_EQ(chosen({kOclgrind}), 0u);
}

TEST(DeviceChoice, PlatformMatchesNameVendorOrIcdFile) {
    const std::vector<DeviceDescription> all = {kNvidia, kRusticl, kPocl, kOclgrind};
    EXPECT_EQ(chosen(all, {DeviceType::any, "pocl"}), 2u);      // vendor and ICD file
    EXPECT_EQ(chosen(all, {DeviceType::any, "Portable"}), 2u);  // name
    EXPECT_EQ(chosen(all, {DeviceType::any, "RUSTICL"}), 1u);   // name, any case
    EXPECT_EQ(chosen(all, {DeviceType::any, "mesa/x"}), 1u);    // vendor
    EXPECT_EQ(chosen(all, {DeviceType::any, "nvidia"}), 0u);
    // Named with a type it lacks: that platform's device, with a warning.
    const DeviceChoice c = choose_device(all, {DeviceType::gpu, "rusticl"}, std::nullopt);
    EXPECT_EQ(c.index, 1u);
    EXPECT_NE(c.warning.find("no OpenCL gpu device on platform 'rusticl'"), std::string::npos)
        << c.warning;
}

TEST(DeviceChoice, UnknownPlatformIsAnErrorListingThePlatforms) {
    const std::string what = test::error_text([] {
        choose_device({kPocl, kRusticl}, {DeviceType::any, "cuda"}, std::nullopt);
    });
    EXPECT_NE(what.find("device.platform 'cuda' matches no OpenCL platform"), std::string::npos)
        << what;
    EXPECT_NE(what.find("Portable Computing Language (pocl.icd)"), std::string::npos) << what;
    EXPECT_NE(what.find("rusticl (rusticl.icd)"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
}

TEST(DeviceChoice, APlatformWithoutDevicesIsNamedAsSuch) {
    DeviceDescription idle_rusticl;
    idle_rusticl.platform = "rusticl";
    idle_rusticl.icd_file = "rusticl.icd";
    const std::string what = test::error_text([&] {
        choose_device({kPocl}, {DeviceType::any, "rusticl"}, std::nullopt, {idle_rusticl});
    });
    EXPECT_NE(what.find("device.platform 'rusticl' names a platform without devices: rusticl "
                        "(rusticl.icd, no device; RUSTICL_ENABLE=swrast enables its CPU device)"),
              std::string::npos)
        << what;
    const std::string none =
        test::error_text([&] { choose_device({}, {}, std::nullopt, {idle_rusticl}); });
    EXPECT_NE(none.find("; platforms without devices: rusticl (rusticl.icd, no device"),
              std::string::npos)
        << none;
    // With devices of its own the same name is no error.
    EXPECT_EQ(chosen({kPocl, kRusticl}, {DeviceType::any, "rusticl"}), 1u);
}

TEST(DeviceChoice, APlatformThatCannotBuildTheKernelsIsNeverChosen) {
    EXPECT_EQ(chosen({clover(), kPocl}), 1u);
    EXPECT_EQ(chosen({clover(), kPocl}, DeviceType::gpu), 1u);  // falls back to a CPU
    EXPECT_NE(unusable_reason(clover()).find("OpenCL C 1.2"), std::string::npos);
    EXPECT_EQ(unusable_reason(kPocl), "");
    const std::string what = test::error_text([] {
        choose_device({clover(), kPocl}, {DeviceType::any, "clover"}, std::nullopt);
    });
    EXPECT_NE(what.find("AMD TURKS (DRM 2.50.0) offers OpenCL C 1.1"), std::string::npos) << what;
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
