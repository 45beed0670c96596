#include "study/set_tests.hpp"

#include "io/files.hpp"
#include "trials/trials.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>

namespace evonav::study {

namespace fs = std::filesystem;

std::vector<std::string> set_test_folders(const std::vector<std::string>& specs) {
  std::vector<std::string> out;
  std::map<std::string, int> seen;
  for (const auto& spec : specs) {
    const auto colon = spec.rfind(':');
    const std::string split = colon == std::string::npos ? spec : spec.substr(colon + 1);
    const int n = ++seen[split];
    out.push_back(n == 1 ? split : fmt::format("{}-{}", split, n));
  }
  return out;
}

std::vector<SetTest> run_set_tests(const ExperimentConfig& c, const std::string& out,
                                   const std::vector<Candidate>& candidates, const std::function<bool()>& should_stop) {
  std::vector<trials::TrialGenome> genomes;
  for (const auto& cand : candidates) genomes.push_back({cand.genome_file, cand.genome});
  for (auto& b : trials::baseline_trial_genomes(c.baselines)) genomes.push_back(std::move(b));
  auto options = generalisation_options(c);
  options.should_stop = should_stop;
  std::vector<SetTest> tests;
  const auto folders = set_test_folders(c.test_sets);
  for (std::size_t i = 0; i < c.test_sets.size(); ++i) {
    const auto set = load_set_split(c.test_sets[i], c.run.robot.radius, "test_sets");
    std::vector<trials::TrialMaze> mazes;
    for (std::size_t m = 0; m < set.mazes.size(); ++m) mazes.push_back({set.labels[m], set.mazes[m], {}, std::nullopt});
    const auto trials = trials::run_trials(genomes, mazes, options);
    const auto groups = trials::grouped_reach(genomes, mazes, trials);
    const auto by_run = trials::reach_by_run(genomes, trials);
    SetTest t{c.test_sets[i], "tests/" + folders[i], "", static_cast<int>(mazes.size()), {}, by_run};
    for (const auto& g : groups) {
      if (g.grouping == "case") t.cases.push_back(g);
    }
    const fs::path dir = fs::path(out) / t.folder;
    io::make_own_folder(dir.string());
    io::write_file_atomic((dir / "trials.csv").string(), trials::trials_csv(genomes, mazes, trials));
    io::write_file_atomic((dir / "summary.csv").string(), trials::grouped_csv(groups));
    std::string runs;
    if (trials::cases_span_runs(by_run)) {
      io::write_file_atomic((dir / "summary-runs.csv").string(), trials::run_reach_csv(by_run));
      runs = "### By run\n\n" + trials::run_reach_markdown(by_run);
    }
    t.markdown = trials::grouped_markdown(groups, "###") + runs;  // under the report's section of this split
    io::write_file_atomic((dir / "summary.md").string(),
                          fmt::format("# evonav experiment: the test on {}\n\n{} controllers, {} mazes, {} trials, {} "
                                      "steps, from each maze's own start, learning before the test: {}.\n\n{}",
                                      t.spec, genomes.size(), mazes.size(), trials.size(), c.test_steps,
                                      evolution::to_string(c.test_learn), trials::grouped_markdown(groups) + runs));
    tests.push_back(std::move(t));
  }
  return tests;
}

}  // namespace evonav::study
