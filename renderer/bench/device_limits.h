#pragma once
// The floors the benchmark sets its figures against, measured on the device in the same run
// (never assumed): global-memory bandwidth from a plain copy kernel, and the cost of one
// kernel launch from empty kernels. Plus the machine's name for the report.

#include <cstddef>
#include <string>

#include "renderer/plot/csv_table.h"

namespace reel {

class ClContext;

struct DeviceLimits {
    double copy_gb_per_s = 0;    // (bytes read + bytes written) / kernel time, best of reps
    std::size_t copy_bytes = 0;  // size of each of the two buffers
    double launch_us = 0;        // empty kernel, enqueued back to back, one clFinish, per launch
    double launch_sync_us = 0;   // empty kernel + clFinish after each (a host round trip)
};

// About 0.5 s on PoCL with the default 64 MiB buffers (clamped to the device's max alloc).
DeviceLimits measure_device_limits(ClContext& cl, std::size_t bytes = std::size_t(64) << 20);

struct MachineInfo {
    std::string cpu_model;    // "model name" of /proc/cpuinfo, or "unknown"
    int cpu_threads = 0;      // processors listed there
    std::string device;       // OpenCL platform / device name, "" when there is none
    std::string device_type;  // gpu | cpu | other
};

MachineInfo machine_info(const ClContext* cl);

// machine.csv: one row, the machine and the measured limits.
CsvTable machine_table(const MachineInfo& machine, const DeviceLimits& limits);
// Measures and writes DIR/machine.csv; returns the limits.
DeviceLimits write_machine_csv(ClContext& cl, const std::string& dir);
// DIR/machine.csv for a run that opened no device (`reel bench scale` without the gpu
// builder): the CPU only, no device, limits nan (not measured).
void write_host_machine_csv(const std::string& dir);

}  // namespace reel
