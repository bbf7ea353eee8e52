#include "scenarios/commands/run_plots.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "scenarios/io/gnuplot.h"
#include "vehicle/wheel.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

std::string header(const std::string& csv, const std::string& title, int width, int height) {
  std::ostringstream s;
  s << "set terminal pngcairo size " << width << "," << height << " enhanced font 'Sans,10'\n"
    << "set output @OUTPUT@\nset datafile separator ','\nset grid\nset key top left box opaque\n"
    << "file = " << gnuplot_path(csv) << "\n"
    << "set title " << gnuplot_text(title) << "\n";
  return s.str();
}

// A panel of column `y` (scaled) against time for each wheel: "fl_slip" etc.
std::string wheel_panel(const std::string& quantity, const std::string& label, double scale) {
  std::ostringstream s;
  s << "set ylabel " << gnuplot_quote(label) << "\nplot ";
  for (vehicle::Wheel w : vehicle::all_wheels) {
    if (w != vehicle::all_wheels.front()) s << ", ";
    s << "file using 'time_s':(column('" << vehicle::name(w) << "_" << quantity << "')*" << scale
      << ") with lines lw 2 title '" << vehicle::label(w) << "'";
  }
  s << "\n";
  return s.str();
}

}  // namespace

const std::vector<std::string>& run_plot_files() {
  static const std::vector<std::string> files = {"trajectory.png", "time_histories.png", "wheel_slip.png",
                                                 "wheel_forces.png"};
  return files;
}

void draw_run_plots(const Scenario& sc, const std::string& csv, const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  const std::string name = sc.name;

  {  // Trajectory, course and cones, to scale.
    std::ostringstream s;
    s << header(csv, name + ": trajectory of the centre of mass, course and cones", 1400, 700);
    s << "$CONES << EOD\n";
    for (const Cone& c : sc.course.cones) s << c.position.x() << ',' << c.position.y() << '\n';
    s << "EOD\n$COURSE << EOD\n";
    for (const auto& p : sc.course.centreline) s << p.x() << ',' << p.y() << '\n';  // the file's separator
    s << "EOD\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset offsets 0, 0, 2, 2\n"
      << "plot file using 'x_m':'y_m' with lines lw 2 title 'tractor (centre of mass)'";
    if (!sc.course.centreline.empty()) s << ", $COURSE using 1:2 with lines dt 2 lc rgb 'gray40' title 'course'";
    if (!sc.course.cones.empty())
      s << ", $CONES using 1:2 with points pt 9 ps 1.2 lc rgb 'orange' title 'cones'";
    s << "\n";
    run_gnuplot(s.str(), (fs::path(dir) / run_plot_files()[0]).string());
  }
  {  // Time histories.
    std::ostringstream s;
    s << header(csv, "", 1400, 900) << "set multiplot layout 2,2 title " << gnuplot_text(name + ": time histories") << "\n"
      << "set xlabel 'time (s)'\n"
      << "set title 'speed and steer'\nset ylabel 'km/h, deg'\n"
      << "plot file using 'time_s':(column('forward_speed_mps')*3.6) with lines lw 2 title 'forward speed (km/h)', "
         "file using 'time_s':(column('steer_rad')*180/pi) with lines lw 2 title 'steer (deg)'\n"
      << "set title 'yaw rate and lateral acceleration'\nset ylabel 'deg/s, m/s^2'\n"
      << "plot file using 'time_s':(column('yaw_rate_radps')*180/pi) with lines lw 2 title 'yaw rate (deg/s)', "
         "file using 'time_s':'lateral_acceleration_mps2' with lines lw 2 title 'lateral acceleration (m/s^2)'\n"
      << "set title 'roll and pitch'\nset ylabel 'deg'\n"
      << "plot file using 'time_s':(column('roll_rad')*180/pi) with lines lw 2 title 'roll', "
         "file using 'time_s':(column('pitch_rad')*180/pi) with lines lw 2 title 'pitch'\n"
      << "set title 'drawbar and path deviation'\nset ylabel 'kN, m'\n"
      << "plot file using 'time_s':(-column('drawbar_N')/1000) with lines lw 2 title 'drawbar pull (kN)', "
         "file using 'time_s':'path_deviation_m' with lines lw 2 title 'path deviation (m)'\n"
      << "unset multiplot\n";
    run_gnuplot(s.str(), (fs::path(dir) / run_plot_files()[1]).string());
  }
  {  // Per-wheel slip.
    std::ostringstream s;
    s << header(csv, "", 1400, 600) << "set multiplot layout 1,2 title " << gnuplot_text(name + ": wheel slip") << "\n"
      << "set xlabel 'time (s)'\nset title 'slip s (eq. 4.8 / 4.9)'\n"
      << wheel_panel("slip", "slip (-)", 1.0) << "set title 'slip angle'\n"
      << wheel_panel("slip_angle_rad", "slip angle (deg)", 57.29577951308232) << "unset multiplot\n";
    run_gnuplot(s.str(), (fs::path(dir) / run_plot_files()[2]).string());
  }
  {  // Per-wheel forces.
    std::ostringstream s;
    s << header(csv, "", 1800, 600) << "set multiplot layout 1,3 title " << gnuplot_text(name + ": tyre forces")
      << "\nset xlabel 'time (s)'\n"
      << "set title 'longitudinal F_x'\n" << wheel_panel("Fx_N", "kN", 1e-3)
      << "set title 'lateral F_y'\n" << wheel_panel("Fy_N", "kN", 1e-3)
      << "set title 'vertical F_z'\n" << wheel_panel("Fz_N", "kN", 1e-3) << "unset multiplot\n";
    run_gnuplot(s.str(), (fs::path(dir) / run_plot_files()[3]).string());
  }
}

}  // namespace offroad::scenarios
