// A genome: a controller kind, its parameters and its genes, plus (when known) its objectives and origin.
// Its file format is in genome_file.hpp.
#pragma once

#include "controllers/kind.hpp"
#include "evolution/random.hpp"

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

}  // namespace evonav::evolution
