#include "scenarios/tyre_plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>

#include "scenarios/gnuplot.h"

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

// One gnuplot datablock with one index per curve: x y pairs.
struct Curve {
  std::string title;
  std::vector<std::pair<double, double>> points;
};

std::string datablock(const std::string& name, const std::vector<Curve>& curves) {
  std::ostringstream out;
  out << "$" << name << " << EOD\n";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) out << "\n\n";
    for (const auto& [x, y] : curves[i].points) out << num(x) << ' ' << num(y) << '\n';
  }
  out << "EOD\n";
  return out.str();
}

std::string plot_command(const std::string& name, const std::vector<Curve>& curves, const std::string& style) {
  std::ostringstream out;
  out << "plot ";
  for (std::size_t i = 0; i < curves.size(); ++i) {
    if (i > 0) out << ", \\\n     ";
    out << "$" << name << " index " << i << " with " << style << " lw 2 title " << gnuplot_quote(curves[i].title);
  }
  out << "\n";
  return out.str();
}

}  // namespace

std::vector<double> pick_spread(const std::vector<double>& v, std::size_t count) {
  if (v.size() <= count) return v;
  std::vector<double> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(v[(i * (v.size() - 1)) / (count - 1)]);
  return out;
}

std::string tyre_characteristics_script(const std::vector<TyreTableRow>& all_rows, const PlotLabels& labels) {
  std::vector<TyreTableRow> rows;
  const double load = all_rows.empty() ? 0.0 : all_rows.front().point.load_N;
  for (const TyreTableRow& r : all_rows)
    if (r.point.load_N == load) rows.push_back(r);

  std::vector<double> slips, alphas;
  for (const TyreTableRow& r : rows) {
    slips.push_back(r.point.slip);
    alphas.push_back(r.point.slip_angle_rad);
  }
  slips = unique_sorted(slips);
  alphas = unique_sorted(alphas);
  const std::vector<double> curve_slips = pick_spread(slips, kMaxCurves);
  const std::vector<double> curve_alphas = pick_spread(alphas, kMaxCurves - 1);
  const bool has_fx = !rows.empty() && rows.front().forces.fx_N.has_value();
  const bool has_fy = !rows.empty() && rows.front().forces.fy_N.has_value();

  auto rows_at_slip = [&](double s) {
    std::vector<const TyreTableRow*> out;
    for (const TyreTableRow& r : rows) if (r.point.slip == s) out.push_back(&r);
    return out;
  };
  auto rows_at_alpha = [&](double a) {
    std::vector<const TyreTableRow*> out;
    for (const TyreTableRow& r : rows) if (r.point.slip_angle_rad == a) out.push_back(&r);
    return out;
  };

  std::vector<Curve> lateral, longitudinal, iso_slip, iso_alpha;
  for (double s : curve_slips) {
    Curve c{"s = " + num(s * 100.0) + " %", {}}, e{"s = " + num(s * 100.0) + " %", {}};
    for (const TyreTableRow* r : rows_at_slip(s)) {
      if (has_fy) c.points.push_back({r->point.slip_angle_rad * kRadToDeg, *r->forces.fy_N / r->point.load_N});
      if (has_fx && has_fy) e.points.push_back({*r->forces.fx_N / 1e3, *r->forces.fy_N / 1e3});
    }
    lateral.push_back(std::move(c));
    iso_slip.push_back(std::move(e));
  }
  for (double a : curve_alphas) {
    const std::string title = "alpha = " + num(a * kRadToDeg) + " deg";
    Curve c{title, {}}, e{title, {}};
    for (const TyreTableRow* r : rows_at_alpha(a)) {
      if (has_fx) c.points.push_back({r->point.slip * 100.0, *r->forces.fx_N / r->point.load_N});
      if (has_fx && has_fy) e.points.push_back({*r->forces.fx_N / 1e3, *r->forces.fy_N / 1e3});
    }
    longitudinal.push_back(std::move(c));
    iso_alpha.push_back(std::move(e));
  }

  const int panels = (has_fy ? 1 : 0) + (has_fx ? 1 : 0) + (has_fx && has_fy ? 1 : 0);
  std::ostringstream s;
  s << "set terminal pngcairo size " << 600 * std::max(panels, 1) << ",600 enhanced font 'Sans,10'\n"
    << "set output @OUTPUT@\n"
    << "set grid\nset key top left box opaque\n";
  if (has_fy) s << datablock("LATERAL", lateral) << datablock("ISOSLIP", iso_slip);
  if (has_fx) s << datablock("LONGITUDINAL", longitudinal) << datablock("ISOALPHA", iso_alpha);
  s << "set multiplot layout 1," << std::max(panels, 1) << " title "
    << gnuplot_quote(labels.model + " model, tyre " + labels.tyre + ", soil " + labels.soil + ", W = " +
                     num(load / 1e3) + " kN")
    << "\n";
  if (has_fy) {
    s << "set title 'Lateral force coefficient against slip angle (Fig. 4.9 form)'\n"
      << "set xlabel 'slip angle {/Symbol a} (deg)'\nset ylabel 'lateral force coefficient F_y / W (-)'\n"
      << plot_command("LATERAL", lateral, "linespoints pt 7 ps 0.4");
  }
  if (has_fx) {
    s << "set title 'Longitudinal force coefficient against slip'\n"
      << "set xlabel 'slip s (%), negative = braking skid'\nset ylabel 'longitudinal force coefficient F_x / W (-)'\n"
      << plot_command("LONGITUDINAL", longitudinal, "linespoints pt 7 ps 0.4");
  }
  if (has_fx && has_fy) {
    s << "set title 'Friction-ellipse graph (Fig. 7.15 form): solid iso-slip, dashed iso-slip-angle'\n"
      << "set xlabel 'longitudinal force F_x (kN), braking < 0 < traction'\nset ylabel 'lateral force F_y (kN)'\n"
      << "set key outside right top\n";
    std::vector<Curve> both = iso_slip;
    both.insert(both.end(), iso_alpha.begin(), iso_alpha.end());
    s << datablock("ELLIPSE", both) << "plot ";
    for (std::size_t i = 0; i < both.size(); ++i) {
      if (i > 0) s << ", \\\n     ";
      const bool dashed = i >= iso_slip.size();
      s << "$ELLIPSE index " << i << " with lines lw 2 " << (dashed ? "dt 2 " : "") << "title "
        << gnuplot_quote(both[i].title);
    }
    s << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

}  // namespace offroad::scenarios
