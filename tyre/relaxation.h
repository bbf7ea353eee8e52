// The transient lag of eq. 2.13 / 2.14 for any tyre model, written in distance travelled rather than
// time: dF/dx = (F_ss - F) / l_r. Over a step in which the contact moves dx with F_ss held, the exact
// update is F <- F_ss + (F - F_ss) exp(-dx / l_r). In time this is the first-order lag with
// T = l_r / U (eq. 2.14); in distance it stays defined at U = 0, where the force simply holds.
#pragma once

#include "tyre/tyre_model.h"

namespace offroad::tyre {

struct RelaxationLengths {
  double longitudinal_m = 0.21;  // l_r for Fx; > 0
  double lateral_m = 0.42;       // l_r for Fy and Mz, about the rolling radius (section 2.1.2); > 0
};

class RelaxationLag {
 public:
  explicit RelaxationLag(RelaxationLengths lengths) : lengths_(lengths) {}

  // Lags Fx, Fy and Mz of `steady` over `distance_m` (>= 0) of travel and returns the lagged forces;
  // the other quantities pass through. Undefined quantities stay undefined.
  TyreForces apply(const TyreForces& steady, double distance_m);

  // Sets the lagged state, e.g. to a steady state at the start of a run.
  void reset(double fx_N, double fy_N, double mz_Nm);

  double fx_N() const { return fx_; }
  double fy_N() const { return fy_; }
  double mz_Nm() const { return mz_; }

 private:
  RelaxationLengths lengths_;
  double fx_ = 0.0, fy_ = 0.0, mz_ = 0.0;
};

}  // namespace offroad::tyre
