// `offroad sweep STUDY.yaml` and `offroad merge STUDY.yaml SHARD.csv...`: a study's cases on threads
// or in shards on a cluster, their results table and plot (docs/scenarios.md (studies)).
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "scenarios/io/input_error.h"
#include "scenarios/run/study_run.h"

namespace offroad::scenarios {

struct SweepCommandOptions {
  std::string file;      // the study
  int jobs = 1;          // threads; 0: one a processor core
  std::string shard;     // "I/N"; empty: every case
  std::string out_dir;   // default out/<study name>
  bool quiet = false;    // no progress line and no closing line
  bool runs = false;     // also each case's time series and summary, in DIR/runs/case-NNNN
};

// Writes DIR/results.csv and DIR/NAME.png (when the study has a plot), or with a shard
// DIR/results-shard-I-of-N.csv only. Exit status: 0 done, 130 interrupted (nothing written).
// Bad input throws InputError before any case runs and before anything is written.
int sweep_command(const SweepCommandOptions& options);

// A study's every case run on `jobs` threads (0: one a processor core, as --jobs) and the rows of its
// results table, as `offroad sweep` writes them into results.csv (results_columns, result_cells);
// nothing is written. When `interrupt` was set the runs end early and there are no rows. Bad input
// throws InputError before any case runs (`jobs_origin` names the thread count in it).
struct StudyResults {
  Study study;
  std::vector<ResultRow> rows;
  bool interrupted = false;
};
StudyResults run_study(const std::string& file, int jobs, const std::atomic<bool>* interrupt = nullptr,
                       const Origin& jobs_origin = Origin{"offroad", "--jobs"});

struct MergeCommandOptions {
  std::string study;
  std::vector<std::string> shards;  // results CSVs of shards (or of the whole study)
  std::string out_dir;              // default out/<study name>
  bool quiet = false;
};

// Joins the shards' rows into DIR/results.csv, in case order, and draws DIR/NAME.png. Each shard
// must have the study's header and each row the parameters of its case; together they must hold
// every case exactly once. Throws InputError otherwise, before anything is written.
int merge_command(const MergeCommandOptions& options);

// `offroad check` for every kind of file: a study is checked with every case's overrides (as a
// sweep would, without running); anything else as check_file does. Throws InputError.
std::string check_any_file(const std::string& path);

}  // namespace offroad::scenarios
