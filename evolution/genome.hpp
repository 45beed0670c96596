// A genome: a controller kind, its parameters and its genes, plus (when known) its objectives and origin.
// Its file format is in genome_file.hpp.
#pragma once

#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "engine/robot.hpp"
#include "evolution/random.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace evonav::evolution {

struct Objectives {
  double f1 = 0.0;
  double f2 = 0.0;
  std::map<std::string, double> extra;  // the run's objectives besides F1 and F2, by name
};

struct Origin {
  std::string run;
  std::string case_name;
  int generation = -1;
  std::uint64_t seed = 0;
  int start = -1;  // index of the start point the genome was evaluated from
};

// The robot and the episode readings a genome was evolved under, so that `test`, `drive` and `render` run it in the
// world it learnt (a genome evolved with walls occluding targets is tested with occlusion). Saved genome files
// carry it; the members of population.json and front.json take it from their run's config.json.
struct Environment {
  engine::RobotSpec robot;
  engine::EpisodeReadings episode;
  std::string training_maze;  // the run's maze_file
  std::string config_hash;    // config_hash() of the run's config
};

struct Genome {
  std::string kind;
  controllers::ControllerParams params;
  std::vector<double> genes;
  std::optional<Objectives> objectives;  // as scored in training (the run's training mazes)
  // A champion chosen on validation mazes (champion: validation): the validation objectives that chose it, and the
  // share of its validation episodes that reached a target.
  struct Validation {
    double f1 = 0.0, f2 = 0.0, reached = 0.0;
    std::map<std::string, double> extra = {};  // the run's other objectives on the validation mazes, by name
  };
  std::optional<Validation> validation;
  std::optional<Origin> origin;
  // A23 lifetime: Kohonen learning steps the genome has already lived through (0 for a new genome).
  long long learning_steps = 0;
  std::optional<Environment> environment;
  // A student fitted to imitate a teacher (`evonav imitate`): the teacher (as given, and the SHA-256 of its file or
  // baseline genome text), the fitter, the steps of the data set it was fitted on and its loss there.
  struct Imitation {
    std::string teacher, teacher_sha256, fitter;
    long long data = 0;
    double loss = 0.0;
  };
  std::optional<Imitation> imitation;

  const controllers::ControllerKind& kind_ref() const;
};

// Genes drawn uniformly within the kind's bounds.
Genome random_genome(const std::string& kind, const controllers::ControllerParams& params, Rng& rng);

// Checks kind, parameters, gene count, finiteness and bounds; throws io::InputError starting with `where`.
void validate(const Genome& g, const std::string& where);

}  // namespace evonav::evolution
