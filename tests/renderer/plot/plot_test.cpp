// gnuplot scripts (one data block per series, the second y axis) and a drawn PNG.

#include "renderer/plot/plot.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "kernels/host/error.h"
#include "tests/support/scoped_env.h"
#include "tests/support/scratch_dir.h"

namespace reel {
namespace {

using test::ScratchDir;

PlotSpec two_axes() {
    PlotSpec spec;
    spec.title = "frames";
    spec.y_label = "ms";
    spec.y2_label = "triangles";
    spec.series = {{"build", {{0, 1.5}, {1, 2.5}}, "lines"},
                   {"triangles", {{0, 100}, {1, 120}}, "lines", true}};
    return spec;
}

TEST(GnuplotScript, OneAxisHasNoSecondAxis) {
    PlotSpec spec = two_axes();
    spec.series.pop_back();
    const std::string s = gnuplot_script(spec, "p.dat", "p.png");
    EXPECT_EQ(s.find("y2"), std::string::npos) << s;
    EXPECT_NE(s.find("\"p.dat\" index 0 using 1:2 with lines title \"build\""), std::string::npos)
        << s;
}

TEST(GnuplotScript, SecondAxisSeriesAreDrawnAgainstY2) {
    const std::string s = gnuplot_script(two_axes(), "p.dat", "p.png");
    EXPECT_NE(s.find("set y2label \"triangles\"\nset y2tics\nset ytics nomirror\n"),
              std::string::npos)
        << s;
    EXPECT_NE(s.find("index 0 using 1:2 with lines title \"build\""), std::string::npos) << s;
    EXPECT_NE(s.find("index 1 using 1:2 axes x1y2 with lines title \"triangles\""),
              std::string::npos)
        << s;
}

TEST(GnuplotScript, LabelledSeriesDrawTheirLabelsFromTheThirdColumn) {
    PlotSpec spec = two_axes();
    spec.series[0].labels = {"1K", "10K"};
    const std::string s = gnuplot_script(spec, "p.dat", "p.png");
    EXPECT_NE(s.find("\"p.dat\" index 0 using 1:2 with lines title \"build\", \\\n     \"p.dat\" "
                     "index 0 using 1:2:3 with labels"),
              std::string::npos)
        << s;
    // Only the labelled series: the second axis's has none.
    EXPECT_EQ(s.find("index 1 using 1:2:3"), std::string::npos) << s;
}

TEST(DrawPlot, LabelsAreAQuotedThirdColumn) {
    ScratchDir dir;
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    PlotSpec spec = two_axes();
    spec.series[0].labels = {"1K", "10 K"};
    draw_plot(spec, dir / "p.png");
    const std::string dat = test::read_text(dir / "p.dat");
    EXPECT_NE(dat.find("0 1.5 \"1K\"\n1 2.5 \"10 K\"\n"), std::string::npos) << dat;
    EXPECT_NE(dat.find("0 100\n1 120\n"), std::string::npos) << dat;
}

TEST(DrawPlot, LabelsMustMatchThePoints) {
    ScratchDir dir;
    PlotSpec spec = two_axes();
    spec.series[0].labels = {"1K"};
    EXPECT_THROW(draw_plot(spec, dir / "p.png"), InternalError);
}

TEST(DrawPlot, WritesThePngWithItsDataAndScript) {
    ScratchDir dir;
    ASSERT_TRUE(draw_plot(two_axes(), dir / "p.png"));
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"p.dat", "p.gp", "p.png"}));
    EXPECT_EQ(test::read_text(dir / "p.png").substr(1, 3), "PNG");
}

TEST(DrawPlot, WithoutGnuplotOnlyTheDataAndScript) {
    ScratchDir dir;
    const ScratchDir empty("empty_path");
    const test::ScopedEnv path("PATH", empty.path().string());
    EXPECT_FALSE(gnuplot_available());
    EXPECT_FALSE(draw_plot(two_axes(), dir / "p.png"));
    EXPECT_EQ(dir.list(), (std::vector<std::string>{"p.dat", "p.gp"}));
}

}  // namespace
}  // namespace reel
