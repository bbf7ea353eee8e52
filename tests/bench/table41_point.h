// The operating point the tyre benchmarks time a model at: Table 4.1's load (5.2 kN) at 10 % slip and a
// 10 deg slip angle, 1 m/s, on the Table 4.1 tyre and soil (tests/support/shipped.h).
#pragma once

#include <numbers>

#include "tyre/tyre_model.h"

namespace offroad::test {

inline constexpr tyre::OperatingPoint kTable41Point{0.10, 10.0 * std::numbers::pi / 180.0, 5.2e3, 1.0};

}  // namespace offroad::test
