#include "renderer/trace/reference_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "kernels/host/error.h"

namespace reel {
namespace {

using glm::dvec3;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Same cut-off as the kernel's REEL_MIN_RAY_WEIGHT (part of the shading specification).
constexpr double kMinRayWeight = 1e-4;
// Secondary rays start this fraction of the triangle's size off the surface: far above double
// rounding (1e-16 relative) and far below anything visible.
constexpr double kOffset = 1e-9;

struct Tri {
    dvec3 v0, v1, v2;
};

struct Box {
    dvec3 lo{kInf}, hi{-kInf};
    void grow(const dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
};

struct Node {
    Box box;
    int left = -1, right = -1;  // children, or -1 for a leaf
    int first = 0, count = 0;   // leaf range in order_
};

struct HitRecord {
    double t = kInf;
    double b0 = 0, b1 = 0, b2 = 0;
    int prim = -1;
};

// Moeller and Trumbore, "Fast, Minimum Storage Ray/Triangle Intersection", 1997.
bool intersect(const Tri& tri, const dvec3& o, const dvec3& d, double t_max, HitRecord* hit) {
    const dvec3 e1 = tri.v1 - tri.v0, e2 = tri.v2 - tri.v0;
    const dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (det == 0.0) return false;
    const double inv = 1.0 / det;
    const dvec3 s = o - tri.v0;
    const double u = glm::dot(s, p) * inv;
    if (u < 0.0 || u > 1.0) return false;
    const dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) * inv;
    if (v < 0.0 || u + v > 1.0) return false;
    const double t = glm::dot(e2, q) * inv;
    if (!(t > 0.0 && t < t_max)) return false;
    hit->t = t;
    hit->b0 = 1.0 - u - v;
    hit->b1 = u;
    hit->b2 = v;
    return true;
}

// The plain slab test, one axis at a time; a zero direction component keeps the axis only if
// the origin lies inside the slab.
bool box_hit(const Box& b, const dvec3& o, const dvec3& d, double t_max) {
    double t0 = 0.0, t1 = t_max;
    for (int a = 0; a < 3; ++a) {
        if (d[a] == 0.0) {
            if (o[a] < b.lo[a] || o[a] > b.hi[a]) return false;
            continue;
        }
        double n = (b.lo[a] - o[a]) / d[a], f = (b.hi[a] - o[a]) / d[a];
        if (n > f) std::swap(n, f);
        t0 = std::max(t0, n);
        t1 = std::min(t1, f);
    }
    return t0 <= t1;
}

class Scene {
  public:
    explicit Scene(const FrameScene& s) {
        tris_.reserve(s.triangles.size());
        for (const Triangle& t : s.triangles)
            tris_.push_back(
                {{t.v0.x, t.v0.y, t.v0.z}, {t.v1.x, t.v1.y, t.v1.z}, {t.v2.x, t.v2.y, t.v2.z}});
        order_.resize(tris_.size());
        std::iota(order_.begin(), order_.end(), 0);
        if (!tris_.empty()) build(0, static_cast<int>(tris_.size()));
    }

    const Tri& tri(int i) const { return tris_[i]; }

    HitRecord closest(const dvec3& o, const dvec3& d, double t_max) const {
        HitRecord h;
        h.t = t_max;
        if (!nodes_.empty()) visit(0, o, d, &h, false);
        return h;
    }

    bool occluded(const dvec3& o, const dvec3& d, double t_max) const {
        HitRecord h;
        h.t = t_max;
        return !nodes_.empty() && visit(0, o, d, &h, true);
    }

