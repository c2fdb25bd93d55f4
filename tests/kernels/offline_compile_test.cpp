// Every OpenCL program variant the host can emit compiles for NVIDIA and AMD GPUs, which no
// machine of this project has: clang compiles the embedded sources offline, for
// nvptx64-nvidia-nvcl (PTX) and for amdgcn-amd-amdhsa gfx90a (to LLVM IR: Debian 12 has no
// ROCm device library, hence -nogpulib). The defines come from the functions the host builds
// them with, so a kernel or a switch that stops compiling on a GPU fails here, on PoCL's
// machine. Variants:
//  - the builder (kernels/build/gpu_builder.cl): the CPU and the GPU launch shape, for every
//    bin count from 4 to 64 (the larger of bvh.bins and bvh.top_bins sizes its arrays), and
//    its tree statistics (kernels/build/tree_stats.cl) in both shapes; and each of its stage
//    headers on its own (the Morton-order builder's, kernels/build/lbvh/, too);
//  - the Morton-order builder (kernels/build/lbvh.cl) in both shapes;
//  - the Whitted kernel: no feature, every feature alone, all of them, each at max_depth 0
//    and 6, in both pixel mappings; the ray counter; the 8-wide layout; the bench's cast in
//    both pixel mappings; the rig's pose kernels with and without normals and UVs.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "bvh/device_tree_stats.h"
#include "bvh/gpu_launch_shape.h"
#include "bvh/lbvh_builder.h"
#include "kernels/host/embedded_kernels.h"
#include "kernels/host/kernel_source.h"
#include "kernels/shared/build_params.h"
#include "renderer/trace/device_rig.h"
#include "renderer/trace/scene_upload.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

struct Target {
    const char* name;
    const char* flags;
};
constexpr Target kTargets[] = {
    {"nvidia", "-target nvptx64-nvidia-nvcl -S"},
    {"amd", "-target amdgcn-amd-amdhsa -mcpu=gfx90a -nogpulib -S -emit-llvm"},
};

struct Variant {
    std::string program;  // path under kernels/
    std::string defines;  // as the host passes them to clBuildProgram
};

// Compiles every variant for every target, two clang processes at a time, and fails once
// per variant that does not compile with the command and the start of clang's log.
void expect_all_compile(const std::vector<Variant>& variants) {
    if (std::string(REEL_OFFLINE_CLANG).empty())
        GTEST_SKIP() << "clang not found at configure time (Debian package clang): the kernels "
                        "cannot be compiled for NVIDIA and AMD here";
    test::ScratchDir dir;
    std::vector<std::string> sources;  // one expanded file per program
    for (const Variant& v : variants) {
        std::string name = v.program.substr(v.program.find('/') + 1);
        std::replace(name.begin(), name.end(), '/', '_');  // build/lbvh/x.h -> lbvh_x.h
        const std::string path = dir / name;
        if (!std::ifstream(path)) test::write_text(path, expand_kernel_source(v.program));
        sources.push_back(path);
    }
    struct Job {
        std::string command, log, what;
    };
    std::vector<Job> jobs;
    for (std::size_t i = 0; i < variants.size(); ++i)
        for (const Target& t : kTargets) {
            const std::string log = dir / ("log_" + std::to_string(jobs.size()) + ".txt");
            // The options ClContext::build_options() gives a device with a correctly rounded
            // divide, as NVIDIA's and AMD's report.
            jobs.push_back(
                {std::string(REEL_OFFLINE_CLANG) + " -x cl -cl-std=CL1.2 " +
                     "-Xclang -finclude-default-header " +
                     "-cl-fp32-correctly-rounded-divide-sqrt " + t.flags + " " +
                     variants[i].defines + " -o /dev/null " + sources[i] + " 2> " + log,
                 log,
                 variants[i].program + " for " + t.name + " with '" + variants[i].defines + "'"});
        }
    std::mutex failures_mutex;
    std::vector<std::string> failures;
    std::size_t next = 0;
    std::mutex next_mutex;
    auto worker = [&] {
        for (;;) {
            std::size_t j;
            {
                std::lock_guard<std::mutex> lock(next_mutex);
                if (next == jobs.size()) return;
                j = next++;
            }
            if (std::system(jobs[j].command.c_str()) == 0) continue;
            std::string log = test::read_text(jobs[j].log);
            if (log.size() > 1500) log = log.substr(0, 1500) + "...";
            std::lock_guard<std::mutex> lock(failures_mutex);
            failures.push_back(jobs[j].what + " does not compile:\n" + log);
        }
    };
    std::thread a(worker), b(worker);
    a.join();
    b.join();
    for (const std::string& f : failures) ADD_FAILURE() << f;
    std::printf("[ offline ] %zu compiles, %zu failed\n", jobs.size(), failures.size());
}

