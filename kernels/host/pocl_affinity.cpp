#include "kernels/host/pocl_affinity.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

namespace reel {

bool pocl_pinning_fits(const std::vector<int>& allowed, int online, const char* max_threads) {
    if (online <= 0) return false;
    int workers = online;
    if (max_threads != nullptr && *max_threads != '\0') {
        char* end = nullptr;
        const long n = std::strtol(max_threads, &end, 10);
        if (*end != '\0' || n <= 0 || n > online) return false;
        workers = static_cast<int>(n);
    }
    // Worker i goes to CPU i: each of CPUs 0 .. workers - 1 must be allowed.
    for (int cpu = 0; cpu < workers; ++cpu)
        if (std::find(allowed.begin(), allowed.end(), cpu) == allowed.end()) return false;
    return true;
}

bool pin_pocl_workers_by_default() {
    if (std::getenv("POCL_AFFINITY") != nullptr) return false;  // the user's choice stands
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) != 0) return false;
    std::vector<int> allowed;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu)
        if (CPU_ISSET(cpu, &set)) allowed.push_back(cpu);
    const int online = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
    if (!pocl_pinning_fits(allowed, online, std::getenv("POCL_MAX_PTHREAD_COUNT"))) return false;
    return setenv("POCL_AFFINITY", "1", 0) == 0;
}

}  // namespace reel