  private:
    // Object median along the largest centroid extent; leaves of at most 4 triangles.
    int build(int begin, int end) {
        const int index = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Box box, centroids;
        for (int i = begin; i < end; ++i) {
            const Tri& t = tris_[order_[i]];
            box.grow(t.v0);
            box.grow(t.v1);
            box.grow(t.v2);
            centroids.grow((t.v0 + t.v1 + t.v2) / 3.0);
        }
        // Pad by a relative 1e-12 so that double rounding in the slab test never culls a hit.
        const double pad =
            1e-12 * std::max({std::abs(box.lo.x), std::abs(box.lo.y), std::abs(box.lo.z),
                              std::abs(box.hi.x), std::abs(box.hi.y), std::abs(box.hi.z), 1e-300});
        box.lo -= dvec3(pad);
        box.hi += dvec3(pad);
        nodes_[index].box = box;
        if (end - begin <= 4) {
            nodes_[index].first = begin;
            nodes_[index].count = end - begin;
            return index;
        }
        const dvec3 extent = centroids.hi - centroids.lo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0
                         : extent.y >= extent.z                       ? 1
                                                                      : 2;
        const int mid = (begin + end) / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                         [&](int a, int b) {
                             const Tri &ta = tris_[a], &tb = tris_[b];
                             return (ta.v0 + ta.v1 + ta.v2)[axis] < (tb.v0 + tb.v1 + tb.v2)[axis];
                         });
        const int left = build(begin, mid);
        const int right = build(mid, end);
        nodes_[index].left = left;
        nodes_[index].right = right;
        return index;
    }

    bool visit(int index, const dvec3& o, const dvec3& d, HitRecord* h, bool any) const {
        const Node& n = nodes_[index];
        if (!box_hit(n.box, o, d, h->t)) return false;
        if (n.left < 0) {
            bool found = false;
            for (int i = n.first; i < n.first + n.count; ++i) {
                if (intersect(tris_[order_[i]], o, d, h->t, h)) {
                    h->prim = order_[i];
                    found = true;
                    if (any) return true;
                }
            }
            return found;
        }
        const bool a = visit(n.left, o, d, h, any);
        if (a && any) return true;
        const bool b = visit(n.right, o, d, h, any);
        return a || b;
    }

    std::vector<Tri> tris_;
    std::vector<int> order_;
    std::vector<Node> nodes_;
};

dvec3 to_d(const glm::vec3& v) { return dvec3(v); }

double max3(const dvec3& v) { return std::max({v.x, v.y, v.z}); }

// Bilinear lookup, texel centres at (i + 0.5) / size, repeat or clamp-to-edge per axis.
dvec3 sample(const Texture& tex, double u, double v) {
    auto axis = [](double s, int size, bool repeat, int* i0, int* i1) {
        const double c = repeat ? s - std::floor(s) : std::clamp(s, 0.0, 1.0);
        const double x = c * size - 0.5;
        const double x0 = std::floor(x);
        int a = static_cast<int>(x0), b = a + 1;
        if (repeat) {
            a = ((a % size) + size) % size;
            b = ((b % size) + size) % size;
        } else {
            a = std::clamp(a, 0, size - 1);
            b = std::clamp(b, 0, size - 1);
        }
        *i0 = a;
        *i1 = b;
        return x - x0;
    };
    int x0, x1, y0, y1;
    const double fx = axis(u, tex.width, tex.repeat_s, &x0, &x1);
    const double fy = axis(v, tex.height, tex.repeat_t, &y0, &y1);
    auto texel = [&](int x, int y) {
        const float* p = &tex.rgba[4 * (static_cast<std::size_t>(y) * tex.width + x)];
        return dvec3(p[0], p[1], p[2]);
    };
    const dvec3 top = texel(x0, y0) * (1.0 - fx) + texel(x1, y0) * fx;
    const dvec3 bottom = texel(x0, y1) * (1.0 - fx) + texel(x1, y1) * fx;
    return top * (1.0 - fy) + bottom * fy;
}

class Integrator {
  public:
    Integrator(const FrameScene& s, const RenderSettings& settings, ReferenceStats* stats)
        : scene_(s), geometry_(s), settings_(settings), stats_(stats) {
        if (scene_.materials.empty()) default_material_.emplace_back();
    }

