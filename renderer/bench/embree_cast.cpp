#include "renderer/bench/embree_cast.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#ifdef REEL_WITH_EMBREE
#include "renderer/bench/embree_device.h"
#endif

namespace reel {

PrimaryRays primary_rays(const TraceParams& p) {
    PrimaryRays rays;
    rays.eye[0] = p.eye_x;
    rays.eye[1] = p.eye_y;
    rays.eye[2] = p.eye_z;
    rays.dirs.reserve(3ull * p.width * p.height * p.samples_x * p.samples_y);
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x)
            for (int j = 0; j < p.samples_y; ++j)
                for (int i = 0; i < p.samples_x; ++i) {
                    const float px = static_cast<float>(x) + (i + 0.5f) / p.samples_x;
                    const float py = static_cast<float>(y) + (j + 0.5f) / p.samples_y;
                    const float sx = 2.0f * px / p.width - 1.0f;
                    const float sy = 1.0f - 2.0f * py / p.height;
                    float d[3] = {p.forward_x + sx * p.right_x + sy * p.up_x,
                                  p.forward_y + sx * p.right_y + sy * p.up_y,
                                  p.forward_z + sx * p.right_z + sy * p.up_z};
                    const float inv = 1.0f / std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
                    for (const float c : d) rays.dirs.push_back(c * inv);
                }
    return rays;
}

#ifdef REEL_WITH_EMBREE

double embree_cast(RTCScene scene, const PrimaryRays& rays, int threads, long long* hits_out,
                   std::vector<int>* prims) {
    const std::size_t count = rays.count();
    if (prims) prims->assign(count, -1);
    std::vector<long long> hits(threads, 0);
    constexpr std::size_t kChunk = 64;  // rays, one reel work-group's worth at spp 1
    std::atomic<std::size_t> next{0};
    auto worker = [&](int w) {
        set_embree_float_modes();
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        long long h = 0;
        // Chunks of consecutive rays handed out on demand, as PoCL hands out reel's
        // work-groups: with a fixed half per thread, a vCPU that another job slows for a
        // while stretches the whole pass, which would flatter reel's ratio.
        for (;;) {
            const std::size_t lo = next.fetch_add(kChunk, std::memory_order_relaxed);
            if (lo >= count) break;
            const std::size_t hi = std::min(count, lo + kChunk);
            for (std::size_t r = lo; r < hi; ++r) {
                RTCRayHit rh;
                rh.ray.org_x = rays.eye[0];
                rh.ray.org_y = rays.eye[1];
                rh.ray.org_z = rays.eye[2];
                rh.ray.tnear = 0.0f;
                rh.ray.dir_x = rays.dirs[3 * r];
                rh.ray.dir_y = rays.dirs[3 * r + 1];
                rh.ray.dir_z = rays.dirs[3 * r + 2];
                rh.ray.time = 0.0f;
                rh.ray.tfar = std::numeric_limits<float>::infinity();
                rh.ray.mask = 0xFFFFFFFFu;
                rh.ray.id = 0;
                rh.ray.flags = 0;
                rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
                rtcIntersect1(scene, &context, &rh);
                const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
                h += hit;
                if (prims && hit) (*prims)[r] = static_cast<int>(rh.hit.primID);
            }
        }
        hits[w] = h;
    };
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w) pool.emplace_back(worker, w);
    for (std::thread& t : pool) t.join();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (hits_out) {
        *hits_out = 0;
        for (const long long h : hits) *hits_out += h;
    }
    return ms;
}

#else

double embree_cast(RTCScene, const PrimaryRays&, int, long long*, std::vector<int>*) { return 0; }

#endif

}  // namespace reel
