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

std::string tyre_csv_header() {
  std::string header = "model";
  for (const TyreTableColumn& c : kTyreTableColumns) (header += ',') += c.name;
  return header + ",soil";
}

void write_tyre_csv(std::ostream& out, const std::vector<TyreTable>& tables) {
  out << tyre_csv_header() << '\n';
  for (const TyreTable& t : tables) {
    const std::string soil = csv_field(t.soil);  // a soil file's name is free text
    for (const TyreTableRow& r : t.rows) {
      out << t.model;
      for (const TyreTableColumn& c : kTyreTableColumns) put(out, c.value(r.point, r.forces));
      out << ',' << soil << '\n';
    }
  }
}

}  // namespace offroad::scenarios
