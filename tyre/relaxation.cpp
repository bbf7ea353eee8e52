#include "tyre/relaxation.h"

#include <cassert>
#include <cmath>

namespace offroad::tyre {

namespace {
double relax(double lagged, double steady, double decay) { return steady + (lagged - steady) * decay; }
}  // namespace

TyreForces RelaxationLag::apply(const TyreForces& steady, double distance_m) {
  assert(distance_m >= 0.0);
  const double decay_x = std::exp(-distance_m / lengths_.longitudinal_m);  // eq. 2.13
  const double decay_y = std::exp(-distance_m / lengths_.lateral_m);       // eq. 2.13
  TyreForces out = steady;
  if (steady.fx_N) out.fx_N = fx_ = relax(fx_, *steady.fx_N, decay_x);
  if (steady.fy_N) out.fy_N = fy_ = relax(fy_, *steady.fy_N, decay_y);
  if (steady.mz_Nm) out.mz_Nm = mz_ = relax(mz_, *steady.mz_Nm, decay_y);
  return out;
}

void RelaxationLag::reset(double fx_N, double fy_N, double mz_Nm) {
  fx_ = fx_N;
  fy_ = fy_N;
  mz_ = mz_Nm;
}

}  // namespace offroad::tyre
