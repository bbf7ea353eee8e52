// Ballast and mounted implements (vehicle/ballast.h, vehicle/implement.h) against the moment
// balance of the tractor, written out here from the files' numbers, independently of the
// tractor's own static start: each expectation is the axle load the wheels carry once the
// tractor has settled, measured at the tyres.
#include <gtest/gtest.h>

#include <cmath>

#include "scenarios/spec/implement_file.h"
#include "tests/support/record.h"
#include "vehicle/ballast.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

constexpr double kG = 9.81;

struct AxleLoads {
  double front = 0.0, rear = 0.0;
};

AxleLoads axle_loads(const vehicle::Tractor& t) {
  auto fz = [&](vehicle::Wheel w) { return t.wheel(w).forces().force_tyre_frame.z(); };
  return {fz(vehicle::Wheel::front_left) + fz(vehicle::Wheel::front_right),
          fz(vehicle::Wheel::rear_left) + fz(vehicle::Wheel::rear_right)};
}

vehicle::TractorControls parked() {
  vehicle::TractorControls c;
  c.drive.parking_brake = true;
  return c;
}

const vehicle::ImplementSpec& plough() {
  static const vehicle::ImplementSpec p = scenarios::load_implement("plough-3-furrow");
  return p;
}

// The default tractor, spoke tyres, with 600 kg of front weights (what the plough needs).
vehicle::TractorSpec with_front_weights(double kg) {
  vehicle::TractorSpec s = default_tractor().tractor;
  s.ballast.front_weights_kg = kg;
  return s;
}

}  // namespace

// Front weights and cast rear wheel weights: each weight's moment about the rear axle.
TEST(Ballast, StaticAxleLoadsEqualTheMomentBalance) {
  vehicle::TractorSpec s = with_front_weights(600.0);
  s.ballast.rear_wheel_kg = 150.0;
  for (const vehicle::WheelBallastKind kind : {vehicle::WheelBallastKind::cast, vehicle::WheelBallastKind::liquid}) {
    s.ballast.rear_wheel_kind = kind;
    Rig rig(sim::Terrain::flat({hard_soil(0.8)}), s);
    rig.run(4.0, parked());
    // The rear wheel ballast sits on the rear axle (x = 0): it adds to the rear only.
    const double total = kG * (s.mass_kg + s.ballast.front_weights_kg + 2.0 * s.ballast.rear_wheel_kg);
    const double front = kG * (s.mass_kg * s.cg_ahead_of_rear_axle_m + s.ballast.front_weights_kg * s.ballast.front_weights_x_m) /
                         s.wheelbase_m;
    const AxleLoads measured = axle_loads(*rig.tractor);
    EXPECT_NEAR(measured.front, front, 0.01 * front);
    EXPECT_NEAR(measured.rear, total - front, 0.01 * (total - front));
    test::record("ballast_front_axle_load_N", "%.6g", measured.front);
  }
}

// The parallel-axis sums of the ballasted tractor, by hand for one front block and two cast weights.
TEST(Ballast, MassPropertiesAreTheParallelAxisSums) {
  vehicle::TractorSpec s = default_tractor().tractor;
  s.ballast.front_weights_kg = 400.0;
  s.ballast.rear_wheel_kg = 100.0;
  s.ballast.rear_wheel_kind = vehicle::WheelBallastKind::cast;
  const double r = 0.78;  // a rear radius
  const vehicle::MassProperties m = vehicle::ballasted_tractor(s, r);
  const double total = s.mass_kg + 400.0 + 200.0;
  EXPECT_DOUBLE_EQ(m.mass_kg, total);
  const double x = (s.mass_kg * s.cg_ahead_of_rear_axle_m + 400.0 * s.ballast.front_weights_x_m) / total;
  const double z = (s.mass_kg * s.cg_height_m + 400.0 * s.ballast.front_weights_height_m + 200.0 * r) / total;
  EXPECT_NEAR(m.cg.x(), x, 1e-12);
  EXPECT_NEAR(m.cg.y(), 0.0, 1e-12);
  EXPECT_NEAR(m.cg.z(), z, 1e-12);
  // Roll: the tractor's own, plus each part's distance to the new centre in y and z, plus the
  // block's own (a cast-iron cube) and the rings' about their diameters.
  const double side = std::cbrt(400.0 / vehicle::kCastIronDensityKgPerM3);
  const double k = s.ballast.cast_radius_of_gyration_m;
  const double ring_y = 0.5 * s.rear.track_m;
  const double roll = s.roll_inertia_kg_m2 + s.mass_kg * std::pow(s.cg_height_m - z, 2) + 400.0 * side * side / 6.0 +
                      400.0 * std::pow(s.ballast.front_weights_height_m - z, 2) +
                      2.0 * (0.5 * 100.0 * k * k + 100.0 * (ring_y * ring_y + std::pow(r - z, 2)));
  EXPECT_NEAR(m.inertia(0, 0), roll, 1e-9 * roll);
  // The cast rings spin with the wheels: m k^2 on each rear wheel's spin inertia; liquid adds none.
  EXPECT_DOUBLE_EQ(vehicle::ballasted_rear_wheel_inertia_kg_m2(s), s.rear.wheel_inertia_kg_m2 + 100.0 * k * k);
  s.ballast.rear_wheel_kind = vehicle::WheelBallastKind::liquid;
  EXPECT_DOUBLE_EQ(vehicle::ballasted_rear_wheel_inertia_kg_m2(s), s.rear.wheel_inertia_kg_m2);
  EXPECT_NEAR(vehicle::ballasted_tractor(s, r).cg.z(),
              (s.mass_kg * s.cg_height_m + 400.0 * s.ballast.front_weights_height_m + 200.0 * (r - 0.24 * r)) / total, 1e-12);
}

