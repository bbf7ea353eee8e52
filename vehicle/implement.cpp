#include "vehicle/implement.h"

#include "vehicle/ode_eigen.h"

#include <algorithm>
#include <cmath>

namespace offroad::vehicle {

namespace {
}  // namespace

double implement_draft_N(const ImplementSpec& spec, double lift_m, double speed_mps) {
  const double working = spec.draft.depth_m;
  if (working <= 0.0) return draft_N(spec.draft, speed_mps);
  // D497's draft is linear in the depth T; the other laws are given at the working depth and
  // scaled the same way, so that lifting the tool always lightens it.
  const double depth = std::max(working - lift_m, 0.0);
  return draft_N(spec.draft, speed_mps) * depth / working;
}

Eigen::Vector3d implement_box_size(const ImplementSpec& spec) {
  // A box of sides a, b, c: I_x = m (b^2 + c^2)/12, and so on; so a^2 = 6 (I_y + I_z - I_x)/m.
  const double ix = spec.roll_inertia_kg_m2, iy = spec.pitch_inertia_kg_m2, iz = spec.yaw_inertia_kg_m2;
  auto side = [&](double sum_of_others, double own) {
    return std::max(std::sqrt(std::max(6.0 * (sum_of_others - own) / spec.mass_kg, 0.0)), 0.05);
  };
  return {side(iy + iz, ix), side(ix + iz, iy), side(ix + iy, iz)};
}

ImplementPlacement implement_placement(const ImplementSpec& spec, const LinkageSpec& linkage, Mount mount) {
  const double away = mount == Mount::rear ? -1.0 : 1.0;  // from the linkage, away from the tractor
  return {Eigen::Vector3d(linkage.x_m + away * spec.cg_distance_m, 0.0, spec.cg_height_m),
          Eigen::Vector3d(linkage.x_m + away * spec.resistance_distance_m, 0.0, spec.resistance_height_m)};
}

MountedImplement::MountedImplement(dWorldID world, dBodyID chassis, const Eigen::Vector3d& chassis_cg_vehicle,
                                   const ImplementSpec& spec, const LinkageSpec& linkage, Mount mount,
                                   double initial_lift_m)
    : spec_(spec), linkage_(linkage), mount_(mount), chassis_(chassis),
      initial_lift_(std::clamp(initial_lift_m, 0.0, linkage.lift_range_m)), lift_(initial_lift_) {
  const ImplementPlacement at = implement_placement(spec, linkage, mount);
  const Eigen::Vector3d cg_vehicle = at.cg_vehicle + Eigen::Vector3d(0.0, 0.0, lift_);
  resistance_local_ = at.resistance_vehicle - at.cg_vehicle;

  body_ = dBodyCreate(world);
  dMass m;
  dMassSetParameters(&m, spec.mass_kg, 0, 0, 0, spec.roll_inertia_kg_m2, spec.pitch_inertia_kg_m2, spec.yaw_inertia_kg_m2,
                     0, 0, 0);
  dBodySetMass(body_, &m);
  // On the chassis's pose: its axes, at the chassis point where the centre of mass sits, moving
  // with that point.
  const Eigen::Vector3d offset = cg_vehicle - chassis_cg_vehicle;
  dVector3 p, v;
  dBodyGetRelPointPos(chassis, offset.x(), offset.y(), offset.z(), p);
  dBodyGetRelPointVel(chassis, offset.x(), offset.y(), offset.z(), v);
  dBodySetPosition(body_, p[0], p[1], p[2]);
  dBodySetRotation(body_, dBodyGetRotation(chassis));
  dBodySetLinearVel(body_, v[0], v[1], v[2]);
  const dReal* w = dBodyGetAngularVel(chassis);
  dBodySetAngularVel(body_, w[0], w[1], w[2]);

  slider_ = dJointCreateSlider(world, nullptr);
  // The implement first: ODE counts a slider's position as body 1's displacement from body 2
  // along the axis, so that a positive position is the implement lifted.
  dJointAttach(slider_, body_, chassis);
  dVector3 z;
  dBodyVectorToWorld(chassis, 0.0, 0.0, 1.0, z);
  dJointSetSliderAxis(slider_, z[0], z[1], z[2]);
  // Both stops at the lift: the linkage holds it there (its position counts from the start).
  dJointSetSliderParam(slider_, dParamLoStop, 0.0);
  dJointSetSliderParam(slider_, dParamHiStop, 0.0);
  dJointSetSliderParam(slider_, dParamBounce, 0.0);
}

MountedImplement::~MountedImplement() {
  if (slider_ != nullptr) dJointDestroy(slider_);
  if (body_ != nullptr) dBodyDestroy(body_);
}

void MountedImplement::apply(double lift_command_m, const DraftControl& control, double dt) {
  // The lift: towards the command, or by draft control, at the lift rate at most.
  const double rate = linkage_.lift_rate_mps;
  double step = 0.0;
  if (control.enabled) {
    step = rate * dt * std::clamp((draft_ - control.set_draft_N) / control.band_N, -1.0, 1.0);
  } else {
    step = std::clamp(lift_command_m - lift_, -rate * dt, rate * dt);
  }
  const double lift = std::clamp(lift_ + step, 0.0, linkage_.lift_range_m);
  const double target = lift - initial_lift_;
  // Raise the upper stop first when lifting, the lower first when lowering: never lo > hi.
  if (lift >= lift_) {
    dJointSetSliderParam(slider_, dParamHiStop, target);
    dJointSetSliderParam(slider_, dParamLoStop, target);
  } else {
    dJointSetSliderParam(slider_, dParamLoStop, target);
    dJointSetSliderParam(slider_, dParamHiStop, target);
  }
  lift_ = lift;

  // The draft at the centre of resistance: backwards along the heading, horizontal, resisting the
  // point's forward speed (the drawbar's sign and hold, drawbar.h); its vertical part pulls down.
  const Eigen::Vector3d& r = resistance_local_;
  dVector3 at, v, x;
  dBodyGetRelPointPos(body_, r.x(), r.y(), r.z(), at);
  dBodyGetRelPointVel(body_, r.x(), r.y(), r.z(), v);
  dBodyVectorToWorld(chassis_, 1.0, 0.0, 0.0, x);
  Eigen::Vector3d forward(x[0], x[1], 0.0);
  draft_ = vertical_ = 0.0;
  if (spec_.draft.kind == DrawbarKind::none || forward.squaredNorm() < 1e-12) return;
  forward.normalize();
  const double speed = vec(v).dot(forward);
  const double full = implement_draft_N(spec_, lift_, std::abs(speed));
  const double signed_draft = -full * std::clamp(speed / spec_.draft.hold_speed_mps, -1.0, 1.0);
  draft_ = std::abs(signed_draft);
  vertical_ = spec_.vertical_draft_ratio * draft_;
  const Eigen::Vector3d f = signed_draft * forward - vertical_ * Eigen::Vector3d::UnitZ();
  dBodyAddForceAtPos(body_, f.x(), f.y(), f.z(), at[0], at[1], at[2]);
}

Eigen::Vector3d MountedImplement::position() const { return vec(dBodyGetPosition(body_)); }
Eigen::Vector3d MountedImplement::velocity() const { return vec(dBodyGetLinearVel(body_)); }
Eigen::Matrix3d MountedImplement::rotation() const {
  return rotation_of(body_);
}

}  // namespace offroad::vehicle
