// The plot of a study's results.
#pragma once

#include <string>
#include <vector>

#include "scenarios/run/study_run.h"

namespace offroad::scenarios {

// The gnuplot script of the study's plot from its rows (output token @OUTPUT@, gnuplot.h).
std::string study_plot_script(const Study& study, const std::vector<ResultRow>& rows);

}  // namespace offroad::scenarios
