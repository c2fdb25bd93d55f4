#pragma once
// PoCL's CPU device runs kernels on one worker thread per CPU, which it leaves unpinned
// unless POCL_AFFINITY=1. Unpinned, the scheduler may park a worker beside the host thread or
// the other worker after a stretch of host-only work, and a level-by-level build, which
// waits for every launch, runs at the speed of the slower core. Measured on the
// development machine (2 vCPUs, reel bvh at 100K triangles, six alternating rounds): 11.6 to
// 12.2 ms pinned, 11.9 to 15.2 ms unpinned; right after a host builder's 75 ms, 12.1 against
// 16.2 ms.
//
// PoCL pins worker i to CPU i, whatever CPUs the process may use. Inside a cpuset (a Slurm
// job step, `taskset`) those may not include CPU i, and the pinning then fails, so reel
// pins only when the process may run on every online CPU and PoCL would start no more
// workers than there are CPUs.

#include <vector>

namespace reel {

// Whether PoCL's pinning (worker i on CPU i) stays inside `allowed` (the CPUs this process
// may run on) with `online` CPUs and PoCL's POCL_MAX_PTHREAD_COUNT value (null when unset).
bool pocl_pinning_fits(const std::vector<int>& allowed, int online, const char* max_threads);

// Sets POCL_AFFINITY=1 for this process where pocl_pinning_fits() and the user has not set
// POCL_AFFINITY; returns whether it did. Call before the first OpenCL call (PoCL reads its
// options once, when it starts its workers): the `reel` CLI does, first thing.
bool pin_pocl_workers_by_default();

}  // namespace reel
