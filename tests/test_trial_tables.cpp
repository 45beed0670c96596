// The tables of a test: reach grouped by case, family and difficulty quartile, where equal measures (to within
// rounding) fall in one quartile and quartiles that tied values make coincide are one group that says so.
#include "trials/trials.hpp"

#include <gtest/gtest.h>

#include <map>

using namespace evonav;

namespace {

// Mazes with the given narrowest gaps (and shortest paths 10, 20, ...), one genome, one trial per maze; the trials
// of the mazes in `reached` reach.
struct Fixture {
  std::vector<trials::TrialGenome> genomes;
  std::vector<trials::TrialMaze> mazes;
  std::vector<trials::Trial> trials;
};

Fixture with_gaps(const std::vector<double>& gaps, const std::vector<int>& reached) {
  Fixture f;
  evolution::Genome g;
  g.kind = "ffnc";
  f.genomes.push_back({"g.json", g});
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    mazes::Maze m;
    m.name = "grid-" + std::to_string(i);
    m.measures = mazes::Measures{};
    m.measures->min_clearance_cm = gaps[i];
    m.measures->shortest_path_cm = 10.0 * static_cast<double>(i + 1);
    f.mazes.push_back({m.name, m, {}, std::nullopt});
    trials::Trial t;
    t.genome = 0;
    t.maze = i;
    t.episode.end = engine::EndReason::budget;
    f.trials.push_back(t);
  }
  for (const int i : reached) f.trials[static_cast<std::size_t>(i)].episode.end = engine::EndReason::reached;
  return f;
}

// group -> (trials, reached) of one grouping.
std::map<std::string, std::pair<int, int>> groups_of(const Fixture& f, const std::string& grouping) {
  std::map<std::string, std::pair<int, int>> out;
  for (const auto& r : trials::grouped_reach(f.genomes, f.mazes, f.trials)) {
    if (r.grouping == grouping) out[r.group] = {r.trials, r.reached};
  }
  return out;
}

}  // namespace

TEST(TrialTables, DistinctValuesMakeFourQuartilesOfTheMazes) {
  // Gaps 1..8: type-7 quartiles 2.75, 4.5, 6.25; two mazes in each.
  const auto f = with_gaps({1, 2, 3, 4, 5, 6, 7, 8}, {0, 7});
  const auto g = groups_of(f, "clearance_quartile");
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g.at("Q1 [1, 2.75]"), std::make_pair(2, 1));
  EXPECT_EQ(g.at("Q2 [2.75, 4.5]"), std::make_pair(2, 0));
  EXPECT_EQ(g.at("Q3 [4.5, 6.25]"), std::make_pair(2, 0));
  EXPECT_EQ(g.at("Q4 [6.25, 8]"), std::make_pair(2, 1));
}

TEST(TrialTables, GapsEqualToWithinRoundingAreOneValueAndTheirQuartilesOneGroup) {
  // Seven mazes of a 12 cm gap computed along different paths, and one of 20 cm: the quartiles of
  // (12 x 7, 20) are 12, 12, 12, so Q1 to Q3 coincide: one group holds the seven, Q4 the one, and Q1 (below 12)
  // has none.
  const auto f = with_gaps({11.999999806, 12.0, 12.000000000000014, 11.9999999, 12.0000001, 12.0, 11.99999995, 20.0},
                           {0, 1, 2});
  const auto g = groups_of(f, "clearance_quartile");
  ASSERT_EQ(g.size(), 2u) << [&] {
    std::string s;
    for (const auto& [k, v] : g) s += k + "; ";
    return s;
  }();
  EXPECT_EQ(g.at("Q1-Q3 [12, 12]"), std::make_pair(7, 3));
  EXPECT_EQ(g.at("Q4 [12, 20]"), std::make_pair(1, 0));
}

TEST(TrialTables, ValuesBelowATiedEdgeKeepAGroupOfTheirOwn) {
  // As the test split of a study: most mazes at one gap, the largest, a few below it. q1 = q2 = q3 = max = 12.
  const auto f = with_gaps({9.6, 10.5, 12, 12, 12, 12, 12, 12, 12, 12}, {0, 2});
  const auto g = groups_of(f, "clearance_quartile");
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g.at("Q1 [9.6, 12)"), std::make_pair(2, 1));
  EXPECT_EQ(g.at("Q1-Q4 [12, 12]"), std::make_pair(8, 1));
}

TEST(TrialTables, AQuartileThatTiedValuesLeaveEmptyHasNoRow) {
  // (1, 2, 5, 5, 5, 5, 9, 10): type-7 quartiles 4.25, 5 and 6; the four 5s are Q2 and no maze lies in (5, 6].
  const auto f = with_gaps({1, 2, 5, 5, 5, 5, 9, 10}, {});
  const auto g = groups_of(f, "clearance_quartile");
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g.at("Q1 [1, 4.25]").first, 2);
  EXPECT_EQ(g.at("Q2 [4.25, 5]").first, 4);
  EXPECT_EQ(g.at("Q4 [6, 10]").first, 2);
}

TEST(TrialTables, MazesOfOneGapAreOneGroupOfEveryQuartile) {
  const auto f = with_gaps({12, 12, 12, 12}, {1});
  const auto g = groups_of(f, "clearance_quartile");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g.at("Q1-Q4 [12, 12]"), std::make_pair(4, 1));
}
