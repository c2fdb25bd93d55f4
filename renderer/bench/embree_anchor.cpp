#include "renderer/bench/embree_anchor.h"

#include "kernels/host/error.h"
#include "renderer/bench/embree_scene.h"

namespace reel {

#ifdef REEL_WITH_EMBREE

bool embree_anchor_available() { return true; }

struct EmbreeAnchor::Impl {
    explicit Impl(int threads_) : scene(threads_), threads(threads_) {}
    EmbreeScene scene;
    int threads = 1;
    double build_ms = 0;
};

EmbreeAnchor::EmbreeAnchor(std::span<const Triangle> triangles, int threads)
    : impl_(std::make_unique<Impl>(threads)) {
    impl_->build_ms = impl_->scene.build(triangles, EmbreeScene::Quality::high);
}

EmbreeAnchor::~EmbreeAnchor() = default;

double EmbreeAnchor::build_ms() const { return impl_->build_ms; }

double EmbreeAnchor::trace(const PrimaryRays& rays, long long* hits, std::vector<int>* prims) {
    return embree_cast(impl_->scene.scene(), rays, impl_->threads, hits, prims);
}

#else

bool embree_anchor_available() { return false; }

struct EmbreeAnchor::Impl {};

EmbreeAnchor::EmbreeAnchor(std::span<const Triangle>, int) {
    throw Error("reel was built without Embree (REEL_WITH_EMBREE=OFF): no CPU anchor");
}

EmbreeAnchor::~EmbreeAnchor() = default;

double EmbreeAnchor::build_ms() const { return 0; }

double EmbreeAnchor::trace(const PrimaryRays&, long long*, std::vector<int>*) { return 0; }

#endif

}  // namespace reel
