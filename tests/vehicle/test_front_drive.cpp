// Front-wheel drive (issue 9, item 5): the transfer ties the rim speeds of the two axles at the
// lead, so traction splits between them as the tyre models say it must; engaged, it lowers the
// rear slip at a given drawbar pull.
//
// The predictions here come from the kinematics of the transfer and the tyre models' own API at the
// wheel loads the vehicle measured, never from the vehicle's results:
//   rim speeds coupled:  omega_f R_f = lead omega_r R_r, and both axles move at the chassis speed U,
//                        so the front's kinematic ratio k = omega R / U is lead times the rear's;
//   slip from k:         traction s = 1 - 1/k (eq. 4.8), braking s = k - 1 (eq. 4.9), which for
//                        two wheels in traction is (1 - s_f) = (1 - s_r) / lead;
//   force balance:       sum over the four wheels of the net Fx(s, W) = pull (the compaction
//                        resistance is inside the net Fx; the vehicle adds no force of its own).
#include <gtest/gtest.h>

#include <utility>

#include <array>
#include <cmath>

#include "tyre/model_registry.h"
#include "tyre/root_find.h"
#include "vehicle_test_support.h"

using namespace offroad;
using namespace offroad::test;

namespace {

using scenarios::SteadyPull;
using vehicle::PerWheel;
using vehicle::Wheel;
constexpr Wheel kFl = Wheel::front_left, kFr = Wheel::front_right, kRl = Wheel::rear_left, kRr = Wheel::rear_right;

vehicle::TractorSpec with_front_drive(vehicle::TractorSpec s, double lead) {
  s.driveline.front_drive_available = true;
  s.driveline.front_lead = lead;
  return s;
}

// The shared straight pull (scenarios/run/steady_pull.h: 15 s from 1 m/s, the last 2 s averaged) on the
// Table 4.1 loam with the default tractor's tyres.
SteadyPull pull_on_loam(const vehicle::TractorSpec& spec, bool front_drive, double pull_N) {
  scenarios::SteadyPullCase c;
  c.pull_N = pull_N;
  c.front_drive = front_drive;
  const SteadyPull m =
      scenarios::run_steady_pull(spec, default_tractor().front_tyre, default_tractor().rear_tyre, table41_soil(), c);
  EXPECT_TRUE(m.completed);
  return m;
}

// Slip of a wheel whose rim runs k times the ground speed (eq. 4.8 driving, eq. 4.9 braking).
double slip_of_ratio(double k) { return k >= 1.0 ? 1.0 - 1.0 / k : k - 1.0; }

// The prediction from the tyre models alone: the rear kinematic ratio at which the four wheels,
// each at its measured load, with the front at `lead` times the rear ratio, give the pull.
struct Split {
  double rear_slip = 0.0, front_slip = 0.0, front_fx_N = 0.0, rear_fx_N = 0.0;
};

Split predicted_split(const tyre::TyreModel& front, const tyre::TyreModel& rear, const SteadyPull& m, double lead,
                      double pull_N) {
  auto fx = [&](const tyre::TyreModel& model, double slip, double load) {
    return model.evaluate({slip, 0.0, load, m.speed_mps}).fx_N.value();
  };
  auto axle_forces = [&](double k, double& f_front, double& f_rear) {
    f_front = fx(front, slip_of_ratio(lead * k), m.wheel[kFl].fz_N) + fx(front, slip_of_ratio(lead * k), m.wheel[kFr].fz_N);
    f_rear = fx(rear, slip_of_ratio(k), m.wheel[kRl].fz_N) + fx(rear, slip_of_ratio(k), m.wheel[kRr].fz_N);
  };
  auto residual = [&](double k) {
    double f_front = 0.0, f_rear = 0.0;
    axle_forces(k, f_front, f_rear);
    return f_front + f_rear - pull_N;
  };
  // k from a rear wheel braking at s = -0.5 to one driving at s = 0.9; the total rises with k.
  const tyre::RootResult root = tyre::bisect(residual, 0.5, 10.0, 1e-12, 200);
  EXPECT_TRUE(root.converged);
  Split p;
  p.rear_slip = slip_of_ratio(root.x);
  p.front_slip = slip_of_ratio(lead * root.x);
  axle_forces(root.x, p.front_fx_N, p.rear_fx_N);
  return p;
}

}  // namespace

