#include "renderer/bench/pareto.h"

#include <gtest/gtest.h>

#include <cmath>

namespace reel {
namespace {

TEST(ParetoFront, KeepsOnlyUndominatedPoints) {
    // (ms, error): (3,4) is beaten by (2,3) on both; the duplicate (2,3) stays.
    const std::vector<bool> f = pareto_front({{1, 5}, {2, 3}, {3, 4}, {2, 3}, {4, 1}});
    EXPECT_EQ(f, (std::vector<bool>{true, true, false, true, true}));
}

TEST(ParetoFront, EqualOnOneObjectiveAndWorseOnAnotherIsDominated) {
    EXPECT_EQ(pareto_front({{1, 1}, {1, 2}}), (std::vector<bool>{true, false}));
}

TEST(ParetoFront, NanIsNeverOnTheFrontNorDominates) {
    EXPECT_EQ(pareto_front({{NAN, 0}, {5, 5}}), (std::vector<bool>{false, true}));
}

TEST(ParetoFront, ThreeObjectives) {
    EXPECT_EQ(pareto_front({{1, 1, 9}, {2, 2, 1}, {2, 2, 2}}),
              (std::vector<bool>{true, true, false}));
}

TEST(RoundSignificant, KeepsTheLeadingDigits) {
    EXPECT_DOUBLE_EQ(round_significant(0.0215751, 3), 0.0216);
    EXPECT_DOUBLE_EQ(round_significant(-1234.5, 2), -1200);
    EXPECT_DOUBLE_EQ(round_significant(0.0, 3), 0.0);
    EXPECT_TRUE(std::isnan(round_significant(NAN, 3)));
}

TEST(RoundSignificant, ASlowerSettingWithAnInvisibleGainIsDominated) {
    // (ms, RMSE): the second is 3.6x slower for an RMSE lower by 5e-6.
    const std::vector<double> rmse = {0.021580, 0.021575};
    EXPECT_EQ(pareto_front({{95, rmse[0]}, {342, rmse[1]}}), (std::vector<bool>{true, true}));
    EXPECT_EQ(
        pareto_front({{95, round_significant(rmse[0], 3)}, {342, round_significant(rmse[1], 3)}}),
        (std::vector<bool>{true, false}));
}

}  // namespace
}  // namespace reel
