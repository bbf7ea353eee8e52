// Bracketed scalar root finding for the per-strip and per-spoke equilibria. Every solve keeps a
// bracket [lo, hi] with a sign change, so it cannot diverge; it reports whether it met its
// tolerance within the iteration limit.
#pragma once

#include <cmath>
#include <utility>

namespace offroad::tyre {

struct RootResult {
  double x = 0.0;
  int iterations = 0;
  bool converged = false;
};

// Newton's method safeguarded by bisection, for a bracket whose sign pattern is known:
// rising means f(lo) < 0 < f(hi), falling the reverse. f(x) returns {value, derivative};
// x0 in (lo, hi) is the warm start. Stops when a Newton step or the bracket is below x_tolerance.
// Near a simple root Newton converges quadratically, so after a Newton step of size d the error is
// of order d^2 / (scale of x): a tolerance of 1e-7 of the scale leaves an error near 1e-14 of it.
template <class F>
RootResult newton_in_bracket(F&& f, double lo, double hi, bool rising, double x0, double x_tolerance,
                             int max_iterations) {
  double x = (x0 > lo && x0 < hi) ? x0 : 0.5 * (lo + hi);
  for (int i = 1; i <= max_iterations; ++i) {
    const auto [fx, dfx] = f(x);
    if (fx == 0.0) return {x, i, true};
    if ((fx < 0.0) == rising) lo = x; else hi = x;
    double next = x - fx / dfx;
    // Fall back to bisection when Newton leaves the bracket or the derivative is useless.
    const bool newton = next > lo && next < hi;
    if (!newton) next = 0.5 * (lo + hi);
    if ((newton && std::abs(next - x) <= x_tolerance) || hi - lo <= x_tolerance) return {next, i, true};
    x = next;
  }
  return {x, max_iterations, false};
}

// The same when the sign pattern is not known in advance: f(lo) and f(hi) must differ in sign
// (or one be zero); f(lo) is evaluated once to find out which way f runs.
template <class F>
RootResult newton_bracketed(F&& f, double lo, double hi, double x0, double x_tolerance, int max_iterations) {
  const double f_lo = f(lo).first;
  if (f_lo == 0.0) return {lo, 0, true};
  return newton_in_bracket(f, lo, hi, f_lo < 0.0, x0, x_tolerance, max_iterations);
}

// Plain bisection on a sign change of f(x) (a value, not a pair).
template <class F>
RootResult bisect(F&& f, double lo, double hi, double x_tolerance, int max_iterations) {
  const double f_lo = f(lo);
  if (f_lo == 0.0) return {lo, 0, true};
  const bool rising = f_lo < 0.0;
  for (int i = 1; i <= max_iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if (fm == 0.0 || hi - lo <= x_tolerance) return {mid, i, true};
    if ((fm < 0.0) == rising) lo = mid; else hi = mid;
  }
  return {0.5 * (lo + hi), max_iterations, false};
}

}  // namespace offroad::tyre
