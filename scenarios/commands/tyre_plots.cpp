#include "scenarios/commands/tyre_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "scenarios/io/gnuplot.h"

namespace offroad::scenarios {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kMaxCurves = 7;  // more lines than this make a panel unreadable

std::vector<double> unique_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// One curve of a panel: x y pairs.
struct Curve {
  std::string title;
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::vector<Curve> curves;
  bool points = true;  // mark the computed points
};

std::string panel_script(const Panel& p, int index) {
  std::ostringstream out;
  const std::string block = "$P" + std::to_string(index);
  out << block << " << EOD\n";
  for (std::size_t i = 0; i < p.curves.size(); ++i) {
    if (i > 0) out << "\n\n";
    for (const auto& [x, y] : p.curves[i].points) out << num(x) << ' ' << num(y) << '\n';
  }
  out << "EOD\n";
  out << "set title " << gnuplot_quote(p.title) << "\nset xlabel " << gnuplot_quote(p.xlabel) << "\nset ylabel "
      << gnuplot_quote(p.ylabel) << "\nplot ";
  for (std::size_t i = 0; i < p.curves.size(); ++i) {
    if (i > 0) out << ", \\\n     ";
    out << block << " index " << i << " with " << (p.points ? "linespoints pt 7 ps 0.4" : "lines") << " lw 2 "
        << (p.curves[i].dashed ? "dt 2 " : "") << "title " << gnuplot_quote(p.curves[i].title);
  }
  out << "\n";
  return out.str();
}

// The value of a sorted list nearest to x.
double nearest(const std::vector<double>& values, double x) {
  double best = values.front();
  for (double v : values)
    if (std::abs(v - x) < std::abs(best - x)) best = v;
  return best;
}

}  // namespace

std::vector<double> pick_spread(const std::vector<double>& v, std::size_t count) {
  if (v.size() <= count) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(v[(i * (v.size() - 1)) / (count - 1)]);
  return out;
}

