#include "scenarios/run/study_run.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "scenarios/io/csv.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

std::string csv_line(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(fields[i]);
  }
  return line + "\n";
}

struct CsvRecord {
  std::vector<std::string> fields;
  std::vector<int> columns;  // where each field starts in its line, 1-based
  int line = 0;              // where the record starts, 1-based
  bool ended = true;         // a line end follows the record (the writer ends every row with one)
};

std::vector<CsvRecord> parse_csv(const std::string& text, const std::string& path) {
  std::vector<CsvRecord> records;
  CsvRecord rec;
  std::string field;
  bool quoted = false, field_started = false;
  int line = 1;
  rec.line = 1;
  int column = 1;  // of the field being read
  std::size_t line_start = 0;
  auto end_field = [&] {
    rec.fields.push_back(std::move(field));
    rec.columns.push_back(column);
    field.clear();
    field_started = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        field += c;
      }
      continue;
    }
    if (c == '"' && !field_started) {
      quoted = field_started = true;
    } else if (c == ',') {
      end_field();
      column = static_cast<int>(i - line_start) + 2;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      end_field();
      records.push_back(std::move(rec));
      rec = CsvRecord{};
      rec.line = ++line;
      column = 1;
      line_start = i + 1;
    } else {
      field += c;
      field_started = true;
    }
  }
  if (quoted) throw InputError(path + ":" + std::to_string(line), "a quoted field is not closed");
  if (field_started || !rec.fields.empty()) {
    end_field();
    rec.ended = false;
    records.push_back(std::move(rec));
  }
  return records;
}


}  // namespace

// without loss, and a value prints the same wherever it was computed.
Shard parse_shard(std::string_view text) {
  const std::string rule =
      "must be I/N, whole numbers with 1 <= I <= N (shard I runs cases I, I+N, I+2N, ...), e.g. --shard 2/3";
  const std::size_t slash = text.find('/');
  Shard s;
  auto whole = [](std::string_view t, int& out) {
    if (t.empty() || t.size() > 6 || t.find_first_not_of("0123456789") != std::string_view::npos) return false;
    out = std::atoi(std::string(t).c_str());
    return true;
  };
  if (slash == std::string_view::npos || !whole(text.substr(0, slash), s.index) || !whole(text.substr(slash + 1), s.count) ||
      s.index < 1 || s.count < 1 || s.index > s.count)
    throw InputError("offroad", "--shard", std::string(text), rule);
  return s;
}

std::vector<std::size_t> shard_cases(std::size_t case_count, const Shard& shard) {
  std::vector<std::size_t> numbers;
  for (std::size_t n = static_cast<std::size_t>(shard.index); n <= case_count; n += static_cast<std::size_t>(shard.count))
    numbers.push_back(n);
  return numbers;
}

std::vector<ResultRow> result_rows(const Study& st, const std::vector<std::size_t>& numbers,
                                   const std::vector<RunSummary>& summaries) {
  std::vector<ResultRow> rows;
  rows.reserve(numbers.size());
  for (std::size_t i = 0; i < numbers.size(); ++i) rows.push_back(result_row(st, numbers[i], summaries.at(i)));
  return rows;
}

ResultRow result_row(const Study& st, std::size_t number, const RunSummary& summary) {
  ResultRow row;
  row.number = number;
  row.values = st.case_values(number);
  row.stop_reason = summary.stop_reason;
  for (const std::string& name : st.metrics) {
    std::string cell;
    for (const auto& [k, v] : summary.metrics)
      if (k == name) cell = number_text(v);
    row.metrics.push_back(std::move(cell));
  }
  return row;
}

std::vector<RunSummary> run_cases(const std::vector<CompiledScenario>& cases, const std::vector<std::size_t>& numbers,
                                  const RunCasesOptions& o) {
  const std::size_t n = cases.size();
  vehicle::TyreMapCache own_maps;
  vehicle::TyreMapCache* maps = o.maps != nullptr ? o.maps : &own_maps;
  std::vector<RunSummary> summaries(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> failed{false};
  // Each worker takes the next case; a case's result goes to its own slot, so the order of
  // completion does not matter.
  auto worker = [&] {
    // After an interrupt no case is started: a case's set-up (its tyre maps, its world) would run
    // whole before its loop saw the flag, and an interrupted study's results are not kept.
    while (!failed.load() && !(o.interrupt != nullptr && o.interrupt->load())) {
      const std::size_t i = next.fetch_add(1);
      if (i >= n) break;
      RunOptions options;  // no out_dir: the case writes nothing
      options.interrupt = o.interrupt;
      options.maps = maps;
      if (!o.runs_dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "case-%04zu", numbers.at(i));
        options.out_dir = (fs::path(o.runs_dir) / name).string();
      }
      try {
        summaries[i] = run_scenario(cases[i], options);
      } catch (...) {
        errors[i] = std::current_exception();
        failed.store(true);
      }
      const std::size_t count = done.fetch_add(1) + 1;
      if (o.on_done) o.on_done(count);
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(o.jobs, 1)), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i]) continue;
    try {
      std::rethrow_exception(errors[i]);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw std::runtime_error("case " + std::to_string(numbers.at(i)) + ": " + e.what());
    }
  }
  return summaries;
}

