#include "vehicle/ballast.h"

#include <cmath>

namespace offroad::vehicle {

Eigen::Matrix3d parallel_axis_inertia(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

MassProperties combined(const MassProperties& a, const MassProperties& b) {
  MassProperties c;
  c.mass_kg = a.mass_kg + b.mass_kg;
  if (c.mass_kg <= 0.0) return c;
  c.cg = (a.mass_kg * a.cg + b.mass_kg * b.cg) / c.mass_kg;
  c.inertia = a.inertia + parallel_axis_inertia(a.mass_kg, a.cg - c.cg) + b.inertia + parallel_axis_inertia(b.mass_kg, b.cg - c.cg);
  return c;
}

MassProperties ballasted_tractor(const TractorSpec& spec, double rear_unloaded_radius_m) {
  MassProperties tractor;
  tractor.mass_kg = spec.mass_kg;
  tractor.cg = Eigen::Vector3d(spec.cg_ahead_of_rear_axle_m, 0.0, spec.cg_height_m);
  tractor.inertia = Eigen::Vector3d(spec.roll_inertia_kg_m2, spec.pitch_inertia_kg_m2, spec.yaw_inertia_kg_m2).asDiagonal();
  const BallastSpec& b = spec.ballast;

  if (b.front_weights_kg > 0.0) {
    MassProperties block;
    block.mass_kg = b.front_weights_kg;
    block.cg = Eigen::Vector3d(b.front_weights_x_m, 0.0, b.front_weights_height_m);
    const double side = std::cbrt(b.front_weights_kg / kCastIronDensityKgPerM3);
    block.inertia = (b.front_weights_kg * side * side / 6.0) * Eigen::Matrix3d::Identity();
    tractor = combined(tractor, block);
  }
  if (b.rear_wheel_kg > 0.0) {
    const double m = b.rear_wheel_kg;
    const bool cast = b.rear_wheel_kind == WheelBallastKind::cast;
    // Cast: a ring about the axle (y), at the wheel centre; its inertia about the axle spins with
    // the wheel (ballasted_rear_wheel_inertia_kg_m2), about the two diameters it is the body's.
    // Liquid: a point low in the tyre.
    const double k = b.cast_radius_of_gyration_m;
    const double below = cast ? 0.0 : kLiquidCentreBelowAxlePerRadius * rear_unloaded_radius_m;
    for (double side : {1.0, -1.0}) {
      MassProperties wheel;
      wheel.mass_kg = m;
      wheel.cg = Eigen::Vector3d(0.0, side * 0.5 * spec.rear.track_m, rear_unloaded_radius_m - below);
      if (cast) wheel.inertia = Eigen::Vector3d(0.5 * m * k * k, 0.0, 0.5 * m * k * k).asDiagonal();
      tractor = combined(tractor, wheel);
    }
  }
  return tractor;
}

double ballasted_rear_wheel_inertia_kg_m2(const TractorSpec& spec) {
  const BallastSpec& b = spec.ballast;
  const double k = b.cast_radius_of_gyration_m;
  return spec.rear.wheel_inertia_kg_m2 + (b.rear_wheel_kind == WheelBallastKind::cast ? b.rear_wheel_kg * k * k : 0.0);
}

}  // namespace offroad::vehicle
