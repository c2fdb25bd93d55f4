#include "renderer/plot/csv_table.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "kernels/host/error.h"
#include "tests/support/error_text.h"

namespace reel {
namespace {

std::string temp_path(const char* name) {
    return (std::filesystem::temp_directory_path() /
            ("reel_plot_test_" + std::to_string(::getpid())) / name)
        .string();
}

TEST(CsvTable, RoundTripQuotesCommasAndQuotes) {
    CsvTable t({"scene", "ms"});
    t.add_row({"builtin:clip:a=1,b=2", csv_number(1.5)});
    t.add_row({"say \"hi\"", csv_number(2)});
    const std::string path = temp_path("round_trip.csv");
    t.write(path);
    const CsvTable back = CsvTable::read(path);
    ASSERT_EQ(back.row_count(), 2u);
    EXPECT_EQ(back.cell(0, "scene"), "builtin:clip:a=1,b=2");
    EXPECT_EQ(back.cell(1, "scene"), "say \"hi\"");
    EXPECT_DOUBLE_EQ(back.number(0, "ms"), 1.5);
}

TEST(CsvTable, RaggedRowIsAnErrorNamingTheLine) {
    const std::string path = temp_path("ragged.csv");
    std::filesystem::create_directories(std::filesystem::path(path).parent_path());
    std::ofstream(path) << "a,b\n1,2\n3\n";
    const std::string e = test::error_text([&] { CsvTable::read(path); });
    EXPECT_NE(e.find("ragged.csv:3"), std::string::npos) << e;
}

TEST(CsvTable, MissingColumnAndBadNumberAreErrors) {
    CsvTable t({"a"});
    t.add_row({"x"});
    EXPECT_THROW(t.column("b"), Error);
    EXPECT_THROW(t.number(0, "a"), Error);
    EXPECT_THROW(t.add_row({"1", "2"}), InternalError);
}

TEST(CsvNumber, NonFiniteAndIntegers) {
    EXPECT_EQ(csv_number(std::nan("")), "nan");
    EXPECT_EQ(csv_number(1e300 * 1e300), "inf");
    EXPECT_EQ(csv_number(12345678), "12345678");
    EXPECT_EQ(csv_number(0.25), "0.25");
}

}  // namespace
}  // namespace reel
