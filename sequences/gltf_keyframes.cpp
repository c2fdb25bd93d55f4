#include "sequences/gltf_keyframes.h"

#include <algorithm>
#include <cmath>

#include "kernels/host/error.h"

namespace reel {
namespace {

void normalise(double* q, int n) {
    double len = 0.0;
    for (int i = 0; i < n; ++i) len += q[i] * q[i];
    len = std::sqrt(len);
    if (len > 0.0) {
        for (int i = 0; i < n; ++i) q[i] /= len;
    }
}

// Spherical linear interpolation along the shorter arc (glTF 2.0 Appendix C), normalised.
void slerp(const double* a, const double* b, double u, double* out) {
    double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    const double sign = d < 0.0 ? -1.0 : 1.0;  // q and -q are the same rotation
    d *= sign;
    double wa = 1.0 - u, wb = u;
    // Close quaternions: sin(theta) -> 0, and linear interpolation is exact to rounding.
    if (d < 1.0 - 1e-9) {
        const double theta = std::acos(std::min(d, 1.0));
        const double s = std::sin(theta);
        wa = std::sin((1.0 - u) * theta) / s;
        wb = std::sin(u * theta) / s;
    }
    for (int i = 0; i < 4; ++i) out[i] = wa * a[i] + wb * sign * b[i];
}

}  // namespace

const char* to_string(GltfInterpolation interpolation) {
    switch (interpolation) {
        case GltfInterpolation::step:
            return "STEP";
        case GltfInterpolation::linear:
            return "LINEAR";
        case GltfInterpolation::cubic_spline:
            return "CUBICSPLINE";
    }
    return "?";
}

void sample_keyframes(const GltfKeyframes& keys, double time_s, bool quaternion,
                      std::vector<double>& out) {
    const int c = keys.components;
    const std::size_t n = keys.times.size();
    REEL_CHECK(n > 0 && c > 0);
    out.resize(c);
    const bool cubic = keys.interpolation == GltfInterpolation::cubic_spline;
    // Keyframe k's value (the middle of the triplet for CUBICSPLINE), in-tangent, out-tangent.
    auto value = [&](std::size_t k) { return &keys.values[(cubic ? 3 * k + 1 : k) * c]; };
    auto in_tangent = [&](std::size_t k) { return &keys.values[3 * k * c]; };
    auto out_tangent = [&](std::size_t k) { return &keys.values[(3 * k + 2) * c]; };

    // k with times[k] <= t < times[k + 1]; outside the range, the first or last keyframe.
    const auto next = std::upper_bound(keys.times.begin(), keys.times.end(), time_s);
    if (next == keys.times.begin() || next == keys.times.end() || !std::isfinite(time_s)) {
        const std::size_t k = next == keys.times.begin() ? 0 : n - 1;
        std::copy(value(k), value(k) + c, out.begin());
        if (quaternion) normalise(out.data(), c);
        return;
    }
    const std::size_t k1 = static_cast<std::size_t>(next - keys.times.begin());
    const std::size_t k = k1 - 1;
    const double dt = keys.times[k1] - keys.times[k];  // > 0: times[k] <= t < times[k1]
    const double u = (time_s - keys.times[k]) / dt;
    switch (keys.interpolation) {
        case GltfInterpolation::step:
            std::copy(value(k), value(k) + c, out.begin());
            break;
        case GltfInterpolation::linear:
            if (quaternion) {
                slerp(value(k), value(k1), u, out.data());
            } else {
                for (int i = 0; i < c; ++i) out[i] = (1.0 - u) * value(k)[i] + u * value(k1)[i];
            }
            break;
        case GltfInterpolation::cubic_spline: {
            // Hermite basis (glTF 2.0 Appendix C.3); tangents are per second, hence * dt.
            const double u2 = u * u, u3 = u2 * u;
            const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u;
            const double h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
            for (int i = 0; i < c; ++i) {
                out[i] = h00 * value(k)[i] + h10 * dt * out_tangent(k)[i] + h01 * value(k1)[i] +
                         h11 * dt * in_tangent(k1)[i];
            }
            break;
        }
    }
    if (quaternion) normalise(out.data(), c);
}

void normalise_quaternions(std::vector<double>& values) {
    for (std::size_t i = 0; i + 3 < values.size(); i += 4) normalise(&values[i], 4);
}

}  // namespace reel