// The shipped plough on the three-point hitch and a front weight block on the front linkage.
TEST(MountedImplement, StaticAxleLoadsEqualTheMomentBalance) {
  const vehicle::TractorSpec s = with_front_weights(600.0);
  const vehicle::ImplementSpec block = scenarios::load_implement("front-weight-600kg");
  for (const bool front_block : {false, true}) {
    vehicle::Equipment e;
    e.rear_implement = &plough();
    if (front_block) e.front_implement = &block;
    Rig rig(sim::Terrain::flat({hard_soil(0.8)}), s, {}, {}, e);
    rig.run(4.0, parked());
    const double x_plough = s.three_point.x_m - plough().cg_distance_m;  // behind the links
    const double x_block = s.front_linkage.x_m + block.cg_distance_m;    // ahead of them
    double total = kG * (s.mass_kg + s.ballast.front_weights_kg + plough().mass_kg);
    double moment = kG * (s.mass_kg * s.cg_ahead_of_rear_axle_m + s.ballast.front_weights_kg * s.ballast.front_weights_x_m +
                          plough().mass_kg * x_plough);
    if (front_block) {
      total += kG * block.mass_kg;
      moment += kG * block.mass_kg * x_block;
    }
    const double front = moment / s.wheelbase_m;
    const AxleLoads measured = axle_loads(*rig.tractor);
    EXPECT_NEAR(measured.front, front, 0.01 * front) << "front block " << front_block;
    EXPECT_NEAR(measured.rear, total - front, 0.01 * (total - front)) << "front block " << front_block;
    EXPECT_TRUE(rig.tractor->events().events().empty());
  }
}

// Lifting moves the implement's centre of mass up the chassis's z: on level ground that changes no
// axle load; on a slope rising ahead it moves m g sin(pitch) dz / L from the front axle to the
// rear, the balance of the plane-normal loads about the rear contacts.
TEST(MountedImplement, LiftingOnASlopeMovesTheLoadsAsTheBalanceSays) {
  const vehicle::TractorSpec s = with_front_weights(600.0);
  const double theta = 10.0 * kDeg;
  vehicle::Equipment e;
  e.rear_implement = &plough();
  Rig rig(sim::Terrain::plane({hard_soil(0.8)}, theta, 0.0), s, {}, {}, e);  // rising along +x: heading uphill
  vehicle::TractorControls c = parked();
  rig.run(10.0, c);  // on the slope the tread springs' slow mode settles too
  const AxleLoads low = axle_loads(*rig.tractor);
  const double lift = 0.5;
  c.rear_lift_m = lift;
  rig.run(12.0, c);  // 2 s of lifting at 0.25 m/s, then settling
  ASSERT_NEAR(rig.tractor->implement(vehicle::Mount::rear)->lift_m(), lift, 1e-12);
  const AxleLoads high = axle_loads(*rig.tractor);
  // The lift is along the chassis's z, which the tyres' unequal deflections pitch a little off the
  // plane's normal: gravity's component along the chassis's x is g sin of the chassis's own pitch.
  const double chassis_pitch = std::asin(rig.tractor->rotation().col(0).z());
  EXPECT_NEAR(chassis_pitch, theta, 1.0 * kDeg);
  const double shift = plough().mass_kg * kG * std::sin(chassis_pitch) * lift / s.wheelbase_m;
  test::record("chassis_pitch_on_10_deg_deg", "%.6g", chassis_pitch / kDeg);
  EXPECT_NEAR(low.front - high.front, shift, 0.03 * shift);
  EXPECT_NEAR(high.rear - low.rear, shift, 0.03 * shift);
  test::record("front_axle_load_moved_by_lifting_0.5_m_on_10_deg_N", "%.6g", low.front - high.front);

  // And on level ground nothing moves.
  Rig flat(sim::Terrain::flat({hard_soil(0.8)}), s, {}, {}, e);
  vehicle::TractorControls f = parked();
  flat.run(4.0, f);
  const AxleLoads before = axle_loads(*flat.tractor);
  f.rear_lift_m = lift;
  flat.run(6.0, f);
  const AxleLoads after = axle_loads(*flat.tractor);
  EXPECT_NEAR(after.front, before.front, 0.002 * before.front);
}

