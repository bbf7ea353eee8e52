#include "scenarios/run/outputs.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "scenarios/io/output_file.h"
#include "scenarios/io/yaml_writer.h"
#include "scenarios/run/metrics.h"

namespace offroad::scenarios {

namespace {

// Time-series cells, as "%.9g": the first of a row, and the others with their comma.
// A value as the time series prints it: the one format of its cells, for the file and the
// in-memory copy alike.
struct PrintedValue {
  char text[32];
  explicit PrintedValue(double v) { std::snprintf(text, sizeof text, "%.9g", v); }
};
void put_first(std::string& row, double v) { row += PrintedValue(v).text; }
void put(std::string& row, double v) {
  row += ',';
  row += PrintedValue(v).text;
}

}  // namespace

std::string trailer_columns() {
  std::string h = ",hitch_pull_N,hitch_lateral_N,hitch_vertical_N,articulation_rad,trailer_x_m,trailer_y_m";
  for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels)
    for (const char* q : {"slip", "slip_angle_rad", "Fx_N", "Fy_N", "Fz_N", "sinkage_m", "brake_torque_Nm"}) {
      h += ",";
      h += vehicle::name(w);
      h += "_";
      h += q;
    }
  return h;
}

std::string timeseries_header(const vehicle::Tractor& tractor, const vehicle::Trailer* trailer) {
  std::string h =
      "time_s,x_m,y_m,z_m,heading_rad,forward_speed_mps,lateral_speed_mps,yaw_rate_radps,lateral_acceleration_mps2,"
      "roll_rad,pitch_rad,steer_rad,engine_speed_radps,throttle,gear,drawbar_N,path_deviation_m";
  for (vehicle::Wheel w : vehicle::all_wheels) {
    for (const char* q : {"slip", "slip_angle_rad", "Fx_N", "Fy_N", "Fz_N", "Mz_Nm", "sinkage_m"}) {
      h += ",";
      h += vehicle::name(w);
      h += "_";
      h += q;
    }
  }
  // A mounted implement's lift and draft, only when there is one (other runs keep their columns).
  if (tractor.implement(vehicle::Mount::rear) != nullptr) h += ",lift_m,implement_draft_N,implement_vertical_N";
  if (tractor.implement(vehicle::Mount::front) != nullptr) h += ",front_lift_m";
  h += ",load_transfer_ratio";  // appended: the columns before it keep their places
  if (trailer != nullptr) h += trailer_columns();
  return h;
}

TimeSeriesWriter::TimeSeriesWriter(const Simulation& simulation, const std::string& path)
    : tractor_(simulation.tractor()), trailer_(simulation.trailer()), file_(path) {
  file_.write(timeseries_header(tractor_, trailer_));
  file_.write("\n");
}

void timeseries_row(const vehicle::Tractor& t, const vehicle::Trailer* trailer, const StepState& st,
                    std::vector<double>& row) {
  const Eigen::Vector3d p = t.position();
  const vehicle::TractorControls& c = *st.controls;
  row.clear();
  for (double q : {st.time_s, p.x(), p.y(), p.z(), st.heading_rad, st.forward_mps, st.lateral_mps, st.yaw_rate_radps,
                   st.lateral_acceleration_mps2, st.roll_rad, st.pitch_rad, t.steer_angle_rad(),
                   t.driveline().state().engine_speed_radps, c.drive.throttle, static_cast<double>(c.drive.gear),
                   t.drawbar_force_N(), st.path_deviation_m})
    row.push_back(q);
  for (vehicle::Wheel w : vehicle::all_wheels) {
    const vehicle::WheelForces& f = t.wheel(w).forces();
    const bool contact = t.wheel(w).in_contact();
    for (double q : {f.slip, f.slip_angle_rad, contact ? f.force_tyre_frame.x() : 0.0, contact ? f.force_tyre_frame.y() : 0.0,
                     contact ? f.force_tyre_frame.z() : 0.0, contact ? f.mz_Nm : 0.0, f.sinkage_m})
      row.push_back(q);
  }
  if (const vehicle::MountedImplement* rear = t.implement(vehicle::Mount::rear))
    for (double q : {rear->lift_m(), rear->draft_N(), rear->vertical_force_N()}) row.push_back(q);
  if (const vehicle::MountedImplement* front = t.implement(vehicle::Mount::front)) row.push_back(front->lift_m());
  row.push_back(load_transfer_ratio(st.wheel_load_N));
  if (trailer != nullptr) {
    for (double q : {st.hitch_pull_N, st.hitch_lateral_N, st.hitch_vertical_N, st.articulation_rad, st.trailer_axle_xy.x(),
                     st.trailer_axle_xy.y()})
      row.push_back(q);
    for (vehicle::TrailerWheel w : vehicle::all_trailer_wheels) {
      const vehicle::WheelForces& f = trailer->wheel(w).forces();
      const bool contact = trailer->wheel(w).in_contact();
      for (double q : {f.slip, f.slip_angle_rad, contact ? f.force_tyre_frame.x() : 0.0, contact ? f.force_tyre_frame.y() : 0.0,
                       contact ? f.force_tyre_frame.z() : 0.0, f.sinkage_m, trailer->brake_torque_Nm(w)})
        row.push_back(q);
    }
  }
}

