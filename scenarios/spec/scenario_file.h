// Scenario files (kind: scenario): read strictly with units into a Scenario. Keys: docs/scenarios.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenarios/spec/scenario.h"
#include "scenarios/io/yaml_reader.h"

namespace offroad::scenarios {

// Reads the body of a `kind: scenario` document; relative files (a heightfield) are taken from `folder`.
Scenario read_scenario(MapReader& reader, const std::string& folder);

// Parses `path`, applies the overrides (`--set KEY=VALUE` of `offroad run`; keys under `tractor.` go to
// the tractor file), validates. Throws InputError.
Scenario load_scenario(const std::string& path, const std::vector<Override>& overrides = {});

// --set tractor.KEY goes to the tractor file (its path without "tractor."); everything else
// overrides the scenario file.
// --set trailer.KEY goes to the trailer file likewise.
struct ScenarioOverrides {
  std::vector<Override> own, tractor, trailer;
};
ScenarioOverrides split_scenario_overrides(const std::vector<Override>& overrides);

// "1280x720" -> 1280, 720 (even sizes, as H.264 in yuv420p needs).
bool parse_frame_size(std::string_view text, int& width, int& height);

}  // namespace offroad::scenarios
