#include "evolution/run_files.hpp"

#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "io/files.hpp"
#include "io/number.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace evonav::evolution {

namespace fs = std::filesystem;

namespace {

std::string path_in(const std::string& dir, const char* name) { return (fs::path(dir) / name).string(); }

std::string genomes_text(const Evolution& evo, const std::vector<Genome>& genomes) {
  std::string out = fmt::format("{{\"generation\": {}, \"case\": \"{}\", \"individuals\": [\n", evo.generation(),
                                evo.config().case_name());
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    out += to_json(genomes[i]).dump();
    out += i + 1 < genomes.size() ? ",\n" : "\n";
  }
  return out + "]}\n";
}

std::string genomes_text(const Evolution& evo, const std::vector<int>& members) {
  std::vector<Genome> genomes;
  for (const int m : members) genomes.push_back(evo.genome_of(evo.population()[static_cast<std::size_t>(m)]));
  return genomes_text(evo, genomes);
}

// A validated champion's validation values for its genome file, the run's other objectives by name.
Genome::Validation validation_of(const EvolutionConfig& c, const Validated& v) {
  Genome::Validation out{v.f1, v.f2, v.reached};
  const auto names = extra_objectives(c);
  for (std::size_t i = 0; i < names.size() && i < v.extra.size(); ++i) out.extra[names[i]] = v.extra[i];
  return out;
}

// RUN/validation.csv: generation,member,train_f1,train_f2,f1,f2,reached (f1, f2 and reached on the validation mazes),
// then train_NAME,NAME for each of the run's other objectives (what a soop run on one of them chooses its champion by).
std::string validation_text(const EvolutionConfig& c, const EvolutionState& s) {
  const auto names = extra_objectives(c);
  std::string out = "generation,member,train_f1,train_f2,f1,f2,reached";
  for (const auto& name : names) out += fmt::format(",train_{},{}", name, name);
  out += "\n";
  for (const auto& r : s.validation) {
    out += fmt::format("{},{},{},{},{},{},{}", r.generation, r.id, io::number(r.train_f1), io::number(r.train_f2),
                       io::number(r.f1), io::number(r.f2), io::number(r.reached));
    for (std::size_t i = 0; i < names.size(); ++i) {
      out += fmt::format(",{},{}", i < r.train_extra.size() ? io::number(r.train_extra[i]) : "",
                         i < r.extra.size() ? io::number(r.extra[i]) : "");
    }
    out += "\n";
  }
  return out;
}

// Mode soop: its champion on the one objective (the validated one with `champion: validation`).
Genome single_best(const Evolution& evo) {
  Genome g;
  if (evo.config().champion == Champion::validation) {
    const auto& v = evo.validated_best(true);  // a SOOP run keeps one champion
    g = evo.genome_of(v.member, v.generation);
    g.validation = validation_of(evo.config(), v);
  } else {
    g = evo.genome_of(evo.population()[static_cast<std::size_t>(evo.best_by_objective())]);
  }
  g.environment = environment_of(evo.config());
  return g;
}

}  // namespace

std::string single_best_file(const EvolutionConfig& c) { return "best_" + c.episode.objectives.front() + ".json"; }

std::vector<std::string> write_final(const std::string& dir, const Evolution& evo) {
  std::vector<int> all(evo.population().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  io::write_file_atomic(path_in(dir, "population.json"), genomes_text(evo, all));
  const bool by_validation = evo.config().champion == Champion::validation;
  if (!evo.config().validation_mazes.empty()) {
    io::write_file_atomic(path_in(dir, "validation.csv"), validation_text(evo.config(), evo.state()));
  }
  if (by_validation) {  // the validation front: every validated member no other beat on both validation objectives
    std::vector<Genome> front;
    for (const auto* v : evo.validated_front()) {
      front.push_back(evo.genome_of(v->member, v->generation));
      front.back().validation = validation_of(evo.config(), *v);
    }
    io::write_file_atomic(path_in(dir, "front.json"), genomes_text(evo, front));
  } else {
    io::write_file_atomic(path_in(dir, "front.json"), genomes_text(evo, evo.first_front()));
  }
  // Standalone genome files carry the run's environment (population.json and front.json have config.json beside them).
  for (const bool f2 : {false, true}) {
    Genome g;
    if (by_validation) {
      const auto& v = evo.validated_best(f2);
      g = evo.genome_of(v.member, v.generation);
      g.validation = validation_of(evo.config(), v);
    } else {
      g = evo.genome_of(evo.population()[evo.best(f2)]);
    }
    g.environment = environment_of(evo.config());
    save_genome(path_in(dir, f2 ? "best_f2.json" : "best_f1.json"), g);
  }
  if (evo.config().mode == Mode::soop)
    save_genome(path_in(dir, single_best_file(evo.config()).c_str()), single_best(evo));
  std::vector<std::string> added;
  if (!evo.curriculum_bands().empty()) {
    auto rows = evo.state().curriculum;
    for (auto& r : rows) {
      r.lo = evo.curriculum_bands()[static_cast<std::size_t>(r.level)].lo;
      r.hi = evo.curriculum_bands()[static_cast<std::size_t>(r.level)].hi;
    }
    io::write_file_atomic(path_in(dir, "curriculum.csv"), curriculum_csv(rows));
    added.push_back("curriculum.csv");
  }
  if (const auto* search = evo.search()) {
    for (const auto& [name, text] : search->files()) {
      io::write_file_atomic(path_in(dir, name.c_str()), text);
      added.push_back(name);
    }
  }
  return added;
}

}  // namespace evonav::evolution
