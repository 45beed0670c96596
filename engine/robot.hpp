// The robot (SPEC 2, 3): a Khepera-like differential-drive disc with eight sensor places on its rim.
// Each place holds an IR (obstacle) sensor and a target sensor facing the same way.
// Lengths in cm, angles in degrees (as in the JSON file; the engine works in radians), time in s, wheel speeds in
// rad/s.
#pragma once

#include "io/enum_names.hpp"

#include <nlohmann/json_fwd.hpp>

#include <array>
#include <string>

namespace evonav::engine {

inline constexpr int kSensorPlaces = 8;

// Angles are kept in degrees, the unit of files and of the paper; the engine converts them once (SensorArray).
struct SensorPlace {
  double phi_deg = 0.0;  // body angle of the sensor's position on the rim, relative to the heading
  double psi_deg = 0.0;  // body angle the sensor faces, relative to the heading
};

// A28: which targets the target sensors report.
enum class TargetSensing {
  per_cone,        // each cone reports its nearest remaining target (SPEC 3)
  global_nearest,  // only the nearest remaining target overall (from the centre), in whichever cones hold it
};

// A30: how the wheels follow their commands.
enum class MotorModel {
  instant,  // each step's commands are the wheel speeds of that step (SPEC 2)
  ramp,     // bounded acceleration: a wheel's speed changes by at most motor_max_change per step (from rest)
};

struct RobotSpec {
  double radius = 2.75;  // body disc (Khepera: 5.5 cm diameter)
  double wheel_radius = 1.0;
  double axle = 5.3;       // wheel separation, A1: Khepera I value (not in the paper)
  double max_wheel = 0.5;  // wheel commands are clamped to [-max_wheel, max_wheel] rad/s
  double dt = 5.0;         // control step; full speed moves wheel_radius * max_wheel * dt = 2.5 cm
  // A2: Khepera I layout as used by KiKS (SPEC 3 table).
  std::array<SensorPlace, kSensorPlaces> places = default_places();
  double ir_range = 5.0;        // cm; IR value = 1 - d / ir_range
  double ir_span_deg = 6.0;     // total fan width
  int ir_rays = 3;              // A3: rays per IR fan, spread evenly over the span
  double target_range = 100.0;  // cm; target value = 1 - d / target_range
  double target_span_deg = 30.0;
  bool target_occlusion = false;                           // A4 switch: walls hide targets when true
  TargetSensing target_sensing = TargetSensing::per_cone;  // A28 switch
  double touch_radius = 2.75;  // A5, A27: a target is touched within this distance of the centre (default R)
  MotorModel motor = MotorModel::instant;  // A30 switch
  double motor_max_change = 0.25;          // rad/s per control step (ramp): full forward to full reverse in 4 steps
  // Seeded noise (off by default, SPEC 3: "optional Gaussian noise is an extension with its own seeded stream"),
  // drawn from the episode's stream (EpisodeOptions::noise_seed):
  double ir_noise_sd = 0.0;      // Gaussian added to each IR value, then clipped to [0, 1]
  double target_noise_sd = 0.0;  // Gaussian added to each target value, then clipped to [0, 1]
  double ir_dropout = 0.0;       // probability that an IR sensor reads 0 in a step
  double wheel_noise_sd = 0.0;   // each wheel's speed times (1 + N(0, sd)) per step, then clamped to max_wheel

  bool sensor_noise() const { return ir_noise_sd > 0.0 || target_noise_sd > 0.0 || ir_dropout > 0.0; }
  bool noisy() const { return sensor_noise() || wheel_noise_sd > 0.0; }

  static std::array<SensorPlace, kSensorPlaces> default_places();

  // Farthest a step can move the centre at full speed on both wheels.
  double max_step_distance() const { return wheel_radius * max_wheel * dt; }
};

// The four noise settings of a robot spec, as a whole (a test's --noise replaces them together).
struct RobotNoise {
  double ir = 0.0, target = 0.0, dropout = 0.0, wheel = 0.0;
  bool operator==(const RobotNoise&) const = default;
};
inline RobotNoise noise_of(const RobotSpec& s) { return {s.ir_noise_sd, s.target_noise_sd, s.ir_dropout, s.wheel_noise_sd}; }
inline void set_noise(RobotSpec& s, const RobotNoise& n) {
  s.ir_noise_sd = n.ir;
  s.target_noise_sd = n.target;
  s.ir_dropout = n.dropout;
  s.wheel_noise_sd = n.wheel;
}

inline constexpr io::EnumNames<TargetSensing, 2> kTargetSensingNames{
    {{TargetSensing::per_cone, "per_cone"}, {TargetSensing::global_nearest, "global_nearest"}}};
inline constexpr io::EnumNames<MotorModel, 2> kMotorModelNames{
    {{MotorModel::instant, "instant"}, {MotorModel::ramp, "ramp"}}};
inline std::string to_string(TargetSensing v) { return io::name_of(kTargetSensingNames, v); }
inline std::string to_string(MotorModel v) { return io::name_of(kMotorModelNames, v); }

// Parses a robot spec; absent fields keep the defaults. Throws io::InputError naming file and field.
RobotSpec parse_robot_spec(const nlohmann::json& j, const std::string& file);
RobotSpec load_robot_spec(const std::string& path);
// The noise fields appear only when non-zero (and the motor fields only off `instant`), so the files and config
// hashes of noiseless robots keep their bytes; `with_defaults` writes the noise fields at 0 too (what `config
// defaults` shows).
nlohmann::json to_json(const RobotSpec& spec, bool with_defaults = false);

}  // namespace evonav::engine
