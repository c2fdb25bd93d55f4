#include "bvh/validate.h"

#include <algorithm>
#include <bit>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "kernels/shared/aabb.h"

namespace reel {
namespace {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

std::string format(const char* fmt, ...) {
    char buf[512];
    va_list args;
    va_start(args, fmt);
    std::vsnprintf(buf, sizeof buf, fmt, args);
    va_end(args);
    return buf;
}

// aabb_union() (kernels/shared/aabb.h) is exact and order-independent: fmin/fmax return one
// of their operands, and inputs are finite and, from triangle_bounds(), free of -0.

// The first component where the node's box differs bitwise from `expected`, or "" if none.
std::string box_difference(const BvhNode& n, const Aabb& expected) {
    const float got[6] = {n.min_x, n.min_y, n.min_z, n.max_x, n.max_y, n.max_z};
    const float want[6] = {expected.lo.x, expected.lo.y, expected.lo.z,
                           expected.hi.x, expected.hi.y, expected.hi.z};
    static const char* const names[6] = {"min_x", "min_y", "min_z", "max_x", "max_y", "max_z"};
    for (int i = 0; i < 6; ++i) {
        const auto g = std::bit_cast<std::uint32_t>(got[i]);
        const auto w = std::bit_cast<std::uint32_t>(want[i]);
        if (g != w)
            return format("%s is %.9g (0x%08x), expected %.9g (0x%08x)", names[i], got[i],
                          static_cast<unsigned>(g), want[i], static_cast<unsigned>(w));
    }
    return "";
}

class Checker {
  public:
    explicit Checker(ValidationReport& report) : report_(report) {}

    void fail(std::string message) {
        report_.ok = false;
        ++report_.error_count;
        if (static_cast<int>(report_.errors.size()) < kMaxReportedErrors)
            report_.errors.push_back(std::move(message));
    }

  private:
    ValidationReport& report_;
};

}  // namespace

ValidationReport validate(const Bvh& bvh, std::span<const Triangle> triangles,
                          const BuildSettings& settings) {
    ValidationReport report;
    Checker check(report);
    const auto& nodes = bvh.nodes;
    const auto& indices = bvh.tri_indices;
    const std::size_t tri_count = triangles.size();

    if (indices.size() != tri_count)
        check.fail(
            format("tri_indices has %zu entries for %zu triangles", indices.size(), tri_count));
    if (tri_count == 0) {
        if (!nodes.empty())
            check.fail(
                format("0 triangles but %zu nodes (an empty Bvh has no nodes)", nodes.size()));
        return report;
    }
    if (nodes.empty()) {
        check.fail(format("no root node for %zu triangles", tri_count));
        return report;
    }

    const int depth_cap = settings.max_depth - 1;  // deepest allowed depth
    std::vector<std::uint8_t> visited(nodes.size(), 0);
    std::vector<std::uint32_t> references(tri_count, 0);
    struct Item {
        std::int64_t node;
        int depth;
    };
    std::vector<Item> stack{{0, 0}};
    while (!stack.empty()) {
        const Item item = stack.back();
        stack.pop_back();
        const auto i = static_cast<std::size_t>(item.node);
        if (visited[i]) {
            check.fail(format("node %zu is reached more than once (a cycle or a shared child)", i));
            continue;
        }
        visited[i] = 1;
        ++report.reachable_nodes;
        report.max_depth = std::max(report.max_depth, item.depth);
        if (item.depth > depth_cap)
            check.fail(format("node %zu is at depth %d, deeper than bvh.max_depth %d allows (%d)",
                              i, item.depth, settings.max_depth, depth_cap));

        const BvhNode& node = nodes[i];
        if (node.min_x > node.max_x || node.min_y > node.max_y || node.min_z > node.max_z)
            check.fail(format("node %zu has an empty box", i));
        if (node.count < 0) {
            check.fail(format("node %zu has a negative count %d", i, node.count));
            continue;
        }

        Aabb expected = aabb_empty();
        if (node.count > 0) {
            ++report.leaves;
            report.max_leaf_tris = std::max(report.max_leaf_tris, static_cast<int>(node.count));
            const std::int64_t first = node.left_or_first;
            if (first < 0 || first + node.count > static_cast<std::int64_t>(indices.size())) {
                check.fail(format("leaf %zu references tri_indices [%lld, %lld), outside 0..%zu", i,
                                  static_cast<long long>(first),
                                  static_cast<long long>(first + node.count), indices.size()));
                continue;
            }
            if (node.count > settings.max_leaf_size && item.depth != depth_cap)
                check.fail(
                    format("leaf %zu at depth %d holds %d triangles, more than "
                           "bvh.max_leaf_size %d (allowed only at the depth cap %d)",
                           i, item.depth, node.count, settings.max_leaf_size, depth_cap));
            bool indices_ok = true;
            for (std::int64_t k = first; k < first + node.count; ++k) {
                const std::uint32_t t = indices[static_cast<std::size_t>(k)];
                if (t >= tri_count) {
                    check.fail(
                        format("tri_indices[%lld] = %u (leaf %zu) is not a triangle index "
                               "(%zu triangles)",
                               static_cast<long long>(k), t, i, tri_count));
                    indices_ok = false;
                    continue;
                }
                ++references[t];
                expected = aabb_union(expected, triangle_bounds(triangles[t]));
            }
            if (!indices_ok) continue;
        } else {
            const std::int64_t left = node.left_or_first;
            if (left < 0 || left + 1 >= static_cast<std::int64_t>(nodes.size())) {
                check.fail(format("inner node %zu has children %lld and %lld, outside 0..%zu", i,
                                  static_cast<long long>(left), static_cast<long long>(left + 1),
                                  nodes.size() - 1));
                continue;
            }
            const auto l = static_cast<std::size_t>(left);
            expected = aabb_union(node_box(nodes[l]), node_box(nodes[l + 1]));
            stack.push_back({left + 1, item.depth + 1});
            stack.push_back({left, item.depth + 1});
        }
        const std::string diff = box_difference(node, expected);
        if (!diff.empty())
            check.fail(format("node %zu's box is not the union of its %s: %s", i,
                              node.count > 0 ? "triangles' boxes" : "children's boxes",
                              diff.c_str()));
    }

    for (std::size_t t = 0; t < tri_count; ++t) {
        if (references[t] == 0)
            check.fail(format("triangle %zu is in no reachable leaf", t));
        else if (references[t] > 1)
            check.fail(format("triangle %zu is referenced %u times", t, references[t]));
    }
    return report;
}

std::string to_string(const ValidationReport& report) {
    if (report.ok) return "ok";
    std::string s = std::to_string(report.error_count) + " error(s):";
    for (const auto& e : report.errors) s += "\n  " + e;
    const int unreported = report.error_count - static_cast<int>(report.errors.size());
    if (unreported > 0) s += "\n  ... and " + std::to_string(unreported) + " more";
    return s;
}

}  // namespace reel
