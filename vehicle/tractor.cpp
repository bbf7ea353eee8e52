#include "vehicle/tractor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "tyre/model_registry.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/tractor_spec_fields.h"

namespace offroad::vehicle {

namespace {

Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// Parallel-axis term: inertia of a point mass m at offset d about the origin.
Eigen::Matrix3d point_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

void set_body_pose(dBodyID body, const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
  dBodySetPosition(body, p.x(), p.y(), p.z());
  dBodySetRotation(body, m);
}

void set_body_mass(dBodyID body, double mass, const Eigen::Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  if (!(eig.eigenvalues().minCoeff() > 0.0))
    throw std::invalid_argument("Tractor: the inertias leave a body with a non-positive principal inertia");
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2),
                     inertia(1, 2));
  dBodySetMass(body, &m);
}

// The spec and its tyres within their files' rules (one copy of each rule: the field lists), checked
// before any member that depends on them is made.
const TractorSpec& checked(const TractorSpec& spec, const tyre::TyreSpec& front_tyre, const tyre::TyreSpec& rear_tyre) {
  tyre::check_fields(kTractorSpecFields, spec, "Tractor");
  tyre::check_fields(tyre::kTyreSpecFields, front_tyre, "Tractor: front tyre");
  tyre::check_fields(tyre::kTyreSpecFields, rear_tyre, "Tractor: rear tyre");
  return spec;
}

}  // namespace

const tyre::ModelInfo& default_tyre_model() {
  const tyre::ModelInfo* spoke = tyre::find_model("spoke");
  return spoke != nullptr ? *spoke : *tyre::find_model("extended");
}

const tyre::ModelInfo& tyre_model_of(const AxleSpec& axle) {
  return axle.tyre_model != nullptr ? *axle.tyre_model : default_tyre_model();
}

