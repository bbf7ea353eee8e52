#include "scenarios/spec/timeline.h"

#include <algorithm>
#include <cassert>

namespace offroad::scenarios {

Timeline::Timeline(std::vector<Keyframe> keys, Interpolation interpolation)
    : keys_(std::move(keys)), interpolation_(interpolation) {
  for (std::size_t i = 1; i < keys_.size(); ++i) assert(keys_[i].time_s > keys_[i - 1].time_s);
}

double Timeline::at(double t) const {
  if (keys_.empty()) return 0.0;
  if (t <= keys_.front().time_s) return keys_.front().value;
  if (t >= keys_.back().time_s) return keys_.back().value;
  // The last keyframe at or before t.
  const auto next = std::upper_bound(keys_.begin(), keys_.end(), t,
                                     [](double time, const Keyframe& k) { return time < k.time_s; });
  const Keyframe& b = *next;
  const Keyframe& a = *(next - 1);
  if (interpolation_ == Interpolation::step) return a.value;
  const double f = (t - a.time_s) / (b.time_s - a.time_s);
  return a.value + f * (b.value - a.value);
}

bool Timeline::exceeds(double level, double* from_s) const {
  for (const Keyframe& k : keys_)
    if (k.value > level) {
      if (from_s != nullptr) *from_s = k.time_s;
      return true;
    }
  return false;
}

}  // namespace offroad::scenarios
