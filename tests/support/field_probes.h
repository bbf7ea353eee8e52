// Values on either side of a field's bounds (tyre/field.h), for the tests that the loader, the
// models and the vehicle refuse the same values: each bound gives the nearest value a rule must
// refuse and the nearest it must allow, one part in 1e9 (relative, or absolute near 0) away.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tyre/field.h"

namespace offroad::test {

struct BoundProbe {
  double value = 0.0;
  bool allowed = false;
};

inline double bound_step(double bound) { return 1e-9 * std::max(1.0, std::abs(bound)); }

// Empty for a range without bounds.
inline std::vector<BoundProbe> bound_probes(const tyre::Range& r) {
  using Kind = tyre::Range::Kind;
  switch (r.kind) {
    case Kind::any: return {};
    case Kind::positive: return {{0.0, false}, {bound_step(0.0), true}};
    case Kind::non_negative: return {{-bound_step(0.0), false}, {0.0, true}};
    case Kind::range: {
      std::vector<BoundProbe> out;
      if (r.lo_inclusive) out.insert(out.end(), {{r.lo - bound_step(r.lo), false}, {r.lo, true}});
      else out.insert(out.end(), {{r.lo, false}, {r.lo + bound_step(r.lo), true}});
      if (r.hi_inclusive) out.insert(out.end(), {{r.hi + bound_step(r.hi), false}, {r.hi, true}});
      else out.insert(out.end(), {{r.hi, false}, {r.hi - bound_step(r.hi), true}});
      return out;
    }
  }
  return {};
}

// A number as text that reads back as the same double.
inline std::string exact_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace offroad::test
