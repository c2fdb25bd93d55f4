#include "renderer/bench/instanced_meshes.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "kernels/host/error.h"

namespace reel {
namespace {

// A float in [0, 1) from 24 bits of the engine: the same on every standard library.
struct Uniform {
    std::mt19937 engine;
    float operator()() { return static_cast<float>(engine() >> 8) * (1.0f / 16777216.0f); }
    float in(float lo, float hi) { return lo + (hi - lo) * (*this)(); }
};

// A mesh moved to its box centre and scaled to a unit box diagonal.
std::vector<Triangle> normalized(const std::vector<Triangle>& mesh) {
    f32x4 lo = mesh[0].v0, hi = mesh[0].v0;
    for (const Triangle& t : mesh)
        for (const f32x4& v : {t.v0, t.v1, t.v2}) {
            lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z), 0};
            hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z), 0};
        }
    const float cx = 0.5f * (lo.x + hi.x), cy = 0.5f * (lo.y + hi.y), cz = 0.5f * (lo.z + hi.z);
    const float dx = hi.x - lo.x, dy = hi.y - lo.y, dz = hi.z - lo.z;
    const float diagonal = std::sqrt(dx * dx + dy * dy + dz * dz);
    const float s = diagonal > 0 ? 1.0f / diagonal : 1.0f;
    std::vector<Triangle> out = mesh;
    for (Triangle& t : out)
        for (f32x4* v : {&t.v0, &t.v1, &t.v2})
            *v = {(v->x - cx) * s, (v->y - cy) * s, (v->z - cz) * s, 0};
    return out;
}

// A rotation matrix from a uniformly random unit quaternion (Shoemake's method).
struct Rotation {
    float m[3][3];
};
Rotation random_rotation(Uniform& u) {
    const float u1 = u(), u2 = 6.28318530718f * u(), u3 = 6.28318530718f * u();
    const float a = std::sqrt(1 - u1), b = std::sqrt(u1);
    const float x = a * std::sin(u2), y = a * std::cos(u2), z = b * std::sin(u3),
                w = b * std::cos(u3);
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
             {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
             {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
}

}  // namespace

std::vector<Triangle> instanced_mesh_scene(const std::vector<std::vector<Triangle>>& meshes,
                                           long long triangles, std::uint32_t seed) {
    if (meshes.empty()) throw Error("instanced scene: no meshes given");
    std::vector<std::vector<Triangle>> units;
    long long per_cycle = 0;
    for (const std::vector<Triangle>& mesh : meshes) {
        if (mesh.empty()) throw Error("instanced scene: a mesh without triangles");
        units.push_back(normalized(mesh));
        per_cycle += static_cast<long long>(mesh.size());
    }
    // About one instance per unit volume: the cube's side from the instance count to come.
    const double instances =
        std::max(1.0, std::ceil(double(triangles) * double(units.size()) / double(per_cycle)));
    const float side = static_cast<float>(std::cbrt(instances));
    Uniform u{std::mt19937(seed)};
    std::vector<Triangle> scene;
    scene.reserve(static_cast<std::size_t>(triangles) + units.back().size());
    for (std::size_t k = 0; static_cast<long long>(scene.size()) < triangles; ++k) {
        const std::vector<Triangle>& mesh = units[k % units.size()];
        const Rotation r = random_rotation(u);
        const float s = u.in(0.5f, 2.0f);
        const float px = u.in(0, side), py = u.in(0, side), pz = u.in(0, side);
        auto place = [&](const f32x4& v) -> f32x4 {
            return {s * (r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z) + px,
                    s * (r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z) + py,
                    s * (r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z) + pz, 0};
        };
        for (const Triangle& t : mesh) scene.push_back({place(t.v0), place(t.v1), place(t.v2)});
    }
    return scene;
}

}  // namespace reel
