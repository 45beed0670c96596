#include "engine/robot.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace evonav::engine {

using io::InputError;
using io::JsonFields;

std::array<SensorPlace, kSensorPlaces> RobotSpec::default_places() {
  constexpr double phi[kSensorPlaces] = {68, 43, 13, -13, -43, -68, -158, 158};
  constexpr double psi[kSensorPlaces] = {90, 45, 10, -10, -45, -90, 180, 180};
  std::array<SensorPlace, kSensorPlaces> out{};
  for (int k = 0; k < kSensorPlaces; ++k) out[k] = {phi[k], psi[k]};
  return out;
}

namespace {

// Angles are read to a nanodegree, so files of versions that stored degrees converted back from radians
// (29.999999999999996) read as the degrees they meant (30) and compare equal to today's.
double degrees(double v) { return std::round(v * 1e9) / 1e9; }

}  // namespace

RobotSpec parse_robot_spec(const nlohmann::json& j, const std::string& file) {
  const JsonFields f(j, file);
  f.only({"radius", "wheel_radius", "axle", "max_wheel", "dt", "sensors", "ir_range", "ir_span_deg", "ir_rays",
          "target_range", "target_span_deg", "target_occlusion", "target_sensing", "touch_radius", "motor",
          "motor_max_change", "ir_noise_sd", "target_noise_sd", "ir_dropout", "wheel_noise_sd", "comment"});
  RobotSpec s;
  s.radius = f.number_or("radius", s.radius, 0.1, 100.0);
  s.wheel_radius = f.number_or("wheel_radius", s.wheel_radius, 0.01, 100.0);
  s.axle = f.number_or("axle", s.axle, 0.01, 200.0);
  s.max_wheel = f.number_or("max_wheel", s.max_wheel, 1e-6, 100.0);
  s.dt = f.number_or("dt", s.dt, 1e-3, 1000.0);
  s.ir_range = f.number_or("ir_range", s.ir_range, 0.01, 1000.0);
  s.ir_span_deg = degrees(f.number_or("ir_span_deg", s.ir_span_deg, 0.0, 180.0));
  s.ir_rays = static_cast<int>(f.integer_or("ir_rays", s.ir_rays, 1, 64));
  s.target_range = f.number_or("target_range", s.target_range, 0.01, 1.0e5);
  s.target_span_deg = degrees(f.number_or("target_span_deg", s.target_span_deg, 0.0, 360.0));
  s.target_occlusion = f.boolean_or("target_occlusion", s.target_occlusion);
  s.target_sensing = f.choice("target_sensing", kTargetSensingNames, s.target_sensing);
  s.touch_radius = f.number_or("touch_radius", s.radius, 0.0, 1000.0);  // A27: default R of this spec
  s.motor = f.choice("motor", kMotorModelNames, s.motor);
  s.motor_max_change = f.number_or("motor_max_change", s.motor_max_change, 1e-6, 1000.0);
  s.ir_noise_sd = f.number_or("ir_noise_sd", s.ir_noise_sd, 0.0, 1.0);
  s.target_noise_sd = f.number_or("target_noise_sd", s.target_noise_sd, 0.0, 1.0);
  s.ir_dropout = f.number_or("ir_dropout", s.ir_dropout, 0.0, 1.0);
  s.wheel_noise_sd = f.number_or("wheel_noise_sd", s.wheel_noise_sd, 0.0, 1.0);
  if (f.has("sensors")) {
    const auto& arr = f.require("sensors");
    if (!arr.is_array() || arr.size() != kSensorPlaces) {
      f.fail("sensors", fmt::format("expected an array of {} objects {{\"phi_deg\", \"psi_deg\"}}", kSensorPlaces));
    }
    for (int k = 0; k < kSensorPlaces; ++k) {
      const JsonFields p(arr[k], file, fmt::format("sensors[{}]", k));
      p.only({"phi_deg", "psi_deg"});
      s.places[k] = {degrees(p.number("phi_deg", -360, 360)), degrees(p.number("psi_deg", -360, 360))};
    }
  }
  if (s.max_step_distance() > 1000.0) {
    f.fail("dt", fmt::format("wheel_radius * max_wheel * dt = {} cm per step is absurd (allowed up to 1000)",
                             s.max_step_distance()));
  }
  return s;
}

RobotSpec load_robot_spec(const std::string& path) { return parse_robot_spec(io::read_json_file(path), path); }

nlohmann::json to_json(const RobotSpec& s, bool with_defaults) {
  nlohmann::json j;
  j["radius"] = s.radius;
  j["wheel_radius"] = s.wheel_radius;
  j["axle"] = s.axle;
  j["max_wheel"] = s.max_wheel;
  j["dt"] = s.dt;
  j["sensors"] = nlohmann::json::array();
  for (const auto& p : s.places) j["sensors"].push_back({{"phi_deg", p.phi_deg}, {"psi_deg", p.psi_deg}});
  j["ir_range"] = s.ir_range;
  j["ir_span_deg"] = s.ir_span_deg;
  j["ir_rays"] = s.ir_rays;
  j["target_range"] = s.target_range;
  j["target_span_deg"] = s.target_span_deg;
  j["target_occlusion"] = s.target_occlusion;
  j["target_sensing"] = to_string(s.target_sensing);
  j["touch_radius"] = s.touch_radius;
  // A30 fields only off the default, so the files (and config hashes) of the instant motor keep their bytes.
  if (s.motor != MotorModel::instant) {
    j["motor"] = to_string(s.motor);
    j["motor_max_change"] = s.motor_max_change;
  }
  const std::pair<const char*, double> noise[] = {{"ir_noise_sd", s.ir_noise_sd},
                                                  {"target_noise_sd", s.target_noise_sd},
                                                  {"ir_dropout", s.ir_dropout},
                                                  {"wheel_noise_sd", s.wheel_noise_sd}};
  for (const auto& [name, value] : noise) {
    if (with_defaults || value != 0.0) j[name] = value;
  }
  return j;
}

}  // namespace evonav::engine