    // Radiance arriving at o from direction -d (d unit length), for a ray of tree depth `depth`.
    dvec3 trace(const dvec3& o, const dvec3& d, int depth, const dvec3& weight, bool* hit_any) {
        const HitRecord h = geometry_.closest(o, d, kInf);
        if (h.prim < 0) return to_d(settings_.background);
        if (hit_any) *hit_any = true;
        const Tri& tri = geometry_.tri(h.prim);
        const dvec3 p = h.b0 * tri.v0 + h.b1 * tri.v1 + h.b2 * tri.v2;
        const dvec3 ng_raw = glm::normalize(glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0));
        const bool entering = glm::dot(d, ng_raw) < 0.0;
        const dvec3 ng = entering ? ng_raw : -ng_raw;
        dvec3 ns = ng;
        if (!scene_.normals.empty()) {
            const dvec3 n = h.b0 * to_d(scene_.normals[3 * h.prim]) +
                            h.b1 * to_d(scene_.normals[3 * h.prim + 1]) +
                            h.b2 * to_d(scene_.normals[3 * h.prim + 2]);
            const double len = glm::length(n);
            if (len > 0.0 && std::isfinite(len)) ns = (entering ? 1.0 : -1.0) * n / len;
        }
        const Material& m = material(scene_.material_ids[h.prim]);
        dvec3 albedo = to_d(m.base_color);
        if (!scene_.uvs.empty() && m.base_color_texture >= 0 &&
            m.base_color_texture < static_cast<int>(scene_.textures.size())) {
            const glm::dvec2 uv = h.b0 * glm::dvec2(scene_.uvs[3 * h.prim]) +
                                  h.b1 * glm::dvec2(scene_.uvs[3 * h.prim + 1]) +
                                  h.b2 * glm::dvec2(scene_.uvs[3 * h.prim + 2]);
            albedo *= sample(*scene_.textures[m.base_color_texture], uv.x, uv.y);
        }
        const double size = std::max({glm::length(tri.v1 - tri.v0), glm::length(tri.v2 - tri.v0),
                                      glm::length(tri.v2 - tri.v1)});
        auto leave = [&](const dvec3& dir) {
            return p + (glm::dot(dir, ng) >= 0.0 ? ng : -ng) * (kOffset * size);
        };

        const double t = m.transmission, mir = m.mirror;
        const double kd = (1.0 - t) * (1.0 - mir);
        dvec3 radiance = to_d(m.emission) + kd * settings_.ambient * albedo;
        for (const Light& light : scene_.lights) {
            dvec3 to_light;
            double scale, t_max;
            if (light.type == LightType::directional) {
                to_light = -glm::normalize(to_d(light.direction));
                scale = light.intensity;
                t_max = kInf;
            } else {
                const dvec3 delta = to_d(light.position) - p;
                const double d2 = glm::dot(delta, delta);
                if (!(d2 > 0.0)) continue;
                to_light = delta / std::sqrt(d2);
                scale = light.intensity / d2;
                if (light.type == LightType::spot) {
                    const double c = glm::dot(glm::normalize(to_d(light.direction)), -to_light);
                    const double co = std::cos(double(light.outer_cone));
                    const double ci = std::cos(double(light.inner_cone));
                    double f;
                    if (ci <= co) {
                        f = c > co ? 1.0 : 0.0;
                    } else {
                        const double x = std::clamp((c - co) / (ci - co), 0.0, 1.0);
                        f = x * x * (3.0 - 2.0 * x);
                    }
                    scale *= f;
                }
                t_max = std::sqrt(d2);
            }
            const double cos_l = glm::dot(ns, to_light);
            if (!(cos_l > 0.0) || !(scale > 0.0)) continue;
            const dvec3 origin = leave(to_light);
            if (stats_) ++stats_->shadow_rays;
            if (light.type != LightType::directional)
                t_max = glm::length(to_d(light.position) - origin);
            if (geometry_.occluded(origin, to_light, t_max)) continue;
            dvec3 brdf = kd / std::numbers::pi * albedo;
            if (m.specular > 0.0f) {
                const dvec3 half = glm::normalize(to_light - d);
                brdf += dvec3(m.specular *
                              std::pow(std::max(glm::dot(ns, half), 0.0), double(m.shininess)));
            }
            radiance += scale * cos_l * to_d(light.color) * brdf;
        }
        if (depth >= settings_.max_depth) return radiance;

