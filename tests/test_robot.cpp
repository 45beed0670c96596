#include "engine/robot.hpp"
#include "io/files.hpp"
#include "io/json_fields.hpp"

#include "test_util.hpp"

#include <gtest/gtest.h>

using namespace evonav;
using evonav::testing::kDeg;
using nlohmann::json;

TEST(RobotSpec, DefaultsAreSpec2And3) {
  const engine::RobotSpec s;
  EXPECT_DOUBLE_EQ(s.radius, 2.75);
  EXPECT_DOUBLE_EQ(s.wheel_radius, 1.0);
  EXPECT_DOUBLE_EQ(s.axle, 5.3);
  EXPECT_DOUBLE_EQ(s.max_wheel, 0.5);
  EXPECT_DOUBLE_EQ(s.dt, 5.0);
  EXPECT_DOUBLE_EQ(s.max_step_distance(), 2.5);
  const double phi[] = {68, 43, 13, -13, -43, -68, -158, 158};
  const double psi[] = {90, 45, 10, -10, -45, -90, 180, 180};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(s.places[k].phi_deg, phi[k]) << k;
    EXPECT_EQ(s.places[k].psi_deg, psi[k]) << k;
  }
  EXPECT_DOUBLE_EQ(s.ir_range, 5.0);
  EXPECT_EQ(s.ir_span_deg, 6.0);
  EXPECT_EQ(s.ir_rays, 3);
  EXPECT_DOUBLE_EQ(s.target_range, 100.0);
  EXPECT_EQ(s.target_span_deg, 30.0);
  EXPECT_FALSE(s.target_occlusion);
}

TEST(RobotSpec, ParseOverridesOnlyGivenFields) {
  const auto s = engine::parse_robot_spec(json{{"axle", 5.0}, {"ir_rays", 5}, {"target_occlusion", true}}, "r.json");
  EXPECT_DOUBLE_EQ(s.axle, 5.0);
  EXPECT_EQ(s.ir_rays, 5);
  EXPECT_TRUE(s.target_occlusion);
  EXPECT_DOUBLE_EQ(s.radius, 2.75);
}

TEST(RobotSpec, RoundTrip) {
  engine::RobotSpec s;
  s.radius = 3.0;
  s.places[2].phi_deg = 11;
  const auto again = engine::parse_robot_spec(engine::to_json(s), "r.json");
  EXPECT_EQ(engine::to_json(again).dump(), engine::to_json(s).dump());
}

TEST(RobotSpec, MotorModelIsWrittenOnlyOffTheDefault) {
  // A30: the instant motor's files keep their bytes (no motor fields); a ramp round-trips with its bound.
  EXPECT_FALSE(engine::to_json(engine::RobotSpec{}).contains("motor"));
  const auto s = engine::parse_robot_spec(json{{"motor", "ramp"}, {"motor_max_change", 0.1}}, "r.json");
  EXPECT_EQ(s.motor, engine::MotorModel::ramp);
  EXPECT_EQ(s.motor_max_change, 0.1);
  const auto again = engine::parse_robot_spec(engine::to_json(s), "r.json");
  EXPECT_EQ(again.motor, engine::MotorModel::ramp);
  EXPECT_EQ(again.motor_max_change, 0.1);
}

TEST(RobotSpec, NoiseFieldsAreWrittenOnlyWhenOn) {
  // Noiseless robots keep their bytes; with_defaults (config defaults) shows the four fields at 0.
  const auto quiet = engine::to_json(engine::RobotSpec{});
  for (const char* k : {"ir_noise_sd", "target_noise_sd", "ir_dropout", "wheel_noise_sd"}) {
    EXPECT_FALSE(quiet.contains(k)) << k;
    EXPECT_EQ(engine::to_json(engine::RobotSpec{}, true).at(k), 0.0) << k;
  }
  const auto s = engine::parse_robot_spec(json{{"ir_noise_sd", 0.02}, {"wheel_noise_sd", 0.05}}, "r.json");
  EXPECT_TRUE(s.noisy());
  EXPECT_TRUE(s.sensor_noise());
  const auto j = engine::to_json(s);
  EXPECT_EQ(j.at("ir_noise_sd"), 0.02);
  EXPECT_EQ(j.at("wheel_noise_sd"), 0.05);
  EXPECT_FALSE(j.contains("ir_dropout"));
  const auto motor_only = engine::parse_robot_spec(json{{"wheel_noise_sd", 0.1}}, "r.json");
  EXPECT_TRUE(motor_only.noisy());
  EXPECT_FALSE(motor_only.sensor_noise());
}

TEST(RobotSpec, AnglesAreWrittenInTheDegreesTheUserGave) {
  // Kept in degrees and converted only inside the engine: 30 prints as 30, not 29.999999999999996.
  const auto j = engine::to_json(engine::RobotSpec{});
  EXPECT_EQ(j["target_span_deg"].dump(), "30.0");
  EXPECT_EQ(j["ir_span_deg"].dump(), "6.0");
  EXPECT_EQ(j["sensors"][0]["phi_deg"].dump(), "68.0");
  EXPECT_EQ(j["sensors"][6]["phi_deg"].dump(), "-158.0");
  // Files of earlier versions stored degrees converted back from radians; they read as the degrees meant.
  const auto old = engine::parse_robot_spec(json{{"target_span_deg", 29.999999999999996}}, "r.json");
  EXPECT_EQ(old.target_span_deg, 30.0);
}

TEST(RobotSpec, RejectsBadValuesNamingTheField) {
  const std::vector<std::pair<json, std::string>> cases = {
      {json{{"radius", -1}}, "r.json: radius: -1 is out of range"},
      {json{{"ir_rays", 0}}, "r.json: ir_rays: 0 is out of range"},
      {json{{"ir_rays", 2.5}}, "r.json: ir_rays: expected an integer"},
      {json{{"axle", "wide"}}, "r.json: axle: expected a number"},
      {json{{"sensors", json::array()}}, "r.json: sensors: expected an array of 8"},
      {json{{"target_occlusion", 1}}, "r.json: target_occlusion: expected true or false"},
      {json{{"radus", 2}}, "r.json: radus: unknown field"},
      {json{{"motor", "lag"}}, "r.json: motor: 'lag' is unknown (allowed: instant, ramp)"},
      {json{{"motor_max_change", 0}}, "r.json: motor_max_change: 0 is out of range"},
      {json{{"ir_noise_sd", -0.01}}, "r.json: ir_noise_sd: -0.01 is out of range"},
      {json{{"ir_dropout", 1.5}}, "r.json: ir_dropout: 1.5 is out of range"},
      {json{{"wheel_noise_sd", "high"}}, "r.json: wheel_noise_sd: expected a number"},
  };
  for (const auto& [j, expect] : cases) {
    try {
      engine::parse_robot_spec(j, "r.json");
      ADD_FAILURE() << "accepted " << j.dump();
    } catch (const io::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expect), std::string::npos) << e.what();
    }
  }
}
