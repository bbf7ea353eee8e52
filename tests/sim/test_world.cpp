// The ODE world and its clock.
#include "sim/world.h"

#include <gtest/gtest.h>

using offroad::sim::World;

TEST(World, FreeFallFollowsSemiImplicitEulerExactly) {
  World w;
  dBodyID b = dBodyCreate(w.id());
  dMass m;
  dMassSetSphereTotal(&m, 1.0, 0.1);
  dBodySetMass(b, &m);
  const int n = 1000;
  for (int i = 0; i < n; ++i) w.step();
  // ODE updates velocity then position: z_n = -g dt^2 n (n + 1) / 2.
  const double dt = w.step_s();
  EXPECT_NEAR(dBodyGetPosition(b)[2], -9.81 * dt * dt * n * (n + 1) / 2.0, 1e-9);
  EXPECT_DOUBLE_EQ(w.time_s(), 1.0);
  dBodyDestroy(b);
}

TEST(World, SeveralWorldsShareOneInitialisation) {
  World a;
  {
    World b;
    b.step();
  }
  a.step();  // still usable after the other world closed
  EXPECT_EQ(a.steps(), 1);
}

TEST(World, RejectsABadStep) {
  offroad::sim::WorldParams p;
  p.step_s = 0.0;
  EXPECT_THROW(World w(p), std::invalid_argument);
}