        dvec3 w_reflect = (1.0 - t) * mir * albedo;
        if (t > 0.0) {
            const double eta = entering ? 1.0 / m.ior : double(m.ior);
            const double cos_i = std::clamp(-glm::dot(d, ns), 0.0, 1.0);
            const double sin2_t = eta * eta * (1.0 - cos_i * cos_i);
            double f = 1.0;
            if (sin2_t < 1.0) {
                const double cos_t = std::sqrt(1.0 - sin2_t);
                const double rs = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
                const double rp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
                f = 0.5 * (rs * rs + rp * rp);
                const dvec3 w_refract = t * (1.0 - f) * albedo;
                if (max3(weight * w_refract) >= kMinRayWeight) {
                    const dvec3 dir = glm::normalize(eta * d + (eta * cos_i - cos_t) * ns);
                    if (stats_) ++stats_->secondary_rays;
                    radiance +=
                        w_refract * trace(leave(dir), dir, depth + 1, weight * w_refract, nullptr);
                }
            } else if (stats_) {
                ++stats_->total_internal_reflections;
            }
            w_reflect += dvec3(t * f);
        }
        if (max3(weight * w_reflect) >= kMinRayWeight) {
            const dvec3 dir = d - 2.0 * glm::dot(d, ns) * ns;
            if (stats_) ++stats_->secondary_rays;
            radiance += w_reflect * trace(leave(dir), dir, depth + 1, weight * w_reflect, nullptr);
        }
        return radiance;
    }

  private:
    const Material& material(std::uint32_t id) const {
        return scene_.materials.empty() ? default_material_[0] : scene_.materials.at(id);
    }

    const FrameScene& scene_;
    Scene geometry_;
    RenderSettings settings_;
    ReferenceStats* stats_;
    std::vector<Material> default_material_;
};

}  // namespace

Image render_reference(const FrameScene& scene, const Camera& camera,
                       const RenderSettings& settings, ReferenceStats* stats) {
    if (settings.width < 1 || settings.height < 1 || settings.spp < 1 || settings.max_depth < 0)
        throw Error("reference tracer: bad render settings");
    if (scene.material_ids.size() != scene.triangles.size())
        throw Error("reference tracer: one material id per triangle needed");
    if (stats) *stats = {};

    // Camera basis (model in renderer/trace/tracer.h).
    const dvec3 eye = to_d(camera.position);
    const dvec3 forward = glm::normalize(to_d(camera.look_at) - eye);
    dvec3 right = glm::cross(forward, to_d(camera.up));
    if (!(glm::length(right) > 1e-9 * glm::length(to_d(camera.up))))
        right = glm::cross(forward, std::abs(forward.y) < 0.999 ? dvec3(0, 1, 0) : dvec3(0, 0, 1));
    right = glm::normalize(right);
    const dvec3 up = glm::cross(right, forward);
    const double tan_half = std::tan(double(camera.fov_y) * std::numbers::pi / 360.0);
    const double aspect =
        camera.aspect ? double(*camera.aspect) : double(settings.width) / settings.height;

    // The grid: ny = largest divisor of spp with ny * ny <= spp, nx = spp / ny.
    int ny = 1;
    for (int k = 1; k * k <= settings.spp; ++k)
        if (settings.spp % k == 0) ny = k;
    const int nx = settings.spp / ny;

    Integrator integrator(scene, settings, stats);
    Image image;
    image.width = settings.width;
    image.height = settings.height;
    image.rgba.resize(4 * static_cast<std::size_t>(settings.width) * settings.height);
    for (int y = 0; y < settings.height; ++y) {
        for (int x = 0; x < settings.width; ++x) {
            dvec3 sum(0.0);
            double covered = 0.0;
            for (int j = 0; j < ny; ++j) {
                for (int i = 0; i < nx; ++i) {
                    const double px = x + (i + 0.5) / nx, py = y + (j + 0.5) / ny;
                    const double sx = 2.0 * px / settings.width - 1.0;
                    const double sy = 1.0 - 2.0 * py / settings.height;
                    const dvec3 dir = glm::normalize(forward + sx * aspect * tan_half * right +
                                                     sy * tan_half * up);
                    bool hit = false;
                    sum += integrator.trace(eye, dir, 0, dvec3(1.0), &hit);
                    covered += hit ? 1.0 : 0.0;
                    if (stats) ++stats->primary_rays;
                }
            }
            float* out = &image.rgba[4 * (static_cast<std::size_t>(y) * settings.width + x)];
            const double inv = 1.0 / (nx * ny);
            out[0] = static_cast<float>(sum.x * inv);
            out[1] = static_cast<float>(sum.y * inv);
            out[2] = static_cast<float>(sum.z * inv);
            out[3] = static_cast<float>(covered * inv);
        }
    }
    return image;
}

}  // namespace reel
