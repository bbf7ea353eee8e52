// The trailer on the tractor's drawbar hitch (vehicle/trailer.h) against closed forms derived here,
// not by the code under test: its static loads from its own moment balance, the off-tracking of a
// steady slow turn from the kinematics of a rigid drawbar, its draft on level soil from its tyre
// model evaluated alone, and its brakes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/support/field_checks.h"
#include "tests/support/towed.h"
#include "tests/vehicle/trailer_test_support.h"
#include "tyre/model_registry.h"
#include "vehicle/trailer_spec_fields.h"

using namespace offroad;
using namespace offroad::test;

namespace {

constexpr double kG = 9.81;

// The shipped trailer with one tyre model, tabulated or not.
vehicle::TrailerSpec trailer_with_model(const std::string& model, vehicle::TyreMapMode map) {
  vehicle::TrailerSpec s = shipped_trailer().trailer;
  s.axle.tyre_model = tyre::find_model(model);
  s.axle.tyre_map = map;
  return s;
}

// Mass and centre of mass ahead of the axle of the loaded trailer, from the file's figures.
double loaded_mass_kg(const vehicle::TrailerSpec& s) { return s.empty_mass_kg + s.payload_mass_kg; }
double loaded_cg_x_m(const vehicle::TrailerSpec& s) {
  return (s.empty_mass_kg * s.empty_cg_ahead_of_axle_m + s.payload_mass_kg * s.payload_cg_ahead_of_axle_m) / loaded_mass_kg(s);
}

// Least-squares circle through points (Kasa's fit: x^2 + y^2 + D x + E y + F = 0, linear in D, E, F).
Eigen::Vector2d circle_centre(const std::vector<Eigen::Vector2d>& p) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(p.size()), 3);
  Eigen::VectorXd b(static_cast<Eigen::Index>(p.size()));
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    a(k, 0) = p[i].x();
    a(k, 1) = p[i].y();
    a(k, 2) = 1.0;
    b(k) = -p[i].squaredNorm();
  }
  const Eigen::Vector3d def = a.colPivHouseholderQr().solve(b);
  return {-0.5 * def(0), -0.5 * def(1)};
}

double mean_distance(const std::vector<Eigen::Vector2d>& p, const Eigen::Vector2d& c) {
  double s = 0.0;
  for (const Eigen::Vector2d& q : p) s += (q - c).norm();
  return s / static_cast<double>(p.size());
}

Eigen::Vector2d rear_axle_centre(const vehicle::Tractor& t) {
  const Eigen::Vector3d c = 0.5 * (t.wheel(vehicle::Wheel::rear_left).geometry().centre_world +
                                   t.wheel(vehicle::Wheel::rear_right).geometry().centre_world);
  return {c.x(), c.y()};
}

}  // namespace

TEST(TrailerSpecFields, ListIsWellFormedAndTheShippedFileIsTheDefaults) {
  expect_well_formed(vehicle::kTrailerSpecFields, vehicle::TrailerSpec{});
  // The spec's defaults are the shipped file's, key by key (trailer_spec.h says so).
  const vehicle::TrailerSpec shipped = shipped_trailer().trailer, defaults;
  for (const tyre::Field<vehicle::TrailerSpec>& f : vehicle::kTrailerSpecFields.fields) {
    if (f.at.type == tyre::FieldType::text) {
      if (f.at.text != nullptr) {
        EXPECT_EQ(f.at.text(shipped), f.at.text(defaults)) << f.dotted();
      }
    } else {
      EXPECT_EQ(f.at.number(shipped), f.at.number(defaults)) << f.dotted();
    }
  }
}

