// The run's files and terminal output, as run observers: the time series (timeseries.csv), the
// summary (summary.yaml), and the progress line. Files stream to temporaries that are renamed into
// place at close, once the run is whole; a run that fails on the way leaves none of them.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "render/output_file.h"
#include "scenarios/run/run_loop.h"

namespace offroad::scenarios {

// Columns of the time series, in order (docs/scenarios.md, "Outputs"): the tractor's, a mounted
// implement's when it carries one, and a trailer's when there is one (other runs keep their columns).
std::string timeseries_header(const vehicle::Tractor& tractor, const vehicle::Trailer* trailer = nullptr);
// The trailer's columns, as they end the header of a run with a trailer (each after a comma).
std::string trailer_columns();

// One row of the time series, in the header's columns, as numbers (before they are printed): what
// the file and the in-memory time series both take. `row` is cleared first, its capacity reused.
void timeseries_row(const vehicle::Tractor& tractor, const vehicle::Trailer* trailer, const StepState& st,
                    std::vector<double>& row);

class TimeSeriesWriter : public RunObserver {
 public:
  TimeSeriesWriter(const Simulation& simulation, const std::string& path);
  void on_row(const StepState& st) override;
  void close(const RunSummary& summary) override;
  long rows() const { return rows_; }

 private:
  const vehicle::Tractor& tractor_;
  const vehicle::Trailer* trailer_;
  render::TemporaryFile file_;
  std::vector<double> values_;  // one row, its capacity reused
  std::string row_;             // the same as a line, likewise
  long rows_ = 0;
};

// The time series kept in memory (library callers: the Python module), column by column under the
// header's names, each value as timeseries.csv prints it ("%.9g" read back), so that it equals the
// file's cells.
struct InMemoryTimeSeries {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> values;  // values[column][row]
};

class TimeSeriesRecorder : public RunObserver {
 public:
  TimeSeriesRecorder(const Simulation& simulation, InMemoryTimeSeries& series);
  void on_row(const StepState& st) override;

 private:
  const vehicle::Tractor& tractor_;
  const vehicle::Trailer* trailer_;
  InMemoryTimeSeries& series_;
  std::vector<double> row_;
};

class SummaryWriter : public RunObserver {
 public:
  // `provenance`: the YAML that ends the file (spec/provenance.h), how the run was made.
  SummaryWriter(std::string path, std::string provenance) : path_(std::move(path)), provenance_(std::move(provenance)) {}
  void close(const RunSummary& summary) override;

 private:
  std::string path_, provenance_;
};

// "\rNAME: t = T / D s" on standard error four times a second, and the closing line.
class ProgressLine : public RunObserver {
 public:
  explicit ProgressLine(const Scenario& scenario) : s_(scenario) {}
  void after_step(const StepState& st, RunSummary& summary, StopRequest& stop) override;
  void finish(const StepState& st, RunSummary& summary) override;

 private:
  const Scenario& s_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace offroad::scenarios
