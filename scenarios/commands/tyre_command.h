// `offroad tyre`: the characteristic table of tyre models on soils, with plots.
#pragma once

#include <string>
#include <vector>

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

// Exit status: 0 done, 3 a solver reported failure at some point (listed on stderr).
// Bad input throws InputError before anything is written.
int run_tyre_command(const TyreCommandOptions& options);

}  // namespace offroad::scenarios
