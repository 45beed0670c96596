// The kinds registry, and a kind defined outside controllers/ that runs through an episode.
#include "controllers/kind.hpp"
#include "engine/episode.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

using namespace evonav;
using namespace evonav::controllers;

namespace {

// A Braitenberg vehicle with two genes: base speed and how strongly the front IR sensors turn it left.
class Braitenberg final : public Controller {
 public:
  Braitenberg(double base, double gain) : base_(base), gain_(gain) {}
  Wheels act(const Inputs& x) override {
    const double front = std::max(x[2], x[3]);
    return {base_, base_ - gain_ * front};
  }

 private:
  double base_, gain_;
};

class BraitenbergKind final : public ControllerKind {
 public:
  std::string name() const override { return "braitenberg"; }
  int gene_count(const ControllerParams&) const override { return 2; }
  std::vector<GeneBounds> bounds(const ControllerParams&) const override { return {{0.0, 0.5}, {0.0, 1.0}}; }
  std::unique_ptr<Controller> build(std::span<const double> g, const ControllerParams&) const override {
    return std::make_unique<Braitenberg>(g[0], g[1]);
  }
};

}  // namespace

TEST(Kinds, BuiltInsAreRegistered) {
  auto& r = KindRegistry::instance();
  EXPECT_EQ(r.get("cpnc").name(), "cpnc");
  EXPECT_EQ(r.get("ffnc").gene_count(ControllerParams{}), 163);
  ControllerParams four;
  four.neurons = 4;
  EXPECT_EQ(r.get("cpnc").gene_count(four), 16 * 4 + 2 * 4 + 1);
}

TEST(Kinds, UnknownKindListsTheKnownOnes) {
  try {
    KindRegistry::instance().get("som");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("cpnc"), std::string::npos);
  }
}

TEST(Kinds, AKindAddedFromOutsideRunsThroughAnEpisode) {
  auto& r = KindRegistry::instance();
  if (r.find("braitenberg") == nullptr) r.add(std::make_unique<BraitenbergKind>());
  EXPECT_THROW(r.add(std::make_unique<BraitenbergKind>()), std::invalid_argument);  // names are unique
  const auto& kind = r.get("braitenberg");
  const std::vector<double> genes = {0.5, 1.0};
  auto c = kind.build(genes, {});
  // Full speed toward the right border: the front sensors slow the right wheel, so it turns right (clockwise).
  const auto maze = evonav::testing::arena(100, 100, {}, {{10, 90}});
  engine::EpisodeOptions o;
  o.max_steps = 30;
  o.record = true;
  const auto res = engine::run_episode(maze, {}, {80, 50, 0}, *c, o);
  ASSERT_GE(res.trajectory.size(), 8u);
  EXPECT_DOUBLE_EQ(res.trajectory[1].wheel_right, 0.5);  // nothing seen yet
  bool turned = false;
  for (const auto& s : res.trajectory) turned = turned || s.pose.heading < -0.01;
  EXPECT_TRUE(turned);
}
