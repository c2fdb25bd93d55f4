#include "renderer/preview/ffmpeg_movie.h"

#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "kernels/host/error.h"
#include "renderer/util/temporary_file.h"

namespace reel {
namespace {

namespace fs = std::filesystem;

// The previews as 000000.png, 000001.png, ... (symbolic links) in a temporary folder beside
// the movie, for ffmpeg's image sequence input, which stops at the first gap in the numbers.
// Removed with everything in it when it goes out of scope.
class NumberedLinks {
  public:
    NumberedLinks(const std::vector<FrameFile>& frames, const std::string& movie_path)
        : folder_(temporary_path(movie_path) + ".frames-XXXXXX"), dir_(folder_.path()) {
        std::error_code ec;
        for (std::size_t i = 0; i < frames.size(); ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "%06zu.png", i);
            fs::create_symlink(fs::absolute(frames[i].png), dir_ / name, ec);
            if (ec)
                throw Error(FileLoc{(dir_ / name).string()},
                            "cannot link to " + frames[i].png + ": " + ec.message());
        }
    }
    std::string pattern() const { return (dir_ / "%06d.png").string(); }

  private:
    TemporaryFolder folder_;
    fs::path dir_;
};

// The size every preview shares; throws Error naming a missing preview or one of another size.
std::pair<int, int> common_size(const std::vector<FrameFile>& frames) {
    std::pair<int, int> first{0, 0};
    for (const FrameFile& f : frames) {
        auto in = OIIO::ImageInput::open(f.png);
        if (!in) throw Error(FileLoc{f.png}, "cannot read the preview: " + OIIO::geterror());
        const std::pair<int, int> size{in->spec().width, in->spec().height};
        if (first.first == 0) first = size;
        if (size != first)
            throw Error(FileLoc{f.png}, "is " + std::to_string(size.first) + "x" +
                                            std::to_string(size.second) + ", the first frame " +
                                            std::to_string(first.first) + "x" +
                                            std::to_string(first.second) +
                                            ": the frames of a movie share one size");
    }
    return first;
}

}  // namespace

std::string frame_rate_text(double fps) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", fps);
    return buf;
}

const char* movie_format_name(MovieFormat format) {
    return format == MovieFormat::mp4 ? "mp4" : "gif";
}

std::vector<std::string> ffmpeg_movie_arguments(MovieFormat format,
                                                const std::string& input_pattern, int width,
                                                int height, double fps, const std::string& output) {
    // -nostdin: ffmpeg never waits for keys; -y: the temporary output may exist from a crash.
    std::vector<std::string> args = {
        "-hide_banner",       "-nostdin",      "-loglevel", "error", "-y",         "-framerate",
        frame_rate_text(fps), "-start_number", "0",         "-i",    input_pattern};
    if (format == MovieFormat::mp4) {
        // The PNGs are sRGB; BT.709 is the matrix players assume for video of this kind.
        std::string filter;
        const int pad_x = width % 2, pad_y = height % 2;
        if (pad_x || pad_y)
            filter = "pad=" + std::to_string(width + pad_x) + ":" + std::to_string(height + pad_y) +
                     ":0:0,fillborders=right=" + std::to_string(pad_x) +
                     ":bottom=" + std::to_string(pad_y) + ":mode=smear,";
        filter += "scale=out_color_matrix=bt709:out_range=tv,format=yuv420p";
        args.insert(args.end(),
                    {"-vf", filter, "-c:v", "libx264", "-preset", "medium", "-crf", "18",
                     "-pix_fmt", "yuv420p", "-colorspace", "bt709", "-color_primaries", "bt709",
                     "-color_trc", "iec61966-2-1", "-movflags", "+faststart"});
    } else {
        // One palette for the whole clip (palettegen sees every frame), so colours hold still.
        args.insert(
            args.end(),
            {"-vf", "split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse", "-loop", "0"});
    }
    // The output is a temporary name without the extension ffmpeg would guess the format from.
    args.insert(args.end(), {"-f", movie_format_name(format), output});
    return args;
}

void write_movie(MovieFormat format, const std::vector<FrameFile>& frames, double fps,
                 const std::string& path) {
    REEL_CHECK(!frames.empty() && fps > 0);
    require_program(kFfmpeg);  // before any file is touched
    const auto [width, height] = common_size(frames);
    const NumberedLinks links(frames, path);
    TemporaryFile temp(path);
    const ProgramRun run = run_program(
        kFfmpeg, ffmpeg_movie_arguments(format, links.pattern(), width, height, fps, temp.path()));
    if (run.exit_code != 0)
        throw Error(FileLoc{path}, "ffmpeg failed (exit " + std::to_string(run.exit_code) +
                                       "): " + output_tail(run.output));
    if (!fs::is_regular_file(temp.path()))
        throw Error(FileLoc{path},
                    "ffmpeg exited without writing the movie: " + output_tail(run.output));
    temp.commit();
}

}  // namespace reel
