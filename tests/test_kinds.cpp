// The kinds registry, and a kind defined outside controllers/ that runs through an episode.
#include "controllers/kind.hpp"
#include "engine/episode.hpp"
#include "evolution/genome_file.hpp"
#include "io/enum_names.hpp"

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
  ControllerParams used_params(const ControllerParams&) const override { return {}; }  // none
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

namespace {

// A kind with a named switch of its own: which wheel the front sensors slow. Its parameter lives in the kind's file
// alone (ControllerParams::choices), checked against its own names table, as a numeric one would (extra).
enum class Side { left, right };
constexpr evonav::io::EnumNames<Side, 2> kSideNames{{{Side::left, "left"}, {Side::right, "right"}}};

class SidedKind final : public ControllerKind {
 public:
  std::string name() const override { return "sided"; }
  int gene_count(const ControllerParams&) const override { return 2; }
  std::vector<GeneBounds> bounds(const ControllerParams&) const override { return {{0.0, 0.5}, {0.0, 1.0}}; }
  std::unique_ptr<Controller> build(std::span<const double> g, const ControllerParams& p) const override {
    const bool right = side(p) == Side::right;
    return std::make_unique<Braitenberg>(g[0], right ? g[1] : -g[1]);
  }
  void check(const ControllerParams& p) const override { side(p); }
  ControllerParams used_params(const ControllerParams& p) const override {
    ControllerParams used;
    if (const auto it = p.choices.find("side"); it != p.choices.end()) used.choices["side"] = it->second;
    return used;
  }

 private:
  static Side side(const ControllerParams& p) {
    const auto it = p.choices.find("side");
    return it == p.choices.end() ? Side::right : evonav::io::value_of(kSideNames, it->second, "side");
  }
};

}  // namespace

TEST(Kinds, AKindsOwnNamedSwitchTravelsInItsParamsAndStaysOutOfOtherKinds) {
  auto& r = KindRegistry::instance();
  if (r.find("sided") == nullptr) r.add(std::make_unique<SidedKind>());
  const auto& kind = r.get("sided");
  const auto p =
      evonav::evolution::params_from_json(nlohmann::json::parse(R"({"extra": {"side": "left"}})"), "p.json", "params");
  EXPECT_EQ(p.choices.at("side"), "left");
  EXPECT_NO_THROW(kind.check(p));
  EXPECT_EQ(evonav::evolution::params_to_json(p).at("extra"), nlohmann::json::parse(R"({"side": "left"})"));
  EXPECT_EQ(kind.used_params(p).choices.at("side"), "left");
  // The CPNC and the FFNC do not use it: their configs (and hashes) are those without it.
  for (const char* other : {"cpnc", "ffnc"}) {
    const auto used = r.get(other).used_params(p);
    EXPECT_TRUE(used.choices.empty() && used.extra.empty()) << other;
    EXPECT_EQ(evonav::evolution::params_to_json(used), evonav::evolution::params_to_json({})) << other;
  }
  auto bad = p;
  bad.choices["side"] = "up";
  try {
    kind.check(bad);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "side 'up' is unknown (allowed: left, right)");
  }
  // The switch changes the controller: at base speed 0.3 the left side speeds the right wheel up near a wall, so the
  // vehicle turns left (counter-clockwise) at the right border.
  const auto maze = evonav::testing::arena(100, 100, {}, {{10, 90}});
  engine::EpisodeOptions o;
  o.max_steps = 30;
  o.record = true;
  auto c = kind.build(std::vector<double>{0.3, 1.0}, p);
  const auto res = engine::run_episode(maze, {}, {80, 50, 0}, *c, o);
  bool turned_left = false;
  for (const auto& s : res.trajectory) turned_left = turned_left || s.pose.heading > 0.01;
  EXPECT_TRUE(turned_left);
}
