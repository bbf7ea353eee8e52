#include "scenarios/commands/tyre_table.h"

#include <cstdio>
#include <numbers>
#include <optional>

#include "scenarios/io/csv.h"

namespace offroad::scenarios {

std::vector<TyreTableRow> compute_tyre_table(const tyre::TyreModel& model, const std::vector<double>& loads_N,
                                             const std::vector<double>& slips, const std::vector<double>& slip_angles_rad,
                                             double speed_mps, const tyre::SoilProfile* history) {
  std::vector<tyre::OperatingPoint> points;
  points.reserve(loads_N.size() * slips.size() * slip_angles_rad.size());
  for (double w : loads_N)
    for (double s : slips)
      for (double a : slip_angles_rad) {
        tyre::OperatingPoint op{s, a, w, speed_mps};
        op.history = history;
        points.push_back(op);
      }
  // Along a line of slip angles the previous solution is a good start (tyre::evaluate_lines).
  std::vector<tyre::TyreForces> forces(points.size());
  tyre::evaluate_lines(model, points, forces);
  std::vector<TyreTableRow> rows;
  rows.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) rows.push_back({points[i], forces[i]});
  return rows;
}

namespace {
void put(std::ostream& out, const std::optional<double>& v) {
  out << ',';
  if (!v) return;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", *v);
  out << buf;
}
}  // namespace

void write_tyre_csv(std::ostream& out, const std::vector<TyreTable>& tables) {
  out << kTyreCsvHeader << '\n';
  for (const TyreTable& t : tables) {
    const std::string soil = csv_field(t.soil);  // a soil file's name is free text
    for (const TyreTableRow& r : t.rows) {
      out << t.model;
      put(out, r.point.load_N);
      put(out, r.point.slip);
      put(out, r.point.slip_angle_rad * 180.0 / std::numbers::pi);
      put(out, r.forces.fx_N);
      put(out, r.forces.fy_N);
      put(out, r.forces.fz_N);
      put(out, r.forces.mz_Nm);
      put(out, r.forces.rolling_resistance_N);
      put(out, r.forces.sinkage_m);
      put(out, r.forces.contact_length_m);
      put(out, r.forces.axle_torque_Nm);
      out << ',' << soil << '\n';
    }
  }
}

}  // namespace offroad::scenarios
