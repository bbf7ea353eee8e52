#include "tyre/extended.h"

#include <cassert>
#include <cmath>
#include <utility>

#include "tyre/root_find.h"
#include "tyre/slip_kinematics.h"

namespace offroad::tyre {

namespace {
// Relative tolerance on the soil displacement j of a strip. 1e-12 of the kinematic displacement
// is far below anything a force can show (forces are summed to about 1e-9 relative).
constexpr double kRelativeTolerance = 1e-12;
constexpr int kMaxIterations = 60;  // bisection alone halves [0, |D|] 60 times to 1e-18 of |D|
// Below this j/K, r(j) = T(j)/j and its derivative use their Taylor series (exact to 1e-16).
constexpr double kSeriesLimit = 1e-6;
}  // namespace

ExtendedModel::Params ExtendedModel::params_from(const TyreSpec& spec, const Soil&) {
  Params p;
  p.contact_width_m = spec.contact_width_m;
  p.contact_length_m = spec.contact_length_m;
  p.longitudinal_stiffness_N_per_m3 = spec.longitudinal_stiffness_N_per_m3;
  p.lateral_stiffness_N_per_m3 = spec.lateral_stiffness_N_per_m3;
  p.strip_count = spec.models.extended_strip_count;
  return p;
}

ExtendedModel::ExtendedModel(Params params, const Soil& soil) : params_(params), soil_(soil) {}

bool ExtendedModel::solve_strip(double dx, double dy, double tau_max, double guess, StripState& out) const {
  const double cx = params_.longitudinal_stiffness_N_per_m3;
  const double cy = params_.lateral_stiffness_N_per_m3;
  const double k = soil_.shear_deformation_modulus_m;
  const double d = std::hypot(dx, dy);
  out = StripState{};
  if (d == 0.0) return true;

  // Eq. 4.10/4.11 with eq. 4.4/4.5 give, for a trial j, the secant modulus of the soil
  // r(j) = tau_max (1 - e^(-j/K)) / j and then j_x = C'x D_x / (r + C'x), j_y = C'y D_y / (r + C'y).
  // The strip is in equilibrium when |(j_x, j_y)| = j (eq. 4.3). F(j) = |(j_x, j_y)| - j is positive
  // at j -> 0 and negative at j = |D|, so [0, |D|] brackets the root.
  auto secant = [&](double j) -> std::pair<double, double> {  // r and dr/dj
    const double q = j / k;
    if (q < kSeriesLimit) return {tau_max / k * (1.0 - 0.5 * q), -tau_max / (2.0 * k * k)};
    const double e = std::exp(-q);
    const double r = tau_max * (1.0 - e) / j;
    return {r, (tau_max * e / k - r) / j};
  };
  auto residual = [&](double j) -> std::pair<double, double> {
    const auto [r, dr] = secant(j);
    const double ax = cx / (r + cx);
    const double ay = cy / (r + cy);
    const double jx = ax * dx;
    const double jy = ay * dy;
    const double h = std::hypot(jx, jy);
    // d(jx)/dj = -jx dr / (r + cx)
    const double dh = -(jx * jx / (r + cx) + jy * jy / (r + cy)) * dr / h;
    return {h - j, dh - 1.0};
  };

  const RootResult root =
      newton_in_bracket(residual, 0.0, d, /*rising=*/false, guess > 0.0 ? guess : 0.5 * d, kRelativeTolerance * d,
                        kMaxIterations);
  const double j = root.x;
  const double r = secant(j).first;
  out.j_x_m = cx * dx / (r + cx);
  out.j_y_m = cy * dy / (r + cy);
  out.eta_x_m = dx - out.j_x_m;  // eq. 4.4
  out.eta_y_m = dy - out.j_y_m;  // eq. 4.5
  // (j_x/j) tau_max (1 - e^(-j/K)) = j_x r: eq. 4.10 / 4.11 written without the cancellation of
  // C'x (D_x - j_x) when C' is very large.
  out.tau_x_Pa = out.j_x_m * r;
  out.tau_y_Pa = out.j_y_m * r;
  return root.converged;
}

TyreForces ExtendedModel::evaluate(const OperatingPoint& op, WarmStart*) const {
  const double b = params_.contact_width_m;
  const double l = params_.contact_length_m;
  const int n = params_.strip_count;
  const double sigma = op.load_N / (b * l);  // section 4.2: constant pressure
  const double tau_max = shear_strength(soil_, sigma);

  TyreForces out;
  out.fz_N = op.load_N;
  out.sinkage_m = bekker_sinkage(soil_, b, sigma);
  out.contact_length_m = l;

  const KinematicGradient g = kinematic_gradient(op.slip, op.slip_angle_rad);
  if (g.locked) {
    // Every strip slides without limit: the full strength acts against the sliding direction.
    const double norm = std::hypot(g.gx, g.gy);
    out.fx_N = b * l * tau_max * g.gx / norm;
    out.fy_N = b * l * tau_max * g.gy / norm;
    return out;
  }

  const double dl = l / n;
  double fx = 0.0, fy = 0.0;
  double ratio_prev = -1.0, ratio_prev2 = -1.0;  // j/|D| of the two previous strips
  bool converged = true;
  StripState strip;
  for (int i = 0; i < n; ++i) {
    const double lambda = (i + 0.5) * dl;  // strip centres from dl/2 to l - dl/2 (section 4.2, step 2)
    const double dx = g.gx * lambda;
    const double dy = g.gy * lambda;
    // j/|D| varies smoothly along the patch: extrapolate it from the two strips before.
    double guess = -1.0;
    if (ratio_prev2 > 0.0) guess = 2.0 * ratio_prev - ratio_prev2;
    else if (ratio_prev > 0.0) guess = ratio_prev;
    const double d = std::hypot(dx, dy);
    converged &= solve_strip(dx, dy, tau_max, guess * d, strip);
    if (d > 0.0) {
      ratio_prev2 = ratio_prev;
      ratio_prev = std::hypot(strip.j_x_m, strip.j_y_m) / d;
    }
    fx += strip.tau_x_Pa * b * dl;  // eq. 4.15
    fy += strip.tau_y_Pa * b * dl;  // eq. 4.16
  }
  out.fx_N = fx;
  out.fy_N = fy;
  if (!converged) out.status = SolveStatus::not_converged;
  return out;
}

}  // namespace offroad::tyre
