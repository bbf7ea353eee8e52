#include "vehicle/driveline.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>

#include "vehicle/tractor_spec_fields.h"

namespace offroad::vehicle {

namespace {

// A wheel's row in the matrices of the step, which hold one row per wheel in the order of all_wheels.
constexpr Eigen::Index row(Wheel w) { return static_cast<Eigen::Index>(index(w)); }

}  // namespace

double engine_torque(const EngineSpec& e, double throttle, double speed_radps, double* slope) {
  const double t_peak = e.rated_torque_Nm * (1.0 + e.torque_backup);
  const double span = e.rated_speed_radps - e.peak_torque_speed_radps;
  // Full-load curve: a parabola with its top at the peak-torque speed, through the rated point.
  const double k = (t_peak - e.rated_torque_Nm) / (span * span);
  // Below the clutch-slip speed the engine is held there and the clutch passes its torque.
  const bool slipping = speed_radps < e.clutch_slip_speed_radps;
  const double w = slipping ? e.clutch_slip_speed_radps : speed_radps;
  const double full_load = std::max(0.0, t_peak - k * (w - e.peak_torque_speed_radps) * (w - e.peak_torque_speed_radps));
  const double full_load_slope = full_load > 0.0 ? -2.0 * k * (w - e.peak_torque_speed_radps) : 0.0;
  // Governor: the no-load (governed) speed runs from idle to high idle with the throttle; the fuel
  // fraction falls from 1 to 0 over the droop band below it.
  const double high_idle = e.rated_speed_radps * (1.0 + e.governor_droop);
  const double governed = e.idle_speed_radps + std::clamp(throttle, 0.0, 1.0) * (high_idle - e.idle_speed_radps);
  const double band = e.rated_speed_radps * e.governor_droop;
  const double fuel_raw = (governed - w) / band;
  const double fuel = std::clamp(fuel_raw, 0.0, 1.0);
  const double friction = e.friction_torque_Nm * speed_radps / e.rated_speed_radps;
  if (slope != nullptr) {
    double d = 0.0;
    if (!slipping) {
      d = fuel * full_load_slope;
      if (fuel_raw > 0.0 && fuel_raw < 1.0) d -= full_load / band;
    }
    *slope = d - e.friction_torque_Nm / e.rated_speed_radps;
  }
  return fuel * full_load - friction;
}

Driveline::Driveline(DrivelineSpec spec, double rear_over_front_radius)
    : spec_(std::move(spec)), rear_over_front_radius_(rear_over_front_radius) {
  check_driveline(spec_, "Driveline");  // the tractor file's rules (vehicle/tractor_spec_fields.h)
  state_.engine_speed_radps = spec_.engine.idle_speed_radps;
}

double Driveline::overall_ratio(int gear) const {
  if (gear > 0 && gear <= static_cast<int>(spec_.forward_ratios.size()))
    return spec_.forward_ratios[gear - 1] * spec_.final_drive_ratio;
  if (gear < 0 && -gear <= static_cast<int>(spec_.reverse_ratios.size()))
    return -spec_.reverse_ratios[-gear - 1] * spec_.final_drive_ratio;
  return 0.0;
}

void Driveline::step(const DrivelineControls& c, const PerWheel<WheelCoupling>& wheels, double dt,
                     PerWheel<double>& omega_out) {
  using Mat4 = Eigen::Matrix4d;
  using Vec4 = Eigen::Vector4d;
  const EngineSpec& e = spec_.engine;
  const double n = overall_ratio(c.gear);
  const bool in_gear = n != 0.0;
  // The front drive is taken off the gearbox output, so it couples the axles in neutral too (a
  // parked tractor with front drive engaged holds its front wheels with the rear brakes).
  const bool front_driven = spec_.front_drive_available && c.front_drive;

  // Generalised speeds q = (rear carrier, rear half-difference, front 1, front 2); wheel speeds
  // omega = G q. A locked differential drops the half-difference; front drive ties the front
  // carrier to the rear one by rho and leaves one front half-difference.
  Eigen::Matrix<double, 4, 4> g = Eigen::Matrix<double, 4, 4>::Zero();
  const bool locked = c.diff_lock;
  const Eigen::Index fl = row(Wheel::front_left), fr = row(Wheel::front_right);
  const Eigen::Index rl = row(Wheel::rear_left), rr = row(Wheel::rear_right);
  g(rl, 0) = 1.0;
  g(rr, 0) = 1.0;
  if (!locked) {
    g(rl, 1) = 1.0;
    g(rr, 1) = -1.0;
  }
  // rho: front carrier speed over rear, so that the front rim (omega R_front) runs front_lead times
  // faster than the rear (omega R_rear), R the free-rolling radii that slip is measured with:
  // omega_f R_f = rho q_0 R_f = front_lead (R_r / R_f) q_0 R_f = front_lead q_0 R_r.
  const double rho = front_driven ? spec_.front_lead * rear_over_front_radius_ : 0.0;
  if (front_driven) {
    g(fl, 0) = rho;
    g(fr, 0) = rho;
    g(fl, 2) = 1.0;
    g(fr, 2) = -1.0;
  } else {
    g(fl, 2) = 1.0;
    g(fr, 3) = 1.0;
  }

  Vec4 omega0;
  for (Wheel w : all_wheels) omega0[row(w)] = wheels[w].omega_radps;

  Mat4 m = Mat4::Zero();
  Mat4 d = Mat4::Zero();
  Vec4 q_force = Vec4::Zero();
  Vec4 q_momentum = Vec4::Zero();  // G^T J omega0
  for (Wheel w : all_wheels) {
    const auto gi = g.row(row(w));
    m += wheels[w].inertia_kg_m2 * gi.transpose() * gi;
    d += wheels[w].tyre_damping_Nms * gi.transpose() * gi;
    q_force += wheels[w].tyre_torque_Nm * gi.transpose();
    q_momentum += wheels[w].inertia_kg_m2 * omega0[row(w)] * gi.transpose();
  }
  // Coordinates that no wheel uses (locked differential, driven front's second slot) keep a unit
  // mass so that the system stays regular; they carry no force and stay at zero.
  for (int k = 0; k < 4; ++k)
    if (g.col(k).squaredNorm() == 0.0) m(k, k) = 1.0;
  // Speeds of the coordinates from the wheel speeds: the least-squares fit weighted by the wheel
  // inertias, q0 = (G^T J G)^-1 G^T J omega0. It is exact when the wheel speeds are consistent with
  // G (every step after the first with the same controls), and when they are not (the moment a
  // differential lock or the front drive engages) it keeps the wheels' angular momentum about
  // the coordinates: the engagement is a plastic impact, not a jump that ignores one axle's momentum.
  const Vec4 q0 = m.ldlt().solve(q_momentum);

  double engine_speed = state_.engine_speed_radps;
  if (in_gear) {
    engine_speed = n * q0[0];
    double slope = 0.0;
    const double te = engine_torque(e, c.throttle, engine_speed, &slope);
    m(0, 0) += e.inertia_kg_m2 * n * n;
    q_force[0] += spec_.efficiency * n * te;
    d(0, 0) += -spec_.efficiency * n * n * slope;  // the governor's slope, taken implicitly
    state_.engine_torque_Nm = te;
  } else {
    // Neutral: the engine runs on its own towards its governed speed (explicit; its time constant
    // J / |dT/dw| is about 0.1 s, a hundred steps).
    const double te = engine_torque(e, c.throttle, engine_speed);
    state_.engine_torque_Nm = te;
    state_.engine_speed_radps = std::max(0.0, engine_speed + dt * te / e.inertia_kg_m2);
  }

  // Brake capacities; only the rear wheels have brakes.
  PerWheel<double> capacity{};
  const BrakeSpec& b = spec_.brakes;
  const double pedal_left = std::clamp(std::max(c.brake_left, c.service_brake), 0.0, 1.0);
  const double pedal_right = std::clamp(std::max(c.brake_right, c.service_brake), 0.0, 1.0);
  capacity[Wheel::rear_left] = pedal_left * b.rear_brake_torque_max_Nm + (c.parking_brake ? b.parking_brake_torque_Nm : 0.0);
  capacity[Wheel::rear_right] = pedal_right * b.rear_brake_torque_max_Nm + (c.parking_brake ? b.parking_brake_torque_Nm : 0.0);

  // Active set over the brakes: a wheel either sticks (a damper of rate capacity / lock_speed,
  // so that the torque it needs stays below the capacity) or slides at full capacity against
  // its spin. Start from the state the wheel is in and switch until consistent.
  enum class Mode { none, stick, slide };
  PerWheel<Mode> mode{};
  PerWheel<double> sense{};
  for (Wheel w : all_wheels) {
    if (capacity[w] <= 0.0) continue;
    const double rate = capacity[w] / b.lock_speed_radps;
    if (std::abs(rate * omega0[row(w)]) <= capacity[w]) mode[w] = Mode::stick;
    else {
      mode[w] = Mode::slide;
      sense[w] = omega0[row(w)] > 0.0 ? 1.0 : -1.0;
    }
  }
  Vec4 q1 = q0;
  Vec4 omega1 = omega0;
  constexpr int kMaxSwitches = 8;  // four brakes, each may switch once each way
  for (int iter = 0; iter <= kMaxSwitches; ++iter) {
    Mat4 a = m + dt * d;
    Vec4 rhs = q_force;
    for (Wheel w : all_wheels) {
      const auto gi = g.row(row(w));
      if (mode[w] == Mode::stick) {
        const double rate = capacity[w] / b.lock_speed_radps;
        a += dt * rate * gi.transpose() * gi;
        rhs -= rate * omega0[row(w)] * gi.transpose();
      } else if (mode[w] == Mode::slide) {
        rhs -= capacity[w] * sense[w] * gi.transpose();
      }
    }
    // Backward Euler, linearised: (M + dt D) (q1 - q0) = dt Q(q0).
    q1 = q0 + a.ldlt().solve(dt * rhs);
    omega1 = g * q1;
    bool changed = false;
    for (Wheel w : all_wheels) {
      const double rate = capacity[w] / b.lock_speed_radps;
      if (mode[w] == Mode::stick && std::abs(rate * omega1[row(w)]) > capacity[w] * (1.0 + 1e-12)) {
        mode[w] = Mode::slide;
        sense[w] = omega1[row(w)] > 0.0 ? 1.0 : -1.0;
        changed = true;
      } else if (mode[w] == Mode::slide && omega1[row(w)] * sense[w] < 0.0) {
        mode[w] = Mode::stick;
        changed = true;
      }
    }
    if (!changed) break;
  }
  for (Wheel w : all_wheels) {
    omega_out[w] = omega1[row(w)];
    const double rate = capacity[w] / b.lock_speed_radps;
    state_.brake_torque_Nm[w] =
        mode[w] == Mode::stick ? -rate * omega1[row(w)] : (mode[w] == Mode::slide ? -capacity[w] * sense[w] : 0.0);
    // What the transmission passed to the wheel over the step: its spin equation
    // J (w1 - w0) / dt = T_drive + T_tyre - D_tyre (w1 - w0) + T_brake, solved for T_drive.
    const double dw = omega1[row(w)] - omega0[row(w)];
    state_.drive_torque_Nm[w] = wheels[w].inertia_kg_m2 * dw / dt - wheels[w].tyre_torque_Nm +
                                wheels[w].tyre_damping_Nms * dw - state_.brake_torque_Nm[w];
  }
  if (in_gear) state_.engine_speed_radps = std::abs(n * q1[0]);
}

}  // namespace offroad::vehicle
