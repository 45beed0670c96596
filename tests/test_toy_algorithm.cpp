// An algorithm is one file and one registration line: a toy algorithm with one setting, declared here alone, is read
// and written by the run config, refused out of its range, named by the no-effect warning, and runs a whole run
// with its setting, with no library file touched for it.
#include "evolution/config_file.hpp"
#include "evolution/run.hpp"
#include "evolution/search/search.hpp"
#include "io/csv.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

using namespace evonav::evolution;
namespace fs = std::filesystem;
using evonav::testing::input_error;

namespace {

// Asks for every member at the bounds' lower end plus toy_step half-widths times the generation (clipped), gene by
// gene; its state is the generation it was last told.
class Toy final : public SearchAlgorithm {
 public:
  explicit Toy(const SearchSetup& s) : n_(s.population), step_(s.settings.number("toy_step")), bounds_(s.bounds) {}
  std::vector<std::vector<double>> ask(int generation) override {
    std::vector<double> x;
    for (const auto& b : bounds_) x.push_back(std::min(b.hi, b.lo + step_ * (b.hi - b.lo) / 2.0 * generation));
    return std::vector<std::vector<double>>(static_cast<std::size_t>(n_), x);
  }
  void tell(const std::vector<double>&, const std::vector<std::vector<double>>&) override { ++told_; }
  nlohmann::json state() const override { return {{"algorithm", "toy"}, {"told", told_}}; }
  void restore(const nlohmann::json& j) override { told_ = j.at("told").get<int>(); }

 private:
  int n_;
  double step_;
  std::vector<evonav::controllers::GeneBounds> bounds_;
  int told_ = 0;
};

void register_toy() {
  static const bool once = [] {
    SearchRegistry::instance().add(std::make_unique<OneObjectiveFactory<Toy>>(
        "toy", 2, std::vector{SearchSetting::number("toy_step", 0.25, 0.0, 1.0, "half-widths per generation")}));
    return true;
  }();
  (void)once;
}

}  // namespace

TEST(ToyAlgorithm, ItsOneSettingIsReadWrittenCheckedAndWarnedOfWithoutALibraryChange) {
  register_toy();
  auto c = evonav::testing::es_config();
  c.algorithm = "toy";
  auto j = to_json(c);
  EXPECT_EQ(j.at("toy_step"), 0.25);  // written at its default
  j["toy_step"] = 0.5;
  const auto read = config_from_json(j, "toy.json");
  EXPECT_EQ(read.search.number("toy_step"), 0.5);
  EXPECT_EQ(to_json(read).at("toy_step"), 0.5);
  j["toy_step"] = 2;
  EXPECT_NE(input_error([&] { config_from_json(j, "toy.json"); }).find("toy_step"), std::string::npos);
  EXPECT_NE(input_error([&] { config_from_json(j, "toy.json"); }).find("1"), std::string::npos);
  // The algorithm's own checks: one objective, a population of at least 2.
  auto moop = read;
  moop.mode = Mode::moop;
  EXPECT_NE(input_error([&] { validate(moop, "toy.json"); }).find("'toy' searches on one objective"),
            std::string::npos);
  // Under another algorithm the setting has no effect, and the warning says which algorithm reads it.
  auto other = read;
  other.algorithm = "nsga2";
  const auto w = inapplicable_settings(other);
  EXPECT_NE(
      std::find(w.begin(), w.end(), "toy_step has no effect: it counts only with algorithm toy (this run: nsga2)"),
      w.end());
  // `config algorithms` of this process would list it; the registry declares it once.
  const auto every = every_search_setting();
  EXPECT_EQ(std::count_if(every.begin(), every.end(), [](const SearchSetting& s) { return s.name == "toy_step"; }), 1);
}

TEST(ToyAlgorithm, ARunOfItAsksWithItsSetting) {
  register_toy();
  auto c = evonav::testing::es_config();
  c.algorithm = "toy";
  c.search.set("toy_step", 0.5);
  c.generations_phase2 = 3;
  const auto dir = ::testing::TempDir() + "evonav_toy_run";
  fs::remove_all(dir);
  ASSERT_TRUE(start_run(dir, c));
  // Three generations of 20 members, the last all at lo + 0.5 * half-width * 3 of each gene's bounds (clipped).
  EXPECT_EQ(evonav::io::read_csv(dir + "/generations.csv").rows(), 60u);
  const auto bounds = evonav::controllers::KindRegistry::instance().get("ffnc").bounds(c.params);
  const auto population = nlohmann::json::parse(evonav::testing::slurp(dir + "/population.json"));
  ASSERT_EQ(population.at("individuals").size(), 20u);
  for (const auto& m : population.at("individuals")) {
    const auto genes = m.at("genes").get<std::vector<double>>();
    ASSERT_EQ(genes.size(), bounds.size());
    for (std::size_t i = 0; i < genes.size(); ++i) {
      EXPECT_EQ(genes[i], std::min(bounds[i].hi, bounds[i].lo + 0.5 * (bounds[i].hi - bounds[i].lo) / 2.0 * 3)) << i;
    }
  }
  EXPECT_EQ(config_from_json(nlohmann::json::parse(evonav::testing::slurp(dir + "/config.json")), "config.json")
                .search.number("toy_step"),
            0.5);
}
