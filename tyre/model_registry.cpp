#include "tyre/model_registry.h"

#include <array>

#include "tyre/empirical.h"
#include "tyre/extended.h"
#include "tyre/grecenko.h"
#include "tyre/jurkat_brady.h"
#include "tyre/schwanghart.h"
#include "tyre/simple.h"
#include "tyre/spoke.h"

namespace offroad::tyre {

namespace {

template <class Model>
std::unique_ptr<TyreModel> make(const TyreSpec& spec, const Soil& soil) {
  return std::make_unique<Model>(Model::params_from(spec, soil), soil);
}

const std::array kModels = {
    ModelInfo{"empirical", "friction-ellipse fit LFC = LFCmax(1 - e^-B.alpha), eq. 2.1-2.12", &make<EmpiricalModel>},
    ModelInfo{"grecenko", "rigid tyre on shearing soil, constant pressure, eq. 2.26-2.37", &make<GrecenkoModel>},
    ModelInfo{"schwanghart", "tread deformation plus soil shear, lateral only, eq. 2.19-2.25, 2.54", &make<SchwanghartModel>, true},
    ModelInfo{"jurkat-brady", "Dugoff's road model with a soil-shear limit, eq. 2.38-2.53", &make<JurkatBradyModel>},
    ModelInfo{"extended", "strip model: soil shear equals tyre deflection stress, chapter 4", &make<ExtendedModel>, true},
    ModelInfo{"simple", "planar spoke tyre, linear springs, Bekker soil; Fz and Fx only, eq. 3.1-3.28", &make<SimpleModel>, true},
    ModelInfo{"spoke", "multi-spoke tyre on Bekker/Janosi soil (hard: Sharp and El-Nashar), eq. 5.1-5.39", &make<SpokeModel>, true},
};

}  // namespace

std::span<const ModelInfo> registered_models() { return kModels; }

const ModelInfo* find_model(std::string_view name) {
  for (const ModelInfo& m : kModels)
    if (m.name == name) return &m;
  return nullptr;
}

const ModelInfo& default_model() { return *find_model(kDefaultModel); }

}  // namespace offroad::tyre
