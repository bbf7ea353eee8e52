#include "scenarios/commands/tyre_profile.h"

#include <cstdio>
#include <numbers>
#include <sstream>

#include "scenarios/io/gnuplot.h"
#include "tyre/simple.h"
#include "tyre/spoke.h"

namespace offroad::scenarios {

namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// Profiles of a model of either spoke kind; both offer the same two calls.
template <class Model>
ContactProfile profile_of(const Model& m, const tyre::OperatingPoint& op, bool static_tyre) {
  ContactProfile p;
  p.forces = static_tyre ? m.evaluate_static_profile(op.load_N, p.spokes) : m.evaluate_profile(op, p.spokes);
  return p;
}

}  // namespace

std::optional<ContactProfile> contact_profile(const tyre::TyreModel& model, const tyre::OperatingPoint& op,
                                              bool static_tyre) {
  if (const auto* spoke = dynamic_cast<const tyre::SpokeModel*>(&model)) return profile_of(*spoke, op, static_tyre);
  if (const auto* simple = dynamic_cast<const tyre::SimpleModel*>(&model)) return profile_of(*simple, op, static_tyre);
  return std::nullopt;
}

void write_profile_csv(std::ostream& out, const std::vector<tyre::SpokeSample>& spokes) {
  out << kProfileCsvHeader << '\n';
  for (const tyre::SpokeSample& s : spokes) {
    out << num(s.x_m) << ',' << num(s.theta_rad * kRadToDeg) << ',' << num(s.fx_N) << ',' << num(s.fy_N) << ','
        << num(s.fz_N) << ',' << num(s.fg_N) << ',' << num(s.fs_N) << ',' << num(s.eta_x_m) << ',' << num(s.eta_y_m)
        << ',' << num(s.radial_deflection_m) << ',' << num(s.jx_m) << ',' << num(s.jy_m) << ',' << num(s.j_m) << ','
        << num(s.sinkage_m) << '\n';
  }
}

std::string profile_plot_script(const ContactProfile& profile, const PlotLabels& labels, const std::string& condition) {
  // Columns of the datablock: x, Z, DR, fx, fy, fz, eta_x, eta_y, j_x, j_y (mm and N).
  std::ostringstream s;
  s << "$SPOKES << EOD\n";
  for (const tyre::SpokeSample& p : profile.spokes) {
    s << num(p.x_m) << ' ' << num(p.sinkage_m * 1e3) << ' ' << num(p.radial_deflection_m * 1e3) << ' ' << num(p.fx_N)
      << ' ' << num(p.fy_N) << ' ' << num(p.fz_N) << ' ' << num(p.eta_x_m * 1e3) << ' ' << num(p.eta_y_m * 1e3) << ' '
      << num(p.jx_m * 1e3) << ' ' << num(p.jy_m * 1e3) << '\n';
  }
  s << "EOD\n"
    << "set terminal pngcairo size 1800,560 enhanced font 'Sans,10'\nset output @OUTPUT@\nset grid\n"
    << "set key top left box opaque\n"
    << "set multiplot layout 1,3 title "
    << gnuplot_text(labels.model + " model, tyre " + labels.tyre + ", soil " + labels.soil + ": " + condition) << "\n"
    << "set xlabel 'position along the patch x (m), forward > 0'\n"
    << "set title 'Soil sinkage and radial spoke deflection (Fig. 3.13 / 5.12 form)'\nset ylabel 'mm'\n"
    << "plot $SPOKES using 1:2 with linespoints pt 7 ps 0.5 lw 2 title 'sinkage Z', "
       "$SPOKES using 1:3 with linespoints pt 7 ps 0.5 lw 2 title 'radial deflection DR'\n"
    << "set title 'Spoke forces (Fig. 5.13 form)'\nset ylabel 'force on the tyre per spoke (N)'\n"
    << "plot $SPOKES using 1:4 with linespoints pt 7 ps 0.5 lw 2 title 'f_x', "
       "$SPOKES using 1:5 with linespoints pt 7 ps 0.5 lw 2 title 'f_y', "
       "$SPOKES using 1:6 with linespoints pt 7 ps 0.5 lw 2 title 'f_z'\n"
    << "set title 'Spoke deflection and soil displacement (Fig. 5.10 / 5.11 form)'\nset ylabel 'mm'\n"
    << "plot $SPOKES using 1:7 with linespoints pt 7 ps 0.5 lw 2 title '{/Symbol h}_x', "
       "$SPOKES using 1:8 with linespoints pt 7 ps 0.5 lw 2 title '{/Symbol h}_y', "
       "$SPOKES using 1:9 with lines lw 2 dt 2 title 'j_x', $SPOKES using 1:10 with lines lw 2 dt 2 title 'j_y'\n"
    << "unset multiplot\n";
  return s.str();
}

}  // namespace offroad::scenarios
