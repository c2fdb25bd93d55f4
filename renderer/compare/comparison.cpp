#include "renderer/compare/comparison.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/compare/difference_image.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// The frame number two single files are shown under: A's, else B's, else -1 (none). Both
// files get it, so that they pair up whatever their names.
int single_file_frame(const std::string& a, const std::string& b) {
    int frame = -1;
    if (frame_number_of(fs::path(a).filename().string(), frame)) return frame;
    if (frame_number_of(fs::path(b).filename().string(), frame)) return frame;
    return -1;
}

std::string nonfinite_text(const NonFiniteCounts& c) {
    return std::to_string(c.nan) + "/" + std::to_string(c.inf);
}

std::string frame_text(int frame) { return frame < 0 ? std::string("-") : std::to_string(frame); }

nlohmann::json optional_json(const std::optional<double>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json frames_json(const FrameFiles& frames) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [frame, path] : frames) list.push_back({{"frame", frame}, {"path", path}});
    return list;
}

}  // namespace

bool Comparison::passed() const {
    return failing_frames().empty() && only_in_a.empty() && only_in_b.empty();
}

std::vector<int> Comparison::failing_frames() const {
    std::vector<int> failing;
    for (const FrameComparison& f : frames)
        if (!f.failures.empty()) failing.push_back(f.frame);
    return failing;
}

Comparison compare_renders(const std::string& a, const std::string& b,
                           const CompareOptions& options) {
    std::error_code ec;
    for (const std::string& side : {a, b})
        if (!fs::exists(side, ec)) throw Error(side + ": no such file or folder");
    const bool a_folder = fs::is_directory(a, ec), b_folder = fs::is_directory(b, ec);
    if (a_folder != b_folder)
        throw Error((a_folder ? b : a) + ": is a file but " + (a_folder ? a : b) +
                    " is a folder; compare two files or two folders");
    if (!a_folder) {
        const int frame = single_file_frame(a, b);
        return compare_frames(a, {{frame, a}}, b, {{frame, b}}, options);
    }
    CompareOptions folders = options;
    folders.unreadable_frames_fail = true;
    return compare_frames(a, frames_in_folder(a, options.pattern), b,
                          frames_in_folder(b, options.pattern), folders);
}

Comparison compare_frames(const std::string& a, const FrameFiles& frames_a, const std::string& b,
                          const FrameFiles& frames_b, const CompareOptions& options) {
    Comparison c;
    c.a = a;
    c.b = b;
    c.thresholds = options.thresholds;
    if (!options.diff_dir.empty()) {
        std::error_code ec;
        fs::create_directories(options.diff_dir, ec);
        if (ec) throw Error(options.diff_dir + ": cannot create the folder: " + ec.message());
    }
    for (const auto& [frame, path_a] : frames_a) {
        const auto in_b = frames_b.find(frame);
        if (in_b == frames_b.end()) {
            c.only_in_a.emplace(frame, path_a);
            continue;
        }
        FrameComparison f;
        f.frame = frame;
        f.a = path_a;
        f.b = in_b->second;
        OIIO::ImageBuf image_a, image_b;
        try {
            image_a = read_float_image(f.a);
            image_b = read_float_image(f.b);
        } catch (const Error& e) {
            if (!options.unreadable_frames_fail) throw;
            // One broken frame of a folder (a truncated file) fails that frame, not the rest.
            f.difference.mismatch = e.what();
            f.failures = {e.what()};
            c.frames.push_back(std::move(f));
            continue;
        }
        f.difference = measure_difference(image_a, image_b, options.thresholds);
        f.failures = threshold_failures(f.difference, options.thresholds);
        const bool wanted = !options.diff_failing_only || !f.failures.empty();
        if (!options.diff_dir.empty() && wanted && f.difference.mismatch.empty()) {
            f.difference_image =
                (fs::path(options.diff_dir) / (fs::path(f.a).stem().string() + ".diff.png"))
                    .string();
            f.difference_scale =
                write_difference_image(image_a, image_b, f.difference_image, options.diff_scale);
        }
        c.frames.push_back(std::move(f));
    }
    for (const auto& [frame, path_b] : frames_b)
        if (!frames_a.count(frame)) c.only_in_b.emplace(frame, path_b);
    return c;
}

