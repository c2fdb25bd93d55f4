#include "bvh/embree_builder.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <limits>
#include <new>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <pmmintrin.h>
#include <xmmintrin.h>
#endif

#include "kernels/host/error.h"
#include "kernels/shared/aabb.h"

namespace reel {

struct EmbreeBuilder::Device {
    RTCDevice handle = nullptr;
    std::string last_error;  // set by Embree's error callback

    Device() {
        handle = rtcNewDevice("verbose=0");
        if (!handle)
            throw Error("embree: rtcNewDevice failed (error " +
                        std::to_string(rtcGetDeviceError(nullptr)) + ")");
        rtcSetDeviceErrorFunction(
            handle,
            [](void* self, RTCError code, const char* message) {
                static_cast<Device*>(self)->last_error =
                    std::string(message ? message : "") + " (error " + std::to_string(code) + ")";
            },
            this);
    }
    ~Device() { rtcReleaseDevice(handle); }
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;
};

namespace {

// Embree wants flush-to-zero and denormals-are-zero on the thread that calls it (DESIGN.md,
// toolchain notes). Scoped, so that the caller's own float code and our box recomputation
// keep IEEE denormals.
class FlushDenormalsScope {
  public:
#if defined(__SSE2__)
    FlushDenormalsScope() : ftz_(_MM_GET_FLUSH_ZERO_MODE()), daz_(_MM_GET_DENORMALS_ZERO_MODE()) {
        _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
        _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    }
    ~FlushDenormalsScope() {
        _MM_SET_FLUSH_ZERO_MODE(ftz_);
        _MM_SET_DENORMALS_ZERO_MODE(daz_);
    }

