// A genome: a controller kind, its parameters and its genes, plus (when known) its objectives and origin.
// Saved as JSON:
//   {"kind": "cpnc", "params": {"neurons": 9, "winner": "euclidean", "alpha0": 0.5, "tau": 50, "lamarckian": true},
//    "slope": 1.7, "genes": [...163 numbers...], "objectives": {"f1": .., "f2": ..},
//    "origin": {"run": "..", "case": "..", "generation": .., "seed": .., "start": ..}}
// "slope" repeats the last gene for readers; on load it must agree with it.
#pragma once

#include "controllers/kind.hpp"
#include "evolution/random.hpp"

#include <nlohmann/json_fwd.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace evonav::evolution {

struct Objectives {
  double f1 = 0.0;
  double f2 = 0.0;
};

struct Origin {
  std::string run;
  std::string case_name;
  int generation = -1;
  std::uint64_t seed = 0;
  int start = -1;  // index of the start point the genome was evaluated from
};

struct Genome {
  std::string kind;
  controllers::ControllerParams params;
  std::vector<double> genes;
  std::optional<Objectives> objectives;
  std::optional<Origin> origin;
  // A23 lifetime: Kohonen learning steps the genome has already lived through (0 for a new genome).
  long long learning_steps = 0;

  const controllers::ControllerKind& kind_ref() const;
};

// Genes drawn uniformly within the kind's bounds.
Genome random_genome(const std::string& kind, const controllers::ControllerParams& params, Rng& rng);

// Checks kind, parameters, gene count, finiteness and bounds; throws io::InputError starting with `where`.
void validate(const Genome& g, const std::string& where);

nlohmann::json to_json(const Genome& g);
nlohmann::json params_to_json(const controllers::ControllerParams& p);
// `file` names the source in messages.
Genome genome_from_json(const nlohmann::json& j, const std::string& file);
controllers::ControllerParams params_from_json(const nlohmann::json& j, const std::string& file,
                                               const std::string& where);
Genome load_genome(const std::string& path);
// The file text save_genome writes: one field per line, kind first, genes last.
std::string genome_text(const Genome& g);
void save_genome(const std::string& path, const Genome& g);

}  // namespace evonav::evolution
