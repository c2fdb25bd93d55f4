#include "renderer/preview/movie_step.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/preview/contact_sheet.h"
#include "renderer/preview/ffmpeg_movie.h"
#include "renderer/preview/label_font.h"
#include "renderer/preview/previews_from_exr.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// "1st", "2nd", "3rd", "4th", ... "11th", "12th", "13th", "21st".
std::string ordinal(int n) {
    const int tens = n % 100, ones = n % 10;
    const char* suffix = tens >= 11 && tens <= 13 ? "th"
                         : ones == 1              ? "st"
                         : ones == 2              ? "nd"
                         : ones == 3              ? "rd"
                                                  : "th";
    return std::to_string(n) + suffix;
}

}  // namespace

void check_movie_tools(const MovieOutput& what) {
    if (what.mp4 || what.gif) require_program(kFfmpeg);
    if (what.contact_sheet) find_label_font();
}

std::vector<std::string> movie_step_outputs(const MovieStep& step) {
    std::vector<std::string> paths;
    const auto add = [&](const char* name) {
        paths.push_back((fs::path(step.out_dir) / name).string());
    };
    if (step.what.contact_sheet) add(kContactSheetName);
    if (step.what.mp4) add(kMovieMp4Name);
    if (step.what.gif) add(kMovieGifName);
    return paths;
}

bool movie_is_up_to_date(const std::vector<FrameFile>& frames, const MovieStep& step,
                         const std::string& settings_file) {
    std::error_code ec;
    fs::file_time_type newest_frame = fs::last_write_time(settings_file, ec);
    if (ec) return false;
    for (const FrameFile& f : frames) {
        const fs::file_time_type t = fs::last_write_time(f.exr, ec);
        if (ec) return false;
        newest_frame = std::max(newest_frame, t);
    }
    for (const std::string& path : movie_step_outputs(step)) {
        const fs::file_time_type t = fs::last_write_time(path, ec);
        if (ec || t < newest_frame) return false;
    }
    return true;
}

std::vector<std::string> make_movie(const std::vector<FrameFile>& frames, const MovieStep& step,
                                    Progress& progress) {
    REEL_CHECK(!frames.empty());
    check_movie_tools(step.what);
    std::error_code ec;
    fs::create_directories(step.out_dir, ec);
    if (!fs::is_directory(step.out_dir))
        throw Error(FileLoc{step.out_dir},
                    "cannot create the folder for the movie" + (ec ? ": " + ec.message() : ""));
    const auto path_of = [&](const char* name) { return (fs::path(step.out_dir) / name).string(); };
    const std::string count = std::to_string(frames.size()) + " frames";

    const std::vector<FrameFile> stale = stale_previews(frames);
    if (!stale.empty()) {
        progress.note("making " + std::to_string(stale.size()) + " PNG previews from the EXRs ...");
        for (const FrameFile& f : stale) make_preview(f);
    }
    std::vector<std::string> written;
    if (step.what.contact_sheet) {
        const std::string path = path_of(kContactSheetName);
        progress.note("making contact sheet " + path + " ...");
        const ContactSheetLayout l =
            write_contact_sheet(frames, step.what.every, find_label_font(), path);
        progress.note("wrote " + path + ": " + std::to_string(l.thumbnails) + " of " + count +
                      (l.every > 1 ? " (every " + ordinal(l.every) + ")" : "") + " in " +
                      std::to_string(l.columns) + "x" + std::to_string(l.rows));
        written.push_back(path);
    }
    for (const MovieFormat format : {MovieFormat::mp4, MovieFormat::gif}) {
        if (!(format == MovieFormat::mp4 ? step.what.mp4 : step.what.gif)) continue;
        const std::string path =
            path_of(format == MovieFormat::mp4 ? kMovieMp4Name : kMovieGifName);
        progress.note("making movie " + path + " ...");
        write_movie(format, frames, step.fps, path);
        progress.note("wrote " + path + ": " + count + " at " + frame_rate_text(step.fps) + " fps");
        written.push_back(path);
    }
    return written;
}

}  // namespace reel
