#pragma once
// A GPU of round figures for the time models' tests (gpu_time_model_test, lbvh_time_model_test):
// 1e9 bytes a ms at full efficiency, 100 SMs, 4 us a launch, 10 us a sync.

#include "renderer/bench/gpu_time_model.h"

namespace reel::test {

inline GpuSpec simple_gpu() {
    GpuSpec g;
    g.name = "test";
    g.bandwidth_gb_s = 1000;  // 1e9 bytes a ms at efficiency 1
    g.bandwidth_efficiency = 1.0;
    g.sms = 100;
    g.launch_us = 4;
    g.sync_us = 10;
    g.memory_latency_us = 0.5;
    g.subtree_op_ns = 20;
    return g;
}

}  // namespace reel::test
