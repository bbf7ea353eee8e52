// Studies (kind: study): one scenario run over the cartesian product of override values (a grid),
// each case's metrics one row of a results table, and a plot of one metric against one parameter.
// Keys and outputs: docs/scenarios.md (studies). The commands that use this are in scenarios/study_command.h.
//
// Cases are numbered from 1 in grid order, the first grid key outermost. A case is a pure function
// of its overrides: runs share nothing mutable (each has its own sim::World and Tractor; the tyre
// maps they share are immutable, vehicle::shared_tyre_map), so the results are the same whatever
// the thread count or the sharding.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/runner.h"
#include "scenarios/scenario.h"
#include "scenarios/yaml_reader.h"

namespace offroad::scenarios {

// An override of the scenario with the place in the study file that gave it, for messages.
struct StudySetting {
  std::string key;    // dotted key of the scenario file; "tractor.KEY" goes to the tractor file
  std::string value;  // as written
  std::string where;  // "study.yaml:7:22"
};

struct StudyParameter {
  std::string key;
  std::vector<std::string> values;  // as written, in the file's order
  std::vector<std::string> where;   // of each value
};

struct StudyPlot {
  bool enabled = false;
  std::string x;        // a grid key
  std::string y;        // a metric of the results
  std::string series;   // a grid key, one line per value; empty: one line
  std::string title;
  std::string x_label;  // default: the grid key, with the unit its values are written in
  std::string y_label;  // default: the metric's name, with y_unit
  std::string y_unit;   // unit the y axis is drawn in ("deg"); empty: SI as in the results
  double y_unit_si = 1.0;  // SI value of one y_unit
};

struct Study {
  std::string file;           // the study file, as given
  std::string name;           // names the plot file; letters, digits, '.', '_', '-'
  std::string description;
  std::string scenario_path;  // resolved against the study file's folder
  std::vector<StudySetting> set;       // every case
  std::vector<StudyParameter> grid;    // first key outermost
  std::vector<std::string> metrics;    // result columns, in this order
  StudyPlot plot;

  std::size_t case_count() const;
  // The grid's values of case `number` (1-based), one per grid key.
  std::vector<std::string> case_values(std::size_t number) const;
  // Its overrides: `set`, then the grid's values.
  std::vector<StudySetting> case_settings(std::size_t number) const;
};

// Every metric run_scenario reports, in the order it reports them (the default `metrics`).
const std::vector<std::string>& known_metrics();

// Reads and checks the study file itself (keys, grid, metrics, plot). Throws InputError.
Study load_study(const std::string& path);

// Loads the scenario with each case's overrides, and the tractor, tyres and soils it names, so
// that a bad value fails before anything runs. Errors name the study file's position of the value
// that caused them. Returns the scenarios of the cases, in order. Throws InputError.
std::vector<Scenario> validate_cases(const Study& study, const std::vector<std::size_t>& numbers);

// Shard I of N (1-based): cases I, I + N, I + 2N, ...
struct Shard {
  int index = 1;
  int count = 1;
};
// "2/3" -> {2, 3}. Throws InputError naming the --shard option.
Shard parse_shard(std::string_view text);
std::vector<std::size_t> shard_cases(std::size_t case_count, const Shard& shard);

// One row of the results, as text, exactly as written to the CSV.
struct ResultRow {
  std::size_t number = 0;           // case, 1-based
  std::vector<std::string> values;  // the grid's, as written
  std::string stop_reason;
  std::vector<std::string> metrics; // in the study's order; empty: absent for this case
};

ResultRow result_row(const Study& study, std::size_t number, const RunSummary& summary);

struct RunCasesOptions {
  int jobs = 1;                                   // threads
  const std::atomic<bool>* interrupt = nullptr;   // set to end the runs early ("interrupted")
  // Called after each case from the worker thread that ran it, with the count done so far; must
  // be thread-safe. May be empty.
  std::function<void(std::size_t)> on_done;
  std::string runs_dir;  // each case's time series and summary in RUNS_DIR/case-NNNN; empty: none
};

// Runs the cases (scenarios[i] is case numbers[i]) and returns their summaries in that order. A
// case that throws stops the study (cases already running finish): the exception of the
// lowest-numbered failing case is rethrown, an InputError as it is, anything else as
// std::runtime_error naming the case.
std::vector<RunSummary> run_cases(const std::vector<Scenario>& scenarios, const std::vector<std::size_t>& numbers,
                                  const RunCasesOptions& options);

// The results table: header `case,<grid keys>,stop_reason,<metrics>`, one line per row.
std::string results_header(const Study& study);
std::string results_csv(const Study& study, const std::vector<ResultRow>& rows);

// Reads a results CSV written for `study` (a shard's or the whole), checking its header and that
// each row's parameters are those of its case. Throws InputError naming the file and line.
struct ReadRow {
  ResultRow row;
  int line = 0;
};
std::vector<ReadRow> read_results_csv(const Study& study, const std::string& path);

// The gnuplot script of the study's plot from its rows (output token @OUTPUT@, gnuplot.h).
std::string study_plot_script(const Study& study, const std::vector<ResultRow>& rows);

}  // namespace offroad::scenarios
