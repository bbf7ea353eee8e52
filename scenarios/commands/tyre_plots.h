// The seed's figure forms for a characteristic table: lateral force coefficient against slip angle
// at several slips (Fig. 4.9), longitudinal coefficient against slip at several slip angles, and
// the friction-ellipse graph Fx-Fy with iso-slip and iso-slip-angle lines (Fig. 7.15 / 6.26).
#pragma once

#include <string>
#include <vector>

#include "scenarios/commands/tyre_table.h"

namespace offroad::scenarios {

struct PlotLabels {
  std::string model;
  std::string tyre;
  std::string soil;
};

// The gnuplot script (with @OUTPUT@ for the file) for the rows at the first load of the table.
std::string tyre_characteristics_script(const std::vector<TyreTableRow>& rows, const PlotLabels& labels);

// At most `count` values of a sorted list, evenly spread, first and last included.
std::vector<double> pick_spread(const std::vector<double>& sorted_values, std::size_t count);

}  // namespace offroad::scenarios
