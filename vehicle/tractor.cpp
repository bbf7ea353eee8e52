#include "vehicle/tractor.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

#include "tyre/model_registry.h"
#include "tyre/tyre_spec_fields.h"
#include "vehicle/ode_eigen.h"
#include "vehicle/tractor_spec_fields.h"

namespace offroad::vehicle {

namespace {

// The spec and its tyres within their files' rules (one copy of each rule: the field lists), checked
// before any member that depends on them is made.
const TractorSpec& checked(const TractorSpec& spec, const tyre::TyreSpec& front_tyre, const tyre::TyreSpec& rear_tyre) {
  tyre::check_fields(kTractorSpecFields, spec, "Tractor");
  tyre::check_fields(tyre::kTyreSpecFields, front_tyre, "Tractor: front tyre");
  tyre::check_fields(tyre::kTyreSpecFields, rear_tyre, "Tractor: rear tyre");
  return spec;
}

}  // namespace

const tyre::ModelInfo& tyre_model_of(const AxleSpec& axle) {
  return axle.tyre_model != nullptr ? *axle.tyre_model : tyre::default_model();
}

bool uses_tyre_map(const AxleSpec& axle) {
  return axle.tyre_map == TyreMapMode::on || (axle.tyre_map == TyreMapMode::automatic && tyre_model_of(axle).slow);
}

Tractor::Tractor(sim::World& world, const sim::Terrain& terrain, const TractorSpec& spec,
                 const tyre::TyreSpec& front_tyre, const tyre::TyreSpec& rear_tyre, const Placement& placement,
                 TyreMapCache* maps, const Equipment& equipment)
    : world_(world),
      terrain_(terrain),
      spec_(checked(spec, front_tyre, rear_tyre)),
      driveline_(spec.driveline),  // its radius ratio is set once the tyres' free-rolling radii are known
      steering_(spec.steering),
      events_(4096) {
  const double g = world.gravity().norm();
  const double big_l = spec.wheelbase_m;
  soil_count_ = static_cast<int>(terrain.soils().size());
  for (const sim::SoilZone& z : terrain.zones().zones())
    if (z.soil >= soil_count_) throw std::invalid_argument("Tractor: soil zone '" + z.name + "' names a soil the terrain lacks");
  if (terrain.zones().default_soil() >= soil_count_) throw std::invalid_argument("Tractor: default soil index out of range");

  // The tractor with its ballast, and what its chassis carries: the implements at their starting
  // lift, a trailer's hitch load as the mass that weighs as much.
  body_ = ballasted_tractor(spec, rear_tyre.unloaded_radius_m);
  if (!(equipment.hitch_static_load_N >= 0.0))
    throw std::invalid_argument("Tractor: a trailer's static hitch load must be >= 0");
  auto carry = [&](const ImplementSpec* implement, const LinkageSpec& linkage, Mount mount, double lift) {
    if (implement == nullptr) return;
    const double h = std::clamp(lift, 0.0, linkage.lift_range_m);
    carried_.push_back({implement->mass_kg, implement_placement(*implement, linkage, mount).cg_vehicle + Eigen::Vector3d(0, 0, h)});
  };
  carry(equipment.rear_implement, spec.three_point, Mount::rear, equipment.rear_initial_lift_m);
  carry(equipment.front_implement, spec.front_linkage, Mount::front, equipment.front_initial_lift_m);
  if (equipment.hitch_static_load_N > 0.0)
    carried_.push_back({equipment.hitch_static_load_N / g, Eigen::Vector3d(spec.hitch_x_m, 0.0, spec.hitch_height_m)});

  // Static wheel loads on level ground: the moment balance of every weight about the rear axle.
  double weight = body_.mass_kg * g, moment = body_.mass_kg * g * body_.cg.x();
  for (const CarriedWeight& c : carried_) {
    weight += c.mass_kg * g;
    moment += c.mass_kg * g * c.at_vehicle.x();
  }
  const double front_axle_load = moment / big_l;
  const double rear_axle_load = weight - front_axle_load;
  if (!(front_axle_load > 0.0))
    throw std::invalid_argument("Tractor: what it carries lifts its front axle off level ground (front axle load " +
                                std::to_string(std::lround(front_axle_load)) + " N): add front ballast");
  if (!(rear_axle_load > 0.0))
    throw std::invalid_argument("Tractor: what it carries lifts its rear axle off level ground (rear axle load " +
                                std::to_string(std::lround(rear_axle_load)) + " N)");
  static_load_ = {{0.5 * front_axle_load, 0.5 * front_axle_load, 0.5 * rear_axle_load, 0.5 * rear_axle_load}};

  // Tyre models per axle and soil; slow ones tabulated.
  auto axle_spec = [&](Axle a) -> const AxleSpec& { return a == Axle::front ? spec.front : spec.rear; };
  auto axle_tyre = [&](Axle a) -> const tyre::TyreSpec& { return a == Axle::front ? front_tyre : rear_tyre; };
  direct_models_.resize(all_axles.size() * static_cast<std::size_t>(soil_count_));
  maps_.resize(direct_models_.size());
  std::array<double, all_axles.size()> free_rolling_radius{};  // per axle: the reference of the wheels' slip
  for (Axle a : all_axles) {
    const AxleSpec& ax = axle_spec(a);
    // An axle's static wheel load: its left wheel's (the two are equal on level ground).
    const double w_static = static_load_[left_wheel(a)];
    const tyre::ModelInfo* info = &tyre_model_of(ax);
    free_rolling_radius[index(a)] = free_rolling_radius_m(*info, axle_tyre(a), w_static);
    if (a == Axle::rear)
      driveline_ = Driveline(spec.driveline, free_rolling_radius[index(Axle::rear)] / free_rolling_radius[index(Axle::front)]);
    const bool map = uses_tyre_map(ax);
    for (int s = 0; s < soil_count_; ++s) {
      const std::size_t k = model_slot(a, s);
      direct_models_[k] = info->make(axle_tyre(a), terrain.soils()[static_cast<std::size_t>(s)]);
      if (map) {
        TyreMapGrid grid;
        grid.load_max_N = 4.0 * w_static;
        // From the owner's store: every tractor of a run or a study with the same tyre, soil and
        // grid (the cases of a sweep) shares one map, built once.
        const tyre::Soil& soil = terrain.soils()[static_cast<std::size_t>(s)];
        maps_[k] = maps != nullptr ? maps->get(*info, axle_tyre(a), soil, grid)
                                   : std::make_shared<const TyreMap>(*direct_models_[k], grid);
      }
    }
  }

  // Wheels.
  const sim::GroundPoint origin_ground = terrain.query(placement.x_m, placement.y_m);
  PerWheel<double> ride_height{};
  for (Wheel wheel : all_wheels) {
    const Axle a = axle_of(wheel);
    const AxleSpec& ax = axle_spec(a);
    const tyre::TyreSpec& ts = axle_tyre(a);
    const double w_static = static_load_[wheel];
    const std::size_t first = model_slot(a, 0), count = static_cast<std::size_t>(soil_count_);
    std::vector<WheelSoil> soils = wheel_soils(std::span(direct_models_).subspan(first, count),
                                               std::span<const std::shared_ptr<const TyreMap>>(maps_).subspan(first, count),
                                               terrain, ts, w_static, free_rolling_radius[index(a)], events_,
                                               event_number(wheel));
    const WheelSoil& home = soils[static_cast<std::size_t>(origin_ground.soil)];
    const WheelGroundParams p = wheel_ground_params(wheel, ts, free_rolling_radius[index(a)], w_static, home,
                                                    ax.tyre_vertical_damping_ratio, spec.low_speed, g);
    ride_height[wheel] = ts.unloaded_radius_m - home.vertical.deflection_m(w_static);
    inertia_[wheel] = a == Axle::rear ? ballasted_rear_wheel_inertia_kg_m2(spec) : ax.wheel_inertia_kg_m2;
    omega_[wheel] = placement.forward_speed_mps / p.rolling_radius_m;
    wheels_[wheel] = std::make_unique<WheelGround>(p, std::move(soils));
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
  mass_chassis_ = body_.mass_kg - m_axle;
  const Eigen::Vector3d cg = body_.cg;
  axle_cg_vehicle_ = Eigen::Vector3d(big_l, 0.0, ride_height[Wheel::front_left]);
  chassis_cg_vehicle_ = (body_.mass_kg * cg - m_axle * axle_cg_vehicle_) / mass_chassis_;
  const Eigen::Matrix3d i_total = body_.inertia;
  const Eigen::Matrix3d i_axle = Eigen::Vector3d(spec.front_axle.roll_inertia_kg_m2, spec.front_axle.pitch_inertia_kg_m2,
                                                 spec.front_axle.yaw_inertia_kg_m2).asDiagonal();
  // Chassis inertia about its own centre, so that the two bodies together have the spec's inertia.
  const Eigen::Matrix3d i_chassis = i_total - (i_axle + parallel_axis_inertia(m_axle, axle_cg_vehicle_ - cg)) -
                                    parallel_axis_inertia(mass_chassis_, chassis_cg_vehicle_ - cg);

  chassis_ = dBodyCreate(world.id());
  axle_ = dBodyCreate(world.id());
  set_body_mass(chassis_, mass_chassis_, i_chassis, "Tractor");
  set_body_mass(axle_, m_axle, i_axle, "Tractor");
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
  wheel_local_[Wheel::front_left] = Eigen::Vector3d(big_l, tf, ride_height[Wheel::front_left]) - axle_cg_vehicle_;
  wheel_local_[Wheel::front_right] = Eigen::Vector3d(big_l, -tf, ride_height[Wheel::front_right]) - axle_cg_vehicle_;
  wheel_local_[Wheel::rear_left] = Eigen::Vector3d(0.0, tr, ride_height[Wheel::rear_left]) - chassis_cg_vehicle_;
  wheel_local_[Wheel::rear_right] = Eigen::Vector3d(0.0, -tr, ride_height[Wheel::rear_right]) - chassis_cg_vehicle_;
  hitch_local_ = Eigen::Vector3d(spec.hitch_x_m, 0.0, spec.hitch_height_m) - chassis_cg_vehicle_;
  {
    int k = 0;
    for (const HullPoint* part : {&spec.hull.bonnet, &spec.hull.mudguards, &spec.hull.rops})
      for (double side : {1.0, -1.0})
        hull_local_[static_cast<std::size_t>(k++)] =
            Eigen::Vector3d(part->x_m, 0.5 * side * part->width_m, part->height_m) - chassis_cg_vehicle_;
  }
  for (Wheel w : all_wheels) coupling_[w].inertia_kg_m2 = inertia_[w];

  start_in_static_equilibrium(origin, r, placement.forward_speed_mps == 0.0);

  // The implements on the chassis's static pose.
  if (equipment.rear_implement != nullptr)
    rear_implement_ = std::make_unique<MountedImplement>(world.id(), chassis_, chassis_cg_vehicle_, *equipment.rear_implement,
                                                         spec.three_point, Mount::rear, equipment.rear_initial_lift_m);
  if (equipment.front_implement != nullptr)
    front_implement_ = std::make_unique<MountedImplement>(world.id(), chassis_, chassis_cg_vehicle_,
                                                          *equipment.front_implement, spec.front_linkage, Mount::front,
                                                          equipment.front_initial_lift_m);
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
  double m = body_.mass_kg;
  for (const CarriedWeight& c : carried_) m += c.mass_kg;
  const double m_a = s.front_axle.mass_kg;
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
  PerWheel<ContactGeometry> geom;
  PerWheel<int> soil{};
  auto update_geometry = [&] {
    for (Wheel w : all_wheels) {
      const bool front = is_front(w);
      const Eigen::Vector3d centre = to_world((front ? axle_cg_vehicle_ : chassis_cg_vehicle_) + wheel_local_[w], front);
      const Eigen::Vector3d axle_dir = (front ? axle_rotation() : chassis_rotation()).col(1);
      const sim::GroundPoint ground = terrain_.query(centre.x(), centre.y());
      geom[w] = contact_geometry(centre, axle_dir, wheels_[w]->params().unloaded_radius_m, ground);
      soil[w] = ground.soil;
    }
  };
  // The two loads of a wheel's axle, summed left first (the order the shares are computed in).
  auto axle_pair = [](const PerWheel<double>& load, Wheel w) {
    const Axle a = axle_of(w);
    return load[left_wheel(a)] + load[right_wheel(a)];
  };

  PerWheel<double> load = static_load_, fx{}, fy{};
  constexpr double kLoadTolerance = 1e-6;  // N: far below anything a tyre model resolves
  constexpr double kPenetrationTolerance = 1e-9;  // m: far below any tyre deflection
  constexpr int kMaxIterations = 20;  // both steps are nearly linear: 3-5 iterations suffice
  bool converged = false;
  for (int outer = 0; outer < kMaxIterations && !converged; ++outer) {
    // 1. Loads at the present contact points. Column j: what a unit of unknown j gives to the
    // whole tractor's force (rows 0-2) and moment about the origin (3-5), and to the axle's moment
    // about its hinge (6). The unknowns: the four normal loads (columns 0-3, in wheel order), the
    // front and the rear axle's lateral force (4, 5) and the rear axle's longitudinal force (6).
    update_geometry();
    const Eigen::Vector3d hinge_axis = chassis_rotation().col(0);
    const Eigen::Vector3d pivot_world = to_world(pivot, false);
    Eigen::Matrix<double, 7, 7> a = Eigen::Matrix<double, 7, 7>::Zero();
    constexpr int kLateralFront = 4, kLateralRear = 5, kLongitudinalRear = 6;
    auto load_column = [](Wheel w) { return static_cast<int>(index(w)); };
    auto add = [&](int column, Wheel wheel, const Eigen::Vector3d& force) {
      const Eigen::Vector3d& p = geom[wheel].point_world;
      a.block<3, 1>(0, column) += force;
      a.block<3, 1>(3, column) += (p - origin).cross(force);
      if (is_front(wheel)) a(6, column) += (p - pivot_world).cross(force).dot(hinge_axis);
    };
    for (Wheel w : all_wheels) {
      const sim::ContactFrame& f = geom[w].frame;
      const double pair = axle_pair(load, w);
      add(load_column(w), w, f.z_world);
      add(is_front(w) ? kLateralFront : kLateralRear, w, (pair > 0.0 ? load[w] / pair : 0.5) * f.y_world);
      if (!is_front(w)) add(kLongitudinalRear, w, 0.5 * f.x_world);
    }
    const Eigen::Vector3d cg_chassis = to_world(chassis_cg_vehicle_, false);
    const Eigen::Vector3d cg_axle = to_world(axle_cg_vehicle_, true);
    Eigen::Matrix<double, 7, 1> rhs;
    rhs.segment<3>(0) = -m * gravity;
    rhs.segment<3>(3) = -((cg_chassis - origin).cross(mass_chassis_ * gravity) + (cg_axle - origin).cross(m_a * gravity));
    for (const CarriedWeight& c : carried_)
      rhs.segment<3>(3) -= (to_world(c.at_vehicle, false) - origin).cross(c.mass_kg * gravity);
    rhs(6) = -(cg_axle - pivot_world).cross(m_a * gravity).dot(hinge_axis);
    const Eigen::Matrix<double, 7, 1> q = a.fullPivLu().solve(rhs);
    double change = 0.0;
    PerWheel<double> next{};
    for (Wheel w : all_wheels) {
      next[w] = std::max(q(load_column(w)), 0.0);
      change = std::max(change, std::abs(next[w] - load[w]));
    }
    for (Wheel w : all_wheels) {
      const double pair = axle_pair(load, w);
      fy[w] = q(is_front(w) ? kLateralFront : kLateralRear) * (pair > 0.0 ? load[w] / pair : 0.5);
      fx[w] = is_front(w) ? 0.0 : 0.5 * q(kLongitudinalRear);
    }
    load = next;

    // 2. Pose for these loads. A chassis point (x, y) rises by heave + roll y - pitch x, an axle
    // point also by axle_roll y (linear in the small angles; iterated on the exact geometry).
    for (int inner = 0; inner < kMaxIterations; ++inner) {
      update_geometry();
      PerWheel<double> up{};  // how far each wheel centre must rise along the normal
      double worst = 0.0;
      for (Wheel w : all_wheels) {
        const double excess = geom[w].penetration_m - wheels_[w]->soil(soil[w]).vertical.deflection_m(load[w]);
        const double along_normal = geom[w].frame.z_world.dot(r.col(2));
        up[w] = excess / std::max(along_normal, 0.1);
        worst = std::max(worst, std::abs(excess));
      }
      if (worst < kPenetrationTolerance) break;
      const double up_fl = up[Wheel::front_left], up_fr = up[Wheel::front_right];
      const double up_rl = up[Wheel::rear_left], up_rr = up[Wheel::rear_right];
      const double d_heave = 0.5 * (up_rl + up_rr);
      const double d_roll = (up_rl - up_rr) / tr;
      heave += d_heave;
      roll += d_roll;
      pitch += (d_heave - 0.5 * (up_fl + up_fr)) / big_l;
      axle_roll += (up_fl - up_fr) / tf - d_roll;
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
  for (Wheel w : all_wheels) {
    // A tyre that cannot give the force (a slope beyond its grip) is reported; the tractor slides.
    if (load[w] > 0.0 && !wheels_[w]->hold_at_rest(soil[w], load[w], fx[w], fy[w]))
      events_.record({sim::EventKind::solver_warning, event_number(w), 0.0,
                      static_cast<double>(tyre::SolveStatus::not_converged), "static start tread pre-load"});
  }
}

Tractor::~Tractor() {
  rear_implement_.reset();  // their joints before the chassis they hang on
  front_implement_.reset();
  if (pivot_ != nullptr) dJointDestroy(pivot_);
  if (axle_ != nullptr) dBodyDestroy(axle_);
  if (chassis_ != nullptr) dBodyDestroy(chassis_);
}

const tyre::TyreModel& Tractor::model(Axle axle, int soil) const {
  const std::size_t k = model_slot(axle, soil);
  if (maps_[k]) return *maps_[k];
  return *direct_models_[k];
}

const tyre::TyreModel& Tractor::direct_model(Axle axle, int soil) const { return *direct_models_[model_slot(axle, soil)]; }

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

  for (Wheel w : all_wheels) {
    const dBodyID body = carrier(w);
    const Eigen::Vector3d& l = wheel_local_[w];
    dVector3 centre, axle_dir, v;
    dBodyGetRelPointPos(body, l.x(), l.y(), l.z(), centre);
    const double delta = wheel_angle_rad(wheel_steer_, w);
    dBodyVectorToWorld(body, -std::sin(delta), std::cos(delta), 0.0, axle_dir);
    const sim::GroundPoint ground = terrain_.query(centre[0], centre[1]);
    const ContactGeometry geom =
        contact_geometry(vec(centre), vec(axle_dir), wheels_[w]->params().unloaded_radius_m, ground);
    Eigen::Vector3d v_contact = Eigen::Vector3d::Zero();
    if (geom.in_contact) {
      dBodyGetPointVel(body, geom.point_world.x(), geom.point_world.y(), geom.point_world.z(), v);
      v_contact = vec(v);
    }
    const WheelForces& f = wheels_[w]->evaluate(geom, v_contact, omega_[w], t, dt, events_);
    coupling_[w].omega_radps = omega_[w];
    coupling_[w].tyre_torque_Nm = f.tyre_torque_Nm;
    coupling_[w].tyre_damping_Nms = f.tyre_damping_Nms;
  }

  driveline_.step(c.drive, coupling_, dt, omega_new_);

  for (Wheel wheel : all_wheels) {
    WheelGround& w = *wheels_[wheel];
    const dBodyID body = carrier(wheel);
    w.advance(omega_new_[wheel], dt);
    const double spin_accel = (omega_new_[wheel] - omega_[wheel]) / dt;
    omega_[wheel] = omega_new_[wheel];
    if (!w.in_contact()) {
      // Only the spin reaction remains.
      const double delta = wheel_angle_rad(wheel_steer_, wheel);
      dVector3 a;
      dBodyVectorToWorld(body, -std::sin(delta), std::cos(delta), 0.0, a);
      const double tq = -inertia_[wheel] * spin_accel;
      dBodyAddTorque(body, tq * a[0], tq * a[1], tq * a[2]);
      continue;
    }
    const ContactGeometry& g = w.geometry();
    const WheelForces& f = w.forces();
    const Eigen::Vector3d force = sim::tyre_to_world(g.frame, f.force_tyre_frame);
    dBodyAddForceAtPos(body, force.x(), force.y(), force.z(), g.point_world.x(), g.point_world.y(), g.point_world.z());
    const Eigen::Vector3d torque = f.mz_Nm * g.frame.z_world - inertia_[wheel] * spin_accel * g.frame.y_world;
    dBodyAddTorque(body, torque.x(), torque.y(), torque.z());
  }

  if (rear_implement_) rear_implement_->apply(c.rear_lift_m, c.draft_control, dt);
  if (front_implement_) front_implement_->apply(c.front_lift_m, DraftControl{}, dt);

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
  for (Wheel wheel : all_wheels)
    if (!std::isfinite(omega_[wheel])) {
      events_.record({sim::EventKind::numerical_trouble, event_number(wheel), t, omega_[wheel], "wheel speed"});
      stopped_ = true;
      return false;
    }
  const double tilt = tilt_from_normal_rad();
  if (tilt > kRolloverTiltRad && !rolled_over_) {
    events_.record({sim::EventKind::rollover, -1, t, tilt, "chassis tilt"});
    rolled_over_ = true;
  }
  // The hull against the ground: the first point at or below it ends the run (the deepest, when
  // two reach it in the same step). Tested against the ground plane under the point.
  int deepest = -1;
  double depth = 0.0;
  for (int k = 0; k < kHullPoints; ++k) {
    const Eigen::Vector3d q = hull_point_world(k);
    const sim::GroundPoint g = terrain_.query(q.x(), q.y());
    const double below = -(q - Eigen::Vector3d(q.x(), q.y(), g.height_m)).dot(g.normal_world);
    if (below >= 0.0 && (deepest < 0 || below > depth)) {
      deepest = k;
      depth = below;
    }
  }
  if (deepest >= 0) {
    events_.record({sim::EventKind::frame_ground_contact, -1, t, depth, kHullPartNames[deepest]});
    stopped_ = true;
    return false;
  }
  return true;
}

Eigen::Vector3d Tractor::hitch_world() const {
  dVector3 p;
  dBodyGetRelPointPos(chassis_, hitch_local_.x(), hitch_local_.y(), hitch_local_.z(), p);
  return vec(p);
}

Eigen::Vector3d Tractor::hull_point_world(int k) const {
  const Eigen::Vector3d& l = hull_local_[static_cast<std::size_t>(k)];
  dVector3 p;
  dBodyGetRelPointPos(chassis_, l.x(), l.y(), l.z(), p);
  return vec(p);
}

Eigen::Vector3d Tractor::position() const { return vec(dBodyGetPosition(chassis_)); }
Eigen::Vector3d Tractor::velocity() const { return vec(dBodyGetLinearVel(chassis_)); }
Eigen::Vector3d Tractor::angular_velocity() const { return vec(dBodyGetAngularVel(chassis_)); }

Eigen::Vector3d Tractor::cg_position() const {
  return (mass_chassis_ * position() + spec_.front_axle.mass_kg * vec(dBodyGetPosition(axle_))) / body_.mass_kg;
}

Eigen::Matrix3d Tractor::rotation() const {
  return rotation_of(chassis_);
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