  private:
    unsigned ftz_, daz_;
#endif
};

// Embree's tree before conversion, allocated from its thread-local allocator (freed with
// the RTCBVH). A leaf has no children and `count` primitive ids.
struct TempNode {
    TempNode* children[2] = {nullptr, nullptr};
    const std::uint32_t* ids = nullptr;
    std::uint32_t count = 0;
};

void* create_node(RTCThreadLocalAllocator alloc, unsigned int, void*) {
    return new (rtcThreadLocalAlloc(alloc, sizeof(TempNode), alignof(TempNode))) TempNode;
}

void set_children(void* node, void** children, unsigned int count, void*) {
    auto* n = static_cast<TempNode*>(node);
    for (unsigned int i = 0; i < count && i < 2; ++i)
        n->children[i] = static_cast<TempNode*>(children[i]);
}

// Embree's boxes are ignored: ours are recomputed bitwise from triangle_bounds().
void set_bounds(void*, const RTCBounds**, unsigned int, void*) {}

void* create_leaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count,
                  void*) {
    auto* ids = static_cast<std::uint32_t*>(
        rtcThreadLocalAlloc(alloc, count * sizeof(std::uint32_t), alignof(std::uint32_t)));
    for (size_t i = 0; i < count; ++i) ids[i] = prims[i].primID;
    auto* leaf = new (rtcThreadLocalAlloc(alloc, sizeof(TempNode), alignof(TempNode))) TempNode;
    leaf->ids = ids;
    leaf->count = static_cast<std::uint32_t>(count);
    return leaf;
}

// Our layout from Embree's tree: node 0 the root, children as adjacent pairs allocated after
// their parent, leaves' ids concatenated in tri_indices. Boxes are then filled bottom-up
// (children always have higher indices than their parent).
Bvh convert(const TempNode* root, std::span<const Triangle> triangles) {
    Bvh bvh;
    bvh.tri_indices.reserve(triangles.size());
    bvh.nodes.push_back(BvhNode{});
    struct Item {
        const TempNode* temp;
        std::size_t index;
    };
    std::vector<Item> stack{{root, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        if (item.temp->count > 0) {
            bvh.nodes[item.index].left_or_first = static_cast<i32>(bvh.tri_indices.size());
            bvh.nodes[item.index].count = static_cast<i32>(item.temp->count);
            bvh.tri_indices.insert(bvh.tri_indices.end(), item.temp->ids,
                                   item.temp->ids + item.temp->count);
        } else {
            const std::size_t left = bvh.nodes.size();
            bvh.nodes.resize(left + 2);
            bvh.nodes[item.index].left_or_first = static_cast<i32>(left);
            stack.push_back({item.temp->children[1], left + 1});
            stack.push_back({item.temp->children[0], left});
        }
    }
    for (std::size_t i = bvh.nodes.size(); i-- > 0;) {
        BvhNode& n = bvh.nodes[i];
        Aabb box;
        if (n.count > 0) {
            box = triangle_bounds(triangles[bvh.tri_indices[n.left_or_first]]);
            for (i32 k = 1; k < n.count; ++k)
                box = aabb_union(box,
                                 triangle_bounds(triangles[bvh.tri_indices[n.left_or_first + k]]));
        } else {
            box = aabb_union(node_box(bvh.nodes[n.left_or_first]),
                             node_box(bvh.nodes[n.left_or_first + 1]));
        }
        set_node_box(n, box);
    }
    return bvh;
}

}  // namespace

EmbreeBuilder::EmbreeBuilder(const BuildSettings& settings, Quality quality)
    : settings_(settings), quality_(quality) {
    settings_.validate();
    FlushDenormalsScope ftz;
    device_ = std::make_unique<Device>();
}

EmbreeBuilder::~EmbreeBuilder() = default;

const char* EmbreeBuilder::name() const {
    switch (quality_) {
        case Quality::high:
            return "embree";
        case Quality::medium:
            return "embree-medium";
        case Quality::low:
            return "embree-low";
    }
    return "embree";
}

Bvh EmbreeBuilder::build(std::span<const Triangle> triangles) {
    const auto start = std::chrono::steady_clock::now();
    require_finite(triangles);
    if (triangles.size() > static_cast<std::size_t>(std::numeric_limits<i32>::max()) / 2)
        throw Error("embree: " + std::to_string(triangles.size()) +
                    " triangles are more than a Bvh can index");
    timings_ = BuildTimings{};
    Bvh bvh;
    if (!triangles.empty()) {
        std::vector<RTCBuildPrimitive> prims(triangles.size());
        for (std::size_t i = 0; i < triangles.size(); ++i) {
            const Aabb b = triangle_bounds(triangles[i]);
            prims[i] = RTCBuildPrimitive{b.lo.x, b.lo.y, b.lo.z, 0,
                                         b.hi.x, b.hi.y, b.hi.z, static_cast<unsigned>(i)};
        }
        const auto release = [](RTCBVH b) { rtcReleaseBVH(b); };
        std::unique_ptr<RTCBVHTy, decltype(release)> temp_bvh(rtcNewBVH(device_->handle), release);

        RTCBuildArguments args = rtcDefaultBuildArguments();
        args.buildQuality = quality_ == Quality::high     ? RTC_BUILD_QUALITY_HIGH
                            : quality_ == Quality::medium ? RTC_BUILD_QUALITY_MEDIUM
                                                          : RTC_BUILD_QUALITY_LOW;
        args.maxBranchingFactor = 2;
        // Embree counts the root as depth 1 and fails past maxDepth: depths 0..max_depth - 1 in
        // our terms. It stops SAH 8 levels above the cap and splits by object median there.
        args.maxDepth = static_cast<unsigned>(settings_.max_depth);
        args.sahBlockSize = 1;  // leaf cost K_I * N, not rounded up to SIMD blocks
        // Embree's minLeafSize is our leaf_size (at or below it, always a leaf) and its
        // maxLeafSize our max_leaf_size (SAH may stop only at or below it). Embree cannot
        // make leaves above RTC_BUILD_MAX_PRIMITIVES_PER_LEAF; smaller leaves are still valid.
        const unsigned cap = RTC_BUILD_MAX_PRIMITIVES_PER_LEAF;
        args.maxLeafSize = std::min(static_cast<unsigned>(settings_.max_leaf_size), cap);
        args.minLeafSize = std::min(static_cast<unsigned>(settings_.leaf_size), args.maxLeafSize);
        args.traversalCost = settings_.k_traversal;
        args.intersectionCost = settings_.k_intersect;
        args.bvh = temp_bvh.get();
        args.primitives = prims.data();
        args.primitiveCount = prims.size();
        args.primitiveArrayCapacity = prims.size();  // no spatial splits: each triangle once
        args.createNode = create_node;
        args.setNodeChildren = set_children;
        args.setNodeBounds = set_bounds;
        args.createLeaf = create_leaf;

        device_->last_error.clear();
        void* root = nullptr;
        {
            FlushDenormalsScope ftz;
            root = rtcBuildBVH(&args);
        }
        if (!root) throw Error("embree: rtcBuildBVH failed: " + device_->last_error);
        bvh = convert(static_cast<const TempNode*>(root), triangles);
    }
    timings_.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return bvh;
}

}  // namespace reel