Tractor::Tractor(sim::World& world, const sim::Terrain& terrain, const TractorSpec& spec,
                 const tyre::TyreSpec& front_tyre, const tyre::TyreSpec& rear_tyre, const Placement& placement)
    : world_(world),
      terrain_(terrain),
      spec_(checked(spec, front_tyre, rear_tyre)),
      driveline_(spec.driveline),  // its radius ratio is set once the tyres' free-rolling radii are known
      steering_(spec.steering),
      events_(4096) {
  const double g = world.gravity().norm();
  const double big_l = spec.wheelbase_m;
  const double b = spec.cg_ahead_of_rear_axle_m;
  soil_count_ = static_cast<int>(terrain.soils().size());
  for (const sim::SoilZone& z : terrain.zones().zones())
    if (z.soil >= soil_count_) throw std::invalid_argument("Tractor: soil zone '" + z.name + "' names a soil the terrain lacks");
  if (terrain.zones().default_soil() >= soil_count_) throw std::invalid_argument("Tractor: default soil index out of range");

  // Static wheel loads on level ground: the axle split of the centre of mass.
  const double front_axle_load = spec.mass_kg * g * b / big_l;
  const double rear_axle_load = spec.mass_kg * g * (big_l - b) / big_l;
  static_load_ = {0.5 * front_axle_load, 0.5 * front_axle_load, 0.5 * rear_axle_load, 0.5 * rear_axle_load};

  // Tyre models per axle and soil; slow ones tabulated.
  const AxleSpec* axles[2] = {&spec.front, &spec.rear};
  const tyre::TyreSpec* tyres[2] = {&front_tyre, &rear_tyre};
  direct_models_.resize(static_cast<std::size_t>(2 * soil_count_));
  maps_.resize(direct_models_.size());
  std::array<double, 2> free_rolling_radius{};  // per axle: the reference of the wheels' slip
  for (int a = 0; a < 2; ++a) {
    const tyre::ModelInfo* info = &tyre_model_of(*axles[a]);
    free_rolling_radius[static_cast<std::size_t>(a)] = free_rolling_radius_m(*info, *tyres[a], static_load_[a == 0 ? 0 : 2]);
    if (a == 1) driveline_ = Driveline(spec.driveline, free_rolling_radius[1] / free_rolling_radius[0]);
    const bool map = axles[a]->tyre_map == TyreMapMode::on || (axles[a]->tyre_map == TyreMapMode::automatic && info->slow);
    for (int s = 0; s < soil_count_; ++s) {
      const std::size_t k = static_cast<std::size_t>(a * soil_count_ + s);
      direct_models_[k] = info->make(*tyres[a], terrain.soils()[static_cast<std::size_t>(s)]);
      if (map) {
        TyreMapGrid grid;
        grid.load_max_N = 4.0 * static_load_[a == 0 ? 0 : 2];
        // Shared with every other tractor of the process that has the same tyre, soil and grid
        // (the cases of a sweep): the map is built once.
        maps_[k] = shared_tyre_map(*info, *tyres[a], terrain.soils()[static_cast<std::size_t>(s)], grid);
      }
    }
  }

  // Wheels.
  const sim::GroundPoint origin_ground = terrain.query(placement.x_m, placement.y_m);
  std::array<double, 4> ride_height{};
  for (int i = 0; i < 4; ++i) {
    const int a = i < 2 ? 0 : 1;
    const AxleSpec& ax = *axles[a];
    const tyre::TyreSpec& ts = *tyres[a];
    // The carcass's vertical stiffness for the models that have none of their own (the strip
    // models; the spoke models' own deflection wins in the table): the tyre file's.
    const double k_tyre = ts.rated_load_N / ts.deflection_m;
    const double w_static = static_load_[static_cast<std::size_t>(i)];
    const double quarter_mass = w_static / g;
    std::vector<WheelSoil> soils(static_cast<std::size_t>(soil_count_));
    for (int s = 0; s < soil_count_; ++s) {
      const std::size_t k = static_cast<std::size_t>(a * soil_count_ + s);
      WheelSoil& ws = soils[static_cast<std::size_t>(s)];
      ws.model = maps_[k] ? maps_[k].get() : direct_models_[k].get();
      ws.soil = &terrain.soils()[static_cast<std::size_t>(s)];
      ws.vertical = VerticalLoadTable(*direct_models_[k], *ws.soil, ts.contact_width_m, ts.contact_length_m,
                                      k_tyre, 6.0 * w_static);
      // A soil that cannot carry the loads the wheel may see (4 x static, the tyre map's range):
      // beyond the table's end the last segment continues. Reported with the load it stops at.
      if (ws.vertical.carried_load_N() < 4.0 * w_static)
        events_.record({sim::EventKind::solver_warning, i, 0.0, ws.vertical.carried_load_N(),
                        "tyre model carries less than 4 x the static load on this soil"});
      // dFx/ds in the vehicle's slip, at its zero: the model's slope at the free-rolling slip s0,
      // times ds_model/ds = R_e/R there.
      const double r_ratio = free_rolling_radius[static_cast<std::size_t>(a)] / ts.unloaded_radius_m;
      ws.slip_stiffness_N = slip_stiffness_N(*direct_models_[k], w_static, 1.0 - r_ratio) * r_ratio;
      ws.cornering_stiffness_N_per_rad = cornering_stiffness_N_per_rad(*direct_models_[k], w_static);
    }
    WheelGroundParams p;
    p.index = i;
    p.unloaded_radius_m = ts.unloaded_radius_m;
    p.rolling_radius_m = free_rolling_radius[static_cast<std::size_t>(a)];
    p.static_load_N = w_static;
    // Damping against the vertical spring the wheel stands on at its start (tyre and soil in series).
    const double k_vertical = soils[static_cast<std::size_t>(origin_ground.soil)].vertical.stiffness_N_per_m(w_static);
    p.vertical_damping_N_s_per_m = 2.0 * ax.tyre_vertical_damping_ratio * std::sqrt(k_vertical * quarter_mass);
    p.transient.longitudinal_relaxation_length_m = ts.longitudinal_relaxation_length_m;
    p.transient.lateral_relaxation_length_m = ts.relaxation_length_m;
    const WheelSoil& home = soils[static_cast<std::size_t>(origin_ground.soil)];
    p.deflection_damping_ratio = spec.low_speed.deflection_damping_ratio;
    p.deflection_damping_fade_speed_mps = spec.low_speed.deflection_damping_fade_speed_mps;
    p.rolling_resistance_hold_speed_mps = spec.low_speed.rolling_resistance_hold_speed_mps;
    ride_height[static_cast<std::size_t>(i)] = ts.unloaded_radius_m - home.vertical.deflection_m(w_static);
    inertia_[static_cast<std::size_t>(i)] = ax.wheel_inertia_kg_m2;
    omega_[static_cast<std::size_t>(i)] = placement.forward_speed_mps / p.rolling_radius_m;
    wheels_[static_cast<std::size_t>(i)] = std::make_unique<WheelGround>(p, std::move(soils));
  }

  // Vehicle frame in the world: on the ground at the placement, z along the ground normal, x the
  // heading projected into the ground plane.
  const Eigen::Vector3d n = origin_ground.normal_world;
  const Eigen::Vector3d heading(std::cos(placement.heading_rad), std::sin(placement.heading_rad), 0.0);
  const Eigen::Vector3d ex = (heading - heading.dot(n) * n).normalized();
  Eigen::Matrix3d r;
  r.col(0) = ex;
  r.col(1) = n.cross(ex);
  r.col(2) = n;
  const Eigen::Vector3d origin(placement.x_m, placement.y_m, origin_ground.height_m);
  auto to_world = [&](const Eigen::Vector3d& p_vehicle) -> Eigen::Vector3d { return origin + r * p_vehicle; };

  // Masses: the front axle at its wheel-centre height, the chassis the rest.
  const double m_axle = spec.front_axle.mass_kg;
  mass_chassis_ = spec.mass_kg - m_axle;
  const Eigen::Vector3d cg(b, 0.0, spec.cg_height_m);
  axle_cg_vehicle_ = Eigen::Vector3d(big_l, 0.0, ride_height[0]);
  chassis_cg_vehicle_ = (spec.mass_kg * cg - m_axle * axle_cg_vehicle_) / mass_chassis_;
  const Eigen::Matrix3d i_total =
      Eigen::Vector3d(spec.roll_inertia_kg_m2, spec.pitch_inertia_kg_m2, spec.yaw_inertia_kg_m2).asDiagonal();
  const Eigen::Matrix3d i_axle = Eigen::Vector3d(spec.front_axle.roll_inertia_kg_m2, spec.front_axle.pitch_inertia_kg_m2,
                                                 spec.front_axle.yaw_inertia_kg_m2).asDiagonal();
  // Chassis inertia about its own centre, so that the two bodies together have the spec's inertia.
  const Eigen::Matrix3d i_chassis = i_total - (i_axle + point_inertia(m_axle, axle_cg_vehicle_ - cg)) -
                                    point_inertia(mass_chassis_, chassis_cg_vehicle_ - cg);

  chassis_ = dBodyCreate(world.id());
  axle_ = dBodyCreate(world.id());
  set_body_mass(chassis_, mass_chassis_, i_chassis);
  set_body_mass(axle_, m_axle, i_axle);
  set_body_pose(chassis_, to_world(chassis_cg_vehicle_), r);
  set_body_pose(axle_, to_world(axle_cg_vehicle_), r);
  const Eigen::Vector3d v0 = placement.forward_speed_mps * ex;
  dBodySetLinearVel(chassis_, v0.x(), v0.y(), v0.z());
  dBodySetLinearVel(axle_, v0.x(), v0.y(), v0.z());

  pivot_ = dJointCreateHinge(world.id(), nullptr);
  dJointAttach(pivot_, chassis_, axle_);
  const Eigen::Vector3d pivot = to_world(Eigen::Vector3d(big_l, 0.0, spec.front_axle.pivot_height_m));
  dJointSetHingeAnchor(pivot_, pivot.x(), pivot.y(), pivot.z());
  dJointSetHingeAxis(pivot_, ex.x(), ex.y(), ex.z());
  dJointSetHingeParam(pivot_, dParamLoStop, -spec.front_axle.oscillation_stop_rad);
  dJointSetHingeParam(pivot_, dParamHiStop, spec.front_axle.oscillation_stop_rad);
  dJointSetHingeParam(pivot_, dParamBounce, 0.0);

  const double tf = 0.5 * spec.front.track_m, tr = 0.5 * spec.rear.track_m;
  wheel_local_[0] = Eigen::Vector3d(big_l, tf, ride_height[0]) - axle_cg_vehicle_;
  wheel_local_[1] = Eigen::Vector3d(big_l, -tf, ride_height[1]) - axle_cg_vehicle_;
  wheel_local_[2] = Eigen::Vector3d(0.0, tr, ride_height[2]) - chassis_cg_vehicle_;
  wheel_local_[3] = Eigen::Vector3d(0.0, -tr, ride_height[3]) - chassis_cg_vehicle_;
  hitch_local_ = Eigen::Vector3d(spec.hitch_x_m, 0.0, spec.hitch_height_m) - chassis_cg_vehicle_;
  for (int i = 0; i < 4; ++i) coupling_[static_cast<std::size_t>(i)].inertia_kg_m2 = inertia_[static_cast<std::size_t>(i)];

  start_in_static_equilibrium(origin, r, placement.forward_speed_mps == 0.0);
}

