// `reel preview OUTDIR`: the movie step of output.movie (renderer/preview/movie_step.h) on the
// output folder of a finished render: contact sheet, movie.mp4 and movie.gif.

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <string>

#include "renderer/batch/progress.h"
#include "renderer/cli/commands.h"
#include "renderer/preview/frame_files.h"
#include "renderer/preview/movie_step.h"

namespace reel {
namespace {

struct PreviewOptions {
    std::string dir;
    std::string out;  // default: dir
    std::string pattern = JobOutput{}.pattern;
    double fps = 0;  // 0: from the frames' headers
    bool mp4 = false, gif = false, contact_sheet = false;
    int every = 0;
    bool quiet = false;
};

void run_preview(const PreviewOptions& o) {
    MovieOutput what;  // mp4 and contact sheet unless some are named
    if (o.mp4 || o.gif || o.contact_sheet) {
        what.mp4 = o.mp4;
        what.gif = o.gif;
        what.contact_sheet = o.contact_sheet;
    }
    what.every = o.every;
    check_movie_tools(what);
    const std::vector<FrameFile> frames = find_frame_files(o.dir, o.pattern);
    const double fps = o.fps > 0 ? o.fps : frame_rate_from_headers(frames);
    Progress progress(stdout, ::isatty(::fileno(stdout)) == 1, o.quiet, 0);
    make_movie(frames, MovieStep{what, fps, o.out.empty() ? o.dir : o.out}, progress);
}

}  // namespace

void add_preview_command(CLI::App& app, int& exit_code) {
    auto o = std::make_shared<PreviewOptions>();
    auto* cmd = app.add_subcommand(
        "preview",
        "Make a finished render's contact sheet and movie from its frames' sRGB previews (PNG "
        "previews missing beside the EXRs are made first): what output.movie makes at the end "
        "of `reel render`");
    cmd->footer(
        "Writes contact_sheet.png, movie.mp4 (H.264, yuv420p; ffmpeg) and movie.gif, replacing "
        "earlier ones; each appears whole or not at all, and the EXRs are only read. The frames "
        "are the EXRs named by --pattern, in frame order (gaps are fine: one video frame per "
        "rendered frame).");
    cmd->add_option("outdir", o->dir, "the render's output.dir")->required();
    cmd->add_option("-o,--out", o->out, "where to write (default: OUTDIR; created if missing)");
    cmd->add_option("--pattern", o->pattern,
                    "the job's output.pattern, the frames' file names (default frame_%04d.exr)");
    cmd->add_option("--fps", o->fps,
                    "frames a second (default: the job's fps, read from the frames' headers)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--mp4", o->mp4,
                  "make movie.mp4 (with none of --mp4, --gif and --contact-sheet: movie.mp4 and "
                  "contact_sheet.png)");
    cmd->add_flag("--gif", o->gif, "make movie.gif");
    cmd->add_flag("--contact-sheet", o->contact_sheet, "make contact_sheet.png");
    cmd->add_option("--every", o->every,
                    "the contact sheet shows every K-th frame (default: the smallest K that keeps "
                    "it to 24 thumbnails)")
        ->check(CLI::PositiveNumber);
    cmd->add_flag("--quiet", o->quiet, "no progress lines (errors only)");
    cmd->callback([o, &exit_code] {
        run_preview(*o);
        exit_code = 0;
    });
}

}  // namespace reel
