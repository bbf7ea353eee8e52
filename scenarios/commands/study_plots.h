// The plot of a study's results.
#pragma once

#include <string>
#include <vector>

#include "scenarios/run/study_run.h"

namespace offroad::scenarios {

// A grid value as the plot labels it: a path's file stem ("../soils/my-loam.yaml" -> "my-loam"), else as written.
std::string label_of_value(const std::string& value);

// The gnuplot script of the study's plot from its rows (output token @OUTPUT@, gnuplot.h).
std::string study_plot_script(const Study& study, const std::vector<ResultRow>& rows);

}  // namespace offroad::scenarios
