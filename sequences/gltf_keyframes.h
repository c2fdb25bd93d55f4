#pragma once
// Keyframe interpolation of one glTF animation channel (glTF 2.0 Appendix C): STEP holds the
// value of the last keyframe at or before t; LINEAR interpolates linearly, rotations by
// spherical linear interpolation along the shorter arc; CUBICSPLINE evaluates the Hermite
// spline through (in-tangent, value, out-tangent) triplets with tangents scaled by the keyframe
// interval. Interpolated quaternions are normalised. Times before the first keyframe or after
// the last clamp to those keyframes.

#include <vector>

namespace reel {

enum class GltfInterpolation { step, linear, cubic_spline };

// "STEP", "LINEAR", "CUBICSPLINE".
const char* to_string(GltfInterpolation interpolation);

// One channel's keyframes, read and checked once.
struct GltfKeyframes {
    GltfInterpolation interpolation = GltfInterpolation::linear;
    int components = 0;  // numbers per value: 3 (translation, scale), 4 (rotation x, y, z, w),
                         // the morph target count (weights)
    std::vector<double> times;   // seconds, non-decreasing (equal times make a jump)
    std::vector<double> values;  // times.size() * components numbers; for CUBICSPLINE 3 times
                                 // that: in-tangent, value, out-tangent per keyframe
};

// The value at `time_s` (clamped to the keyframe range), `components` numbers written to `out`.
// `quaternion` (rotations, x y z w) selects slerp for LINEAR and normalises the result.
void sample_keyframes(const GltfKeyframes& keys, double time_s, bool quaternion,
                      std::vector<double>& out);

// Scales each 4-number value of `values` to unit length (zero quaternions stay zero).
void normalise_quaternions(std::vector<double>& values);

}  // namespace reel
