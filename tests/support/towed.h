// A towed wheel, from its tyre model alone: the slip (eq. 4.8, against the unloaded radius) at
// which the model's axle torque vanishes. An expected value for the vehicle and tyre tests that is
// independent of the vehicle: a bisection on the model's own output.
#pragma once

#include <gtest/gtest.h>

#include "tyre/root_find.h"
#include "tyre/tyre_model.h"

namespace offroad::test {

inline double towed_slip(const tyre::TyreModel& m, double load_N) {
  auto torque = [&](double s) { return m.evaluate({s, 0.0, load_N, 1.0}).axle_torque_Nm.value(); };
  const tyre::RootResult root = tyre::bisect(torque, -0.5, 0.5, 1e-10, 200);
  EXPECT_TRUE(root.converged);
  return root.x;
}

}  // namespace offroad::test