void TimeSeriesWriter::on_row(const StepState& st) {
  timeseries_row(tractor_, trailer_, st, values_);
  row_.clear();
  for (std::size_t i = 0; i < values_.size(); ++i) (i == 0 ? put_first : put)(row_, values_[i]);
  row_ += '\n';
  file_.write(row_);
  ++rows_;
}

void TimeSeriesWriter::close(const RunSummary&) { file_.commit(); }

TimeSeriesRecorder::TimeSeriesRecorder(const Simulation& simulation, InMemoryTimeSeries& series)
    : tractor_(simulation.tractor()), trailer_(simulation.trailer()), series_(series) {
  // The header is the one list of the columns; the recorder takes its names from it.
  series_.columns.clear();
  const std::string header = timeseries_header(tractor_, trailer_);
  for (std::size_t start = 0;;) {
    const std::size_t comma = header.find(',', start);
    series_.columns.push_back(header.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  series_.values.assign(series_.columns.size(), {});
}

void TimeSeriesRecorder::on_row(const StepState& st) {
  timeseries_row(tractor_, trailer_, st, row_);
  if (row_.size() != series_.columns.size())
    throw std::logic_error("time series row of " + std::to_string(row_.size()) + " values under " +
                           std::to_string(series_.columns.size()) + " columns");
  for (std::size_t i = 0; i < row_.size(); ++i) series_.values[i].push_back(std::strtod(PrintedValue(row_[i]).text, nullptr));
}

void SummaryWriter::close(const RunSummary& summary) { write_file_atomically(path_, summary_yaml(summary) + provenance_); }

void ProgressLine::after_step(const StepState& st, RunSummary&, StopRequest&) {
  const auto wall = std::chrono::steady_clock::now();
  if (wall - last_ > std::chrono::milliseconds(250)) {
    std::fprintf(stderr, "\r%s: t = %6.2f / %.2f s", s_.name.c_str(), st.time_s, s_.duration_s);
    std::fflush(stderr);
    last_ = wall;
  }
}

void ProgressLine::finish(const StepState&, RunSummary& summary) {
  std::fprintf(stderr, "\r%s: t = %6.2f / %.2f s, %s\n", s_.name.c_str(), summary.end_time_s, s_.duration_s,
               summary.stop_reason.c_str());
}

double RunSummary::metric(const std::string& name) const {
  for (const auto& [k, v] : metrics)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

std::string summary_yaml(const RunSummary& s) {
  std::ostringstream y;
  y << "# offroad run summary; SI units (names say them)\n";
  y << "scenario: " << yaml_quoted(s.scenario) << "\n";  // a name such as null or 0x10 stays text
  y << "stop_reason: " << s.stop_reason << "\n";
  y << "interrupted: " << (s.interrupted ? "true" : "false") << "\n";
  y << "frames: " << s.frames << "\n";
  y << "metrics:\n";
  char buf[64];
  for (const auto& [k, v] : s.metrics) {
    std::snprintf(buf, sizeof buf, "%.9g", v);
    y << "  " << k << ": " << (std::isfinite(v) ? buf : "null") << "\n";
  }
  // Why a metric has no value; and the abnormal end, if any.
  y << "undefined:" << (s.undefined.empty() ? " {}" : "") << "\n";
  for (const auto& [k, why] : s.undefined) y << "  " << k << ": " << yaml_quoted(why) << "\n";
  y << "warnings:" << (s.warnings.empty() ? " []" : "") << "\n";
  for (const std::string& w : s.warnings) y << "  - " << yaml_quoted(w) << "\n";
  if (!s.passes.empty()) {
    // Each pass over the ground (terrain memory): what the ground gave and kept.
    y << "passes:\n";
    auto number = [&](double v) {
      std::snprintf(buf, sizeof buf, "%.6g", v);
      return std::isfinite(v) ? std::string(buf) : std::string("null");
    };
    for (const PassSummary& p : s.passes)
      y << "  - {pass: " << p.number << ", direction: " << (p.forward ? "forward" : "backward")
        << ", start_s: " << number(p.start_s) << ", end_s: " << number(p.end_s) << ", distance_m: " << number(p.distance_m)
        << ", rolling_resistance_N: " << number(p.rolling_resistance_N) << ", rut_depth_m: " << number(p.rut_depth_m)
        << "}\n";
  }
  y << "events:" << (s.events.empty() ? " []" : "") << "\n";
  for (const SummaryEvent& e : s.events) {
    std::snprintf(buf, sizeof buf, "%.6g", e.time_s);
    y << "  - {kind: " << e.kind << ", time_s: " << buf;
    if (e.wheel) y << ", wheel: " << vehicle::name(*e.wheel);
    std::snprintf(buf, sizeof buf, "%.9g", e.value);
    y << ", value: " << (std::isfinite(e.value) ? buf : ".nan") << ", what: \"" << e.what << "\"}\n";
  }
  return y.str();
}

}  // namespace offroad::scenarios