// The static start (docs/models.md section 11, "Rest and static start"). The bodies stand in the
// design pose: chassis parallel to the ground plane at the placement, wheel centres at their
// flat-ground static ride heights. On a slope that is not an equilibrium: the loads shift
// between the wheels, the tyres deflect and sink by other amounts, and the tread springs must
// carry the slope's pull; left so, the tractor drops onto the slope and slides by the spring
// deflections in the first second (issue 9). This moves it into the equilibrium before t = 0,
// alternating two steps until the loads stop changing:
//  1. Wheel loads: the statics of the two bodies with the ground forces at the contact points of
//     the present pose (on a cambered wheel the contact lies off the wheel centre) and gravity at
//     the centres of mass. Seven unknowns, the four normal loads, the lateral force of each axle
//     and the rear axle's longitudinal force; seven equations, the whole tractor's force and
//     moment and the oscillating axle's hinge (no moment about its axis). The rear wheels (the
//     braked ones) share the longitudinal force equally, the free front wheels carry none; an
//     axle's lateral force is shared in proportion to the loads.
//  2. Pose: each wheel's penetration (tyre deflection plus sinkage) for its load on the soil below
//     it, from its own load table, and the chassis heave, pitch and roll and the axle's roll that
//     put every wheel there against the ground below it (Gauss-Newton on the exact geometry; the
//     in-plane position and heading stay the placement's).
// Then, at rest, the tread deflections that make each tyre push with its forces of step 1 (the
// spring pre-loaded with the slope's pull). Moving, the treads start undeflected (rolling
// freely), as before. A load that comes out negative (beyond the tipping point) is taken as zero:
// the tractor then tips.
void Tractor::start_in_static_equilibrium(const Eigen::Vector3d& origin, const Eigen::Matrix3d& r, bool at_rest) {
  const TractorSpec& s = spec_;
  const double m = s.mass_kg, m_a = s.front_axle.mass_kg;
  const double big_l = s.wheelbase_m, tf = s.front.track_m, tr = s.rear.track_m;
  const Eigen::Vector3d gravity = world_.gravity();
  const Eigen::Vector3d pivot(big_l, 0.0, s.front_axle.pivot_height_m);  // vehicle frame

  double heave = 0.0, roll = 0.0, pitch = 0.0, axle_roll = 0.0;
  auto rotation_of = [](const Eigen::Vector3d& w) -> Eigen::Matrix3d {
    const double angle = w.norm();
    return angle > 0.0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  };
  auto chassis_rotation = [&] { return Eigen::Matrix3d(r * rotation_of(Eigen::Vector3d(roll, pitch, 0.0))); };
  auto axle_rotation = [&] { return Eigen::Matrix3d(chassis_rotation() * rotation_of(Eigen::Vector3d(axle_roll, 0.0, 0.0))); };
  // World position of a vehicle-frame point of the chassis (axle = false) or of the front axle:
  // turned by roll and pitch about the origin and raised by the heave along the normal there; the
  // axle's points also turned by its roll about the hinge.
  auto to_world = [&](const Eigen::Vector3d& p, bool axle) -> Eigen::Vector3d {
    const Eigen::Vector3d q = axle ? Eigen::Vector3d(pivot + rotation_of(Eigen::Vector3d(axle_roll, 0.0, 0.0)) * (p - pivot)) : p;
    return origin + r * (rotation_of(Eigen::Vector3d(roll, pitch, 0.0)) * q + Eigen::Vector3d(0.0, 0.0, heave));
  };
  std::array<ContactGeometry, 4> geom;
  std::array<int, 4> soil{};
  auto update_geometry = [&] {
    for (int i = 0; i < 4; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const bool front = i < 2;
      const Eigen::Vector3d centre = to_world((front ? axle_cg_vehicle_ : chassis_cg_vehicle_) + wheel_local_[k], front);
      const Eigen::Vector3d axle_dir = (front ? axle_rotation() : chassis_rotation()).col(1);
      const sim::GroundPoint ground = terrain_.query(centre.x(), centre.y());
      geom[k] = contact_geometry(centre, axle_dir, wheels_[k]->params().unloaded_radius_m, ground);
      soil[k] = ground.soil;
    }
  };

  std::array<double, 4> load = static_load_, fx{}, fy{};
  constexpr double kLoadTolerance = 1e-6;  // N: far below anything a tyre model resolves
  constexpr double kPenetrationTolerance = 1e-9;  // m: far below any tyre deflection
  constexpr int kMaxIterations = 20;  // both steps are nearly linear: 3-5 iterations suffice
  bool converged = false;
  for (int outer = 0; outer < kMaxIterations && !converged; ++outer) {
    // 1. Loads at the present contact points. Column j: what a unit of unknown j gives to the
    // whole tractor's force (rows 0-2) and moment about the origin (3-5), and to the axle's moment
    // about its hinge (6).
    update_geometry();
    const Eigen::Vector3d hinge_axis = chassis_rotation().col(0);
    const Eigen::Vector3d pivot_world = to_world(pivot, false);
    Eigen::Matrix<double, 7, 7> a = Eigen::Matrix<double, 7, 7>::Zero();
    auto add = [&](int column, int wheel, const Eigen::Vector3d& force) {
      const Eigen::Vector3d& p = geom[static_cast<std::size_t>(wheel)].point_world;
      a.block<3, 1>(0, column) += force;
      a.block<3, 1>(3, column) += (p - origin).cross(force);
      if (wheel < 2) a(6, column) += (p - pivot_world).cross(force).dot(hinge_axis);
    };
    for (int i = 0; i < 4; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const sim::ContactFrame& f = geom[k].frame;
      const double pair = i < 2 ? load[0] + load[1] : load[2] + load[3];
      add(i, i, f.z_world);
      add(i < 2 ? 4 : 5, i, (pair > 0.0 ? load[k] / pair : 0.5) * f.y_world);
      if (i >= 2) add(6, i, 0.5 * f.x_world);
    }
    const Eigen::Vector3d cg_chassis = to_world(chassis_cg_vehicle_, false);
    const Eigen::Vector3d cg_axle = to_world(axle_cg_vehicle_, true);
    Eigen::Matrix<double, 7, 1> rhs;
    rhs.segment<3>(0) = -m * gravity;
    rhs.segment<3>(3) = -((cg_chassis - origin).cross(mass_chassis_ * gravity) + (cg_axle - origin).cross(m_a * gravity));
    rhs(6) = -(cg_axle - pivot_world).cross(m_a * gravity).dot(hinge_axis);
    const Eigen::Matrix<double, 7, 1> q = a.fullPivLu().solve(rhs);
    double change = 0.0;
    std::array<double, 4> next{};
    for (int i = 0; i < 4; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      next[k] = std::max(q(i), 0.0);
      change = std::max(change, std::abs(next[k] - load[k]));
    }
    for (int i = 0; i < 4; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      const double pair = i < 2 ? load[0] + load[1] : load[2] + load[3];
      fy[k] = q(i < 2 ? 4 : 5) * (pair > 0.0 ? load[k] / pair : 0.5);
      fx[k] = i < 2 ? 0.0 : 0.5 * q(6);
    }
    load = next;

    // 2. Pose for these loads. A chassis point (x, y) rises by heave + roll y - pitch x, an axle
    // point also by axle_roll y (linear in the small angles; iterated on the exact geometry).
    for (int inner = 0; inner < kMaxIterations; ++inner) {
      update_geometry();
      std::array<double, 4> up{};  // how far each wheel centre must rise along the normal
      double worst = 0.0;
      for (int i = 0; i < 4; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const double excess = geom[k].penetration_m - wheels_[k]->soil(soil[k]).vertical.deflection_m(load[k]);
        const double along_normal = geom[k].frame.z_world.dot(r.col(2));
        up[k] = excess / std::max(along_normal, 0.1);
        worst = std::max(worst, std::abs(excess));
      }
      if (worst < kPenetrationTolerance) break;
      const double d_heave = 0.5 * (up[2] + up[3]);
      const double d_roll = (up[2] - up[3]) / tr;
      heave += d_heave;
      roll += d_roll;
      pitch += (d_heave - 0.5 * (up[0] + up[1])) / big_l;
      axle_roll += (up[0] - up[1]) / tf - d_roll;
    }
    converged = change < kLoadTolerance;
  }
  // Reported, and the run goes on from the last iterate (it then settles dynamically).
  if (!converged)
    events_.record({sim::EventKind::solver_warning, -1, 0.0, static_cast<double>(tyre::SolveStatus::not_converged),
                    "static start"});
  set_body_pose(chassis_, to_world(chassis_cg_vehicle_, false), chassis_rotation());
  set_body_pose(axle_, to_world(axle_cg_vehicle_, true), axle_rotation());

  // The tread springs pre-loaded with the forces of step 1.
  if (!at_rest) return;
  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    // A tyre that cannot give the force (a slope beyond its grip) is reported; the tractor slides.
    if (load[k] > 0.0 && !wheels_[k]->hold_at_rest(soil[k], load[k], fx[k], fy[k]))
      events_.record({sim::EventKind::solver_warning, i, 0.0, static_cast<double>(tyre::SolveStatus::not_converged),
                      "static start tread pre-load"});
  }
}

