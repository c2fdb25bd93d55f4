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

}  // namespace
}  // namespace reel
