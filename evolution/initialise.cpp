#include "evolution/initialise.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace evonav::evolution {

namespace {

class RandomWheels final : public controllers::Controller {
 public:
  RandomWheels(Rng& rng, double max_wheel, int hold) : rng_(rng), max_(max_wheel), hold_(hold) {}
  controllers::Wheels act(const controllers::Inputs&) override {
    if (step_++ % hold_ == 0) wheels_ = {rng_.uniform(-max_, max_), rng_.uniform(-max_, max_)};
    return wheels_;
  }

 private:
  Rng& rng_;
  double max_;
  int hold_;
  int step_ = 0;
  controllers::Wheels wheels_;
};

}  // namespace

std::vector<controllers::Inputs> random_wheel_inputs(const mazes::Maze& maze, const engine::RobotSpec& robot,
                                                     engine::EpisodeOptions options, const engine::Pose& start,
                                                     Rng& rng, int steps, int hold) {
  if (steps < 1 || hold < 1)
    throw std::invalid_argument("random_wheel_inputs: steps = " + std::to_string(steps) +
                                " and hold = " + std::to_string(hold) + " must be >= 1");
  RandomWheels wheels(rng, robot.max_wheel, hold);
  options.max_steps = steps;
  options.record = true;
  options.learn = false;
  options.stop_on_touch = false;
  const auto r = engine::run_episode(maze, robot, start, wheels, options);
  std::vector<controllers::Inputs> out;
  for (std::size_t i = 1; i < r.trajectory.size(); ++i) out.push_back(r.trajectory[i].inputs);
  return out;
}

void sample_prototypes(std::span<double> genes, int prototypes, const std::vector<controllers::Inputs>& recorded,
                       Rng& rng) {
  if (recorded.empty()) throw std::invalid_argument("sample_prototypes: no recorded input");
  const auto m = recorded.size();
  std::vector<std::size_t> pick(m);
  std::iota(pick.begin(), pick.end(), std::size_t{0});
  for (int j = 0; j < prototypes; ++j) {
    std::size_t chosen;
    if (static_cast<std::size_t>(prototypes) <= m) {  // distinct steps: a partial Fisher-Yates shuffle
      const auto r = static_cast<std::size_t>(j) + rng.below(m - static_cast<std::size_t>(j));
      std::swap(pick[static_cast<std::size_t>(j)], pick[r]);
      chosen = pick[static_cast<std::size_t>(j)];
    } else {
      chosen = rng.below(m);
    }
    std::copy(recorded[chosen].begin(), recorded[chosen].end(), genes.begin() + controllers::kInputs * j);
  }
}

}  // namespace evonav::evolution
