#include "evolution/inspect.hpp"

#include "controllers/layout.hpp"
#include "engine/world.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace evonav::evolution {

GenomeInspection inspect_genome(const Genome& g, const mazes::Maze& maze, const engine::RobotSpec& robot,
                                const engine::Pose& start, engine::EpisodeOptions options, bool learn) {
  const auto& kind = g.kind_ref();
  auto controller = kind.build(g.genes, g.params);
  const int n = controller->classes();
  if (n == 0) throw io::InputError(fmt::format("genome inspect: kind '{}' has no Kohonen classes", g.kind));
  engine::World world(maze, robot);
  if (learn && kind.learns()) {
    engine::EpisodeOptions a = options;
    a.learn = true;
    a.record = false;
    a.stop_on_touch = false;
    engine::run_episode(world, start, *controller, a);
  }
  options.learn = false;
  options.record = true;
  GenomeInspection out;
  out.episode = engine::run_episode(world, start, *controller, options);
  out.stats = engine::cluster_stats(out.episode);
  std::vector<double> genes = g.genes;
  controller->learnt_genes(genes);
  const controllers::Layout l{n};
  const double s = genes[static_cast<std::size_t>(l.slope())];
  for (int j = 0; j < n; ++j) {
    NeuronReport r;
    r.neuron = j;
    r.steps_won = out.episode.class_steps[static_cast<std::size_t>(j)];
    r.share = out.episode.steps > 0 ? static_cast<double>(r.steps_won) / out.episode.steps : 0.0;
    r.wheel_left = controllers::sigmoid(s * genes[static_cast<std::size_t>(l.second(j, 0))]) - 0.5;
    r.wheel_right = controllers::sigmoid(s * genes[static_cast<std::size_t>(l.second(j, 1))]) - 0.5;
    r.prototype.assign(genes.begin() + l.first(j, 0), genes.begin() + l.first(j, 0) + controllers::kInputs);
    r.nearest_input = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < out.episode.trajectory.size(); ++k) {
      const auto& x = out.episode.trajectory[k].inputs;
      double d2 = 0.0;
      for (int i = 0; i < controllers::kInputs; ++i) d2 += (x[i] - r.prototype[i]) * (x[i] - r.prototype[i]);
      r.nearest_input = std::min(r.nearest_input, std::sqrt(d2));
    }
    r.dead = r.steps_won == 0;
    out.neurons.push_back(std::move(r));
  }
  return out;
}

}  // namespace evonav::evolution
