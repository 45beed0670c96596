// The out-of-distribution measure: nearest-neighbour distances against hand computations, the spread of the sampled
// steps, and the reference replayed the same every time.
#include "evolution/evaluate.hpp"
#include "evolution/genome.hpp"
#include "evolution/random.hpp"
#include "trials/ood.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace evonav;
using controllers::Inputs;

namespace {

Inputs unit(int k, double v = 1.0) {
  Inputs x{};
  x[k] = v;
  return x;
}

}  // namespace

TEST(Ood, NearestDistanceIsZeroInTheSampleAndEuclideanOutside) {
  const std::vector<Inputs> sample = {unit(0), unit(1), unit(15, 0.5)};
  EXPECT_EQ(trials::nearest_distance(unit(1), sample), 0.0);
  // (0.3, 0, ..., 0, 0.4): to e0 sqrt(0.7^2 + 0.4^2), to e1 sqrt(0.3^2 + 1 + 0.4^2), to 0.5 e15 sqrt(0.3^2 + 0.1^2).
  Inputs x{};
  x[0] = 0.3;
  x[15] = 0.4;
  EXPECT_DOUBLE_EQ(trials::nearest_distance(x, sample), std::sqrt(0.09 + 0.01));
  EXPECT_TRUE(std::isinf(trials::nearest_distance(x, std::vector<Inputs>{})));
}

TEST(Ood, MedianAndP90OfEvenlySpacedSteps) {
  // Ten steps at distances 0, 0.1, ..., 0.9 from the one reference vector 0: all ten are measured.
  std::vector<Inputs> xs;
  for (int i = 0; i < 10; ++i) xs.push_back(unit(3, 0.1 * i));
  trials::OodReference ref{{Inputs{}}, 0.0};
  const auto m = trials::ood_of(xs, 0.0, ref);
  EXPECT_NEAR(m.median, 0.45, 1e-12);  // between the 5th and 6th of ten
  EXPECT_NEAR(m.p90, 0.81, 1e-12);     // 0.9 * 9 = 8.1: 0.8 + 0.1 * 0.1
  EXPECT_EQ(m.qe_ratio, -1.0);
  // 640 steps measured at 64 of them, every tenth: the ones at distance 1 (steps 0, 10, ...) only.
  std::vector<Inputs> many(640, unit(2, 0.25));
  for (std::size_t i = 0; i < many.size(); i += 10) many[i] = unit(2, 1.0);
  EXPECT_DOUBLE_EQ(trials::ood_of(many, 0.0, ref).median, 1.0);
  // A CPNC's quantisation error against the training one.
  ref.training_qe = 0.2;
  EXPECT_DOUBLE_EQ(trials::ood_of(xs, 0.3, ref).qe_ratio, 1.5);
}

TEST(Ood, TheSearchByNormsIsThePlainScanToTheBit) {
  // Sparse vectors, as sensors read them (most values 0), some repeated, some queries in the sample.
  auto rng = evolution::stream(9, "ood-search");
  const auto draw = [&] {
    Inputs x{};
    for (auto& v : x) v = rng.uniform() < 0.7 ? 0.0 : static_cast<double>(rng.below(8)) / 8.0 + rng.uniform() * 0.01;
    return x;
  };
  trials::OodReference ref;
  for (int i = 0; i < 1024; ++i) ref.sample.push_back(i % 7 == 3 && i > 0 ? ref.sample[i - 1] : draw());
  const auto plain = ref.sample;
  ref.index();
  for (int q = 0; q < 2000; ++q) {
    const Inputs x = q % 10 == 0 ? plain[q % plain.size()] : draw();
    EXPECT_EQ(trials::nearest_distance(x, ref), trials::nearest_distance(x, plain)) << q;
  }
}

TEST(Ood, TheReferenceIsTheTrainingEpisodesReplayed) {
  auto rng = evolution::stream(5, "ood-test");
  const auto g = evolution::random_genome("cpnc", {}, rng);
  const auto training = mazes::load_maze(evonav::testing::source("mazes/training.json"));
  const evolution::Environment env;
  const auto a = trials::ood_reference(g, env, training), b = trials::ood_reference(g, env, training);
  EXPECT_EQ(a.sample, b.sample);
  EXPECT_GT(a.training_qe, 0.0);
  // The sample is the scored episodes' inputs, the ones a recorded trajectory holds: as many as their steps (up to
  // 1024, evenly spaced beyond).
  std::size_t steps = 0;
  engine::EpisodeOptions o(env.episode);
  o.record = true;
  std::vector<Inputs> recorded;
  for (int s = 0; s < 4; ++s) {
    const auto e = evolution::run_genome(g, training, env.robot, evolution::start_pose(training, s), o,
                                         evolution::scored_after_learning(g));
    steps += e.steps;
    for (std::size_t i = 1; i < e.trajectory.size(); ++i) recorded.push_back(e.trajectory[i].inputs);
  }
  for (const auto& x : a.sample) EXPECT_EQ(trials::nearest_distance(x, recorded), 0.0);
  EXPECT_EQ(a.sample.size(), std::min<std::size_t>(steps, trials::kOodSample));
  const auto small = trials::ood_reference(g, env, training, 10);
  ASSERT_EQ(small.sample.size(), std::min<std::size_t>(steps, 10));
  // With no more inputs than the full sample holds, the full sample is every input: a smaller one lies inside it.
  ASSERT_LE(steps, trials::kOodSample);
  for (const auto& x : small.sample) EXPECT_EQ(trials::nearest_distance(x, a.sample), 0.0);
}
