// Steady circular driving on a hard surface at low lateral acceleration against the linear
// single-track model (facts.md section 3): r/delta = (U/L) / (1 + K_us U^2 / (g L)),
// K_us = W_f/C_af - W_r/C_ar, with C_alpha the tyre model's own cornering stiffness at the static
// loads. Jurkat-Brady on a hard surface is Dugoff's tyre, linear up to the friction limit.
#include <gtest/gtest.h>

#include "vehicle/wheel_ground.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

TEST(SteadyCircle, YawRateGainMatchesTheLinearBicycleModel) {
  const vehicle::TractorSpec spec = spec_with_model("jurkat-brady");
  constexpr double kSpeed = 3.9;  // m/s, gear 6 near the governed speed at 90 % throttle
  Rig rig(sim::Terrain::flat({hard_soil(0.8)}), spec, vehicle::Placement{0, 0, 0, kSpeed});
  vehicle::TractorControls c;
  c.steer_rad = 0.08;
  c.drive.gear = 6;
  c.drive.throttle = 0.9;
  rig.run(25.0, c);  // the yaw transient (time constant about 1 s) and the speed settle
  double r_sum = 0.0, u_sum = 0.0, ay_max = 0.0;
  int n = 0;
  rig.run(5.0, c, [&](const vehicle::Tractor& t) {
    r_sum += t.yaw_rate_radps();
    u_sum += t.forward_speed_mps();
    ay_max = std::max(ay_max, std::abs(t.yaw_rate_radps() * t.forward_speed_mps()));
    ++n;
  });
  ASSERT_FALSE(rig.tractor->stopped());
  const double r = r_sum / n, u = u_sum / n;
  EXPECT_LT(ay_max, 1.0);  // low lateral acceleration, m/s^2: the linear region

  const double g = 9.81, l = spec.wheelbase_m;
  const double w_f = spec.mass_kg * g * spec.cg_ahead_of_rear_axle_m / l;
  const double w_r = spec.mass_kg * g - w_f;
  const double c_af = 2.0 * vehicle::cornering_stiffness_N_per_rad(rig.tractor->direct_model(vehicle::Axle::front, 0), 0.5 * w_f);
  const double c_ar = 2.0 * vehicle::cornering_stiffness_N_per_rad(rig.tractor->direct_model(vehicle::Axle::rear, 0), 0.5 * w_r);
  const double k_us = w_f / c_af - w_r / c_ar;
  const double delta = rig.tractor->steer_angle_rad();
  const double gain_bicycle = (u / l) / (1.0 + k_us * u * u / (g * l));
  const double gain = r / delta;
  record("circle", "U %.3f m/s, r %.4f rad/s, gain %.4f 1/s, bicycle %.4f 1/s (K_us %.4f rad)", u, r, gain, gain_bicycle,
         k_us);
  EXPECT_GT(k_us, 0.0);  // the tractor understeers
  EXPECT_NEAR(gain, gain_bicycle, 0.03 * gain_bicycle);  // 3 %, the requirement
}
