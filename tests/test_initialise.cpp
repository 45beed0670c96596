// A20 `kohonen_init = sampled`: prototypes are sensor vectors recorded on a random-wheel episode.
#include "engine/sensors.hpp"
#include "engine/world.hpp"
#include "evolution/config_file.hpp"
#include "evolution/genome_file.hpp"
#include "evolution/initialise.hpp"
#include "evolution/procedure.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace evonav;
using namespace evonav::evolution;

namespace {

const mazes::Maze& training() {
  static const auto m = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  return m;
}

bool is_recorded(std::span<const double> prototype, const std::vector<controllers::Inputs>& recorded) {
  return std::any_of(recorded.begin(), recorded.end(),
                     [&](const controllers::Inputs& x) { return std::equal(x.begin(), x.end(), prototype.begin()); });
}

}  // namespace

TEST(Initialise, RecordedInputsAreTheSensorReadingsAlongTheEpisode) {
  // Replay the same random wheels and read the sensors at every pose before its step, by hand.
  Rng a(3), b(3);
  const auto inputs = random_wheel_inputs(training(), {}, {}, start_pose(training(), 2), a, 60, 10);
  ASSERT_FALSE(inputs.empty());
  ASSERT_LE(inputs.size(), 60u);
  engine::World world(training(), {});
  world.place(start_pose(training(), 2));
  engine::TargetField targets(training().targets, 2.75);
  const engine::SensorArray sensors(engine::RobotSpec{});
  double wl = 0, wr = 0;
  for (std::size_t j = 0; j < inputs.size(); ++j) {
    controllers::Inputs x{};
    sensors.read(world, targets, x);
    ASSERT_EQ(x, inputs[j]) << "step " << j;
    if (j % 10 == 0) {  // a new wheel pair every 10 steps, from the same stream
      wl = b.uniform(-0.5, 0.5);
      wr = b.uniform(-0.5, 0.5);
    }
    if (world.step(wl, wr)) {
      EXPECT_EQ(j + 1, inputs.size());  // the colliding step's input is the last one
      break;
    }
    targets.update(world.pose().position());
  }
}

TEST(Initialise, SampledPrototypesEqualRecordedInputs) {
  Rng rng(9);
  const auto inputs = random_wheel_inputs(training(), {}, {}, start_pose(training(), 0), rng);
  std::vector<double> genes(163, -1.0);
  sample_prototypes(genes, 9, inputs, rng);
  std::vector<std::size_t> picked;
  for (int j = 0; j < 9; ++j) {
    const std::span<const double> w(genes.data() + 16 * j, 16);
    EXPECT_TRUE(is_recorded(w, inputs)) << "prototype " << j;
  }
  EXPECT_EQ(genes[144], -1.0);  // only the first layer is written
  // With fewer recorded steps than prototypes, steps repeat.
  const std::vector<controllers::Inputs> two = {inputs.front(), inputs.back()};
  sample_prototypes(genes, 9, two, rng);
  for (int j = 0; j < 9; ++j) EXPECT_TRUE(is_recorded(std::span<const double>(genes.data() + 16 * j, 16), two));
}

TEST(Initialise, SampledEvolutionStartsFromRecordedInputsOfEachGroupsStart) {
  EvolutionConfig c;
  c.population = 8;
  c.groups = 4;
  c.generations_phase1 = 1;
  c.generations_phase2 = 1;
  c.maze = training();
  c.params.kohonen_init = controllers::KohonenInit::sampled;
  const Evolution e(c);
  for (const auto& ind : e.population()) {
    // Each prototype is a sensor vector: its IR half is in [0, 1] and it is not a uniform draw of [0, 1]^16
    // (every recorded input has most IR values at 0 in this maze's open starts).
    for (int j = 0; j < 9; ++j) {
      const auto* w = ind.genes.data() + 16 * j;
      EXPECT_GE(*std::min_element(w, w + 16), 0.0);
      EXPECT_LE(*std::max_element(w, w + 16), 1.0);
      EXPECT_GE(std::count(w, w + 8, 0.0), 1) << "neuron " << j;
    }
  }
  // The same seed gives the same population; another seed another one.
  EXPECT_EQ(Evolution(c).population()[5].genes, e.population()[5].genes);
  c.seed = 2;
  EXPECT_NE(Evolution(c).population()[5].genes, e.population()[5].genes);
}
