// Names and constructors of every tyre model, the one place where a model name meets its class.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "tyre/soil.h"
#include "tyre/tyre_model.h"
#include "tyre/tyre_spec.h"

namespace offroad::tyre {

struct ModelInfo {
  std::string_view name;
  std::string_view summary;  // one line: what the model is and where the seed gives it
  std::unique_ptr<TyreModel> (*make)(const TyreSpec&, const Soil&);
  // Too slow to call at each wheel every step (strips or spokes solved per call): a vehicle
  // tabulates it unless told otherwise (vehicle::TyreMapMode::automatic).
  bool slow = false;
};

std::span<const ModelInfo> registered_models();

// nullptr when no model has that name.
const ModelInfo* find_model(std::string_view name);

// The project's default model, wherever a model is not named (a tractor file's `tyre_model: ""`,
// `offroad tyre` without --model): the multi-spoke model of chapter 5, the one of the seed's models
// built for deformable soil (docs/models.md).
inline constexpr std::string_view kDefaultModel = "spoke";
const ModelInfo& default_model();

}  // namespace offroad::tyre
