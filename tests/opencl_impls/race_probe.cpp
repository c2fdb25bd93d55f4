// Runs kernels/test/race_probe.cl once, a group of 64 work-items, on the device reel would
// pick (under the oclgrind wrapper: Oclgrind). Exit 0 when the launch ran; whether the race was
// seen is for the harness to read in Oclgrind's log (compare_implementations.cmake).

#include <cstdio>
#include <vector>

#include "kernels/host/context.h"
#include "kernels/host/error.h"
#include "kernels/host/kernel_args.h"

int main() {
    try {
        reel::ClContext cl({}, reel::KernelArgChecks::on);
        constexpr std::size_t kItems = 64;
        cl::Kernel probe = cl.kernel("test/race_probe.cl", "race_probe");
        cl::Buffer out = cl.buffer(kItems * sizeof(cl_int));
        reel::bind_kernel_args(cl, probe, reel::global<cl_int>(out));
        reel::launch_kernel(cl.queue(), probe, kItems, kItems);
        std::vector<cl_int> seen(kItems);
        reel::check_cl(
            cl.queue().enqueueReadBuffer(out, CL_TRUE, 0, kItems * sizeof(cl_int), seen.data()),
            "clEnqueueReadBuffer(race probe)");
        std::printf("race probe ran on %s\n", cl.device_description().name.c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
}