// The payload joined to the empty trailer by the parallel-axis theorem, in two limiting cases: a
// point payload at the empty trailer's centre adds mass and no inertia; an empty trailer that is a
// point at the payload's centre leaves the box's own inertia m/12 (b^2 + c^2), ... .
TEST(TrailerMass, PayloadJoinsByTheParallelAxisTheorem) {
  vehicle::TrailerSpec s;
  s.payload_length_m = s.payload_width_m = s.payload_height_m = 0.0;
  s.payload_cg_ahead_of_axle_m = s.empty_cg_ahead_of_axle_m;
  s.payload_cg_height_m = s.empty_cg_height_m;
  vehicle::MassProperties m = vehicle::loaded_mass(s);
  EXPECT_DOUBLE_EQ(m.mass_kg, s.empty_mass_kg + s.payload_mass_kg);
  EXPECT_NEAR(m.inertia(0, 0), s.empty_roll_inertia_kg_m2, 1e-9);
  EXPECT_NEAR(m.inertia(1, 1), s.empty_pitch_inertia_kg_m2, 1e-9);
  EXPECT_NEAR(m.inertia(2, 2), s.empty_yaw_inertia_kg_m2, 1e-9);

  // Payload 1 m above the empty trailer's centre: pitch and roll gain m_e m_p / (m_e + m_p) (1 m)^2.
  s.payload_cg_height_m = s.empty_cg_height_m + 1.0;
  m = vehicle::loaded_mass(s);
  const double reduced = s.empty_mass_kg * s.payload_mass_kg / (s.empty_mass_kg + s.payload_mass_kg);
  EXPECT_NEAR(m.inertia(0, 0), s.empty_roll_inertia_kg_m2 + reduced, 1e-9);
  EXPECT_NEAR(m.inertia(1, 1), s.empty_pitch_inertia_kg_m2 + reduced, 1e-9);
  EXPECT_NEAR(m.inertia(2, 2), s.empty_yaw_inertia_kg_m2, 1e-9);
  EXPECT_NEAR(m.cg.z(), s.empty_cg_height_m + s.payload_mass_kg / (s.empty_mass_kg + s.payload_mass_kg), 1e-12);

  // A 2 x 1 x 0.5 m box of 1200 kg: 1200/12 (1 + 0.25), 1200/12 (4 + 0.25), 1200/12 (4 + 1) about x, y, z.
  vehicle::TrailerSpec box = s;
  box.payload_mass_kg = 1200.0;
  box.payload_length_m = 2.0;
  box.payload_width_m = 1.0;
  box.payload_height_m = 0.5;
  box.payload_cg_height_m = box.empty_cg_height_m;
  const vehicle::MassProperties mb = vehicle::loaded_mass(box);
  EXPECT_NEAR(mb.inertia(0, 0), s.empty_roll_inertia_kg_m2 + 125.0, 1e-9);
  EXPECT_NEAR(mb.inertia(1, 1), s.empty_pitch_inertia_kg_m2 + 425.0, 1e-9);
  EXPECT_NEAR(mb.inertia(2, 2), s.empty_yaw_inertia_kg_m2 + 500.0, 1e-9);
}

// At rest on level ground the trailer is a beam on two supports, the axle and the hitch eye: the
// eye carries m g c / l and the axle the rest (c the loaded centre of mass ahead of the axle, l the
// drawbar length). Measured after the tractor has settled under the hitch load, within 1 %.
TEST(Trailer, StaticLoadsEqualTheTrailersMomentBalance) {
  const vehicle::TrailerSpec spec = shipped_trailer().trailer;
  TrailerRig rig(sim::Terrain::flat({shipped_soil("concrete-dry")}), default_tractor().tractor, &spec);
  vehicle::TractorControls parked;
  parked.drive.parking_brake = true;
  ASSERT_EQ(rig.run(4.0, parked), 4000);
  double axle = 0.0, hitch = 0.0;
  int n = 0;
  rig.run(0.5, parked, 0.0, [&] {
    for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels) axle += rig.trailer->wheel(w).forces().force_tyre_frame.z();
    hitch += rig.trailer->hitch_force_world().z();
    ++n;
  });
  axle /= n;
  hitch /= n;
  const double m = loaded_mass_kg(spec), c = loaded_cg_x_m(spec), l = spec.drawbar_length_m;
  const double hitch_expected = m * kG * c / l, axle_expected = m * kG * (l - c) / l;
  record("trailer static", "axle %.1f N (balance %.1f N), hitch %.1f N (balance %.1f N)", axle, axle_expected, hitch,
         hitch_expected);
  EXPECT_NEAR(axle, axle_expected, 0.01 * axle_expected);
  EXPECT_NEAR(hitch, hitch_expected, 0.01 * hitch_expected);
  EXPECT_NEAR(rig.trailer->static_hitch_load_N(), hitch_expected, 1e-6 * hitch_expected);
  EXPECT_NEAR(std::abs(rig.trailer->articulation_angle_rad()), 0.0, 1e-6);
}

