// An input that changes with time: keyframes (time, value), held (step) or interpolated linearly
// between them. Before the first keyframe the first value holds, after the last the last.
#pragma once

#include <vector>

namespace offroad::scenarios {

struct Keyframe {
  double time_s = 0.0;
  double value = 0.0;  // SI
};

class Timeline {
 public:
  enum class Interpolation { step, linear };

  Timeline() = default;
  // Keyframes must be in strictly increasing time (the loader checks; here a debug assert).
  Timeline(std::vector<Keyframe> keys, Interpolation interpolation);
  static Timeline constant(double value) { return Timeline({{0.0, value}}, Interpolation::step); }

  double at(double time_s) const;
  // Whether the timeline ever exceeds `level`, and from which time: the first keyframe above it
  // (stepped or linear, a timeline exceeds a level only where one of its keyframes does).
  bool exceeds(double level, double* from_s = nullptr) const;
  bool empty() const { return keys_.empty(); }
  const std::vector<Keyframe>& keys() const { return keys_; }
  Interpolation interpolation() const { return interpolation_; }

 private:
  std::vector<Keyframe> keys_;
  Interpolation interpolation_ = Interpolation::step;
};

}  // namespace offroad::scenarios