Tractor::~Tractor() {
  if (pivot_ != nullptr) dJointDestroy(pivot_);
  if (axle_ != nullptr) dBodyDestroy(axle_);
  if (chassis_ != nullptr) dBodyDestroy(chassis_);
}

const tyre::TyreModel& Tractor::model(int axle, int soil) const {
  const std::size_t k = static_cast<std::size_t>(axle * soil_count_ + soil);
  if (maps_[k]) return *maps_[k];
  return *direct_models_[k];
}

const tyre::TyreModel& Tractor::direct_model(int axle, int soil) const {
  return *direct_models_[static_cast<std::size_t>(axle * soil_count_ + soil)];
}

bool Tractor::step(const TractorControls& c) {
  if (stopped_) return false;
  apply_forces(c);
  world_.step();
  return finish_step();
}

void Tractor::apply_forces(const TractorControls& c) {
  const double dt = world_.step_s();
  const double t = world_.time_s();
  steering_.update(c.steer_rad, dt);
  wheel_steer_ = ackermann(steering_.angle_rad(), spec_.wheelbase_m, spec_.front.track_m);

  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const dBodyID body = i < 2 ? axle_ : chassis_;
    const Eigen::Vector3d& l = wheel_local_[k];
    dVector3 centre, axle_dir, v;
    dBodyGetRelPointPos(body, l.x(), l.y(), l.z(), centre);
    const double delta = i == 0 ? wheel_steer_.left_rad : (i == 1 ? wheel_steer_.right_rad : 0.0);
    dBodyVectorToWorld(body, -std::sin(delta), std::cos(delta), 0.0, axle_dir);
    const sim::GroundPoint ground = terrain_.query(centre[0], centre[1]);
    const ContactGeometry geom =
        contact_geometry(vec(centre), vec(axle_dir), wheels_[k]->params().unloaded_radius_m, ground);
    Eigen::Vector3d v_contact = Eigen::Vector3d::Zero();
    if (geom.in_contact) {
      dBodyGetPointVel(body, geom.point_world.x(), geom.point_world.y(), geom.point_world.z(), v);
      v_contact = vec(v);
    }
    const WheelForces& f = wheels_[k]->evaluate(geom, v_contact, omega_[k], t, dt, events_);
    coupling_[k].omega_radps = omega_[k];
    coupling_[k].tyre_torque_Nm = f.tyre_torque_Nm;
    coupling_[k].tyre_damping_Nms = f.tyre_damping_Nms;
  }

  driveline_.step(c.drive, coupling_, dt, omega_new_);

  for (int i = 0; i < 4; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    WheelGround& w = *wheels_[k];
    const dBodyID body = i < 2 ? axle_ : chassis_;
    w.advance(omega_new_[k], dt);
    const double spin_accel = (omega_new_[k] - omega_[k]) / dt;
    omega_[k] = omega_new_[k];
    if (!w.in_contact()) {
      // Only the spin reaction remains.
      const double delta = i == 0 ? wheel_steer_.left_rad : (i == 1 ? wheel_steer_.right_rad : 0.0);
      dVector3 a;
      dBodyVectorToWorld(body, -std::sin(delta), std::cos(delta), 0.0, a);
      const double tq = -inertia_[k] * spin_accel;
      dBodyAddTorque(body, tq * a[0], tq * a[1], tq * a[2]);
      continue;
    }
    const ContactGeometry& g = w.geometry();
    const WheelForces& f = w.forces();
    const Eigen::Vector3d force = sim::tyre_to_world(g.frame, f.force_tyre_frame);
    dBodyAddForceAtPos(body, force.x(), force.y(), force.z(), g.point_world.x(), g.point_world.y(), g.point_world.z());
    const Eigen::Vector3d torque = f.mz_Nm * g.frame.z_world - inertia_[k] * spin_accel * g.frame.y_world;
    dBodyAddTorque(body, torque.x(), torque.y(), torque.z());
  }

  if (drawbar_.kind != DrawbarKind::none) {
    dVector3 hitch, v, x;
    dBodyGetRelPointPos(chassis_, hitch_local_.x(), hitch_local_.y(), hitch_local_.z(), hitch);
    dBodyGetPointVel(chassis_, hitch[0], hitch[1], hitch[2], v);
    dBodyVectorToWorld(chassis_, 1.0, 0.0, 0.0, x);
    // The pull acts horizontally along the heading (the implement follows in line).
    Eigen::Vector3d forward(x[0], x[1], 0.0);
    if (forward.squaredNorm() > 1e-12) {
      forward.normalize();
      drawbar_force_ = vehicle::drawbar_force_N(drawbar_, vec(v).dot(forward));
      const Eigen::Vector3d f = drawbar_force_ * forward;
      dBodyAddForceAtPos(chassis_, f.x(), f.y(), f.z(), hitch[0], hitch[1], hitch[2]);
    }
  }
}