// A steady slow turn on a hard surface: the rear axle centre runs on R1, the hitch a behind it on
// sqrt(R1^2 + a^2), and the trailer axle, whose velocity points along the drawbar (no side slip at
// this low lateral acceleration), on R_t = sqrt(R1^2 + a^2 - l^2). Within 3 %.
TEST(Trailer, OffTrackingInASteadySlowTurnMatchesTheKinematicClosedForm) {
  vehicle::TractorSpec tractor = spec_with_model("jurkat-brady");
  const vehicle::TrailerSpec trailer = trailer_with_model("jurkat-brady", vehicle::TyreMapMode::off);
  TrailerRig rig(sim::Terrain::flat({hard_soil(0.8)}), tractor, &trailer, vehicle::Placement{0, 0, 0, 1.0});
  vehicle::TractorControls c;
  c.steer_rad = 0.25;
  c.drive.gear = 3;
  c.drive.throttle = 0.8;
  ASSERT_EQ(rig.run(45.0, c), 45000);  // about 50 m: the trailer's approach to its circle (length scale l) is over
  std::vector<Eigen::Vector2d> rear, axle;
  double ay_max = 0.0;
  rig.run(25.0, c, 0.0, [&] {
    rear.push_back(rear_axle_centre(*rig.tractor));
    const Eigen::Vector3d t = rig.trailer->axle_centre_world();
    axle.push_back({t.x(), t.y()});
    ay_max = std::max(ay_max, std::abs(rig.tractor->yaw_rate_radps() * rig.tractor->forward_speed_mps()));
  });
  ASSERT_EQ(rear.size(), 25000u);
  const Eigen::Vector2d centre = circle_centre(rear);
  const double r1 = mean_distance(rear, centre), rt = mean_distance(axle, centre);
  const double a = std::abs(tractor.hitch_x_m), l = trailer.drawbar_length_m;
  const double rt_expected = std::sqrt(r1 * r1 + a * a - l * l);
  record("trailer off-tracking", "R1 %.3f m, R_t %.3f m, closed form %.3f m, a_y max %.3f m/s^2", r1, rt, rt_expected, ay_max);
  EXPECT_LT(ay_max, 0.3);  // slow: the kinematic regime
  EXPECT_NEAR(rt, rt_expected, 0.03 * rt_expected);
  EXPECT_GT(r1 - rt, 0.5);  // the trailer cuts inside by more than half a metre
}

