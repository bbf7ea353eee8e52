// `offroad run FILE`: one scenario, with its outputs (and video) in a folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace offroad::scenarios {

struct RunCommandOptions {
  std::string file;
  std::string out_dir;             // default: out/<scenario name>
  std::vector<std::string> sets;   // KEY=VALUE for the scenario file; tractor.KEY=VALUE for the tractor
  bool quiet = false;
  bool no_plots = false;
  std::string video;               // .mp4
  std::string frames;              // folder of PNG frames
  std::optional<int> fps;  // empty: the scenario's
  std::string size;                // WIDTHxHEIGHT
  std::string camera;
};

// Exit status: 0 done (whatever the run's stop reason), 130 interrupted (the outputs up to then are
// written). Bad input throws InputError before anything is written.
int run_command(const RunCommandOptions& options);

}  // namespace offroad::scenarios