DeviceDescription cpu_device() {
    DeviceDescription d;
    d.is_cpu = true;
    d.compute_units = 2;
    d.local_mem_bytes = 512 * 1024;  // PoCL's
    return d;
}

DeviceDescription gpu_device() {
    DeviceDescription d;
    d.is_gpu = true;
    d.compute_units = 132;          // an H100
    d.local_mem_bytes = 48 * 1024;  // what OpenCL reports on NVIDIA
    return d;
}

TEST(OfflineCompile, EveryBuilderVariantCompilesForNvidiaAndAmd) {
    std::vector<Variant> variants;
    for (const DeviceDescription& device : {cpu_device(), gpu_device()}) {
        for (int bins_max = 4; bins_max <= REEL_SETTINGS_BINS_LIMIT; ++bins_max)
            variants.push_back({"build/gpu_builder.cl",
                                GpuLaunchShape::for_device(device, bins_max).defines(bins_max)});
        const GpuLaunchShape shape = GpuLaunchShape::for_device(device);
        variants.push_back(
            {"build/tree_stats.cl", DeviceTreeStats::defines(shape.wg_plan, shape.strided_loops)});
        variants.push_back({"build/lbvh.cl", LbvhLaunchShape::for_device(device).defines()});
    }
    expect_all_compile(variants);
}

// Each stage header of the builder includes what it uses, so any include order works: each
// compiles on its own, in both shapes.
TEST(OfflineCompile, EveryBuilderStageHeaderCompilesOnItsOwn) {
    std::vector<Variant> variants;
    for (const EmbeddedKernelFile& f : embedded_kernel_files()) {
        const std::string path(f.path);
        if (path.rfind("build/", 0) != 0 || path.size() < 2 || path.substr(path.size() - 2) != ".h")
            continue;
        for (const DeviceDescription& device : {cpu_device(), gpu_device()})
            variants.push_back({path, GpuLaunchShape::for_device(device).defines(16)});
    }
    EXPECT_GE(variants.size(), 2u * 10);
    expect_all_compile(variants);
}

TEST(OfflineCompile, TraceLayoutAndPoseProgramsCompileForNvidiaAndAmd) {
    std::vector<TraceFeatures> feature_sets(1);  // none
    TraceFeatures all;
    for (const TraceFeatureSwitch& s : kTraceFeatureSwitches) {
        TraceFeatures one;
        one.*s.flag = true;
        all.*s.flag = true;
        feature_sets.push_back(one);
    }
    feature_sets.push_back(all);
    std::vector<Variant> variants;
    for (const PixelMapping mapping : {PixelMapping::tiles, PixelMapping::spans}) {
        for (const TraceFeatures& f : feature_sets)
            for (const int max_depth : {0, 6})
                variants.push_back({"trace/whitted.cl",
                                    trace_defines(f, max_depth) + pixel_mapping_defines(mapping)});
        // The counting variant (Tracer::set_work_counting), with every feature on.
        variants.push_back(
            {"trace/whitted.cl",
             trace_defines(all, 6) + pixel_mapping_defines(mapping) + " -D REEL_COUNT_WORK"});
        variants.push_back({"bench/cast.cl", pixel_mapping_defines(mapping)});
    }
    variants.push_back({"trace/count_rays.cl", ""});
    variants.push_back({"trace/collapse.cl", ""});
    for (const bool normals : {false, true})
        for (const bool uvs : {false, true})
            variants.push_back({"rig/pose.cl", rig_defines(normals, uvs)});
    expect_all_compile(variants);
}

}  // namespace
}  // namespace reel
