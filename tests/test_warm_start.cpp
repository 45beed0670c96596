// Warm starts (a config's initial_genome): the genome read and recorded with its file's SHA-256, another kind
// refused, the evolution strategies' first mean at the genome, and the genetic searches' first population the genome
// and its mutants.
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/procedure.hpp"
#include "evolution/search/gene_space.hpp"
#include "io/files.hpp"
#include "io/sha256.hpp"

#include "search_config.hpp"
#include "test_util.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace evonav::evolution {
namespace {

namespace fs = std::filesystem;

std::string temp_dir(const std::string& name) {
  const auto d = ::testing::TempDir() + "evonav_warm_" + name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A genome of `kind` with the run's params: each gene a quarter of the way up its bounds.
Genome quarter_genome(const std::string& kind, const controllers::ControllerParams& params) {
  Genome g;
  g.kind = kind;
  g.params = params;
  for (const auto& b : controllers::KindRegistry::instance().get(kind).bounds(params))
    g.genes.push_back(b.lo + 0.25 * (b.hi - b.lo));
  return g;
}

// The search tests' run config, read from JSON beside `dir` with `initial_genome` set to `spec`.
EvolutionConfig warm_config(const std::string& dir, const std::string& spec, const std::string& algorithm) {
  auto j = to_json(evonav::testing::es_config());
  j["algorithm"] = algorithm;
  j["initial_genome"] = spec;
  const auto path = dir + "/run.json";
  io::write_file_atomic(path, j.dump(2));
  return config_from_file(path);
}

TEST(WarmStart, AGenomeFileIsReadBesideTheConfigAndRecordedWithItsSha256) {
  const auto dir = temp_dir("file");
  const auto plain = evonav::testing::es_config();
  save_genome(dir + "/teacher.json", quarter_genome("ffnc", plain.params));
  const auto c = warm_config(dir, "teacher.json", "cmaes");
  EXPECT_EQ(c.initial_genome.from, "teacher.json");
  EXPECT_EQ(c.initial_genome.sha256, io::sha256_hex(io::read_text_file(dir + "/teacher.json")));
  EXPECT_EQ(c.initial_genome.genes, quarter_genome("ffnc", plain.params).genes);
  // config.json holds the genes, so a resumed run needs no file; its hash is not the plain run's.
  const auto j = to_json(c);
  ASSERT_TRUE(j.at("initial_genome").is_object());
  EXPECT_EQ(config_from_json(j, "config.json").initial_genome, c.initial_genome);
  EXPECT_NE(config_hash(c), config_hash(plain));
  EXPECT_FALSE(to_json(plain).contains("initial_genome"));
}

TEST(WarmStart, AMemberOfAPopulationFileAndABaselineAreGenomesToo) {
  const auto dir = temp_dir("member");
  const auto params = evonav::testing::es_config().params;
  auto second = quarter_genome("ffnc", params);
  second.genes[0] = 0.125;
  const nlohmann::json population = {{"individuals", {to_json(quarter_genome("ffnc", params)), to_json(second)}}};
  io::write_file_atomic(dir + "/population.json", population.dump());
  EXPECT_EQ(warm_config(dir, "population.json#1", "cmaes").initial_genome.genes, second.genes);

  auto j = to_json(evonav::testing::es_config());
  j["controller"] = "wall_follow";
  j.erase("params");
  j["initial_genome"] = "baseline:wall_follow";
  const auto c = config_from_json(j, "run.json");
  const auto baseline = load_genome("baseline:wall_follow");
  EXPECT_EQ(c.initial_genome.genes, baseline.genes);
  EXPECT_EQ(c.initial_genome.sha256, io::sha256_hex(genome_text(baseline)));
}

TEST(WarmStart, AGenomeOfAnotherKindIsRefusedNamingBoth) {
  const auto dir = temp_dir("kind");
  save_genome(dir + "/cpnc.json", quarter_genome("cpnc", {}));
  auto message = evonav::testing::input_error([&] { warm_config(dir, "cpnc.json", "cmaes"); });
  EXPECT_NE(message.find("initial_genome: cpnc.json is a genome of kind 'cpnc', the run's kind is 'ffnc'"),
            std::string::npos)
      << message;
  message = evonav::testing::input_error([&] { warm_config(dir, "missing.json", "cmaes"); });
  EXPECT_NE(message.find("initial_genome"), std::string::npos) << message;
  EXPECT_NE(message.find("missing.json"), std::string::npos) << message;
}

TEST(WarmStart, OnlyTheParamsTheKindReadsMustAgree) {
  const auto dir = temp_dir("params");
  auto g = quarter_genome("ffnc", evonav::testing::es_config().params);
  g.params.alpha0 = 0.0;  // a CPNC switch, which an FFNC ignores
  save_genome(dir + "/teacher.json", g);
  EXPECT_EQ(warm_config(dir, "teacher.json", "cmaes").initial_genome.genes, g.genes);
  g = quarter_genome("ffnc", [] {
    controllers::ControllerParams p;
    p.neurons = 4;
    return p;
  }());
  save_genome(dir + "/small.json", g);
  const auto message = evonav::testing::input_error([&] { warm_config(dir, "small.json", "cmaes"); });
  EXPECT_NE(message.find("initial_genome: small.json has other params than the run's: neurons 4, the run's 9"),
            std::string::npos)
      << message;
}

TEST(WarmStart, TheEvolutionStrategiesFirstMeanIsTheGenome) {
  const auto dir = temp_dir("mean");
  const auto c0 = evonav::testing::es_config();
  save_genome(dir + "/teacher.json", quarter_genome("ffnc", c0.params));
  for (const char* name : {"cmaes", "xnes", "openai_es"}) {
    const auto c = warm_config(dir, "teacher.json", name);
    const auto& kind = controllers::KindRegistry::instance().get(c.controller);
    const auto bounds = kind.bounds(c.params);
    auto search = SearchRegistry::instance().get(name).make(search_setup(c, bounds, kind.initial_bounds(c.params)));
    const auto state = search->state();
    const auto mean = state.at(std::string(name) == "openai_es" ? "z" : "mean").get<std::vector<double>>();
    EXPECT_EQ(mean, GeneSpace(bounds).point(c.initial_genome.genes)) << name;
    for (std::size_t i = 0; i < mean.size(); ++i) EXPECT_NEAR(mean[i], -0.5, 1e-12) << name << " " << i;
  }
}

TEST(WarmStart, NsgaIisFirstPopulationIsTheGenomeAndItsMutantsInEveryGroup) {
  const auto dir = temp_dir("nsga2");
  auto base = evonav::testing::es_config();
  base.algorithm = "nsga2";
  base.groups = 2;
  save_genome(dir + "/teacher.json", quarter_genome("ffnc", base.params));
  auto j = to_json(base);
  j["initial_genome"] = "teacher.json";
  io::write_file_atomic(dir + "/run.json", j.dump());
  const auto c = config_from_file(dir + "/run.json");
  const Evolution e(c);
  const auto& pop = e.population();
  const auto& genes = c.initial_genome.genes;
  for (const auto& [begin, end] : e.groups(1)) {
    EXPECT_EQ(pop[static_cast<std::size_t>(begin)].genes, genes);
    int changed = 0;  // each mutant differs from the genome where mutation drew (1 / genes a gene)
    for (int i = begin + 1; i < end; ++i) changed += pop[static_cast<std::size_t>(i)].genes != genes;
    EXPECT_GT(changed, 0);
  }
  // Without a warm start, the first member is drawn.
  EXPECT_NE(Evolution(base).population().front().genes, genes);
}

TEST(WarmStart, NoveltyAndMapElitesAskForTheGenomeAndItsMutantsFirst) {
  const auto dir = temp_dir("genetic");
  save_genome(dir + "/teacher.json", quarter_genome("ffnc", evonav::testing::es_config().params));
  for (const char* name : {"novelty", "map_elites"}) {
    const auto c = warm_config(dir, "teacher.json", name);
    const auto& kind = controllers::KindRegistry::instance().get(c.controller);
    auto search = SearchRegistry::instance().get(name).make(
        search_setup(c, kind.bounds(c.params), kind.initial_bounds(c.params)));
    const auto first = search->ask(1);
    ASSERT_EQ(first.size(), static_cast<std::size_t>(c.population)) << name;
    EXPECT_EQ(first.front(), c.initial_genome.genes) << name;
    std::size_t kept = 0, total = 0;
    for (std::size_t i = 1; i < first.size(); ++i) {
      for (std::size_t k = 0; k < first[i].size(); ++k, ++total) kept += first[i][k] == c.initial_genome.genes[k];
    }
    // A mutant keeps most of the genome's genes (each mutated with probability 1 / genes); a drawn one keeps none.
    EXPECT_GT(static_cast<double>(kept) / static_cast<double>(total), 0.9) << name;
  }
}

TEST(WarmStart, AWholeInitialPopulationAndAWarmStartAreNotBoth) {
  const auto dir = temp_dir("both");
  auto base = evonav::testing::es_config();
  base.algorithm = "nsga2";
  save_genome(dir + "/teacher.json", quarter_genome("ffnc", base.params));
  auto j = to_json(base);
  j["initial_genome"] = "teacher.json";
  j["initial"] = std::vector<std::vector<double>>(static_cast<std::size_t>(base.population),
                                                  quarter_genome("ffnc", base.params).genes);
  io::write_file_atomic(dir + "/run.json", j.dump());
  const auto message = evonav::testing::input_error([&] { config_from_file(dir + "/run.json"); });
  EXPECT_NE(message.find("give initial (a whole first population) or initial_genome, not both"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace evonav::evolution
