#include "scenarios/commands/study_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "scenarios/io/gnuplot.h"
#include "scenarios/io/interrupt.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/provenance.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/commands/study_plots.h"
#include "scenarios/run/study_run.h"
#include "scenarios/spec/study_file.h"
#include "scenarios/io/yaml_reader.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

std::string out_dir_of(const std::string& given, const Study& st) {
  return given.empty() ? (fs::path("out") / st.name).string() : given;
}

// "stall 12, end of time 3": the stop reasons and how often, in order of first appearance.
std::string stop_reason_counts(const std::vector<ResultRow>& rows) {
  std::vector<std::pair<std::string, int>> counts;
  for (const ResultRow& r : rows) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == r.stop_reason; });
    if (it == counts.end())
      counts.push_back({r.stop_reason, 1});
    else
      ++it->second;
  }
  std::string text;
  for (const auto& [reason, n] : counts) {
    if (!text.empty()) text += ", ";
    text += reason + " " + std::to_string(n);
  }
  return text;
}

// Checks that the output folder can be made and the files written there, then makes it: before any work.
void prepare_outputs(const std::string& dir, const std::vector<std::string>& files) {
  check_output_folder("--out", dir);
  for (const std::string& f : files) check_replaceable("--out", f);
  OutputFolder(dir).keep();
}


// The cases that ended in an abnormal state (stuck, sliding downhill, rolled over, numerical
// trouble), each case's first warning, the first few on standard error; their summaries say all.
void warn_abnormal_ends(const std::string& study, const std::vector<std::size_t>& numbers,
                        const std::vector<RunSummary>& summaries) {
  constexpr std::size_t kShown = 5;
  std::size_t abnormal = 0;
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    if (summaries[i].warnings.empty()) continue;
    if (++abnormal <= kShown)
      std::fprintf(stderr, "offroad: warning: %s case %zu: %s\n", study.c_str(), numbers[i], summaries[i].warnings[0].c_str());
  }
  if (abnormal > kShown)
    std::fprintf(stderr, "offroad: warning: %s: %zu more cases ended in an abnormal state (%zu of %zu)\n", study.c_str(),
                 abnormal - kShown, abnormal, summaries.size());
}
// The threads of --jobs (0: one a processor core); `origin` names it in the error.
int thread_count(const Origin& origin, int jobs) {
  if (jobs < 0 || jobs > 1024)
    throw InputError(origin.where, origin.key, std::to_string(jobs), "must be in [0, 1024] (0: one a processor core)");
  return jobs == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : jobs;
}
}  // namespace

StudyResults run_study(const std::string& file, int jobs, const std::atomic<bool>* interrupt, const Origin& jobs_origin) {
  StudyResults r{load_study(file), {}, false};
  RunCasesOptions ro;
  ro.jobs = thread_count(jobs_origin, jobs);
  ro.interrupt = interrupt;
  const std::vector<std::size_t> numbers = shard_cases(r.study.case_count(), Shard{});
  const std::vector<RunSummary> summaries = run_cases(compile_cases(r.study, numbers), numbers, ro);
  r.interrupted = interrupt != nullptr && interrupt->load();
  if (r.interrupted) return r;
  r.rows = result_rows(r.study, numbers, summaries);
  return r;
}

