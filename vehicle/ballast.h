// The tractor's mass with its ballast (docs/models.md section 13.1): the tractor file's whole-
// tractor mass, centre of mass and inertias, plus front weights and rear wheel ballast, combined
// by the parallel-axis theorem into one consistent set; and the rear wheels' spin inertia with
// cast weights.
#pragma once

#include <Eigen/Dense>

#include "vehicle/tractor_spec.h"

namespace offroad::vehicle {

// Mass, centre of mass and inertia about it, in the vehicle frame.
struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// Two bodies as one.
MassProperties combined(const MassProperties& a, const MassProperties& b);

// The parallel-axis term: the inertia about a point of a mass m whose centre lies at d from it.
Eigen::Matrix3d parallel_axis_inertia(double m, const Eigen::Vector3d& d);

// The density of the cast iron of front weights: their block is a cube of this density, whose own
// inertia (m s^2 / 6 about each axis) is added to its parallel-axis term.
inline constexpr double kCastIronDensityKgPerM3 = 7200.0;
// Liquid ballast: the tyre 75 % full. Its water lies low in the tyre: the centre of a ring filled
// to 75 % lies 0.30 of the ring's radius below the axle, and the ring of water is taken at 0.8 of
// the tyre's unloaded radius, so 0.24 R below the wheel centre. It slides in the tyre rather than
// turning with it, so it adds no spin inertia.
inline constexpr double kLiquidCentreBelowAxlePerRadius = 0.24;

// The whole tractor with its ballast. The rear wheel centres are taken at the rear tyre's
// unloaded radius above the ground (the few centimetres of deflection move a ballast's centre too
// little to matter against the tractor's).
MassProperties ballasted_tractor(const TractorSpec& spec, double rear_unloaded_radius_m);

// The spin inertia of one rear wheel with its ballast: the file's wheel, plus cast weights as a
// ring of the cast radius of gyration; liquid adds none.
double ballasted_rear_wheel_inertia_kg_m2(const TractorSpec& spec);

}  // namespace offroad::vehicle
