#include "renderer/bench/embree_dynamic_scene.h"

#include <chrono>
#include <string>
#include <vector>

#include "kernels/host/error.h"

#ifdef REEL_WITH_EMBREE
#include "renderer/bench/embree_device.h"
#endif

namespace reel {

#ifdef REEL_WITH_EMBREE

struct EmbreeDynamicScene::Impl {
    explicit Impl(int threads) : device(threads) {}
    ~Impl() {
        if (geometry) rtcReleaseGeometry(geometry);
        if (scene) rtcReleaseScene(scene);
    }
    EmbreeDevice device;
    RTCScene scene = nullptr;
    RTCGeometry geometry = nullptr;
    // Triangle soup: 3 vertices of 3 floats per triangle, and one float more, since Embree
    // reads the last vertex with a 16-byte load (rtcSetSharedGeometryBuffer's padding rule).
    std::vector<float> vertices;
    // 3t, 3t+1, 3t+2, written when the buffers are created; one more, so that an empty
    // frame's pointer is not null either.
    std::vector<unsigned> indices;
    std::size_t triangles = 0;  // of the buffers shared with the geometry
    bool shared = false;
};

EmbreeDynamicScene::EmbreeDynamicScene(int threads) : impl_(std::make_unique<Impl>(threads)) {
    RTCDevice device = impl_->device.get();
    impl_->scene = rtcNewScene(device);
    rtcSetSceneFlags(impl_->scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_LOW);
    impl_->geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(impl_->geometry, RTC_BUILD_QUALITY_LOW);
    rtcAttachGeometry(impl_->scene, impl_->geometry);
    check_embree(device, "creating the dynamic LOW scene");
}

EmbreeDynamicScene::~EmbreeDynamicScene() = default;

double EmbreeDynamicScene::build(std::span<const Triangle> triangles) {
    set_embree_float_modes();
    Impl& m = *impl_;
    const std::size_t n = triangles.size();
    const bool recreate = !m.shared || m.triangles != n;
    if (recreate) {
        m.vertices.assign(9 * n + 1, 0.0f);
        m.indices.resize(3 * n + 1);
        for (std::size_t i = 0; i < m.indices.size(); ++i) m.indices[i] = static_cast<unsigned>(i);
    }
    // The frame's vertices, written in place as a posing step would (untimed, see the header).
    float* v = m.vertices.data();
    for (const Triangle& t : triangles)
        for (const f32x4* p : {&t.v0, &t.v1, &t.v2}) {
            *v++ = p->x;
            *v++ = p->y;
            *v++ = p->z;
        }
    const auto start = std::chrono::steady_clock::now();
    if (recreate) {
        rtcSetSharedGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                   m.vertices.data(), 0, 3 * sizeof(float), 3 * n);
        rtcSetSharedGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                   m.indices.data(), 0, 3 * sizeof(unsigned), n);
        m.shared = true;
        m.triangles = n;
    } else {
        rtcUpdateGeometryBuffer(m.geometry, RTC_BUFFER_TYPE_VERTEX, 0);
    }
    rtcCommitGeometry(m.geometry);
    rtcCommitScene(m.scene);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    check_embree(m.device.get(),
                 "the dynamic LOW scene's frame over " + std::to_string(n) + " triangles");
    return ms;
}

RTCScene EmbreeDynamicScene::scene() const { return impl_->scene; }

#else

struct EmbreeDynamicScene::Impl {};

EmbreeDynamicScene::EmbreeDynamicScene(int) {
    throw Error("embree-scene-low needs reel built with Embree (REEL_WITH_EMBREE)");
}

EmbreeDynamicScene::~EmbreeDynamicScene() = default;

double EmbreeDynamicScene::build(std::span<const Triangle>) { return 0; }

RTCScene EmbreeDynamicScene::scene() const { return nullptr; }

#endif

}  // namespace reel