int sweep_command(const SweepCommandOptions& o) {
  const Study st = load_study(o.file);
  const int jobs = thread_count(Origin{"offroad", "--jobs"}, o.jobs);
  const bool sharded = !o.shard.empty();
  Shard shard;
  if (sharded) shard = parse_shard(o.shard);
  std::vector<std::size_t> numbers = shard_cases(st.case_count(), shard);
  const std::vector<CompiledScenario> cases = compile_cases(st, numbers);

  const std::string dir = out_dir_of(o.out_dir, st);
  const std::string csv_path =
      (fs::path(dir) / (sharded ? "results-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".csv"
                                : std::string("results.csv")))
          .string();
  const bool plotting = !sharded && st.plot.enabled;
  const std::string png_path = (fs::path(dir) / (st.name + ".png")).string();
  const std::string provenance_path =
      (fs::path(dir) / (sharded ? "provenance-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".yaml"
                                : std::string("provenance.yaml")))
          .string();
  if (plotting) require_gnuplot("plot");
  std::vector<std::string> outputs{csv_path, provenance_path};
  if (plotting) outputs.push_back(png_path);
  prepare_outputs(dir, outputs);

  const bool progress = !o.quiet && ::isatty(STDERR_FILENO);
  std::mutex progress_mutex;
  RunCasesOptions ro;
  ro.jobs = jobs;
  if (o.runs) ro.runs_dir = (fs::path(dir) / "runs").string();
  if (progress) {
    ro.on_done = [&](std::size_t done) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      std::fprintf(stderr, "\r%s: %zu / %zu cases", st.name.c_str(), done, numbers.size());
      std::fflush(stderr);
    };
  }
  std::vector<RunSummary> summaries;
  {
    const InterruptGuard interrupt;
    ro.interrupt = interrupt.flag();
    try {
      summaries = run_cases(cases, numbers, ro);
    } catch (...) {
      if (progress) std::fputc('\n', stderr);
      throw;
    }
    if (progress) std::fputc('\n', stderr);
    if (interrupt.interrupted()) {
      std::fprintf(stderr, "%s: interrupted; no results written\n", st.name.c_str());
      return interrupt.exit_status();
    }
  }

  const std::vector<ResultRow> rows = result_rows(st, numbers, summaries);
  write_file_atomically(csv_path, results_csv(st, rows));
  write_file_atomically(provenance_path, study_provenance_yaml(st.name, o.file, cases));
  warn_abnormal_ends(st.name, numbers, summaries);
  if (plotting) run_gnuplot(study_plot_script(st, rows, metric_upper_limit(st.plot.y, cases)), png_path);
  if (!o.quiet) {
    std::printf("%s: %zu %s (%s); results in %s%s%s\n", st.name.c_str(), rows.size(), rows.size() == 1 ? "case" : "cases",
                stop_reason_counts(rows).c_str(), csv_path.c_str(), plotting ? ", plot " : "",
                plotting ? png_path.c_str() : "");
  }
  return 0;
}

int merge_command(const MergeCommandOptions& o) {
  const Study st = load_study(o.study);
  if (o.shards.empty()) throw InputError("offroad", "merge", std::nullopt, "give the shards' results files");
  std::map<std::size_t, std::pair<ResultRow, std::string>> by_case;  // case -> row, where it was read
  for (const std::string& path : o.shards) {
    for (ReadRow& r : read_results_csv(st, path)) {
      const std::string where = path + ":" + std::to_string(r.line);
      const auto [it, inserted] = by_case.emplace(r.row.number, std::make_pair(r.row, where));
      if (!inserted)
        throw InputError(where, "case", std::to_string(r.row.number), "also in " + it->second.second);
    }
  }
  std::vector<std::size_t> missing;
  for (std::size_t n = 1; n <= st.case_count(); ++n)
    if (!by_case.count(n)) missing.push_back(n);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t i = 0; i < missing.size() && i < 10; ++i) {
      if (i > 0) list += ", ";
      list += std::to_string(missing[i]);
    }
    if (missing.size() > 10) list += ", ...";
    throw InputError("offroad", "merge", std::nullopt,
                     std::to_string(missing.size()) + " of the " + std::to_string(st.case_count()) + " cases of study '" +
                         st.name + "' are in no shard (" + list + ")");
  }
  std::vector<ResultRow> rows;
  for (auto& [n, row_where] : by_case) rows.push_back(std::move(row_where.first));

  const std::string dir = out_dir_of(o.out_dir, st);
  const std::string csv_path = (fs::path(dir) / "results.csv").string();
  const std::string png_path = (fs::path(dir) / (st.name + ".png")).string();
  if (st.plot.enabled) require_gnuplot("plot");
  // The plot's y limit comes from the cases (their steering stop, their duration): compiled, as a
  // sweep does, before anything is written.
  const std::optional<MetricLimit> y_limit =
      st.plot.enabled ? metric_upper_limit(st.plot.y, compile_cases(st, shard_cases(st.case_count(), Shard{})))
                      : std::nullopt;
  prepare_outputs(dir, st.plot.enabled ? std::vector<std::string>{csv_path, png_path} : std::vector<std::string>{csv_path});
  write_file_atomically(csv_path, results_csv(st, rows));
  if (st.plot.enabled) run_gnuplot(study_plot_script(st, rows, y_limit), png_path);
  if (!o.quiet) {
    std::printf("%s: %zu cases from %zu %s (%s); results in %s%s%s\n", st.name.c_str(), rows.size(), o.shards.size(),
                o.shards.size() == 1 ? "file" : "files", stop_reason_counts(rows).c_str(), csv_path.c_str(),
                st.plot.enabled ? ", plot " : "", st.plot.enabled ? png_path.c_str() : "");
  }
  return 0;
}

std::string check_any_file(const std::string& path) {
  if (kind_of_file(path) == "study") {
    const Study st = load_study(path);
    compile_cases(st, shard_cases(st.case_count(), Shard{}));
    return "study '" + st.name + "', " + std::to_string(st.case_count()) + (st.case_count() == 1 ? " case" : " cases");
  }
  return check_file(path);
}

}  // namespace offroad::scenarios