std::string comparison_table(const Comparison& c) {
    std::string out;
    char line[512];
    std::snprintf(line, sizeof line, "%6s %10s %10s %9s %8s %10s %10s  %s\n", "frame", "rmse",
                  "max", "psnr dB", "over %", "NaN/Inf A", "NaN/Inf B", "result");
    out += line;
    for (const FrameComparison& f : c.frames) {
        const ImageDifference& d = f.difference;
        std::string result = "ok";
        if (!f.failures.empty()) {
            result = "FAIL:";
            for (std::size_t i = 0; i < f.failures.size(); ++i)
                result += (i ? "; " : " ") + f.failures[i];
        }
        if (!d.mismatch.empty()) {
            std::snprintf(line, sizeof line, "%6s %10s %10s %9s %8s %10s %10s  %s\n",
                          frame_text(f.frame).c_str(), "-", "-", "-", "-", "-", "-",
                          result.c_str());
        } else {
            std::snprintf(line, sizeof line, "%6s %10.3e %10.3e %9.2f %8.3f %10s %10s  %s\n",
                          frame_text(f.frame).c_str(), d.rmse, d.max_abs, d.psnr,
                          100.0 * d.fraction_over(), nonfinite_text(d.nonfinite_a).c_str(),
                          nonfinite_text(d.nonfinite_b).c_str(), result.c_str());
        }
        out += line;
    }
    for (const auto& [frame, path] : c.only_in_a)
        out += "frame " + frame_text(frame) + " only in " + c.a + " (" + path + "): FAIL\n";
    for (const auto& [frame, path] : c.only_in_b)
        out += "frame " + frame_text(frame) + " only in " + c.b + " (" + path + "): FAIL\n";
    const std::vector<int> failing = c.failing_frames();
    const std::size_t missing = c.only_in_a.size() + c.only_in_b.size();
    if (c.passed()) {
        out += "same: " + std::to_string(c.frames.size()) + " frame" +
               (c.frames.size() == 1 ? "" : "s") + " within the thresholds\n";
    } else {
        out += "DIFFERENT: " + std::to_string(failing.size()) + " of " +
               std::to_string(c.frames.size()) + " compared frames over the thresholds";
        if (!failing.empty()) {
            out += " (";
            for (std::size_t i = 0; i < failing.size(); ++i)
                out += (i ? ", " : "") + frame_text(failing[i]);
            out += ")";
        }
        if (missing) out += ", " + std::to_string(missing) + " on one side only";
        out += "\n";
    }
    return out;
}

nlohmann::json comparison_json(const Comparison& c) {
    const CompareThresholds& t = c.thresholds;
    nlohmann::json frames = nlohmann::json::array();
    for (const FrameComparison& f : c.frames) {
        const ImageDifference& d = f.difference;
        nlohmann::json row = {{"frame", f.frame},
                              {"a", f.a},
                              {"b", f.b},
                              {"passed", f.failures.empty()},
                              {"failures", f.failures}};
        if (!d.mismatch.empty()) {
            row["mismatch"] = d.mismatch;
        } else {
            const nlohmann::json measures = {
                {"width", d.width},
                {"height", d.height},
                {"channels", d.channels},
                {"rmse", d.rmse},
                {"mean_abs", d.mean_abs},
                {"max_abs", d.max_abs},
                {"max_at", {d.max_x, d.max_y}},
                {"psnr_db", std::isinf(d.psnr) ? nlohmann::json(nullptr) : nlohmann::json(d.psnr)},
                {"pixels_over", d.pixels_over},
                {"fraction_over", d.fraction_over()},
                {"nan_a", d.nonfinite_a.nan},
                {"inf_a", d.nonfinite_a.inf},
                {"nan_b", d.nonfinite_b.nan},
                {"inf_b", d.nonfinite_b.inf},
                {"perceptual_pixels", d.perceptual_pixels ? nlohmann::json(*d.perceptual_pixels)
                                                          : nlohmann::json(nullptr)}};
            row.update(measures);
        }
        if (!f.difference_image.empty()) {
            row["difference_image"] = f.difference_image;
            row["difference_scale"] = f.difference_scale;
        }
        frames.push_back(std::move(row));
    }
    return {{"a", c.a},
            {"b", c.b},
            {"passed", c.passed()},
            {"thresholds",
             {{"pixel_threshold", t.pixel_threshold},
              {"max_pixel_fraction", optional_json(t.max_pixel_fraction)},
              {"max_abs", optional_json(t.max_abs)},
              {"max_rmse", optional_json(t.max_rmse)},
              {"min_psnr", optional_json(t.min_psnr)},
              {"max_perceptual_fraction", optional_json(t.max_perceptual_fraction)},
              {"max_nonfinite", t.max_nonfinite}}},
            {"frames", std::move(frames)},
            {"only_in_a", frames_json(c.only_in_a)},
            {"only_in_b", frames_json(c.only_in_b)}};
}

}  // namespace reel
