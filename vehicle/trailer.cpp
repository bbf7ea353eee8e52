#include "vehicle/trailer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string_view>

#include "tyre/model_registry.h"
#include "vehicle/ode_eigen.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/trailer_spec_fields.h"

namespace offroad::vehicle {

namespace {

const TrailerSpec& checked(const TrailerSpec& spec, const tyre::TyreSpec& tyre) {
  tyre::check_fields(kTrailerSpecFields, spec, "Trailer");
  tyre::check_fields(tyre::kTyreSpecFields, tyre, "Trailer: tyre");
  return spec;
}

// The wheel whose forces stand for a trailer wheel in WheelGround (its events go to the trailer's
// own log, where the number is converted back by trailer_event_wheel).
Wheel ground_wheel(TrailerWheel w) { return static_cast<Wheel>(event_number(w)); }

}  // namespace

MassProperties loaded_mass(const TrailerSpec& s) {
  MassProperties empty, payload;
  empty.mass_kg = s.empty_mass_kg;
  empty.cg = Eigen::Vector3d(s.empty_cg_ahead_of_axle_m, 0.0, s.empty_cg_height_m);
  empty.inertia = Eigen::Vector3d(s.empty_roll_inertia_kg_m2, s.empty_pitch_inertia_kg_m2, s.empty_yaw_inertia_kg_m2).asDiagonal();
  payload.mass_kg = s.payload_mass_kg;
  payload.cg = Eigen::Vector3d(s.payload_cg_ahead_of_axle_m, 0.0, s.payload_cg_height_m);
  // A uniform box a x b x c about its centre: m/12 (b^2 + c^2), m/12 (a^2 + c^2), m/12 (a^2 + b^2).
  const double a2 = s.payload_length_m * s.payload_length_m, b2 = s.payload_width_m * s.payload_width_m,
               c2 = s.payload_height_m * s.payload_height_m;
  payload.inertia = (s.payload_mass_kg / 12.0) * Eigen::Vector3d(b2 + c2, a2 + c2, a2 + b2).asDiagonal().toDenseMatrix();
  return combined(empty, payload);
}

double static_hitch_load_N(const TrailerSpec& spec, double g) {
  const MassProperties m = loaded_mass(spec);
  return m.mass_kg * g * m.cg.x() / spec.drawbar_length_m;
}

Trailer::Trailer(sim::World& world, const sim::Terrain& terrain, const TrailerSpec& spec, const tyre::TyreSpec& tyre,
                 const Tractor& tractor, TyreMapCache* maps)
    : world_(world), terrain_(terrain), spec_(checked(spec, tyre)), mass_(loaded_mass(spec)), events_(1024) {
  const double g = world.gravity().norm();
  const double l = spec.drawbar_length_m;
  // The trailer's moment balance about the hitch eye and the axle, on level ground at rest: the
  // ground carries m g (l - c) / l on the axle, the hitch m g c / l.
  static_hitch_load_ = vehicle::static_hitch_load_N(spec, g);
  static_wheel_load_ = 0.5 * (mass_.mass_kg * g - static_hitch_load_);
  const int soils = static_cast<int>(terrain.soils().size());

  const tyre::ModelInfo& info = tyre_model_of(spec.axle);
  const double w_static = static_wheel_load_;
  const double rolling_radius = free_rolling_radius_m(info, tyre, w_static);
  const bool map = uses_tyre_map(spec.axle);
  direct_models_.resize(static_cast<std::size_t>(soils));
  maps_.resize(direct_models_.size());
  for (int s = 0; s < soils; ++s) {
    const auto k = static_cast<std::size_t>(s);
    const tyre::Soil& soil = terrain.soils()[k];
    direct_models_[k] = info.make(tyre, soil);
    if (map) {
      TyreMapGrid grid;
      grid.load_max_N = 4.0 * w_static;  // as the tractor's wheels
      maps_[k] = maps != nullptr ? maps->get(info, tyre, soil, grid) : std::make_shared<const TyreMap>(*direct_models_[k], grid);
    }
  }

  // The wheels, built as the tractor's (wheel_soils, vehicle/wheel_ground.h) for the trailer's static load.
  const Eigen::Vector3d hitch = tractor.hitch_world();
  const sim::GroundPoint home_ground = terrain.query(hitch.x(), hitch.y());
  double ride_height = tyre.unloaded_radius_m;
  for (TrailerWheel tw : all_trailer_wheels) {
    std::vector<WheelSoil> ws = wheel_soils(direct_models_, maps_, terrain, tyre, w_static, rolling_radius, events_,
                                            event_number(tw));
    const WheelSoil& home = ws[static_cast<std::size_t>(home_ground.soil)];
    // The low-speed regularisation is that of the tractor that pulls it (one set per run).
    const WheelGroundParams p = wheel_ground_params(ground_wheel(tw), tyre, rolling_radius, w_static, home,
                                                    spec.axle.tyre_vertical_damping_ratio, tractor.spec().low_speed, g);
    ride_height = tyre.unloaded_radius_m - home.vertical.deflection_m(w_static);
    wheels_[index(tw)] = std::make_unique<WheelGround>(p, std::move(ws));
    omega_[index(tw)] = tractor.forward_speed_mps() / rolling_radius;
  }

  const double half_track = 0.5 * spec.axle.track_m;
  wheel_local_[index(TrailerWheel::left)] = Eigen::Vector3d(0.0, half_track, ride_height) - mass_.cg;
  wheel_local_[index(TrailerWheel::right)] = Eigen::Vector3d(0.0, -half_track, ride_height) - mass_.cg;
  eye_local_ = Eigen::Vector3d(l, 0.0, spec.hitch_eye_height_m) - mass_.cg;

  body_ = dBodyCreate(world.id());
  set_body_mass(body_, mass_.mass_kg, mass_.inertia, "Trailer");
  start_pose(tractor);

  tractor_chassis_ = tractor.chassis_body();
  hitch_ = dJointCreateBall(world.id(), nullptr);
  dJointAttach(hitch_, body_, tractor_chassis_);  // body 1 the trailer: the feedback's f1 acts on it
  dJointSetBallAnchor(hitch_, hitch.x(), hitch.y(), hitch.z());
  dJointSetFeedback(hitch_, &feedback_);
}

// The start: in line behind the tractor, the hitch eye on the tractor's hitch point, the axle's
// wheel centres at their ride height for the static load above the ground under them, the body
// pitched (about its y, in the ground plane under the axle) as those two points require; found by
// a fixed-point iteration on the ground point under the axle (exact on a plane in 2-3 passes).
// The static wheel loads are the level-ground moment balance; the tractor takes the hitch load
// from the first step and settles under it.
void Trailer::start_pose(const Tractor& tractor) {
  const Eigen::Vector3d hitch = tractor.hitch_world();
  const Eigen::Vector3d x = tractor.rotation().col(0);
  Eigen::Vector3d heading(x.x(), x.y(), 0.0);
  heading.normalize();
  const double l = spec_.drawbar_length_m;
  const double ride = wheel_local_[0].z() + mass_.cg.z();
  const double d = spec_.hitch_eye_height_m - ride;  // eye above the axle centre, trailer level
  const double r = std::hypot(l, d), phi = std::atan2(d, l);
  Eigen::Vector2d under_axle(hitch.x() - l * heading.x(), hitch.y() - l * heading.y());
  Eigen::Vector3d ground, n, ex;
  double theta = 0.0;
  for (int pass = 0; pass < 8; ++pass) {
    const sim::GroundPoint gp = terrain_.query(under_axle.x(), under_axle.y());
    ground = Eigen::Vector3d(under_axle.x(), under_axle.y(), gp.height_m);
    n = gp.normal_world;
    ex = (heading - heading.dot(n) * n).normalized();
    const double up = n.dot(hitch - ground);
    theta = std::asin(std::clamp((up - ride) / r, -1.0, 1.0)) - phi;
    const double along = l * std::cos(theta) - d * std::sin(theta);
    const Eigen::Vector3d next = hitch - along * ex - up * n;
    under_axle = Eigen::Vector2d(next.x(), next.y());
  }
  const Eigen::Vector3d ey = n.cross(ex);
  Eigen::Matrix3d rot;
  rot.col(0) = std::cos(theta) * ex + std::sin(theta) * n;
  rot.col(1) = ey;
  rot.col(2) = -std::sin(theta) * ex + std::cos(theta) * n;
  // The trailer frame's origin: the axle centre (0, 0, ride) sits at `ride` above the ground point.
  const Eigen::Vector3d origin = ground + ride * n - ride * rot.col(2);
  const Eigen::Vector3d cg = origin + rot * mass_.cg;
  set_body_pose(body_, cg, rot);
  const Eigen::Vector3d v = tractor.velocity();
  dBodySetLinearVel(body_, v.x(), v.y(), v.z());
}

Trailer::~Trailer() {
  if (hitch_ != nullptr) dJointDestroy(hitch_);
  if (body_ != nullptr) dBodyDestroy(body_);
}

void Trailer::apply_forces(double brake) {
  const double dt = world_.step_s();
  const double t = world_.time_s();
  const double capacity = std::clamp(brake, 0.0, 1.0) * spec_.brake_torque_max_Nm;
  const double rate = capacity / spec_.brake_lock_speed_radps;
  for (TrailerWheel tw : all_trailer_wheels) {
    const std::size_t k = index(tw);
    WheelGround& w = *wheels_[k];
    const Eigen::Vector3d& lp = wheel_local_[k];
    dVector3 centre, axle_dir, v;
    dBodyGetRelPointPos(body_, lp.x(), lp.y(), lp.z(), centre);
    dBodyVectorToWorld(body_, 0.0, 1.0, 0.0, axle_dir);
    const sim::GroundPoint ground = terrain_.query(centre[0], centre[1]);
    const ContactGeometry geom = contact_geometry(vec(centre), vec(axle_dir), w.params().unloaded_radius_m, ground);
    Eigen::Vector3d v_contact = Eigen::Vector3d::Zero();
    if (geom.in_contact) {
      dBodyGetPointVel(body_, geom.point_world.x(), geom.point_world.y(), geom.point_world.z(), v);
      v_contact = vec(v);
    }
    const WheelForces& f = w.evaluate(geom, v_contact, omega_[k], t, dt, events_);

    // Spin, backward Euler linearised in the tyre torque (rate D): (J + dt D)(w1 - w0) = dt (T + T_b).
    // The brake is Coulomb friction: it sticks as a stiff damper of rate C / lock_speed while that
    // needs no more than the capacity C, else it slides at C against the spin (as the tractor's,
    // vehicle/driveline.cpp).
    const double j = spec_.axle.wheel_inertia_kg_m2;
    const double w0 = omega_[k];
    const double a = j + dt * f.tyre_damping_Nms;
    double w1 = w0 + dt * f.tyre_torque_Nm / a;
    double tb = 0.0;
    if (capacity > 0.0) {
      const double stick = (a * w0 + dt * f.tyre_torque_Nm) / (a + dt * rate);
      if (std::abs(rate * stick) <= capacity) {
        w1 = stick;
        tb = -rate * stick;
      } else {
        const double sense = stick > 0.0 ? 1.0 : -1.0;
        w1 = w0 + dt * (f.tyre_torque_Nm - capacity * sense) / a;
        tb = -capacity * sense;
        if (w1 * sense < 0.0) {  // the slide would reverse the spin: the brake holds it instead
          w1 = stick;
          tb = -rate * stick;
        }
      }
    }
    brake_torque_[k] = tb;
    w.advance(w1, dt);
    const double spin_accel = (w1 - w0) / dt;
    omega_[k] = w1;
    if (!w.in_contact()) {
      const double tq = -j * spin_accel;
      dBodyAddTorque(body_, tq * axle_dir[0], tq * axle_dir[1], tq * axle_dir[2]);
      continue;
    }
    const ContactGeometry& gm = w.geometry();
    const Eigen::Vector3d force = sim::tyre_to_world(gm.frame, w.forces().force_tyre_frame);
    dBodyAddForceAtPos(body_, force.x(), force.y(), force.z(), gm.point_world.x(), gm.point_world.y(), gm.point_world.z());
    const Eigen::Vector3d torque = w.forces().mz_Nm * gm.frame.z_world - j * spin_accel * gm.frame.y_world;
    dBodyAddTorque(body_, torque.x(), torque.y(), torque.z());
  }
}

bool Trailer::finish_step() {
  if (stopped_) return false;
  const double t = world_.time_s();
  const Eigen::Vector3d p = position(), v = velocity(), w = vec(dBodyGetAngularVel(body_));
  static constexpr std::string_view kNames[3] = {"trailer position", "trailer velocity", "trailer angular velocity"};
  const Eigen::Vector3d* values[3] = {&p, &v, &w};
  for (int q = 0; q < 3; ++q)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite((*values[q])[k])) {
        events_.record({sim::EventKind::numerical_trouble, -1, t, (*values[q])[k], kNames[q]});
        stopped_ = true;
        return false;
      }
  for (TrailerWheel tw : all_trailer_wheels)
    if (!std::isfinite(omega_[index(tw)])) {
      events_.record({sim::EventKind::numerical_trouble, event_number(tw), t, omega_[index(tw)], "trailer wheel speed"});
      stopped_ = true;
      return false;
    }
  const Eigen::Vector3d n = terrain_.query(p.x(), p.y()).normal_world;
  const double tilt = std::acos(std::clamp(rotation().col(2).dot(n), -1.0, 1.0));
  if (tilt > Tractor::kRolloverTiltRad) {
    events_.record({sim::EventKind::rollover, -1, t, tilt, "trailer tilt"});
    stopped_ = true;
    return false;
  }
  return true;
}

Eigen::Vector3d Trailer::hitch_force_world() const { return vec(feedback_.f1); }

double Trailer::heading_rad() const {
  const Eigen::Vector3d x = rotation().col(0);
  return std::atan2(x.y(), x.x());
}

double Trailer::articulation_angle_rad() const {
  const Eigen::Vector3d x = rotation_of(tractor_chassis_).col(0);
  const double tractor_heading = std::atan2(x.y(), x.x());
  double a = tractor_heading - heading_rad();
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

Eigen::Vector3d Trailer::position() const { return vec(dBodyGetPosition(body_)); }
Eigen::Vector3d Trailer::velocity() const { return vec(dBodyGetLinearVel(body_)); }

Eigen::Matrix3d Trailer::rotation() const { return rotation_of(body_); }

Eigen::Vector3d Trailer::axle_centre_world() const {
  const Eigen::Vector3d a = 0.5 * (wheel_local_[0] + wheel_local_[1]);
  dVector3 p;
  dBodyGetRelPointPos(body_, a.x(), a.y(), a.z(), p);
  return vec(p);
}

}  // namespace offroad::vehicle