// The driveline alone: with the front drive engaged the mean front rim speed is the lead times the
// mean rear rim speed after every step, whatever the torques; and the power the transmission
// passes to the four wheels is the engine's delivered power less what its inertia took (the
// transfer and the differentials make and lose none), so power that the lead sends round the
// loop comes back through the other axle.
TEST(FrontDrive, TheTransferTiesTheRimsAtTheLeadAndMakesNoPowerOfItsOwn) {
  // The shipped MFWD tractor's driveline, at a lead of its own (the check holds for any lead).
  vehicle::DrivelineSpec spec = shipped_tractor("default-mfwd").tractor.driveline;
  ASSERT_TRUE(spec.front_drive_available);
  spec.front_lead = 1.05;
  const double r_front = 0.4, r_rear = 0.775;
  vehicle::Driveline d(spec, r_rear / r_front);
  PerWheel<vehicle::WheelCoupling> w{};
  const double rear_omega = 1.6;
  for (Wheel i : vehicle::all_wheels) {
    vehicle::WheelCoupling& c = w[i];
    c.inertia_kg_m2 = is_front(i) ? 3.0 : 40.0;
    c.omega_radps = is_front(i) ? rear_omega * spec.front_lead * r_rear / r_front : rear_omega;
  }
  // Unequal tyre torques and damping: the front wheels held back less than the rear, one side more.
  const PerWheel<double> torque{{-900.0, -700.0, -2600.0, -3100.0}};
  const PerWheel<double> damping{{150.0, 120.0, 900.0, 1100.0}};
  vehicle::DrivelineControls c;
  c.gear = 3;
  c.throttle = 1.0;
  c.front_drive = true;
  const double dt = 1e-3;
  d.set_engine_speed(rear_omega * d.overall_ratio(c.gear));
  PerWheel<double> out{};
  for (int step = 0; step < 200; ++step) {
    for (Wheel i : vehicle::all_wheels) {
      w[i].tyre_torque_Nm = torque[i] * (1.0 + 0.002 * step);
      w[i].tyre_damping_Nms = damping[i];
    }
    const double engine_before = d.state().engine_speed_radps;
    double slope = 0.0;
    const double te = vehicle::engine_torque(spec.engine, c.throttle, engine_before, &slope);
    d.step(c, w, dt, out);
    const double front_rim = 0.5 * (out[kFl] + out[kFr]) * r_front;
    const double rear_rim = 0.5 * (out[kRl] + out[kRr]) * r_rear;
    // 1e-12: rounding of a 4 x 4 solve on speeds of order 1.
    ASSERT_NEAR(front_rim, spec.front_lead * rear_rim, 1e-12 * rear_rim) << "step " << step;
    // Power: the engine's torque over the step is its start torque plus the slope times the change
    // (the driveline takes the governor implicitly), less the engine inertia's share.
    const double engine_after = d.state().engine_speed_radps;
    const double delivered = engine_after * (spec.efficiency * (te + slope * (engine_after - engine_before)) -
                                             spec.engine.inertia_kg_m2 * (engine_after - engine_before) / dt);
    double to_wheels = 0.0, largest = 0.0;
    for (Wheel i : vehicle::all_wheels) {
      const double p = d.state().drive_torque_Nm[i] * out[i];
      to_wheels += p;
      largest = std::max(largest, std::abs(p));
    }
    // 1e-9 of the largest wheel's power: rounding in the solve and in J dw/dt with dw ~ 1e-3 dw.
    ASSERT_NEAR(to_wheels, delivered, 1e-9 * largest) << "step " << step;
    for (Wheel i : vehicle::all_wheels) w[i].omega_radps = out[i];
  }
}

