#include "scenarios/spec/provenance.h"

#include <set>

#include "scenarios/io/sha256.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/spec/scenario_fields.h"

#include "scenarios/io/version.h"
#include "scenarios/io/yaml_writer.h"
#include "vehicle/tractor.h"
#include "vehicle/tractor_spec_fields.h"

namespace offroad::scenarios {

namespace {

std::vector<std::string>& stored_command_line() {
  static std::vector<std::string> argv;
  return argv;
}

std::string overrides_list(const std::vector<Override>& overrides) {
  std::vector<std::string> items;
  for (const Override& o : overrides) items.push_back(o.path + "=" + o.value);
  return yaml_quoted_list(items);
}

std::string axle_yaml(const char* axle, const vehicle::AxleSpec& a, const tyre::TyreSpec& t) {
  return std::string("    ") + axle + ": {tyre: " + yaml_quoted(t.name) + ", model: " +
         std::string(vehicle::tyre_model_of(a).name) + ", tyre_map: " +
         std::string(tyre::choice_name_of(vehicle::tractor_spec_fields::kMapModes, static_cast<int>(a.tyre_map))) +
         ", tabulated: " + (vehicle::uses_tyre_map(a) ? "true" : "false") + "}\n";
}

}  // namespace

void set_command_line(std::vector<std::string> argv) { stored_command_line() = std::move(argv); }
const std::vector<std::string>& command_line() { return stored_command_line(); }

std::string program_yaml() {
  return "  program: " + yaml_quoted("offroad " + std::string(program_version())) + "\n" +
         "  command: " + yaml_quoted_list(command_line()) + "\n";
}

std::string sources_yaml(const std::vector<SourceFile>& sources, int indent) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  std::string y;
  for (const SourceFile& f : sources)
    y += pad + "- {role: " + yaml_quoted(f.role) + ", path: " + yaml_quoted(f.path) + ", sha256: " + f.sha256 + "}\n";
  return y;
}

std::string provenance_yaml(const CompiledScenario& c) {
  const Scenario& s = c.scenario;
  std::vector<std::string> soils;
  for (const tyre::Soil& soil : c.soils) soils.push_back(soil.name);
  std::string y = "provenance:\n" + program_yaml();
  y += "  overrides: " + overrides_list(c.overrides) + "\n";
  y += "  tractor: {name: " + yaml_quoted(c.tractor.name) + ", set: " + overrides_list(s.tractor_overrides) + "}\n";
  y += "  tyres:\n" + axle_yaml("front", c.tractor.front, c.front_tyre) + axle_yaml("rear", c.tractor.rear, c.rear_tyre);
  if (c.has_trailer()) {  // only with one: a run without a trailer keeps its provenance as it was
    y += "  trailer: {name: " + yaml_quoted(c.trailer.name) + ", set: " + overrides_list(s.trailer_overrides) + "}\n";
    y += "  trailer_tyre:\n" + axle_yaml("axle", c.trailer.axle, c.trailer_tyre);
  }
  y += "  soils: " + yaml_quoted_list(soils) + "\n";
  y += "  terrain: {shape: " +
       std::string(tyre::choice_name_of(scenario_fields_detail::kShapes, static_cast<int>(s.terrain.shape))) + "}\n";
  y += "  files:\n" + sources_yaml(c.sources, 4);
  return y;
}

std::string study_provenance_yaml(const std::string& study_name, const std::string& study_path,
                                  const std::vector<CompiledScenario>& cases) {
  const std::string path = absolute_path(study_path);
  std::vector<SourceFile> files{{"study", path, sha256_of_file(path)}};
  std::set<std::pair<std::string, std::string>> seen;
  for (const CompiledScenario& c : cases)
    for (const SourceFile& f : c.sources)
      if (seen.insert({f.role, f.path}).second) files.push_back(f);
  return "# offroad study provenance: how the results beside this file were made\nstudy: " + yaml_quoted(study_name) +
         "\ncases: " + std::to_string(cases.size()) + "\nprovenance:\n" + program_yaml() + "  files:\n" +
         sources_yaml(files, 4);
}

}  // namespace offroad::scenarios
