// Plots of a run (gnuplot, reading the run's timeseries.csv): the trajectory with the course and
// cones, time histories, and per-wheel slip and forces.
#pragma once

#include <string>
#include <vector>

#include "scenarios/spec/scenario.h"

namespace offroad::scenarios {

// The files draw_run_plots writes, in order.
const std::vector<std::string>& run_plot_files();

// Writes trajectory.png, time_histories.png, wheel_slip.png and wheel_forces.png into `plots_dir`.
// Throws std::runtime_error when gnuplot fails.
void draw_run_plots(const Scenario& scenario, const std::string& csv_path, const std::string& plots_dir);

}  // namespace offroad::scenarios
