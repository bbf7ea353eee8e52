// Study files (kind: study): one scenario run over the cartesian product of override values (a grid),
// each case's metrics one row of a results table, and a plot of one metric against one parameter.
// Keys and outputs: docs/scenarios.md (studies). Running the cases: scenarios/run/study_run.h; the
// commands: scenarios/commands/study_command.h.
//
// Cases are numbered from 1 in grid order, the first grid key outermost.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "scenarios/spec/compiled_scenario.h"
#include "scenarios/spec/scenario.h"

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

// Compiles the scenario with each case's overrides (scenarios/spec/compiled_scenario.h), so that a
// bad value fails before anything runs. Errors name the study file's position of the value that
// caused them. Returns the cases, in order. Throws InputError.
std::vector<CompiledScenario> compile_cases(const Study& study, const std::vector<std::size_t>& numbers);


}  // namespace offroad::scenarios