// Straight at a steady slow speed on soft soil the trailer's wheels roll towed (no brake, no
// drive): each resists with its model's force at the towed slip, -Fx(s_towed, W), W its load. The
// hitch's pull on the trailer is their sum, and the tractor's rear wheels push by that much more
// than without the trailer (less what the unloaded front wheels no longer resist).
TEST(Trailer, OnLevelSoilTheHitchCarriesTheTrailersRollingResistance) {
  const tyre::Soil& soil = table41_soil();
  const vehicle::TrailerSpec trailer = shipped_trailer().trailer;
  vehicle::TractorControls c;
  c.drive.gear = 3;
  c.drive.throttle = 0.8;
  struct Steady {
    double hitch = 0.0, rear_fx = 0.0, front_fx = 0.0, speed = 0.0;
    double load[2] = {0.0, 0.0};
  };
  auto steady = [&](bool with_trailer) {
    TrailerRig rig(sim::Terrain::flat({soil}), default_tractor().tractor, with_trailer ? &trailer : nullptr,
                   vehicle::Placement{0, 0, 0, 1.0});
    EXPECT_EQ(rig.run(15.0, c), 15000);
    Steady s;
    int n = 0;
    rig.run(5.0, c, 0.0, [&] {
      using vehicle::Wheel;
      s.rear_fx += rig.tractor->wheel(Wheel::rear_left).forces().force_tyre_frame.x() +
                   rig.tractor->wheel(Wheel::rear_right).forces().force_tyre_frame.x();
      s.front_fx += rig.tractor->wheel(Wheel::front_left).forces().force_tyre_frame.x() +
                    rig.tractor->wheel(Wheel::front_right).forces().force_tyre_frame.x();
      s.speed += rig.tractor->forward_speed_mps();
      if (rig.trailer) {
        s.hitch += rig.trailer->hitch_force_world().dot(rig.tractor->rotation().col(0));
        for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels)
          s.load[vehicle::index(w)] += rig.trailer->wheel(w).forces().force_tyre_frame.z();
      }
      ++n;
    });
    for (double* q : {&s.hitch, &s.rear_fx, &s.front_fx, &s.speed, &s.load[0], &s.load[1]}) *q /= n;
    return s;
  };
  const Steady alone = steady(false), towing = steady(true);

  // The model alone, towed at each wheel's load: the same model and soil the trailer's wheels call.
  const tyre::ModelInfo& info = vehicle::tyre_model_of(trailer.axle);
  const std::unique_ptr<tyre::TyreModel> model = info.make(shipped_trailer().tyre, soil);
  double resistance = 0.0;
  for (double w : towing.load) {
    const double s = towed_slip(*model, w);
    resistance += -model->evaluate({s, 0.0, w, towing.speed}).fx_N.value();
  }
  const double rise = towing.rear_fx - alone.rear_fx;
  const double front_relief = towing.front_fx - alone.front_fx;  // > 0: the unloaded front resists less
  record("trailer draft", "speed %.3f m/s, hitch %.1f N, towed resistance %.1f N, rear thrust %.1f -> %.1f N, front %.1f -> %.1f N",
         towing.speed, towing.hitch, resistance, alone.rear_fx, towing.rear_fx, alone.front_fx, towing.front_fx);
  EXPECT_GT(resistance, 0.0);
  EXPECT_NEAR(towing.hitch, resistance, 0.03 * resistance);
  EXPECT_NEAR(rise + front_relief, towing.hitch, 0.03 * towing.hitch);
  EXPECT_GT(rise, 0.8 * towing.hitch);
}

// The trailer's brakes take energy out of the combination, and a brake torque never drives its
// wheel. Coasting in neutral from 2 m/s on a hard surface (Jurkat-Brady: no rolling resistance
// there), the brakes below the tyres' grip, 2 x 8 kN m over the 0.775 m wheels, decelerate the
// combination's 8000 kg and the wheels' spin inertia as mass (J / R^2: 2 x 40 / 0.775^2,
// 2 x 3 / 0.42^2, 2 x 25 / 0.775^2; 8250 kg) at a = 2.50 m/s^2: it stops in v^2 / (2 a) = 0.80 m;
// within 10 %: the lever arm of the ground force lies between that unloaded radius and the loaded
// one (0.68 m at 22 kN on this tyre's 237 kN/m), a stop of 0.70-0.80 m. Unbraked it rolls on. With brakes past
// the tyres' grip a wheel locks and reports slip -1 (eq. 4.9) while the trailer still moves.
TEST(Trailer, BrakesSlowTheCombinationAndALockedWheelSlipsMinusOne) {
  vehicle::TrailerSpec trailer = trailer_with_model("jurkat-brady", vehicle::TyreMapMode::off);
  const vehicle::TractorSpec tractor = spec_with_model("jurkat-brady");
  vehicle::TractorControls neutral;
  neutral.drive.gear = 0;
  auto coast = [&](const vehicle::TrailerSpec& spec, double brake, bool* brake_ever_drove) {
    TrailerRig rig(sim::Terrain::flat({hard_soil(0.8)}), tractor, &spec, vehicle::Placement{0, 0, 0, 2.0});
    const double x0 = rig.tractor->position().x();
    EXPECT_EQ(rig.run(1.5, neutral, brake, [&] {
      if (brake_ever_drove == nullptr) return;
      for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels)
        if (rig.trailer->brake_torque_Nm(w) * rig.trailer->wheel_speed_radps(w) > 0.0) *brake_ever_drove = true;
    }), 1500);
    return rig.tractor->position().x() - x0;
  };
  bool drove = false;
  const double free_distance = coast(trailer, 0.0, nullptr);
  const double braked_distance = coast(trailer, 1.0, &drove);
  const double mass = 3000.0 + 5000.0 + 2.0 * 40.0 / (0.775 * 0.775) + 2.0 * 3.0 / (0.42 * 0.42) + 2.0 * 25.0 / (0.775 * 0.775);
  const double a = 2.0 * trailer.brake_torque_max_Nm / 0.775 / mass;
  const double stop = 2.0 * 2.0 / (2.0 * a);
  record("trailer brakes", "in 1.5 s from 2 m/s: %.3f m free, %.3f m braked (closed form %.3f m at %.3f m/s^2)", free_distance,
         braked_distance, stop, a);
  EXPECT_FALSE(drove);
  EXPECT_GT(free_distance, 2.8);  // unbraked it rolls on at nearly 2 m/s
  EXPECT_NEAR(braked_distance, stop, 0.1 * stop);

  // Locked on a slippery surface (mu 0.3: 30 kN m is far past its grip of 0.3 x 22 kN at 0.775 m),
  // so that the combination still rolls after some 4 m, ten relaxation lengths of the tyre's
  // longitudinal deflection (the transient slip the model is given reaches -1 over them).
  trailer.brake_torque_max_Nm = 30000.0;
  TrailerRig rig(sim::Terrain::flat({hard_soil(0.3)}), tractor, &trailer, vehicle::Placement{0, 0, 0, 4.0});
  ASSERT_EQ(rig.run(1.5, neutral, 1.0), 1500);
  ASSERT_GT(rig.trailer->velocity().norm(), 0.5);
  for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels) {
    EXPECT_LT(std::abs(rig.trailer->wheel_speed_radps(w)), 1e-3) << vehicle::name(w);
    EXPECT_NEAR(rig.trailer->wheel(w).forces().slip, -1.0, 1e-3) << vehicle::name(w);
  }
}

