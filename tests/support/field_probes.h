// Values on either side of a field's bounds (tyre/field.h), for the tests that the loader, the
// models and the vehicle refuse the same values: each bound gives the nearest value a rule must
// refuse and the nearest it must allow, one part in 1e9 (relative, or absolute near 0) away.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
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

// Checks that a model's constructor, made by `make(spec)` from a copy of `base` with one field
// moved to each probe of its range, refuses exactly the probes outside the range (with a message
// "WHO: KEY (SYMBOL) = ...") and allows the others; for every field of `fields` that `chosen`
// picks. Returns the number of probes.
template <class Spec, class Chosen, class Make>
int expect_refused_outside_bounds(const tyre::SpecFields<Spec>& fields, const Spec& base, Chosen chosen,
                                  const std::string& who, Make make) {
  int probes = 0;
  for (const tyre::Field<Spec>& f : fields.fields) {
    if (!chosen(f)) continue;
    for (const BoundProbe& p : bound_probes(f.range)) {
      Spec spec = base;
      f.at.set_number(spec, p.value);
      const std::string what = f.dotted() + " = " + exact_text(p.value);
      ++probes;
      if (p.allowed) {
        EXPECT_NO_THROW(make(spec)) << what;
        continue;
      }
      try {
        make(spec);
        ADD_FAILURE() << what << ": allowed";
      } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(who + ": " + tyre::label_of(f) + " = "), std::string::npos) << e.what();
      }
    }
  }
  return probes;
}

}  // namespace offroad::test