// Weight transfer under draft: driving steadily, a draft D acting backwards at height h_r with a
// downward part V at x_r (behind the rear axle) adds (h_r D + (L - x_r) V) / L to the rear axle,
// the moment balance about the front contact.
TEST(MountedImplement, DraftTransfersWeightToTheRearAxle) {
  const vehicle::TractorSpec s = with_front_weights(600.0);
  vehicle::ImplementSpec tool;
  tool.name = "test-tool";
  tool.mass_kg = 300.0;
  tool.cg_distance_m = 1.0;
  tool.cg_height_m = 0.5;
  tool.resistance_distance_m = 1.2;
  tool.resistance_height_m = 0.3;
  tool.vertical_draft_ratio = 0.2;
  tool.draft.kind = vehicle::DrawbarKind::constant;
  tool.draft.pull_N = 6000.0;
  vehicle::ImplementSpec idle = tool;
  idle.draft.kind = vehicle::DrawbarKind::none;

  auto steady = [&](const vehicle::ImplementSpec& implement, double* draft) {
    vehicle::Equipment e;
    e.rear_implement = &implement;
    Rig rig(sim::Terrain::flat({hard_soil(0.9)}), s, {}, {}, e);
    vehicle::TractorControls c;
    c.drive.throttle = 1.0;
    c.drive.gear = 1;
    rig.run(10.0, c);  // governed in first gear: a steady 2 km/h
    *draft = rig.tractor->implement(vehicle::Mount::rear)->draft_N();
    EXPECT_GT(rig.tractor->forward_speed_mps(), 0.3);
    return axle_loads(*rig.tractor);
  };
  double d0 = 0.0, d = 0.0;
  const AxleLoads without = steady(idle, &d0);
  const AxleLoads with = steady(tool, &d);
  ASSERT_EQ(d0, 0.0);
  ASSERT_NEAR(d, 6000.0, 1e-9);  // moving faster than the hold speed: the whole draft
  const double x_r = s.three_point.x_m - tool.resistance_distance_m;
  const double h_r = tool.resistance_height_m;  // above the ground
  const double v = tool.vertical_draft_ratio * d;
  const double rise = (h_r * d + (s.wheelbase_m - x_r) * v) / s.wheelbase_m;
  EXPECT_NEAR(with.rear - without.rear, rise, 0.03 * rise);
  // The front loses what the rear gains beyond the vertical pull.
  EXPECT_NEAR(without.front - with.front, rise - v, 0.03 * rise);
  test::record("rear_axle_load_rise_under_6_kN_of_draft_N", "%.6g", with.rear - without.rear);
  test::record("its_moment_balance_N", "%.6g", rise);
}

// Draft control lifts the plough until its D497 draft, linear in the depth worked, is the set
// value: at speed S the draft at depth T - h is F_i (A + B S + C S^2) W (T - h), so it settles at
// h = T (1 - set / D(T)).
TEST(MountedImplement, DraftControlHoldsTheSetDraft) {
  const vehicle::TractorSpec s = with_front_weights(600.0);
  vehicle::Equipment e;
  e.rear_implement = &plough();
  Rig rig(sim::Terrain::flat({hard_soil(0.9)}), s, {}, {}, e);
  vehicle::TractorControls c;
  c.drive.throttle = 1.0;
  c.drive.gear = 2;
  c.draft_control.enabled = true;
  c.draft_control.set_draft_N = 4000.0;
  rig.run(12.0, c);
  const vehicle::MountedImplement& p = *rig.tractor->implement(vehicle::Mount::rear);
  const vehicle::DrawbarSpec& d = plough().draft;
  const double speed = rig.tractor->forward_speed_mps();
  const double full = d.texture_factor * (d.a_N_per_m2 + d.b_N_s_per_m3 * speed + d.c_N_s2_per_m4 * speed * speed) *
                      d.width_m * d.depth_m;
  const double lift = d.depth_m * (1.0 - 4000.0 / full);
  // The band: the hydraulics move at lift_rate * error / band, so the draft error left is that
  // needed to follow the speed's slow drift: well under 2 %.
  EXPECT_NEAR(p.draft_N(), 4000.0, 80.0);
  EXPECT_NEAR(p.lift_m(), lift, 0.02 * d.depth_m);
  test::record("plough_lift_under_draft_control_m", "%.6g", p.lift_m());
}
