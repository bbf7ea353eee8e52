// The study file's keys of a single value (scenarios/spec/study_file.h), described once: key,
// default, meaning and rule. load_study reads each through this list (the rules that look at the
// grid and the metrics, which are read in between, are its own code right after the key), and the
// study table of docs/scenarios.md is generated from it. The structured keys (set, grid, metrics)
// are read by load_study itself.
#pragma once

#include "scenarios/spec/study_file.h"
#include "tyre/field.h"

namespace offroad::scenarios {

namespace study_fields_detail {
using tyre::Field;
using S = Study;
inline constexpr Field<S> kFields[] = {
    {.key = "name", .at = tyre::text<&S::name>(), .absent = tyre::required,
     .meaning = "letters, digits, '.', '_', '-', not starting with '.' (a scenario's rule): the plot is NAME.png, the default "
                "output folder out/NAME"},
    {.key = "description", .at = tyre::text<&S::description>(), .meaning = "free text"},
    {.key = "scenario", .at = tyre::text<&S::scenario_path>(), .absent = tyre::required,
     .meaning = "the scenario file, relative to the study file (or absolute); it must exist"},
    {.section = "plot", .key = "x", .at = tyre::text<&S::plot, &StudyPlot::x>(), .absent = tyre::required,
     .meaning = "a grid key: the horizontal axis. Numbers written in one unit are drawn in that unit, in mixed units in SI; "
                "names (soils) as evenly spaced labels in grid order"},
    {.section = "plot", .key = "y", .at = tyre::text<&S::plot, &StudyPlot::y>(), .absent = tyre::required,
     .meaning = "one of the study's metrics: the vertical axis"},
    {.section = "plot", .key = "series", .at = tyre::text<&S::plot, &StudyPlot::series>(),
     .meaning = "a grid key other than x: one line per value, in grid order; absent: one line"},
    {.section = "plot", .key = "title", .at = tyre::text<&S::plot, &StudyPlot::title>(),
     .meaning = "the plot's title; absent: \"NAME: y against x\""},
    {.section = "plot", .key = "x_label", .at = tyre::text<&S::plot, &StudyPlot::x_label>(),
     .meaning = "absent: the x key with the unit its values are written in"},
    {.section = "plot", .key = "y_label", .at = tyre::text<&S::plot, &StudyPlot::y_label>(),
     .meaning = "absent: the metric's name with y_unit"},
    {.section = "plot", .key = "y_unit", .at = tyre::text<&S::plot, &StudyPlot::y_unit>(),
     .meaning = "a unit of the metric's dimension to draw y in (deg for an angle in rad); absent: SI as in the results"},
};
}  // namespace study_fields_detail

inline constexpr tyre::SpecFields<Study> kStudyFields{study_fields_detail::kFields, {}, nullptr};

}  // namespace offroad::scenarios
