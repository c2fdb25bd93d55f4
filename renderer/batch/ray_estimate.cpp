#include "renderer/batch/ray_estimate.h"

#include "renderer/trace/scene_upload.h"

namespace reel {

RayCounts ray_bound(const FrameScene& scene, const RenderSettings& settings) {
    // The same feature flags the trace program is compiled with: a kind the kernel has no
    // code for is never spawned.
    const TraceFeatures f = scene_features(scene);
    const int children = f.refraction ? 2 : f.mirror ? 1 : 0;
    const int depth = children > 0 ? settings.max_depth : 0;
    double per_level = 1, traced_per_sample = 0;
    for (int d = 0; d <= depth; ++d) {
        traced_per_sample += per_level;
        per_level *= children;
    }
    const SampleGrid grid = sample_grid(settings.spp);
    RayCounts r;
    r.primary = static_cast<double>(settings.width) * settings.height * grid.x * grid.y;
    r.secondary = r.primary * (traced_per_sample - 1);
    r.shadow = (r.primary + r.secondary) * static_cast<double>(scene.lights.size());
    return r;
}

RayCounts bound_fractions(const RayCounts& counted, const RayCounts& bound) {
    const auto fraction = [](double n, double most) { return most > 0 ? n / most : 1.0; };
    return {fraction(counted.primary, bound.primary), fraction(counted.shadow, bound.shadow),
            fraction(counted.secondary, bound.secondary)};
}

RayCounts predicted_rays(const RayCounts& bound, const RayCounts& fractions) {
    return {bound.primary * fractions.primary, bound.shadow * fractions.shadow,
            bound.secondary * fractions.secondary};
}

}  // namespace reel
