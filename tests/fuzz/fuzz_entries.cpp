#include "tests/fuzz/fuzz_entries.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kernels/host/error.h"
#include "renderer/job/job.h"
#include "sequences/gltf_scene.h"
#include "sequences/obj_mesh.h"

namespace reel::fuzz {
namespace {

namespace fs = std::filesystem;

// A per-process scratch folder (the loaders read files, not memory). Kept for the process's
// life: fuzzing writes one file per input over and over.
const fs::path& scratch() {
    static const fs::path dir = [] {
        const fs::path d = fs::temp_directory_path() / ("reel_fuzz_" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return dir;
}

std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
    const fs::path path = scratch() / name;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path.string();
}

[[noreturn]] void broken(const char* what, const std::string& detail) {
    std::fprintf(stderr, "fuzz invariant broken: %s: %s\n", what, detail.c_str());
    std::abort();
}

}  // namespace

void obj_input(const std::uint8_t* data, std::size_t size) {
    const std::string path = write_input("input.obj", data, size);
    std::size_t scene_triangles = 0;
    try {
        const FrameScene scene = load_obj_scene(path);
        scene_triangles = scene.triangles.size();
        if (scene.material_ids.size() != scene_triangles)
            broken("obj", "material id count differs from the triangle count");
        for (const std::uint32_t id : scene.material_ids)
            if (id >= scene.materials.size()) broken("obj", "material id out of range");
        if (!scene.normals.empty() && scene.normals.size() != 3 * scene_triangles)
            broken("obj", "normal count is not 3 per triangle");
    } catch (const Error&) {
        return;
    }
    try {
        if (load_obj_triangles(path).size() != scene_triangles)
            broken("obj", "load_obj_triangles and load_obj_scene disagree");
    } catch (const Error& e) {
        broken("obj",
               std::string("load_obj_triangles rejects what load_obj_scene took: ") + e.what());
    }
}

void gltf_input(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::string(reinterpret_cast<const char*>(data), 4) == "glTF";
    const std::string path = write_input(binary ? "input.glb" : "input.gltf", data, size);
    try {
        // Broken textures skipped, not errors: most fuzzed images are broken, and an error
        // there would keep the fuzzer out of everything opened after the materials.
        GltfSceneOptions options;
        options.broken_textures = BrokenTextures::skip;
        const GltfScene scene = GltfScene::open(path, options);
        const double d = scene.duration_s();
        for (const double t : {0.0, 0.5 * d, d}) {
            const FrameScene frame = scene.evaluate(t);
            if (frame.material_ids.size() != frame.triangles.size())
                broken("gltf", "material id count differs from the triangle count");
            for (const std::uint32_t id : frame.material_ids)
                if (id >= frame.materials.size()) broken("gltf", "material id out of range");
        }
    } catch (const Error&) {
    }
}

void job_input(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::string path = (scratch() / "job.yaml").string();
    Job job;
    try {
        job = parse_job(text, path);
    } catch (const Error&) {
        return;
    }
    try {
        parse_job(job_to_yaml(job), path);
    } catch (const Error& e) {
        broken("job", std::string("job_to_yaml output does not parse: ") + e.what());
    }
}

}  // namespace reel::fuzz
