// The characteristic table of tyre models: forces over a grid of load, slip and slip angle, one
// table per model and soil, as written by `offroad tyre` (CSV) and drawn in the seed's figure
// forms (scenarios/commands/tyre_plots.h).
#pragma once

#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "tyre/tyre_model.h"

namespace offroad::scenarios {

struct TyreTableRow {
  tyre::OperatingPoint point;
  tyre::TyreForces forces;
};

// Every combination, load outermost, then slip, then slip angle.
std::vector<TyreTableRow> compute_tyre_table(const tyre::TyreModel& model, const std::vector<double>& loads_N,
                                             const std::vector<double>& slips, const std::vector<double>& slip_angles_rad,
                                             double speed_mps, const tyre::SoilProfile* history = nullptr);

// One model on one soil over the grid, with the names its rows are labelled by.
struct TyreTable {
  std::string model;
  std::string soil;
  std::vector<TyreTableRow> rows;
};

// The numeric columns of the table, between the model's name and the soil's, and where each value
// comes from (empty: the model does not define it): the one list the CSV and Python's offroad.tyre
// are made from.
struct TyreTableColumn {
  std::string_view name;
  std::optional<double> (*value)(const tyre::OperatingPoint&, const tyre::TyreForces&);
};
inline constexpr TyreTableColumn kTyreTableColumns[] = {
    {"load_N", [](const tyre::OperatingPoint& p, const tyre::TyreForces&) -> std::optional<double> { return p.load_N; }},
    {"slip", [](const tyre::OperatingPoint& p, const tyre::TyreForces&) -> std::optional<double> { return p.slip; }},
    {"slip_angle_deg",
     [](const tyre::OperatingPoint& p, const tyre::TyreForces&) -> std::optional<double> {
       return p.slip_angle_rad * 180.0 / std::numbers::pi;
     }},
    {"Fx_N", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.fx_N; }},
    {"Fy_N", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.fy_N; }},
    {"Fz_N", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.fz_N; }},
    {"Mz_Nm", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.mz_Nm; }},
    {"rolling_resistance_N", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.rolling_resistance_N; }},
    {"sinkage_m", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.sinkage_m; }},
    {"contact_length_m", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.contact_length_m; }},
    {"axle_torque_Nm", [](const tyre::OperatingPoint&, const tyre::TyreForces& f) { return f.axle_torque_Nm; }},
};

// The CSV header: model, the columns above, soil. The soil column is last, so that the columns the
// table had before it (when it held one soil) keep their places.
std::string tyre_csv_header();

// The tables one after another, in their order, under one header.
void write_tyre_csv(std::ostream& out, const std::vector<TyreTable>& tables);

}  // namespace offroad::scenarios
