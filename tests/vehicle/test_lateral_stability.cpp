// Lateral stability in a steady turn on level hard ground (Jurkat-Brady, Dugoff's tyre, mu = 1;
// tyres ten times stiffer vertically than the shipped ones, so that the chassis hardly rolls).
//
// Load transfer. With a_y the lateral acceleration (r u in a steady turn: yaw rate times forward
// speed, the same at every point of the chassis) and dF = F_right - F_left of an axle (a left
// turn loads the right side), two moment balances about x:
//  - the oscillating front axle about its pivot (height h_p), which carries no moment about its
//    hinge: the ground's lateral force on it, Y_f, acts h_p below the pivot, and the axle's own
//    inertia m_a a_y at its centre z_a (Y_f is measured, the front tyres' forces along the chassis
//    y: the yaw balance's m a_y b / L leaves out the yaw moment of the steered wheels' unequal side
//    forces, 4 % at this steer; it is recorded beside):
//      (t_f / 2) dF_f = h_p Y_f + (z_a - h_p) m_a a_y;
//  - the whole tractor about the ground line under its centre: the loads against the inertia at
//    the centre of mass (height h) and the weight moved sideways by the chassis roll phi (about
//    the ground: h phi, the roll compliance of the tyres):
//      (t_r / 2) dF_r + (t_f / 2) dF_f = m a_y h + m g h phi.
// So the rear axle takes the rest; its LTR is dF_r over its load.
//
// Lift-off: the inner rear wheel leaves the ground when the resultant of gravity and the inertia
// of the chassis passes the stability triangle's side (outer rear contact to the front axle's
// pivot): a_y / g = tan(beta), beta the static overturning angle of the tilt table
// (tests/vehicle/test_tilt_table.cpp), for the chassis's centre of mass; the front axle's mass
// stands on its own wheels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;
using vehicle::Wheel;

namespace {

constexpr double kG = 9.81;

struct StiffRig {
  vehicle::TractorSpec spec = spec_with_model("jurkat-brady");
  tyre::TyreSpec front = default_tractor().front_tyre, rear = default_tractor().rear_tyre;
  std::unique_ptr<Rig> rig;
  StiffRig(double speed_mps, double mu, double engine_factor = 1.0) {
    spec.driveline.engine.rated_torque_Nm *= engine_factor;
    front.deflection_m /= 10.0;
    rear.deflection_m /= 10.0;
    rig = std::make_unique<Rig>(sim::Terrain::flat({hard_soil(mu)}), spec, front, rear,
                                vehicle::Placement{0.0, 0.0, 0.0, speed_mps});
  }
  // The front axle's centre of mass height: the wheel centre at its static load on the stiff tyre.
  double axle_cg_height_m() const {
    const double w_front = 0.5 * spec.mass_kg * kG * spec.cg_ahead_of_rear_axle_m / spec.wheelbase_m;
    return front.unloaded_radius_m - w_front * front.deflection_m / front.rated_load_N;
  }
};

double load(const vehicle::Tractor& t, Wheel w) {
  return t.wheel(w).in_contact() ? t.wheel(w).forces().force_tyre_frame.z() : 0.0;
}

// The roll of the chassis against the level ground, > 0 to the right (the outside of a left turn).
double roll_right_rad(const vehicle::Tractor& t) {
  const Eigen::Matrix3d r = t.rotation();
  return std::atan2(r(2, 1), r(2, 2));  // the left side (the chassis y) up
}

// The tilt table's closed form for the chassis's centre of mass (as in test_tilt_table.cpp).
double triangle_tan(const vehicle::TractorSpec& s, double z_axle) {
  const double m_a = s.front_axle.mass_kg, m_c = s.mass_kg - m_a;
  const double x = (s.mass_kg * s.cg_ahead_of_rear_axle_m - m_a * s.wheelbase_m) / m_c;
  const double z = (s.mass_kg * s.cg_height_m - m_a * z_axle) / m_c;
  const double l = s.wheelbase_m;
  return (0.5 * s.rear.track_m * (l - x) / l) / (z - x / l * s.front_axle.pivot_height_m);
}

}  // namespace

