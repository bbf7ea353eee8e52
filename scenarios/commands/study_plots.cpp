#include "scenarios/commands/study_plots.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "scenarios/io/gnuplot.h"
#include "scenarios/io/units.h"

namespace offroad::scenarios {

// A grid value as a legend or axis label shows it: a file given by its path (a soil, a tractor) by
// its name, the file's stem, so that a path does not fill the legend; anything else as written.
std::string label_of_value(const std::string& value) {
  const bool is_path = value.find('/') != std::string::npos ||
                       (value.size() > 5 && value.compare(value.size() - 5, 5, ".yaml") == 0);
  return is_path ? std::filesystem::path(value).stem().string() : value;
}

std::string study_plot_script(const Study& st, const std::vector<ResultRow>& rows) {
  const StudyPlot& plot = st.plot;
  std::size_t xk = 0, sk = st.grid.size();
  for (std::size_t k = 0; k < st.grid.size(); ++k) {
    if (st.grid[k].key == plot.x) xk = k;
    if (st.grid[k].key == plot.series) sk = k;
  }
  const std::size_t yk =
      static_cast<std::size_t>(std::find(st.metrics.begin(), st.metrics.end(), plot.y) - st.metrics.begin());
  const StudyParameter& xp = st.grid[xk];

  // x: numbers in the unit they are written in when all share one ("6 kN", "7 kN": kN), else SI;
  // values that are not numbers (soil names) are categories at 0, 1, 2, ... in grid order.
  std::vector<double> x_of(xp.values.size());
  bool numeric = true;
  std::string unit_text;
  bool one_unit = true;
  for (std::size_t i = 0; i < xp.values.size() && numeric; ++i) {
    try {
      const Quantity q = parse_quantity(xp.values[i]);
      const char* begin = xp.values[i].c_str();
      char* end = nullptr;
      std::strtod(begin, &end);
      std::string unit(end);
      unit.erase(0, unit.find_first_not_of(' '));
      if (i == 0) unit_text = unit;
      one_unit = one_unit && unit == unit_text;
      x_of[i] = q.value;
    } catch (const UnitError&) {
      numeric = false;
    }
  }
  std::string x_label = plot.x;
  if (numeric && one_unit && !unit_text.empty()) {
    const double factor = parse_quantity("1 " + unit_text).unit_factor;
    for (double& v : x_of) v /= factor;
    x_label += " (" + unit_text + ")";
  } else if (!numeric) {
    for (std::size_t i = 0; i < x_of.size(); ++i) x_of[i] = static_cast<double>(i);
  } else if (!one_unit) {
    x_label += " (SI)";
  }

  std::vector<std::string> series_values{""};
  if (sk < st.grid.size()) series_values = st.grid[sk].values;
  std::ostringstream s;
  s.precision(17);
  s << "set terminal pngcairo size 1000,700 enhanced font 'Sans,10'\nset output @OUTPUT@\nset grid\n"
    << "set key outside right top box opaque\n"
    << "set title " << gnuplot_text(plot.title) << "\n"
    << "set xlabel " << gnuplot_text(plot.x_label.empty() ? x_label : plot.x_label) << "\n"
    << "set ylabel "
    << gnuplot_text(plot.y_label.empty() ? plot.y + (plot.y_unit.empty() ? "" : " (" + plot.y_unit + ")") : plot.y_label)
    << "\n";
  if (!numeric) {
    s << "set xtics (";
    for (std::size_t i = 0; i < xp.values.size(); ++i) s << (i ? ", " : "") << gnuplot_text(label_of_value(xp.values[i])) << " " << i;
    s << ")\nset offsets 0.25, 0.25, 0, 0\n";
  }
  bool any_y = false;
  std::ostringstream blocks;
  blocks.precision(17);
  for (std::size_t v = 0; v < series_values.size(); ++v) {
    // One block per line, points in increasing x; an absent value is NaN, a gap in the line.
    std::vector<std::pair<double, std::string>> points;
    for (const ResultRow& r : rows) {
      if (sk < st.grid.size() && r.values[sk] != series_values[v]) continue;
      const std::size_t xi =
          static_cast<std::size_t>(std::find(xp.values.begin(), xp.values.end(), r.values[xk]) - xp.values.begin());
      const std::string& cell = r.metrics[yk];
      std::string y = "NaN";
      if (!cell.empty()) {
        any_y = true;
        std::ostringstream yv;
        yv.precision(17);
        yv << std::strtod(cell.c_str(), nullptr) / plot.y_unit_si;
        y = yv.str();
      }
      points.push_back({x_of[xi], y});
    }
    std::stable_sort(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    blocks << "$S" << v << " << EOD\n";
    for (const auto& [x, y] : points) blocks << x << " " << y << "\n";
    blocks << "EOD\n";
  }
  if (!any_y) {
    // gnuplot refuses a plot without a single point unless both ranges are fixed: draw the empty
    // frame and say why it is empty.
    const auto [lo, hi] = std::minmax_element(x_of.begin(), x_of.end());
    const double pad = *hi > *lo ? 0.0 : 1.0;
    s << "set xrange [" << (numeric ? *lo - pad : -0.5) << ":" << (numeric ? *hi + pad : *hi + 0.5) << "]\n"
      << "set yrange [0:1]\nunset key\nset label 1 " << gnuplot_text("no case reports " + plot.y) << " at graph 0.5, 0.5 center\n";
  }
  s << blocks.str() << "plot ";
  for (std::size_t v = 0; v < series_values.size(); ++v) {
    s << (v ? ", " : "") << "$S" << v << " using 1:2 with linespoints lw 2 pt 7 title "
      << (series_values[v].empty() ? std::string("''") : gnuplot_text(label_of_value(series_values[v])));
  }
  s << "\n";
  return s.str();
}

}  // namespace offroad::scenarios
