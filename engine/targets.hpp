// Targets of a maze during one episode (SPEC 4).
// A target is touched when the robot centre is within touch_radius (the robot radius, A5) of it after a step.
// A touched target is consumed; when all are consumed they all reappear, and a reappeared target can be touched
// again only once the centre has been farther than touch_radius from it (A6).
#pragma once

#include "mazes/geometry.hpp"

#include <cmath>
#include <vector>

namespace evonav::engine {

class TargetField {
 public:
  TargetField(std::vector<mazes::Vec2> positions, double touch_radius);

  // Every target present and armed (start of an episode).
  void reset();
  // Marks targets as consumed (e.g. `evonav sense --consumed`).
  void consume(int index);

  // Applies the robot's new centre: arms, touches and consumes; reappears all when none is left.
  // Returns the number of targets touched; their indices are in touched().
  int update(mazes::Vec2 centre);
  // After an update(centre) that touched none: nearest_distance(centre), computed by that update.
  double nearest_distance_after_update() const { return std::sqrt(nearest2_); }
  const std::vector<int>& touched() const { return touched_; }
  bool reappeared() const { return reappeared_; }

  // Distance from p to the nearest present target.
  double nearest_distance(mazes::Vec2 p) const;

  const std::vector<mazes::Vec2>& positions() const { return positions_; }
  // The positions of the present targets, in index order (kept as targets are consumed and reappear).
  const std::vector<mazes::Vec2>& present_positions() const { return present_positions_; }
  bool present(int i) const { return present_[i] != 0; }
  int size() const { return static_cast<int>(positions_.size()); }

 private:
  std::vector<mazes::Vec2> positions_;
  double radius2_;
  std::vector<char> present_;
  std::vector<char> armed_;
  std::vector<mazes::Vec2> present_positions_;
  void list_present();
  int remaining_ = 0;
  double nearest2_ = 0.0;  // update's squared distance to the nearest target it left present
  std::vector<int> touched_;
  bool reappeared_ = false;
};

}  // namespace evonav::engine
