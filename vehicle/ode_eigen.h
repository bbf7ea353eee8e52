// ODE's vectors and rotation matrices as Eigen's, for the vehicle's bodies.
#pragma once

#include <ode/ode.h>

#include <Eigen/Dense>

namespace offroad::vehicle {

inline Eigen::Vector3d vec(const dReal* v) { return {v[0], v[1], v[2]}; }

// A body's rotation: its axes in the world (ODE stores the 3 x 3 matrix in rows of 4).
inline Eigen::Matrix3d rotation_of(dBodyID body) {
  const dReal* m = dBodyGetRotation(body);
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i * 4 + j];
  return r;
}

}  // namespace offroad::vehicle
