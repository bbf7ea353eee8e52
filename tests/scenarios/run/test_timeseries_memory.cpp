// The in-memory time series (RunOptions::series, for the Python module) holds what timeseries.csv
// prints: the same columns in the same order, and each value the number of its cell.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "scenarios/run/runner.h"
#include "tests/scenarios/command.h"

using namespace offroad::scenarios;

namespace {

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

}  // namespace

TEST(TimeSeriesInMemory, EqualsTheFileCellForCell) {
  const std::string dir = offroad::testing::scratch_dir("timeseries_memory").string();
  RunOptions options;
  options.out_dir = dir;
  InMemoryTimeSeries series;
  options.series = &series;
  run_scenario(compile_scenario(offroad::testing::shipped_scenario("step_steer"), {{"duration", "1.5 s"}}), options);

  std::stringstream file(offroad::testing::read_text(timeseries_path(dir)));
  std::string header;
  std::getline(file, header);
  ASSERT_EQ(cells(header), series.columns);
  ASSERT_EQ(series.values.size(), series.columns.size());
  std::size_t rows = 0;
  for (std::string line; std::getline(file, line); ++rows) {
    const std::vector<std::string> row = cells(line);
    ASSERT_EQ(row.size(), series.columns.size()) << "row " << rows;
    for (std::size_t c = 0; c < row.size(); ++c) {
      ASSERT_LT(rows, series.values[c].size());
      const double v = series.values[c][rows];
      char printed[32];
      std::snprintf(printed, sizeof printed, "%.9g", v);
      EXPECT_EQ(printed, row[c]) << series.columns[c] << " row " << rows;
      EXPECT_EQ(v, std::strtod(row[c].c_str(), nullptr)) << series.columns[c] << " row " << rows;  // the cell's number itself
    }
  }
  // 1.5 s at the scenario's output rate (step_steer: the default 100 Hz), a row after each 0.01 s.
  EXPECT_EQ(rows, 150u);
  EXPECT_EQ(series.values[0].front(), 0.01);
  EXPECT_EQ(series.values[0].size(), rows);
  EXPECT_EQ(series.columns.front(), "time_s");
  EXPECT_EQ(series.values[0].back(), 1.5);
}