std::vector<std::string> results_columns(const Study& st) {
  std::vector<std::string> columns{"case"};
  for (const StudyParameter& p : st.grid) columns.push_back(p.key);
  columns.push_back("stop_reason");
  columns.insert(columns.end(), st.metrics.begin(), st.metrics.end());
  return columns;
}

std::vector<std::string> result_cells(const ResultRow& r) {
  std::vector<std::string> fields{std::to_string(r.number)};
  fields.insert(fields.end(), r.values.begin(), r.values.end());
  fields.push_back(r.stop_reason);
  fields.insert(fields.end(), r.metrics.begin(), r.metrics.end());
  return fields;
}

std::string results_header(const Study& st) { return csv_line(results_columns(st)); }

std::string results_csv(const Study& st, const std::vector<ResultRow>& rows) {
  std::string text = results_header(st);
  for (const ResultRow& r : rows) text += csv_line(result_cells(r));
  return text;
}

namespace {

// Every cell past the grid values of a shard's row: the stop reason is one a run gives, each metric
// is empty or a number as results_csv writes it, and the row ends with a line end (a shard cut
// inside its last number would otherwise pass as a shorter number).
void check_result_cells(const Study& st, const std::string& path, const CsvRecord& rec) {
  const std::size_t keys = st.grid.size();
  auto at = [&](std::size_t i) { return path + ":" + std::to_string(rec.line) + ":" + std::to_string(rec.columns[i]); };
  static const std::vector<std::string> reasons = {"end of time", "stall",    "rollover",         "off course",
                                                   "cone hit",    "interrupted", "numerical trouble", "ground contact"};
  if (!rec.ended)
    fail_at(at(rec.fields.size() - 1), st.metrics.empty() ? "stop_reason" : st.metrics.back(),
            rec.fields.back(), "the file ends inside its last row (no line end): the shard is cut; run it again");
  const std::string& reason = rec.fields[1 + keys];
  if (std::find(reasons.begin(), reasons.end(), reason) == reasons.end())
    fail_at(at(1 + keys), "stop_reason", reason, "must be a stop reason of a run (" + joined(reasons) + ")");
  for (std::size_t m = 0; m < st.metrics.size(); ++m) {
    const std::size_t i = 2 + keys + m;
    const std::string& cell = rec.fields[i];
    if (cell.empty()) continue;
    double v = 0.0;
    const auto parsed = std::from_chars(cell.data(), cell.data() + cell.size(), v);
    if (parsed.ec != std::errc() || parsed.ptr != cell.data() + cell.size() || number_text(v) != cell)
      fail_at(at(i), st.metrics[m], cell, "must be empty or a number as offroad sweep writes it");
  }
}

}  // namespace

std::vector<ReadRow> read_results_csv(const Study& st, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::vector<CsvRecord> records = parse_csv(buffer.str(), path);
  const std::string header = results_header(st);
  const std::string header_text = header.substr(0, header.size() - 1);
  if (records.empty())
    throw InputError(path + ":1", "empty file, expected the results of study '" + st.name + "' (" + header_text + ")");
  const std::string got = csv_line(records[0].fields);
  if (got != header)
    throw InputError(path + ":1", "header", got.substr(0, got.size() - 1),
                     "not the results of study '" + st.name + "' (" + header_text + ")");
  const std::size_t columns = records[0].fields.size();
  const std::size_t keys = st.grid.size();
  std::vector<ReadRow> rows;
  for (std::size_t r = 1; r < records.size(); ++r) {
    const CsvRecord& rec = records[r];
    const std::string at = path + ":" + std::to_string(rec.line);
    if (rec.fields.size() == 1 && rec.fields[0].empty()) continue;  // a blank line
    if (rec.fields.size() != columns)
      throw InputError(at, "row has " + std::to_string(rec.fields.size()) + " cells, the header " + std::to_string(columns));
    const std::string& number_text = rec.fields[0];
    std::size_t number = 0;
    const auto parsed = std::from_chars(number_text.data(), number_text.data() + number_text.size(), number);
    if (parsed.ec != std::errc() || parsed.ptr != number_text.data() + number_text.size() || number < 1 ||
        number > st.case_count())
      fail_at(at, "case", number_text,
              "must be a case number of study '" + st.name + "', 1 to " + std::to_string(st.case_count()));
    ReadRow read;
    read.line = rec.line;
    read.row.number = number;
    read.row.values.assign(rec.fields.begin() + 1, rec.fields.begin() + 1 + static_cast<std::ptrdiff_t>(keys));
    const std::vector<std::string> expected = st.case_values(number);
    for (std::size_t k = 0; k < keys; ++k)
      if (read.row.values[k] != expected[k])
        fail_at(at, "case", number_text,
                st.grid[k].key + " = '" + read.row.values[k] + "' is not case " + number_text + " of study '" + st.name +
                    "' (" + st.grid[k].key + " = '" + expected[k] + "'); were the cases run from another study file?");
    read.row.stop_reason = rec.fields[1 + keys];
    read.row.metrics.assign(rec.fields.begin() + 2 + static_cast<std::ptrdiff_t>(keys), rec.fields.end());
    check_result_cells(st, path, rec);
    rows.push_back(std::move(read));
  }
  return rows;
}

}  // namespace offroad::scenarios