TEST(LateralStability, SteadyTurnLoadTransferMatchesTheMomentBalanceOfChassisAndAxle) {
  StiffRig s(3.0, 1.0);
  vehicle::TractorControls c;
  c.steer_rad = 0.55;
  c.drive.gear = 8;
  c.drive.throttle = 0.15;
  ASSERT_FALSE(s.rig->run(15.0, c) < std::lround(15.0 / s.rig->world.step_s()));  // the turn settles
  double ay = 0.0, roll = 0.0, df_f = 0.0, df_r = 0.0, rear = 0.0, y_f = 0.0;
  int n = 0;
  s.rig->run(3.0, c, [&](const vehicle::Tractor& t) {
    ay += t.yaw_rate_radps() * t.forward_speed_mps();
    roll += roll_right_rad(t);
    df_f += load(t, Wheel::front_right) - load(t, Wheel::front_left);
    df_r += load(t, Wheel::rear_right) - load(t, Wheel::rear_left);
    rear += load(t, Wheel::rear_right) + load(t, Wheel::rear_left);
    for (Wheel w : {Wheel::front_left, Wheel::front_right}) {
      const vehicle::WheelGround& g = t.wheel(w);
      if (g.in_contact()) y_f += sim::tyre_to_world(g.geometry().frame, g.forces().force_tyre_frame).dot(t.rotation().col(1));
    }
    ++n;
  });
  ASSERT_FALSE(s.rig->tractor->stopped());
  ay /= n, roll /= n, df_f /= n, df_r /= n, rear /= n, y_f /= n;
  const vehicle::TractorSpec& p = s.spec;
  const double m = p.mass_kg, m_a = p.front_axle.mass_kg, h_p = p.front_axle.pivot_height_m;
  const double y_f_yaw = m * ay * p.cg_ahead_of_rear_axle_m / p.wheelbase_m;
  const double expected_df_f = (h_p * y_f + (s.axle_cg_height_m() - h_p) * m_a * ay) / (0.5 * p.front.track_m);
  const double expected_df_r =
      (m * ay * p.cg_height_m + m * kG * p.cg_height_m * roll - 0.5 * p.front.track_m * expected_df_f) / (0.5 * p.rear.track_m);
  record("steady turn load transfer",
         "a_y %.3f m/s^2, roll %.3f deg; rear dF %.0f N (balance %.0f N), LTR_rear %.4f (%.4f); front dF %.0f N (%.0f N); "
         "Y_f %.0f N (m a_y b / L %.0f N)",
         ay, roll / kDeg, df_r, expected_df_r, df_r / rear, expected_df_r / rear, df_f, expected_df_f, y_f, y_f_yaw);
  EXPECT_GT(ay, 1.0);  // a turn with a load transfer worth measuring ...
  EXPECT_LT(ay, 3.5);  // ... far from lift-off (6.5 m/s^2)
  EXPECT_NEAR(df_r / rear, expected_df_r / rear, 0.01 * expected_df_r / rear);  // 1 %
  EXPECT_NEAR(df_f, expected_df_f, 0.02 * expected_df_f);  // 2 %: a small difference of two large loads
}

TEST(LateralStability, TheInnerRearWheelLiftsAtTheStabilityTrianglesLateralAcceleration) {
  // mu = 1.5: with mu = 1 the front tyres saturate at a_y = 5 m/s^2 (the tractor ploughs on,
  // front load 35 %) before the rear one can lift; a grip that lets it tip.
  constexpr double kSpeed = 7.0;
  StiffRig s(kSpeed, 1.5);
  // Pushed at the hitch, in neutral: driven through its open differential, the unloading inner
  // wheel spins and the speed surges and falls by 1-2 m/s^2 near lift-off, which is no steady turn.
  // A push along the heading through the centre line holds the speed (a PI law on it) and puts
  // no moment about the tipping axis but 1 % of the lateral one (its line runs 0.45 m high).
  vehicle::TractorControls c;
  c.drive.gear = 0;
  double integral = 0.0;
  auto hold_speed = [&](const vehicle::Tractor& t) {
    const double error = kSpeed - t.forward_speed_mps();
    integral += error * s.rig->world.step_s();
    vehicle::DrawbarSpec push;
    push.kind = vehicle::DrawbarKind::constant;
    push.pull_N = -s.spec.mass_kg * (2.0 * error + 1.0 * integral);  // < 0: a push
    s.rig->tractor->set_drawbar(push);
  };
  // The steer ramped 0.1 -> 0.4 rad over 150 s: the lateral acceleration rises by about
  // 0.05 m/s^2 a second, slowly against the roll dynamics (about 2 Hz): a quasi-steady turn.
  double ay_lift = -1.0, speed_lift = 0.0;
  const double dt = s.rig->world.step_s();
  for (double t = 0.0; t < 150.0 && ay_lift < 0.0; t += dt) {
    c.steer_rad = 0.1 + 0.3 * t / 150.0;
    hold_speed(*s.rig->tractor);
    if (!s.rig->tractor->step(c)) break;
    const vehicle::Tractor& tr = *s.rig->tractor;
    if (!tr.wheel(Wheel::rear_left).in_contact()) {
      ay_lift = tr.yaw_rate_radps() * tr.forward_speed_mps();
      speed_lift = tr.forward_speed_mps();
    }
  }
  ASSERT_GT(ay_lift, 0.0) << "the inner rear wheel never lifted";
  const double expected = kG * triangle_tan(s.spec, s.axle_cg_height_m());
  record("lift-off in a turn", "inner rear wheel lifts at a_y %.3f m/s^2 (%.2f m/s); stability triangle %.3f m/s^2", ay_lift,
         speed_lift, expected);
  // 5 %: the tilt table with the same stiff tyres lifts 0.1 deg (0.5 % in tan) before the closed
  // form; a turn adds forces the static triangle leaves out, each 1-3 % of the tipping moment about
  // the triangle's side: the front tyres' drag (their side forces along the steered wheels, 0.3
  // rad) and the centrifugal force's forward part (the turn's centre is not beside the centre of
  // mass) both tip, the push at the hitch (0.15 m below the pivot) holds, and the chassis's
  // product of inertia (the axle's mass taken out of it) gives a gyroscopic pitch moment.
  // Measured: 3.0 % above (6.674 against 6.478 m/s^2); their sum is not worked out here, so the
  // tolerance is the size of the terms, not a fit to the figure.
  EXPECT_NEAR(ay_lift, expected, 0.05 * expected);
}
