// `reel bench scale|build`: the CLI glue of the benchmarks that need only the builder, the
// sequences and OpenCL. Shared by `reel` and the minimal `reel-bench-gpu` (bench_gpu_main.cpp).

#include <charconv>
#include <memory>
#include <string>
#include <vector>

#include "bvh/builder.h"
#include "kernels/host/error.h"
#include "renderer/bench/build_bench.h"
#include "renderer/bench/gpu_time_model.h"
#include "renderer/bench/scale_bench.h"
#include "renderer/cli/bench_subcommands.h"
#include "renderer/cli/device_options.h"

namespace reel {
namespace {

// --gpu-model of `bench scale` and `bench build`: the GPUs of renderer/bench/gpu_time_model.h.
void add_gpu_model_option(CLI::App* cmd, std::string& gpu_model) {
    std::vector<std::string> gpus;
    for (const GpuSpec& g : known_gpus()) gpus.push_back(g.name);
    cmd->add_option("--gpu-model", gpu_model,
                    "also predict the device builds on this GPU from what they count (bytes, "
                    "launches, serial planning, host syncs; renderer/bench/gpu_time_model.h, "
                    "and for lbvh in `bench scale` lbvh_time_model.h) and write gpu_model.csv")
        ->check(CLI::IsMember(gpus));
}

// --sizes takes triangle counts, or the one word "none" for no procedural points (mesh files
// only): CLI11 cannot empty a vector option, so the values arrive as text.
constexpr const char* kNoSizes = "none";

bool parse_size(const std::string& text, int& size) {
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), size);
    return ec == std::errc() && end == text.data() + text.size();
}

std::vector<int> parse_sizes(const std::vector<std::string>& texts) {
    std::vector<int> sizes;
    if (texts.size() == 1 && texts[0] == kNoSizes) return sizes;
    for (const std::string& text : texts) {
        if (text == kNoSizes)
            throw Error("--sizes: '" + std::string(kNoSizes) +
                        "' stands alone, not beside triangle counts");
        int size = 0;
        REEL_CHECK(parse_size(text, size));  // the option's validator let only these through
        sizes.push_back(size);
    }
    return sizes;
}

std::string joined(const std::vector<int>& values) {
    std::string s;
    for (const int v : values) s += (s.empty() ? "" : ",") + std::to_string(v);
    return s;
}

}  // namespace

void add_bench_scale_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<ScaleOptions>();
    auto* scale = bench.add_subcommand(
        "scale", "Build time and SAH cost against triangle count, all builders side by side");
    scale->add_option("--mesh", o->mesh, "the procedural mesh: a builtin with an n key")
        ->capture_default_str();
    auto sizes = std::make_shared<std::vector<std::string>>();
    scale
        ->add_option("--sizes", *sizes,
                     "triangle counts of the procedural mesh, ','-separated; 'none' for the "
                     "mesh files (--files) alone")
        ->delimiter(',')
        ->check(CLI::Validator(
            [](std::string& text) -> std::string {
                int size = 0;
                if (text == kNoSizes || parse_size(text, size)) return "";
                return "expected a triangle count or '" + std::string(kNoSizes) + "', got '" +
                       text + "'";
            },
            "INT|none"))
        ->default_str(joined(o->sizes));
    scale
        ->add_option("--files", o->files,
                     "mesh files (.obj, .gltf, .glb; first frame), each one more point at its "
                     "own triangle count; ';'-separated, space-separated or repeated")
        ->delimiter(';');
    scale
        ->add_option("--instance", o->instance_files,
                     "mesh files to instance at seeded random poses and scales into one more "
                     "point per --sizes value (real meshes at scale); ';'-separated or repeated")
        ->delimiter(';');
    scale
        ->add_option("--builders", o->builders,
                     "builders to compare, and the Embree scene anchors: embree-scene (a new "
                     "scene per build, rtcCommitScene at MEDIUM) and embree-scene-low (one "
                     "dynamic LOW scene kept across rounds, vertices updated per build), "
                     "each with a primary cast into its tree")
        ->delimiter(',')
        ->check(CLI::IsMember(scale_contender_names()))
        ->capture_default_str();
    scale
        ->add_option("--repeat", o->repeat,
                     "interleaved rounds; in each, every builder builds once untimed, then timed")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    scale->add_flag("--whitted", o->whitted,
                    "also trace every builder's tree with the Whitted kernel at spp 1, 4 and 16 "
                    "(the cast's image size; the mesh grey under the default light)");
    scale->add_option("--sweep-limit", o->sweep_limit, "skip sweep above this many triangles")
        ->capture_default_str();
    scale
        ->add_option("--anchor-threads", o->anchor_threads,
                     "std::threads of the Embree scene anchors' rtcIntersect1 cast")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    add_device_options(scale, o->device, o->platform, " for the gpu builder");
    scale->add_option("--out", o->out, "folder to write scale.csv into");
    scale->add_option("--candidates", o->candidates,
                      "a CSV of candidate builders tried and not kept (candidate,scene,triangles,"
                      "build_ms,sah_over_sweep,note; renderer/bench/results/candidates.csv), "
                      "their points drawn into scale_front.png");
    add_gpu_model_option(scale, o->gpu_model);
    scale->callback([o, sizes, &exit_code] {
        if (!sizes->empty()) o->sizes = parse_sizes(*sizes);
        run_scale_bench(*o);
        exit_code = 0;
    });
}

void add_bench_build_command(CLI::App& bench, int& exit_code) {
    auto o = std::make_shared<BuildBenchOptions>();
    auto* cmd = bench.add_subcommand(
        "build", "Per-frame device build profile: stages, kernels, launches, bytes, SAH, floors");
    cmd->add_option("scene", o->scene, "scene spec (builtin:..., .gltf/.glb, OBJ pattern)")
        ->required();
    cmd->add_option("--frames", o->frames, "frame range A-B (inclusive); default: all frames");
    cmd->add_option("--fps", o->fps, "frames per second (frame f is at f / fps s)")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    cmd->add_option("--repeat", o->repeat, "timed builds per frame after a warm-up")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    cmd->add_option("--bins", o->settings.bins, "bvh.bins")->capture_default_str();
    cmd->add_option("--leaf", o->settings.leaf_size, "bvh.leaf_size")->capture_default_str();
    add_device_options(cmd, o->device, o->platform);
    cmd->add_option("--out", o->out,
                    "folder for build.csv, build_levels.csv, machine.csv, "
                    "build.png")
        ->capture_default_str();
    add_gpu_model_option(cmd, o->gpu_model);
    cmd->callback([o, &exit_code] {
        run_build_bench(*o);
        exit_code = 0;
    });
}

}  // namespace reel
