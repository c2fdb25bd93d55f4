#include "renderer/bench/embree_scene.h"

#include <chrono>
#include <string>

#include "kernels/host/error.h"

#ifdef REEL_WITH_EMBREE
#include "renderer/bench/embree_device.h"
#endif

namespace reel {

#ifdef REEL_WITH_EMBREE

bool embree_scene_available() { return true; }

struct EmbreeScene::Impl {
    explicit Impl(int threads) : device(threads) {}
    EmbreeDevice device;
    RTCScene scene = nullptr;
    ~Impl() {
        if (scene) rtcReleaseScene(scene);
    }
};

EmbreeScene::EmbreeScene(int threads) : impl_(std::make_unique<Impl>(threads)) {}

EmbreeScene::~EmbreeScene() = default;

double EmbreeScene::build(std::span<const Triangle> triangles, Quality quality) {
    set_embree_float_modes();
    if (impl_->scene) rtcReleaseScene(impl_->scene);
    impl_->scene = rtcNewScene(impl_->device.get());
    RTCGeometry geom = rtcNewGeometry(impl_->device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    const std::size_t n = triangles.size();
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * n));
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), n));
    if (!v || !idx) {
        rtcReleaseGeometry(geom);
        throw Error("embree: cannot allocate the geometry buffers of " + std::to_string(n) +
                    " triangles");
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
    rtcAttachGeometry(impl_->scene, geom);
    rtcReleaseGeometry(geom);
    rtcSetSceneBuildQuality(
        impl_->scene, quality == Quality::high ? RTC_BUILD_QUALITY_HIGH : RTC_BUILD_QUALITY_MEDIUM);
    const auto start = std::chrono::steady_clock::now();
    rtcCommitScene(impl_->scene);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    check_embree(impl_->device.get(), "rtcCommitScene over " + std::to_string(n) + " triangles");
    return ms;
}

RTCScene EmbreeScene::scene() const { return impl_->scene; }

#else

bool embree_scene_available() { return false; }

struct EmbreeScene::Impl {};

EmbreeScene::EmbreeScene(int) {
    throw Error("embree-scene needs reel built with Embree (REEL_WITH_EMBREE)");
}

EmbreeScene::~EmbreeScene() = default;

double EmbreeScene::build(std::span<const Triangle>, Quality) { return 0; }

RTCScene EmbreeScene::scene() const { return nullptr; }

#endif

}  // namespace reel
