#include "tyre/tyre_model.h"

namespace offroad::tyre {

std::string_view to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok: return "ok";
    case SolveStatus::not_converged: return "not converged";
    case SolveStatus::no_bracket: return "root not bracketed";
  }
  return "unknown";
}

void evaluate_lines(const TyreModel& model, std::span<const OperatingPoint> points, std::span<TyreForces> out) {
  WarmStart warm;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const OperatingPoint& p = points[i];
    if (i > 0) {
      const OperatingPoint& q = points[i - 1];
      if (p.load_N != q.load_N || p.slip != q.slip || p.speed_mps != q.speed_mps) warm = WarmStart{};
    }
    out[i] = model.evaluate(p, &warm);
  }
}

}  // namespace offroad::tyre