// The Trailer's constructor refuses what the trailer file refuses, at the same bounds, naming the
// key, before it builds anything: every bound of every quantity (the nearest value outside it), the
// balance rule, and a tyre outside its file's rules.
TEST(TrailerSpecFields, TheTrailerRefusesWhatTheFileRefuses) {
  const vehicle::TrailerSpec base = shipped_trailer().trailer;
  const sim::Terrain flat = sim::Terrain::flat({shipped_soil("sandy-loam-table-4.1")});
  vehicle::TractorSpec tractor = spec_with_model("jurkat-brady");
  auto refused = [&](const vehicle::TrailerSpec& spec, const tyre::TyreSpec& tyre, const std::string& label) {
    sim::World world{sim::WorldParams{}};
    const vehicle::Tractor t(world, flat, tractor, default_tractor().front_tyre, default_tractor().rear_tyre);
    try {
      vehicle::Trailer trailer(world, flat, spec, tyre, t);
      ADD_FAILURE() << label << ": built";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(label), std::string::npos) << e.what();
    }
  };
  int probes = 0;
  for (const tyre::Field<vehicle::TrailerSpec>& f : vehicle::kTrailerSpecFields.fields) {
    if (f.at.type != tyre::FieldType::quantity) continue;
    for (const BoundProbe& p : bound_probes(tyre::range_of(vehicle::kTrailerSpecFields, f, base))) {
      if (p.allowed) continue;
      vehicle::TrailerSpec spec = base;
      f.at.set_number(spec, p.value);
      refused(spec, shipped_trailer().tyre, "Trailer: " + tyre::label_of(f) + " = ");
      ++probes;
    }
  }
  EXPECT_EQ(probes, 19);
  vehicle::TrailerSpec behind = base;
  behind.payload_cg_ahead_of_axle_m = -2.0;  // the loaded centre of mass behind the axle
  refused(behind, shipped_trailer().tyre, "Trailer: payload.cg_ahead_of_axle");
  tyre::TyreSpec bad_tyre = shipped_trailer().tyre;
  bad_tyre.rated_load_N = 0.0;
  refused(base, bad_tyre, "Trailer: tyre: rated_load (W) = 0: must be > 0");
}
