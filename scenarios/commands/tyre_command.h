// `offroad tyre`: the characteristic table of tyre models on soils, with plots.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scenarios/io/yaml_reader.h"
#include "tyre/model_registry.h"

namespace offroad::scenarios {

struct TyreCommandOptions {
  std::string model = std::string(tyre::kDefaultModel);  // a comma list of models
  std::string tyre = "7.50x18-table-4.1";
  std::string soil = "sandy-loam-table-4.1";  // a comma list of soil names or files
  std::string loads = "5.2 kN";
  std::string slips = "-0.9:0.9:0.05";
  std::string slip_angles = "0:45:1 deg";
  std::string speed = "1 m/s";
  std::vector<std::string> sets;  // "tyre.KEY=VALUE", "soil.KEY=VALUE"
  std::string out;                // CSV; stdout when empty
  std::string plot;               // PNG; none when empty
  bool profile = false;           // per-spoke profile at one operating point instead of the table (one model, one soil)
  bool static_tyre = false;       // with profile: the tyre lowered onto the soil, not rolling
  // "DEEPEST, PRESSURE[, SHARE]": the soil under the patch (SHARE of its width, default all of it)
  // was loaded before to that sinkage and pressure (z_u, p_u of tyre/repetitive_loading.h), as a
  // terrain with memory keeps it; empty: fresh soil.
  std::string history;
};

// The pieces of `offroad tyre` that other front ends (the Python module) share, so that they take
// and refuse the same input with the same words. `where` and `key` name the input in errors
// ("offroad", "--model").
//
// A model by name; InputError (listing the known models) for an unknown one.
const tyre::ModelInfo& find_tyre_model(const std::string& where, const std::string& key, const std::string& name);
// "tyre.KEY=VALUE" and "soil.KEY=VALUE" overrides, split by their prefix; any other is refused.
void split_tyre_sets(const std::vector<std::string>& sets, std::vector<Override>& tyre_sets, std::vector<Override>& soil_sets);
// The model made for the tyre on the soil; what a constructor refuses (a combination of the two
// files) is the input's fault, an InputError.
std::unique_ptr<tyre::TyreModel> make_tyre_model(const tyre::ModelInfo& info, const tyre::TyreSpec& spec, const tyre::Soil& soil,
                                                 const std::string& where, const std::string& key);
// An operating point's quantities and their rules: load > 0, slip in [-1, 1], slip angle in
// (-90 deg, 90 deg), speed >= 0. The refusal of a value (SI) in words ("1.5 must be in [-1, 1]"), or
// empty when the value is accepted.
enum class PointQuantity { load, slip, slip_angle, speed };
std::optional<std::string> point_refusal(PointQuantity quantity, double value_si);

// Exit status: 0 done, 3 a solver reported failure at some point (listed on stderr).
// Bad input throws InputError before anything is written.
int run_tyre_command(const TyreCommandOptions& options);

}  // namespace offroad::scenarios
