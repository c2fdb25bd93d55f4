#include "renderer/bench/embree_anchor.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "bvh/error.h"
#include "renderer/cli/median.h"

#ifdef REEL_WITH_EMBREE
#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>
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

bool embree_anchor_available() { return true; }

AnchorResult embree_intersect_primary(std::span<const Triangle> triangles, const PrimaryRays& rays,
                                      int threads, int repeat) {
    // DESIGN.md: Embree wants flush-to-zero and denormals-are-zero on every calling thread.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    const std::string config = "threads=" + std::to_string(threads);
    RTCDevice device = rtcNewDevice(config.c_str());
    if (!device) throw Error("embree: rtcNewDevice failed");
    RTCScene scene = rtcNewScene(device);
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t n = triangles.size();
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    if (!v || !idx) {
        rtcReleaseGeometry(geom);
        rtcReleaseScene(scene);
        rtcReleaseDevice(device);
        throw Error("embree: cannot allocate the geometry buffers");
    }
    for (std::size_t t = 0; t < n; ++t) {
        const f32x4* vs[3] = {&triangles[t].v0, &triangles[t].v1, &triangles[t].v2};
        for (int k = 0; k < 3; ++k) {
            v[9 * t + 3 * k + 0] = vs[k]->x;
            v[9 * t + 3 * k + 1] = vs[k]->y;
            v[9 * t + 3 * k + 2] = vs[k]->z;
            idx[3 * t + k] = static_cast<unsigned>(3 * t + k);
        }
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene, geom);
    rtcReleaseGeometry(geom);
    rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
    AnchorResult result;
    auto start = std::chrono::steady_clock::now();
    rtcCommitScene(scene);
    result.build_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    const std::size_t count = rays.count();
    std::vector<long long> hits(threads, 0);
    auto worker = [&](int w) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
        RTCIntersectContext context;
        rtcInitIntersectContext(&context);
        const std::size_t lo = count * w / threads, hi = count * (w + 1) / threads;
        long long h = 0;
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
            h += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
        }
        hits[w] = h;
    };
    std::vector<double> times;
    for (int r = 0; r <= repeat; ++r) {  // r = 0 warms caches and Embree's lazy state
        start = std::chrono::steady_clock::now();
        std::vector<std::thread> pool;
        for (int w = 0; w < threads; ++w) pool.emplace_back(worker, w);
        for (std::thread& t : pool) t.join();
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        if (r > 0) times.push_back(ms);
    }
    result.trace_ms = median(times);
    result.rays = static_cast<long long>(count);
    for (const long long h : hits) result.hits += h;
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    return result;
}

#else

bool embree_anchor_available() { return false; }

AnchorResult embree_intersect_primary(std::span<const Triangle>, const PrimaryRays&, int, int) {
    throw Error("reel was built without Embree (REEL_WITH_EMBREE=OFF): no CPU anchor");
}

#endif

}  // namespace reel
