#pragma once
// Scenes built in code for the renderer tests, the device render path (upload, GpuBuilder,
// Tracer) and image comparisons. Small on purpose: 2 cores and PoCL run the whole suite.

#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "bvh/builder.h"
#include "renderer/trace/reference_tracer.h"
#include "renderer/trace/tracer.h"
#include "sequences/frame_scene.h"
#include "tests/support/shared_context.h"

namespace reel::test {

// Appends geometry to a scene. Every triangle gets vertex normals (the face normal for flat
// shapes) and UVs; call drop_normals/drop_uvs for scenes that should not have them.
class SceneBuilder {
  public:
    explicit SceneBuilder(FrameScene& scene) : scene_(scene) {}

    std::uint32_t material(const Material& m);
    void triangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, std::uint32_t material, glm::dvec3 na,
                  glm::dvec3 nb, glm::dvec3 nc, glm::dvec2 ta = {0, 0}, glm::dvec2 tb = {1, 0},
                  glm::dvec2 tc = {0, 1});
    void flat_triangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, std::uint32_t material);
    // Quad a b c d (counter-clockwise seen from the front) as cells x cells quads of two
    // triangles, UVs 0..uv_scale. `checker` alternates with material_b.
    void quad(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d, std::uint32_t material,
              int cells = 1, double uv_scale = 1.0, int checker_material = -1);
    // Axis-aligned box of half extents `half` around `centre`, rotated by `yaw` (radians)
    // about the y axis, faces outwards, each face cells x cells.
    void box(glm::dvec3 centre, glm::dvec3 half, double yaw, std::uint32_t material, int cells = 1,
             double uv_scale = 1.0);
    // UV sphere, outward winding, smooth vertex normals.
    void sphere(glm::dvec3 centre, double radius, int slices, int stacks, std::uint32_t material);

    void drop_normals() { scene_.normals.clear(); }
    void drop_uvs() { scene_.uvs.clear(); }

  private:
    FrameScene& scene_;
};

Material diffuse(glm::vec3 colour);

// The two lights most test scenes use. `toward` is the way the sun's light travels; it is
// normalised here, so callers may pass any length.
Light point_light(glm::vec3 position, float intensity, glm::vec3 color = glm::vec3(1.0f));
Light sun_light(glm::vec3 toward, float intensity);

// A scene's triangles on the device and a BVH over them by any builder (the builder owns the
// BVH's buffers, so it lives as long as they are used).
struct DeviceScene {
    cl::Buffer triangles;
    std::unique_ptr<DeviceBuilder> builder;
    DeviceBvh bvh;
};
DeviceScene build_on_device(const std::vector<Triangle>& triangles,
                            const std::string& builder = kDeviceBuilder,
                            const BuildSettings& settings = {});

// Uploads the triangles, builds the BVH with the device builder and renders with `tracer` (a
// fresh one when null).
Image render_device(const FrameScene& scene, const Camera& camera, const RenderSettings& settings,
                    TraceStats* stats = nullptr, Tracer* tracer = nullptr);

struct ImageDiff {
    double mean_abs = 0;       // over the RGB channels of every pixel
    double max_abs = 0;        // largest channel difference
    int pixels_over = 0;       // pixels with a channel off by more than the threshold
    double fraction_over = 0;  // pixels_over / pixel count
};
ImageDiff compare_images(const Image& a, const Image& b, double threshold = 0.02);
std::string describe(const ImageDiff& d);

bool all_finite(const Image& image);

// Writes $REEL_TEST_DUMP_DIR/<name>.pfm (RGB float) when that variable is set, for a look at
// what a test rendered (`oiiotool x.pfm --colorconvert linear sRGB -o x.png`).
void dump_image(const Image& image, const std::string& name);

// The three feature clips of the reference comparison.
struct TestScene {
    FrameScene scene;
    Camera camera;
    RenderSettings settings;
};
TestScene shadows_scene();
TestScene mirror_scene();  // mirror sphere, planar mirror, textured boxes
TestScene glass_scene();   // glass sphere and glass cube seen at grazing angles

}  // namespace reel::test
