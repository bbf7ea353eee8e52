// ODE's vectors and rotation matrices as Eigen's, for the vehicle's bodies.
#pragma once

#include <ode/ode.h>

#include <stdexcept>
#include <string>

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

// Places a body: its centre at p, its axes the columns of r (the inverse of vec and rotation_of).
inline void set_body_pose(dBodyID body, const Eigen::Vector3d& p, const Eigen::Matrix3d& r) {
  dMatrix3 m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[i * 4 + j] = r(i, j);
    m[i * 4 + 3] = 0.0;
  }
  dBodySetPosition(body, p.x(), p.y(), p.z());
  dBodySetRotation(body, m);
}

// A body's mass and its inertia about its centre (ODE keeps the centre at the body's origin).
// Throws std::invalid_argument, naming `who`, for an inertia with a non-positive principal value.
inline void set_body_mass(dBodyID body, double mass, const Eigen::Matrix3d& inertia, const std::string& who) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
  if (!(eig.eigenvalues().minCoeff() > 0.0))
    throw std::invalid_argument(who + ": the inertias leave a body with a non-positive principal inertia");
  dMass m;
  dMassSetParameters(&m, mass, 0, 0, 0, inertia(0, 0), inertia(1, 1), inertia(2, 2), inertia(0, 1), inertia(0, 2),
                     inertia(1, 2));
  dBodySetMass(body, &m);
}

}  // namespace offroad::vehicle