// Engaging the front drive while the axles turn at speeds that disagree with the lead keeps the
// wheels' angular momentum about the coupled coordinates (a plastic engagement): in neutral, with
// no torques, the carrier's momentum sum_i J_i omega_i G_i0 (G_i0 = rho for a front wheel, 1 for a
// rear one) is the same before and after, and the differentials' half-differences are untouched.
TEST(FrontDrive, EngagingWithMismatchedSpeedsKeepsTheWheelsMomentum) {
  vehicle::DrivelineSpec spec = shipped_tractor("default-mfwd").tractor.driveline;
  ASSERT_TRUE(spec.front_drive_available);
  spec.front_lead = 1.03;
  const double ratio = 0.775 / 0.4;
  vehicle::Driveline d(spec, ratio);
  PerWheel<vehicle::WheelCoupling> w{};
  const PerWheel<double> inertia{{3.0, 3.0, 40.0, 40.0}};
  const PerWheel<double> omega{{2.0, 2.2, 1.5, 1.4}};  // front too slow for the lead (needs 2.93)
  for (Wheel i : vehicle::all_wheels) {
    w[i].inertia_kg_m2 = inertia[i];
    w[i].omega_radps = omega[i];
  }
  vehicle::DrivelineControls c;  // neutral: nothing but the wheels' inertia
  c.front_drive = true;
  PerWheel<double> out{};
  d.step(c, w, 1e-3, out);
  const double rho = spec.front_lead * ratio;
  // The carrier's momentum, with the front carried at rho times the rear carrier.
  const double before = rho * (inertia[kFl] * omega[kFl] + inertia[kFr] * omega[kFr]) + inertia[kRl] * omega[kRl] +
                        inertia[kRr] * omega[kRr];
  const double after =
      rho * (inertia[kFl] * out[kFl] + inertia[kFr] * out[kFr]) + inertia[kRl] * out[kRl] + inertia[kRr] * out[kRr];
  EXPECT_NEAR(after, before, 1e-12 * before);
  // Closed form of the carrier speed: that momentum over the carrier's inertia.
  const double carrier = before / (rho * rho * (inertia[kFl] + inertia[kFr]) + inertia[kRl] + inertia[kRr]);
  EXPECT_NEAR(0.5 * (out[kRl] + out[kRr]), carrier, 1e-12);
  EXPECT_NEAR(0.5 * (out[kFl] + out[kFr]), rho * carrier, 1e-12);
  // The differentials' half-differences are untouched.
  EXPECT_NEAR(out[kRl] - out[kRr], omega[kRl] - omega[kRr], 1e-12);
  EXPECT_NEAR(out[kFl] - out[kFr], omega[kFl] - omega[kFr], 1e-12);
  // Without front_drive_available the input is ignored: the front wheels keep their own speeds.
  vehicle::DrivelineSpec two_wd = spec;
  two_wd.front_drive_available = false;
  vehicle::Driveline d2(two_wd, ratio);
  d2.step(c, w, 1e-3, out);
  EXPECT_NEAR(out[kFl], omega[kFl], 1e-15 * omega[kFl]);
  EXPECT_NEAR(out[kFr], omega[kFr], 1e-15 * omega[kFr]);
}

// Equal drawbar pull on the Table 4.1 loam: with the front axle pulling its share the rear tyres
// need less force, so they run at less slip.
namespace {
void expect_front_drive_lowers_rear_slip(const vehicle::TractorSpec& two_wd) {
  constexpr double kPull = 6.0e3;
  const SteadyPull a = pull_on_loam(two_wd, false, kPull);
  const SteadyPull b = pull_on_loam(with_front_drive(two_wd, 1.03), true, kPull);
  EXPECT_NEAR(a.pull_N, kPull, 1e-6 * kPull);  // moving well above the hold speed
  EXPECT_NEAR(b.pull_N, kPull, 1e-6 * kPull);
  EXPECT_GT(a.rear_slip(), 0.0);
  EXPECT_LT(b.rear_slip(), a.rear_slip());
  for (const auto& [key, m] : {std::pair<const char*, const SteadyPull&>{"2WD", a}, {"MFWD", b}}) {
    // For the test report: the table of docs/models.md, "Driveline and front-wheel drive".
    record(key, "rear slip %.4f, front slip %.4f, front Fx %.0f N, rear Fx %.0f N, speed %.3f m/s", m.rear_slip(),
           m.front_slip(), m.front_fx(), m.rear_fx(), m.speed_mps);
  }
  // The front axle now pulls: its Fx goes from the small towed value to a share of the pull.
  EXPECT_GT(b.front_fx(), a.front_fx() + 0.1 * kPull);
  EXPECT_LT(b.rear_fx(), a.rear_fx());
}
}  // namespace

