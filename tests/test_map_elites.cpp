// MAP-Elites through the ask/tell interface, on a problem whose descriptor map is known: the behaviour is the first
// two genes, so every cell's elite must be the fittest of the asked points that fell in it, and the archive's counts
// (coverage, QD-score) follow from the points by hand.
#include "evolution/config.hpp"
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "mazes/maze.hpp"
#include "evolution/search/search.hpp"
#include "io/csv.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

using namespace evonav::evolution;

namespace {

EvolutionConfig map_config() {
  EvolutionConfig c;
  c.controller = "ffnc";
  c.mode = Mode::soop_f2;
  c.algorithm = "map_elites";
  c.population = 20;
  c.search.set("map_elites_cells", 5);
  return c;
}

// Fitness: the third gene; behaviour: the first two (in [0, 1]).
double fitness_of(const std::vector<double>& x) { return x[2]; }
int cell_of(const std::vector<double>& x) {
  const auto i = [](double v) { return std::min(4, static_cast<int>(std::floor(v * 5))); };
  return i(x[1]) * 5 + i(x[0]);
}

}  // namespace

TEST(MapElites, EachCellKeepsTheFittestPointThatFellInIt) {
  const std::vector<evonav::controllers::GeneBounds> box(3, {0.0, 1.0}), start = {{0.0, 0.2}, {0.0, 0.2}, {0.0, 1.0}};
  auto me = SearchRegistry::instance().get("map_elites").make(search_setup(map_config(), box, start));
  std::map<int, double> best;  // by hand: the fittest point seen in each cell
  for (int g = 1; g <= 200; ++g) {
    const auto xs = me->ask(g);
    ASSERT_EQ(xs.size(), 20u);
    std::vector<double> fit;
    std::vector<std::vector<double>> beh;
    for (const auto& x : xs) {
      for (double v : x) ASSERT_TRUE(v >= 0.0 && v <= 1.0);
      fit.push_back(fitness_of(x));
      beh.push_back({x[0], x[1]});
      const int c = cell_of(x);
      if (!best.count(c) || fit.back() > best[c]) best[c] = fit.back();
    }
    me->tell(fit, beh);
    if (g == 1) EXPECT_EQ(best.size(), 1u);  // generation 1 lies in the first cell only
  }
  const auto state = me->state();
  ASSERT_EQ(state.at("archive").size(), best.size());
  double qd = 0.0;
  for (const auto& e : state.at("archive")) {
    const int c = e.at("cell").get<int>();
    EXPECT_EQ(e.at("fitness").get<double>(), best.at(c)) << c;
    EXPECT_EQ(cell_of(e.at("genes").get<std::vector<double>>()), c);
    qd += best.at(c);
  }
  // Breeding from the elites spreads the archive from one cell over most of the 25 within 200 generations.
  EXPECT_GE(best.size(), 20u);
  // archive.csv: the last row's counts are the archive's, by hand; archive-map.csv: 25 cells, NaN where empty.
  const auto files = me->files();
  ASSERT_EQ(files.size(), 2u);
  std::istringstream history(files[0].second);
  std::string line, last;
  std::getline(history, line);
  EXPECT_EQ(line, "generation,filled,cells,coverage,qd_score,best");
  int rows = 0;
  while (std::getline(history, line)) {
    last = line;
    ++rows;
  }
  EXPECT_EQ(rows, 200);
  std::istringstream fields(last);
  std::vector<std::string> v;
  for (std::string f; std::getline(fields, f, ',');) v.push_back(f);
  EXPECT_EQ(std::stoi(v[1]), static_cast<int>(best.size()));
  EXPECT_EQ(v[2], "25");
  EXPECT_DOUBLE_EQ(std::stod(v[3]), best.size() / 25.0);
  EXPECT_NEAR(std::stod(v[4]), qd, 1e-9);
  std::istringstream map(files[1].second);
  int cells = 0, empty = 0;
  std::getline(map, line);
  while (std::getline(map, line)) {
    ++cells;
    empty += line.find("NaN") != std::string::npos;
  }
  EXPECT_EQ(cells, 25);
  EXPECT_EQ(empty, 25 - static_cast<int>(best.size()));
  // The state carries the archive across a resume.
  auto copy = SearchRegistry::instance().get("map_elites").make(search_setup(map_config(), box, start));
  copy->restore(nlohmann::json::parse(state.dump()));
  EXPECT_EQ(copy->ask(201), me->ask(201));
}

TEST(MapElites, ABehaviourOutsideTheGridFallsInTheEdgeCell) {
  const std::vector<evonav::controllers::GeneBounds> box(3, {0.0, 1.0});
  auto me = SearchRegistry::instance().get("map_elites").make(search_setup(map_config(), box, box));
  const auto xs = me->ask(1);
  std::vector<double> fit(xs.size(), 0.5);
  std::vector<std::vector<double>> beh(xs.size(), {-3.0, 7.0});
  fit[3] = 0.9;
  me->tell(fit, beh);
  const auto a = me->state().at("archive");
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].at("cell").get<int>(), 4 * 5 + 0);  // x below 0: column 0; y above 1: row 4
  EXPECT_EQ(a[0].at("fitness").get<double>(), 0.9);
  EXPECT_EQ(a[0].at("genes").get<std::vector<double>>(), xs[3]);
}

TEST(MapElites, ARunOnTheLayoutFreeDescriptorFillsItsArchiveFromConduct) {
  // Over the paper's training maze: the descriptor wall_and_heading (shares of steps near a wall and closing on a
  // target), each in [0, 1], not the final position; an unknown descriptor is refused naming the field.
  auto c = map_config();
  c.groups = 1;
  c.generations_phase1 = 0;
  c.generations_phase2 = 4;
  c.episode.max_steps = 60;
  c.maze_file = evonav::testing::source("mazes/training.json");
  c.maze = evonav::mazes::load_maze(c.maze_file);
  c.search.set("behaviour", "wall_and_heading");
  const auto dir = ::testing::TempDir() + "evonav_map_elites_conduct";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(start_run(dir, c));
  const auto cp = nlohmann::json::parse(evonav::testing::slurp(dir + "/checkpoint.json"));
  const auto& archive = cp.at("search").at("archive");
  ASSERT_GE(archive.size(), 2u);
  for (const auto& e : archive) {
    for (const double v : e.at("behaviour").get<std::vector<double>>()) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/archive.csv"));
  nlohmann::json j = to_json(c);
  j["behaviour"] = "final_pose";
  EXPECT_NE(evonav::testing::input_error([&] { config_from_json(j, "c.json"); })
                .find("behaviour: 'final_pose' is unknown (allowed: final_position, wall_and_heading)"),
            std::string::npos);
}