std::string tyre_characteristics_script(const std::vector<TyreTableRow>& rows, const PlotLabels& labels) {
  if (rows.empty()) return "";
  std::vector<double> loads, slips, alphas;
  for (const TyreTableRow& r : rows) {
    loads.push_back(r.point.load_N);
    slips.push_back(r.point.slip);
    alphas.push_back(r.point.slip_angle_rad);
  }
  loads = unique_sorted(loads);
  slips = unique_sorted(slips);
  alphas = unique_sorted(alphas);
  const double first_load = rows.front().point.load_N;
  const double slip0 = nearest(slips, 0.0);
  const double alpha0 = nearest(alphas, 0.0);
  const std::vector<double> curve_slips = pick_spread(slips, kMaxCurves);
  const std::vector<double> curve_alphas = pick_spread(alphas, kMaxCurves - 1);
  const std::vector<double> curve_loads = pick_spread(loads, kMaxCurves - 1);
  const tyre::TyreForces& f0 = rows.front().forces;
  const bool has_fx = f0.fx_N.has_value(), has_fy = f0.fy_N.has_value(), has_mz = f0.mz_Nm.has_value();

  // Curve through the rows that match `select`, x and y taken from each row.
  auto curve = [&](std::string title, auto select, auto x_of, auto y_of, bool dashed = false) {
    Curve c{std::move(title), {}, dashed};
    for (const TyreTableRow& r : rows)
      if (select(r)) c.points.push_back({x_of(r), y_of(r)});
    return c;
  };
  auto at_load = [&](const TyreTableRow& r) { return r.point.load_N == first_load; };
  auto slip_title = [](double s) { return "s = " + num(s * 100.0) + " %"; };
  auto alpha_title = [](double a) { return "alpha = " + num(a * kRadToDeg) + " deg"; };
  auto load_title = [](double w) { return "W = " + num(w / 1e3) + " kN"; };
  const std::string at = " (W = " + num(first_load / 1e3) + " kN)";

  std::vector<Panel> panels;
  if (has_fy) {
    Panel p{"Lateral force coefficient against slip angle (Fig. 4.9 form)" + at, "slip angle {/Symbol a} (deg)",
            "lateral force coefficient F_y / W (-)", {}};
    for (double s : curve_slips)
      p.curves.push_back(curve(slip_title(s), [&](const auto& r) { return at_load(r) && r.point.slip == s; },
                               [](const auto& r) { return r.point.slip_angle_rad * kRadToDeg; },
                               [](const auto& r) { return *r.forces.fy_N / r.point.load_N; }));
    panels.push_back(std::move(p));
  }
  if (has_fx) {
    Panel p{"Longitudinal force coefficient against slip" + at, "slip s (%), negative = braking skid",
            "longitudinal force coefficient F_x / W (-)", {}};
    for (double a : curve_alphas)
      p.curves.push_back(curve(alpha_title(a), [&](const auto& r) { return at_load(r) && r.point.slip_angle_rad == a; },
                               [](const auto& r) { return r.point.slip * 100.0; },
                               [](const auto& r) { return *r.forces.fx_N / r.point.load_N; }));
    panels.push_back(std::move(p));
  }
  if (has_fx && has_fy) {
    Panel p{"Friction-ellipse graph (Fig. 7.15 form): solid iso-slip, dashed iso-slip-angle",
            "longitudinal force F_x (kN), braking < 0 < traction", "lateral force F_y (kN)", {}, false};
    auto fx_kn = [](const auto& r) { return *r.forces.fx_N / 1e3; };
    auto fy_kn = [](const auto& r) { return *r.forces.fy_N / 1e3; };
    for (double s : curve_slips)
      p.curves.push_back(curve(slip_title(s), [&](const auto& r) { return at_load(r) && r.point.slip == s; }, fx_kn, fy_kn));
    for (double a : curve_alphas)
      p.curves.push_back(curve(alpha_title(a), [&](const auto& r) { return at_load(r) && r.point.slip_angle_rad == a; },
                               fx_kn, fy_kn, true));
    panels.push_back(std::move(p));
  }
  if (loads.size() > 1 && has_fy) {
    Panel p{"Lateral force against load (Fig. 5.14 form), s = " + num(slip0 * 100.0) + " %", "load W (kN)",
            "lateral force F_y (kN)", {}};
    for (double a : curve_alphas)
      p.curves.push_back(curve(alpha_title(a), [&](const auto& r) { return r.point.slip == slip0 && r.point.slip_angle_rad == a; },
                               [](const auto& r) { return r.point.load_N / 1e3; },
                               [](const auto& r) { return *r.forces.fy_N / 1e3; }));
    panels.push_back(std::move(p));
  }
  if (loads.size() > 1 && has_fx) {
    Panel p{"Longitudinal force against load (Fig. 5.15 form), alpha = " + num(alpha0 * kRadToDeg) + " deg",
            "load W (kN)", "longitudinal force F_x (kN)", {}};
    for (double s : curve_slips)
      p.curves.push_back(curve(slip_title(s), [&](const auto& r) { return r.point.slip_angle_rad == alpha0 && r.point.slip == s; },
                               [](const auto& r) { return r.point.load_N / 1e3; },
                               [](const auto& r) { return *r.forces.fx_N / 1e3; }));
    panels.push_back(std::move(p));
  }
  if (has_mz) {
    Panel p{"Aligning moment against slip angle (Fig. 7.9 form), s = " + num(slip0 * 100.0) + " %",
            "slip angle {/Symbol a} (deg)", "aligning moment -M_z (N m)", {}};
    for (double w : curve_loads)
      p.curves.push_back(curve(load_title(w), [&](const auto& r) { return r.point.load_N == w && r.point.slip == slip0; },
                               [](const auto& r) { return r.point.slip_angle_rad * kRadToDeg; },
                               [](const auto& r) { return -*r.forces.mz_Nm; }));
    panels.push_back(std::move(p));
  }

  const int count = std::max<int>(1, static_cast<int>(panels.size()));
  const int columns = std::min(count, 3);
  const int rows_of_panels = (count + columns - 1) / columns;
  std::ostringstream s;
  s << "set terminal pngcairo size " << 600 * columns << "," << 560 * rows_of_panels << " enhanced font 'Sans,10'\n"
    << "set output @OUTPUT@\nset grid\nset key top left box opaque\n"
    << "set multiplot layout " << rows_of_panels << "," << columns << " title "
    << gnuplot_text(labels.model + " model, tyre " + labels.tyre + ", soil " + labels.soil) << "\n";
  for (std::size_t i = 0; i < panels.size(); ++i) s << panel_script(panels[i], static_cast<int>(i));
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace offroad::scenarios
