// The controller interface (SPEC 5): 16 sensor values in [0, 1] in, two wheel speeds in rad/s out.
// x[0..7] are the IR sensors 0..7, x[8..15] the target sensors 0..7. Controllers know nothing of
// Box2D, mazes or files; they may learn during an episode (lifetime learning, Interact #a).
#pragma once

#include <array>
#include <span>

namespace evonav::controllers {

inline constexpr int kInputs = 16;
using Inputs = std::array<double, kInputs>;

struct Wheels {
  double left = 0.0;  // rad/s; the engine clamps to the robot's range ([-0.5, 0.5] by default)
  double right = 0.0;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Called once before an episode; `learning` tells whether learn() will be called (restarts schedules).
  virtual void begin_episode(bool /*learning*/) {}
  // Wheel speeds for the sensor vector x.
  virtual Wheels act(const Inputs& x) = 0;
  // Lifetime-learning hook, called after act() at step `step` (0-based) of a learning episode.
  virtual void learn(const Inputs& /*x*/, int /*step*/) {}
  // The class (e.g. winning Kohonen neuron) behind the last act(), or -1 if the kind has none.
  virtual int last_class() const { return -1; }
  // How many classes the controller has (0 if none), and the distance from the last act()'s input to its
  // class prototype (the quantisation error of that step; 0 if the kind has no prototypes).
  virtual int classes() const { return 0; }
  virtual double last_distance() const { return 0.0; }
  // Writes what lifetime learning changed into `genes` (the controller's own gene layout); no-op otherwise.
  virtual void learnt_genes(std::span<double> /*genes*/) const {}
};

// Drives with fixed wheel speeds; used by `evonav drive --wheels` and by the engine's tests.
class ConstantController final : public Controller {
 public:
  ConstantController(double left, double right) : wheels_{left, right} {}
  Wheels act(const Inputs&) override { return wheels_; }

 private:
  Wheels wheels_;
};

}  // namespace evonav::controllers
