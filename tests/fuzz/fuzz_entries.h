#pragma once
// The entry points the libFuzzer targets (obj_fuzzer.cpp, gltf_fuzzer.cpp, job_fuzzer.cpp) and
// the regression test (fuzz_regression_test.cpp) share, so a crash found by a fuzzer is
// replayed in a normal unit test through exactly the same code.
//
// Each takes arbitrary bytes. Rejecting them with reel::Error is the expected outcome for
// broken input; anything else (another exception, a sanitizer report, a crash, or an
// invariant below failing) is a bug. Invariants are checked with abort() so that libFuzzer
// records them as crashes.

#include <cstddef>
#include <cstdint>

namespace reel::fuzz {

// The bytes as an .obj file (load_obj_scene and load_obj_triangles, which must agree on the
// triangle count).
void obj_input(const std::uint8_t* data, std::size_t size);

// The bytes as a .glb (when they start with the "glTF" magic) or .gltf file, opened as an
// animated scene (GltfScene::open) and evaluated at the start, middle and end.
void gltf_input(const std::uint8_t* data, std::size_t size);

// The bytes as a job file (parse_job); an accepted job must survive job_to_yaml and
// parse_job again.
void job_input(const std::uint8_t* data, std::size_t size);

}  // namespace reel::fuzz