// The extended model at every wheel, called directly.
TEST(FrontDrive, MfwdRunsAtLowerRearSlipThan2wdAtEqualPullWithTheExtendedModel) {
  expect_front_drive_lowers_rear_slip(spec_with_model("extended"));
}

// The tractor's default tyres: the spoke model, tabulated as the tractor uses it.
TEST(FrontDrive, MfwdRunsAtLowerRearSlipThan2wdAtEqualPullWithTheDefaultTyres) {
  expect_front_drive_lowers_rear_slip(default_tractor().tractor);
}

// Lead 1.00 against 1.05 at 6 kN on the loam (extended, direct): the vehicle's steady slips and
// axle forces are those the tyre models give when the rims are tied at the lead and the four
// wheels carry the pull; and the lead moves traction from the rear to the front by the amount the
// models predict.
TEST(FrontDrive, TheLeadShiftsTractionFromRearToFrontAsTheTyreModelsPredict) {
  constexpr double kPull = 6.0e3;
  const vehicle::TractorSpec base = spec_with_model("extended");
  // The tyre models themselves, from the registry, on the same tyres and soil.
  const tyre::ModelInfo* extended = tyre::find_model("extended");
  ASSERT_NE(extended, nullptr);
  const auto front = extended->make(default_tractor().front_tyre, table41_soil());
  const auto rear = extended->make(default_tractor().rear_tyre, table41_soil());
  std::array<SteadyPull, 2> measured;
  std::array<Split, 2> predicted;
  const std::array<double, 2> leads{1.00, 1.05};
  for (std::size_t k = 0; k < 2; ++k) {
    measured[k] = pull_on_loam(with_front_drive(base, leads[k]), true, kPull);
    const SteadyPull& m = measured[k];
    predicted[k] = predicted_split(*front, *rear, m, leads[k], kPull);
    const Split& p = predicted[k];
    // The rims run at the lead (kinematics of the transfer, rounding only).
    const double front_rim = 0.5 * (m.wheel[kFl].rim_speed_mps + m.wheel[kFr].rim_speed_mps);
    const double rear_rim = 0.5 * (m.wheel[kRl].rim_speed_mps + m.wheel[kRr].rim_speed_mps);
    EXPECT_NEAR(front_rim, leads[k] * rear_rim, 1e-9 * rear_rim) << "lead " << leads[k];
    // Slips: 2 % of the rear slip (the drawbar-pull test's requirement; what is left of the
    // transients after 15 s and the averaging window). The front slip is tied to the rear one by
    // the lead, so the same 2 % of the rear slip bounds its error (at lead 1.05, ds_f/ds_r = 1/1.05).
    EXPECT_NEAR(m.rear_slip(), p.rear_slip, 0.02 * p.rear_slip) << "lead " << leads[k];
    EXPECT_NEAR(m.front_slip(), p.front_slip, 0.02 * p.rear_slip) << "lead " << leads[k];
    // Axle forces: 1 % of what the four wheels carry (the pull: their net forces), as the
    // drawbar-pull test allows for the transients left after 15 s.
    const double carried = kPull;
    EXPECT_NEAR(m.front_fx(), p.front_fx_N, 0.01 * carried) << "lead " << leads[k];
    EXPECT_NEAR(m.rear_fx(), p.rear_fx_N, 0.01 * carried) << "lead " << leads[k];
  }
  // The shift: the lead makes the front rims run faster, so the front takes more and the rear
  // less; measured against predicted within the same 1 % of the carried force, counted twice (an
  // error in each of the two runs).
  const double carried = kPull;
  const double shift_front = measured[1].front_fx() - measured[0].front_fx();
  const double shift_front_predicted = predicted[1].front_fx_N - predicted[0].front_fx_N;
  const double shift_rear = measured[1].rear_fx() - measured[0].rear_fx();
  const double shift_rear_predicted = predicted[1].rear_fx_N - predicted[0].rear_fx_N;
  EXPECT_GT(shift_front_predicted, 0.0);
  EXPECT_LT(shift_rear_predicted, 0.0);
  EXPECT_NEAR(shift_front, shift_front_predicted, 0.02 * carried);
  EXPECT_NEAR(shift_rear, shift_rear_predicted, 0.02 * carried);
}