bool Tractor::finish_step() {
  const double t = world_.time_s();
  const Eigen::Vector3d p = position();
  const Eigen::Vector3d v = velocity();
  const Eigen::Vector3d w = angular_velocity();
  for (int k = 0; k < 3; ++k) {
    const double values[3] = {p[k], v[k], w[k]};
    static constexpr std::string_view kNames[3] = {"chassis position", "chassis velocity", "chassis angular velocity"};
    for (int q = 0; q < 3; ++q)
      if (!std::isfinite(values[q])) {
        events_.record({sim::EventKind::numerical_trouble, -1, t, values[q], kNames[q]});
        stopped_ = true;
        return false;
      }
  }
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(omega_[static_cast<std::size_t>(i)])) {
      events_.record({sim::EventKind::numerical_trouble, i, t, omega_[static_cast<std::size_t>(i)], "wheel speed"});
      stopped_ = true;
      return false;
    }
  const double tilt = tilt_from_normal_rad();
  if (tilt > kRolloverTiltRad) {
    events_.record({sim::EventKind::rollover, -1, t, tilt, "chassis tilt"});
    stopped_ = true;
    return false;
  }
  return true;
}

Eigen::Vector3d Tractor::position() const { return vec(dBodyGetPosition(chassis_)); }
Eigen::Vector3d Tractor::velocity() const { return vec(dBodyGetLinearVel(chassis_)); }
Eigen::Vector3d Tractor::angular_velocity() const { return vec(dBodyGetAngularVel(chassis_)); }

Eigen::Vector3d Tractor::cg_position() const {
  return (mass_chassis_ * position() + spec_.front_axle.mass_kg * vec(dBodyGetPosition(axle_))) / spec_.mass_kg;
}

Eigen::Matrix3d Tractor::rotation() const {
  const dReal* m = dBodyGetRotation(chassis_);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i * 4 + j];
  return r;
}

double Tractor::forward_speed_mps() const { return rotation().col(0).dot(velocity()); }
double Tractor::yaw_rate_radps() const { return angular_velocity().z(); }
double Tractor::front_axle_angle_rad() const { return dJointGetHingeAngle(pivot_); }

double Tractor::tilt_from_normal_rad() const {
  const Eigen::Vector3d p = position();
  const Eigen::Vector3d n = terrain_.query(p.x(), p.y()).normal_world;
  return std::acos(std::clamp(rotation().col(2).dot(n), -1.0, 1.0));
}

}  // namespace offroad::vehicle
