#include "engine/targets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace evonav::engine {

TargetField::TargetField(std::vector<mazes::Vec2> positions, double touch_radius)
    : positions_(std::move(positions)), radius2_(touch_radius * touch_radius) {
  if (positions_.empty()) throw std::invalid_argument("a target field needs at least one target");
  reset();
}

void TargetField::reset() {
  present_.assign(positions_.size(), 1);
  armed_.assign(positions_.size(), 1);
  remaining_ = size();
  touched_.clear();
  reappeared_ = false;
  list_present();
}

void TargetField::list_present() {
  present_positions_.clear();
  for (int i = 0; i < size(); ++i) {
    if (present_[i]) present_positions_.push_back(positions_[i]);
  }
}

void TargetField::consume(int index) {
  if (index < 0 || index >= size()) throw std::out_of_range("target index out of range");
  if (present_[index]) {
    present_[index] = 0;
    --remaining_;
  }
  if (remaining_ == 0) throw std::invalid_argument("cannot consume every target (they would all reappear at once)");
  list_present();
}

int TargetField::update(mazes::Vec2 c) {
  touched_.clear();
  reappeared_ = false;
  nearest2_ = std::numeric_limits<double>::infinity();
  for (int i = 0; i < size(); ++i) {
    if (!present_[i]) continue;
    const mazes::Vec2 d = positions_[i] - c;
    const double d2 = mazes::dot(d, d);
    const bool near = d2 <= radius2_;
    if (!armed_[i]) {
      armed_[i] = near ? 0 : 1;  // A6: re-armed once the centre has left the touch radius
    } else if (near) {
      present_[i] = 0;
      --remaining_;
      touched_.push_back(i);
      continue;
    }
    nearest2_ = std::min(nearest2_, d2);  // the operations of nearest_distance(c), over the targets left present
  }
  if (remaining_ == 0) {
    reappeared_ = true;
    remaining_ = size();
    for (int i = 0; i < size(); ++i) {
      present_[i] = 1;
      const mazes::Vec2 d = positions_[i] - c;
      armed_[i] = mazes::dot(d, d) > radius2_ ? 1 : 0;
    }
  }
  if (!touched_.empty() || reappeared_) list_present();
  return static_cast<int>(touched_.size());
}

double TargetField::nearest_distance(mazes::Vec2 p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const mazes::Vec2& t : present_positions_) {
    const mazes::Vec2 d = t - p;
    best = std::min(best, mazes::dot(d, d));
  }
  return std::sqrt(best);
}

}  // namespace evonav::engine
