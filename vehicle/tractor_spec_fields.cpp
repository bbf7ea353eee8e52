#include "vehicle/tractor_spec_fields.h"

#include <vector>

namespace offroad::vehicle {

namespace tractor_spec_fields {

std::span<const Choice> tyre_models() {
  static const std::vector<Choice> choices = [] {
    std::vector<Choice> c;
    const std::span<const tyre::ModelInfo> models = tyre::registered_models();
    for (std::size_t i = 0; i < models.size(); ++i) c.push_back({models[i].name, static_cast<int>(i)});
    c.push_back({"", -1});
    return c;
  }();
  return choices;
}

int tyre_model_index(const tyre::ModelInfo* model) {
  return model == nullptr ? -1 : static_cast<int>(model - tyre::registered_models().data());
}

const tyre::ModelInfo* tyre_model_at(int index) {
  return index < 0 ? nullptr : &tyre::registered_models()[static_cast<std::size_t>(index)];
}

}  // namespace tractor_spec_fields

void check_driveline(const DrivelineSpec& driveline, std::string_view who) {
  TractorSpec probe;
  probe.driveline = driveline;
  tyre::check_fields(kTractorSpecFields, probe, who, "driveline");
}

}  // namespace offroad::vehicle
