// Novelty search (Lehman & Stanley 2011) behind the ask/tell interface: the measure on points whose distances are
// known, the spread over a behaviour space, and novelty plus fitness (Shorten & Nitschke 2015).
#include "evolution/config_file.hpp"
#include "evolution/search/search.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <set>

using namespace evonav::evolution;
using evonav::testing::es_config;
using evonav::testing::input_error;

TEST(Novelty, IsTheMeanDistanceToTheNearestBehaviours) {
  // Members (0, 0), (1, 0), (0, 2) and an archived (3, 0), k = 2: (0, 0) has 1, 2, 3 about it, so (1 + 2) / 2; (1, 0)
  // has 1, sqrt 5, 2, so (1 + 2) / 2; (0, 2) has 2, sqrt 5, sqrt 13, so (2 + sqrt 5) / 2.
  const std::vector<std::vector<double>> members = {{0, 0}, {1, 0}, {0, 2}};
  const std::deque<std::vector<double>> archive = {{3, 0}};
  const auto n = novelty_of(members, archive, 2);
  EXPECT_DOUBLE_EQ(n[0], 1.5);
  EXPECT_DOUBLE_EQ(n[1], 1.5);
  EXPECT_DOUBLE_EQ(n[2], (2.0 + std::sqrt(5.0)) / 2.0);
  EXPECT_DOUBLE_EQ(novelty_of({{0, 0}}, {}, 3)[0], 0.0);  // alone: nothing to differ from
}

TEST(Novelty, SpreadsOverTheBehaviourSpaceItIsGiven) {
  // The behaviour is the two genes themselves, starting in the middle ninth of [0, 1]^2: within 40 generations of 20
  // the evaluated behaviours reach at least 20 of the 25 cells of a 5 x 5 grid, which a search that stays put (the
  // start covers 1 to 4 cells) cannot.
  auto c = es_config();
  c.algorithm = "novelty";
  c.search.set("novelty_k", 5);
  const std::vector<evonav::controllers::GeneBounds> box(2, {0.0, 1.0}), start(2, {0.4, 0.6});
  auto nv = SearchRegistry::instance().get("novelty").make(search_setup(c, box, start));
  std::set<int> cells;
  for (int g = 1; g <= 40; ++g) {
    const auto xs = nv->ask(g);
    ASSERT_EQ(xs.size(), 20u);
    for (const auto& x : xs)
      cells.insert(std::min(4, static_cast<int>(x[0] * 5)) * 5 + std::min(4, static_cast<int>(x[1] * 5)));
    nv->tell(std::vector<double>(xs.size(), 0.0), xs);
    if (g == 1) {
      EXPECT_LE(cells.size(), 4u);
    }
  }
  EXPECT_GE(cells.size(), 20u);
  // Its state carries on: a restored copy asks the same.
  auto copy = SearchRegistry::instance().get("novelty").make(search_setup(c, box, start));
  copy->restore(nv->state());
  EXPECT_EQ(copy->ask(41), nv->ask(41));
}

TEST(Novelty, PlusFitnessFindsTheOptimumWhileItSpreads) {
  // Behaviour: the two genes; fitness: -|x - (0.8, 0.2)|^2, from the middle ninth of [0, 1]^2. NSGA-II on (novelty,
  // fitness) keeps the fittest found (its last population holds a point within 0.02 of the optimum) and still
  // spreads over at least 10 of 25 cells, well beyond the 1 to 4 of its start; novelty alone, which never sees the
  // fitness, keeps no such point.
  const std::vector<evonav::controllers::GeneBounds> box(2, {0.0, 1.0}), start(2, {0.4, 0.6});
  const auto fit = [](const std::vector<double>& x) {
    return -((x[0] - 0.8) * (x[0] - 0.8) + (x[1] - 0.2) * (x[1] - 0.2));
  };
  const auto search = [&](bool with_fitness, std::set<int>& cells) {
    auto c = es_config();
    c.algorithm = "novelty";
    c.search.set("novelty_k", 5);
    c.search.set_flag("novelty_fitness", with_fitness);
    auto nv = SearchRegistry::instance().get("novelty").make(search_setup(c, box, start));
    for (int g = 1; g <= 40; ++g) {
      const auto xs = nv->ask(g);
      std::vector<double> f;
      for (const auto& x : xs) {
        f.push_back(fit(x));
        cells.insert(std::min(4, static_cast<int>(x[0] * 5)) * 5 + std::min(4, static_cast<int>(x[1] * 5)));
      }
      nv->tell(f, xs);
    }
    double best = -1.0;              // the fittest of the population the search keeps
    const auto state = nv->state();  // kept: a range over a temporary's member would dangle
    for (const auto& g : state.at("genes")) best = std::max(best, fit(g.get<std::vector<double>>()));
    auto copy = SearchRegistry::instance().get("novelty").make(search_setup(c, box, start));
    copy->restore(nv->state());
    EXPECT_EQ(copy->ask(41), nv->ask(41));
    return best;
  };
  std::set<int> with, without;
  EXPECT_GT(search(true, with), -0.02 * 0.02);
  EXPECT_GE(with.size(), 10u);
  EXPECT_LT(search(false, without), -0.02 * 0.02);
  auto c = es_config();
  c.algorithm = "novelty";
  c.search.set_flag("novelty_fitness", true);
  c.mode = Mode::moop;
  EXPECT_NE(
      input_error([&] { validate(c, "c.json"); }).find("'novelty with novelty_fitness' searches on one objective"),
      std::string::npos);
}
