// Running a study's cases, sharding them, and the results table they make.
//
// A case is a pure function of its overrides: runs share nothing mutable (each has its own
// sim::World and Tractor; the tyre maps they share are immutable, from the study's vehicle::TyreMapCache), so the
// results are the same whatever the thread count or the sharding.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "scenarios/io/units.h"  // number_text, the results' cells
#include "scenarios/run/runner.h"
#include "scenarios/spec/study_file.h"

namespace offroad::scenarios {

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
// The rows of cases `numbers`, whose runs ended with `summaries` (in the same order).
std::vector<ResultRow> result_rows(const Study& study, const std::vector<std::size_t>& numbers,
                                   const std::vector<RunSummary>& summaries);

struct RunCasesOptions {
  int jobs = 1;                                   // threads
  const std::atomic<bool>* interrupt = nullptr;   // set to end the runs early ("interrupted"); no case starts after it
  // Called after each case from the worker thread that ran it, with the count done so far; must
  // be thread-safe. May be empty.
  std::function<void(std::size_t)> on_done;
  std::string runs_dir;  // each case's time series and summary in RUNS_DIR/case-NNNN; empty: none
  // The tyre maps every case takes from; null: a store of this call's own, shared by its cases.
  vehicle::TyreMapCache* maps = nullptr;
};

// Runs the cases (cases[i] is case numbers[i]) and returns their summaries in that order. A
// case that throws stops the study (cases already running finish): the exception of the
// lowest-numbered failing case is rethrown, an InputError as it is, anything else as
// std::runtime_error naming the case.
std::vector<RunSummary> run_cases(const std::vector<CompiledScenario>& cases, const std::vector<std::size_t>& numbers,
                                  const RunCasesOptions& options);

// The results table: header `case,<grid keys>,stop_reason,<metrics>`, one line per row.
std::vector<std::string> results_columns(const Study& study);
std::vector<std::string> result_cells(const ResultRow& row);  // a row's cells, in the columns' order
std::string results_header(const Study& study);
std::string results_csv(const Study& study, const std::vector<ResultRow>& rows);

// Reads a results CSV written for `study` (a shard's or the whole), checking its header and that
// each row's parameters are those of its case. Throws InputError naming the file and line.
struct ReadRow {
  ResultRow row;
  int line = 0;
};
std::vector<ReadRow> read_results_csv(const Study& study, const std::string& path);

}  // namespace offroad::scenarios
