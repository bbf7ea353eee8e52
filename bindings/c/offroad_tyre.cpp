// The C interface (offroad_tyre.h) over the tyre layer and the file loaders. Every entry point
// catches everything: a C caller gets a status and a message, never an exception.
#include "bindings/c/offroad_tyre.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include "scenarios/io/input_error.h"
#include "scenarios/io/units.h"
#include "scenarios/io/version.h"
#include "scenarios/spec/parameter_files.h"
#include "tyre/model_registry.h"
#include "tyre/repetitive_loading.h"
#include "tyre/tyre_model.h"

struct offroad_tyre {
  std::string model_name;
  offroad::tyre::TyreSpec spec;
  offroad::tyre::Soil soil;
  std::unique_ptr<offroad::tyre::TyreModel> model;
};

struct offroad_wheel {
  const offroad_tyre* tyre = nullptr;
  offroad::tyre::WarmStart warm;
  offroad::tyre::SoilProfile history;  // virgin until the caller gives one
};

namespace {

using namespace offroad;
using scenarios::InputError;
using scenarios::number_text;

thread_local std::string last_error;

offroad_status fail(offroad_status status, std::string message) {
  last_error = std::move(message);
  return status;
}

// Runs `body` (which returns a status), turning every exception into a status and a message.
template <class Body>
offroad_status guarded(const char* function, Body body) noexcept {
  try {
    return body();
  } catch (const InputError& e) {
    return fail(OFFROAD_BAD_INPUT, e.what());
  } catch (const std::bad_alloc&) {
    return fail(OFFROAD_OUT_OF_MEMORY, std::string(function) + ": out of memory");
  } catch (const std::exception& e) {
    return fail(OFFROAD_INTERNAL_ERROR, std::string(function) + ": " + e.what());
  } catch (...) {
    return fail(OFFROAD_INTERNAL_ERROR, std::string(function) + ": an unknown exception");
  }
}

// The members of a point with their names in messages and their ranges (tyre::OperatingPointRanges):
// one list for the check and its message.
struct PointMember {
  const char* key;
  double tyre::OperatingPoint::*at;
  tyre::Range range;
};
constexpr PointMember kPointMembers[] = {
    {"slip", &tyre::OperatingPoint::slip, tyre::OperatingPointRanges::slip},
    {"slip_angle_rad", &tyre::OperatingPoint::slip_angle_rad, tyre::OperatingPointRanges::slip_angle_rad},
    {"load_N", &tyre::OperatingPoint::load_N, tyre::OperatingPointRanges::load_N},
    {"speed_mps", &tyre::OperatingPoint::speed_mps, tyre::OperatingPointRanges::speed_mps},
};

inline bool member_in_range(const PointMember& m, const tyre::OperatingPoint& p) {
  const double v = p.*m.at;
  return std::isfinite(v) && m.range.holds(v);
}

// Whether every member of a point is finite and in its range: the hot path, a few compares against
// constants once the loop is unrolled.
inline bool point_in_range(const tyre::OperatingPoint& p) {
  for (const PointMember& m : kPointMembers)
    if (!member_in_range(m, p)) return false;
  return true;
}

// The message of a point that is not (its first member out of range), kept out of the hot path.
[[gnu::cold, gnu::noinline]] offroad_status refuse_point(const char* function, const tyre::OperatingPoint& p,
                                                         std::size_t index, std::size_t n) {
  for (const PointMember& m : kPointMembers) {
    if (member_in_range(m, p)) continue;
    const double v = p.*m.at;
    const std::string where = n > 1 ? std::string(function) + " point " + std::to_string(index) : std::string(function);
    return fail(OFFROAD_BAD_INPUT, InputError(where, m.key, number_text(v),
                                              std::isfinite(v) ? tyre::range_text_si(m.range) : "must be finite")
                                       .what());
  }
  return fail(OFFROAD_INTERNAL_ERROR, std::string(function) + ": a point refused with no member out of range");
}

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Each result of tyre::TyreForces, where it goes in the struct of one point and in the arrays, and
// its bit: one list for both conversions.
struct ForceMember {
  std::optional<double> tyre::TyreForces::*from;
  unsigned bit;
  double offroad_forces::*one;
  double* offroad_force_arrays::*many;
};
constexpr ForceMember kForceMembers[] = {
    {&tyre::TyreForces::fx_N, OFFROAD_HAS_FX, &offroad_forces::fx_N, &offroad_force_arrays::fx_N},
    {&tyre::TyreForces::fy_N, OFFROAD_HAS_FY, &offroad_forces::fy_N, &offroad_force_arrays::fy_N},
    {&tyre::TyreForces::fz_N, OFFROAD_HAS_FZ, &offroad_forces::fz_N, &offroad_force_arrays::fz_N},
    {&tyre::TyreForces::mz_Nm, OFFROAD_HAS_MZ, &offroad_forces::mz_Nm, &offroad_force_arrays::mz_Nm},
    {&tyre::TyreForces::rolling_resistance_N, OFFROAD_HAS_ROLLING_RESISTANCE, &offroad_forces::rolling_resistance_N,
     &offroad_force_arrays::rolling_resistance_N},
    {&tyre::TyreForces::axle_torque_Nm, OFFROAD_HAS_AXLE_TORQUE, &offroad_forces::axle_torque_Nm,
     &offroad_force_arrays::axle_torque_Nm},
    {&tyre::TyreForces::sinkage_m, OFFROAD_HAS_SINKAGE, &offroad_forces::sinkage_m, &offroad_force_arrays::sinkage_m},
    {&tyre::TyreForces::contact_length_m, OFFROAD_HAS_CONTACT_LENGTH, &offroad_forces::contact_length_m,
     &offroad_force_arrays::contact_length_m},
    {&tyre::TyreForces::tyre_deflection_m, OFFROAD_HAS_TYRE_DEFLECTION, &offroad_forces::tyre_deflection_m,
     &offroad_force_arrays::tyre_deflection_m},
    {&tyre::TyreForces::contact_offset_m, OFFROAD_HAS_CONTACT_OFFSET, &offroad_forces::contact_offset_m,
     &offroad_force_arrays::contact_offset_m},
};

void to_c(const tyre::TyreForces& f, offroad_forces& out) {
  unsigned defined = 0;
  for (const ForceMember& m : kForceMembers) {
    const std::optional<double>& v = f.*m.from;
    out.*m.one = v ? *v : kNaN;
    if (v) defined |= m.bit;
  }
  out.defined = defined;
  out.status = static_cast<int>(f.status);
}

void to_c(const tyre::TyreForces& f, const offroad_force_arrays& out, std::size_t i) {
  for (const ForceMember& m : kForceMembers)
    if (double* array = out.*m.many; array != nullptr) {
      const std::optional<double>& v = f.*m.from;
      array[i] = v ? *v : kNaN;
    }
  if (out.status != nullptr) out.status[i] = static_cast<int>(f.status);
}

offroad_status solver_warning(const char* function, const offroad_tyre& t, const tyre::OperatingPoint& p,
                              tyre::SolveStatus status, std::size_t index, std::size_t failures) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "%s: warning: %s on soil %s: %s at load %.6g N, slip %.6g, slip angle %.6g rad (point %zu; %zu points failed)",
                function, t.model_name.c_str(), t.soil.name.c_str(), std::string(tyre::to_string(status)).c_str(), p.load_N,
                p.slip, p.slip_angle_rad, index, failures);
  return fail(OFFROAD_SOLVER_WARNING, buf);
}

std::vector<std::string> set_list(const char* const* sets, size_t n_sets) {
  std::vector<std::string> out;
  for (size_t i = 0; i < n_sets; ++i) {
    if (sets[i] == nullptr) throw InputError("offroad_tyre_create", "sets[" + std::to_string(i) + "]", std::nullopt, "is NULL");
    out.emplace_back(sets[i]);
  }
  return out;
}

// The two ways of making a model share everything but how the files are read.
template <class LoadTyre, class LoadSoil>
offroad_status create(const char* function, const char* model, const char* const* sets, size_t n_sets, offroad_tyre** out,
                      LoadTyre load_tyre_spec, LoadSoil load_soil_spec) {
  return guarded(function, [&] {
    if (out == nullptr) return fail(OFFROAD_BAD_ARGUMENT, std::string(function) + ": out is NULL");
    *out = nullptr;
    if (n_sets > 0 && sets == nullptr) return fail(OFFROAD_BAD_ARGUMENT, std::string(function) + ": sets is NULL");
    const scenarios::Origin origin{function, "model"};
    const tyre::ModelInfo& info =
        model == nullptr || *model == '\0' ? tyre::default_model() : scenarios::model_named(model, origin);
    const scenarios::TyreSoilOverrides overrides = scenarios::split_tyre_soil_overrides(set_list(sets, n_sets), function);
    auto t = std::make_unique<offroad_tyre>();
    t->model_name = std::string(info.name);
    t->spec = load_tyre_spec(overrides.tyre);
    t->soil = load_soil_spec(overrides.soil);
    t->model = scenarios::make_model_on(info, t->spec, t->soil, origin);
    *out = t.release();
    return OFFROAD_OK;
  });
}

}  // namespace

extern "C" {

const char* offroad_last_error(void) { return last_error.c_str(); }

const char* offroad_version(void) {
  static const std::string version(scenarios::program_version());
  return version.c_str();
}

int offroad_model_count(void) { return static_cast<int>(tyre::registered_models().size()); }

const char* offroad_model_name(int i) {
  const auto models = tyre::registered_models();
  if (i < 0 || static_cast<std::size_t>(i) >= models.size()) return nullptr;
  return models[static_cast<std::size_t>(i)].name.data();  // the registry's names are literals
}

const char* offroad_default_model(void) { return tyre::kDefaultModel.data(); }

offroad_status offroad_tyre_create(const char* model, const char* tyre_name, const char* soil_name, const char* const* sets,
                                   size_t n_sets, offroad_tyre** out) {
  constexpr const char* kFunction = "offroad_tyre_create";
  if (tyre_name == nullptr || soil_name == nullptr) {
    if (out != nullptr) *out = nullptr;
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": tyre or soil is NULL");
  }
  const scenarios::Origin tyre_origin{kFunction, "tyre"}, soil_origin{kFunction, "soil"};
  return create(
      kFunction, model, sets, n_sets, out,
      [&](const std::vector<scenarios::Override>& o) { return scenarios::load_tyre(tyre_name, o, &tyre_origin); },
      [&](const std::vector<scenarios::Override>& o) { return scenarios::load_soil(soil_name, o, &soil_origin); });
}

offroad_status offroad_tyre_create_from_text(const char* model, const char* tyre_yaml, const char* soil_yaml,
                                             const char* const* sets, size_t n_sets, offroad_tyre** out) {
  constexpr const char* kFunction = "offroad_tyre_create_from_text";
  if (tyre_yaml == nullptr || soil_yaml == nullptr) {
    if (out != nullptr) *out = nullptr;
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": tyre_yaml or soil_yaml is NULL");
  }
  return create(
      kFunction, model, sets, n_sets, out,
      [&](const std::vector<scenarios::Override>& o) { return scenarios::load_tyre_text(tyre_yaml, "<tyre text>", o); },
      [&](const std::vector<scenarios::Override>& o) { return scenarios::load_soil_text(soil_yaml, "<soil text>", o); });
}

void offroad_tyre_free(offroad_tyre* tyre) { delete tyre; }

const char* offroad_tyre_model(const offroad_tyre* t) { return t ? t->model_name.c_str() : nullptr; }
const char* offroad_tyre_tyre_name(const offroad_tyre* t) { return t ? t->spec.name.c_str() : nullptr; }
const char* offroad_tyre_soil_name(const offroad_tyre* t) { return t ? t->soil.name.c_str() : nullptr; }
double offroad_tyre_radius(const offroad_tyre* t) { return t ? t->spec.unloaded_radius_m : kNaN; }
double offroad_tyre_width(const offroad_tyre* t) { return t ? t->spec.contact_width_m : kNaN; }

offroad_status offroad_wheel_create(const offroad_tyre* tyre, offroad_wheel** out) {
  return guarded("offroad_wheel_create", [&] {
    if (out == nullptr || tyre == nullptr) {
      if (out != nullptr) *out = nullptr;
      return fail(OFFROAD_BAD_ARGUMENT, "offroad_wheel_create: tyre or out is NULL");
    }
    *out = new offroad_wheel{tyre, {}, {}};
    return OFFROAD_OK;
  });
}

void offroad_wheel_free(offroad_wheel* wheel) { delete wheel; }

void offroad_wheel_reset(offroad_wheel* wheel) {
  if (wheel != nullptr) wheel->warm = tyre::WarmStart{};
}

offroad_status offroad_evaluate(const offroad_tyre* t, offroad_wheel* wheel, const offroad_point* point,
                                offroad_forces* out) {
  constexpr const char* kFunction = "offroad_evaluate";
  if (t == nullptr || point == nullptr || out == nullptr)
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": tyre, point or out is NULL");
  if (wheel != nullptr && wheel->tyre != t)
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": the wheel was made for another model");
  return guarded(kFunction, [&] {
    tyre::OperatingPoint p{point->slip, point->slip_angle_rad, point->load_N, point->speed_mps};
    if (!point_in_range(p)) return refuse_point(kFunction, p, 0, 1);
    if (wheel != nullptr && !wheel->history.virgin) p.history = &wheel->history;
    const tyre::TyreForces f = t->model->evaluate(p, wheel != nullptr ? &wheel->warm : nullptr);
    to_c(f, *out);
    if (f.status != tyre::SolveStatus::ok) return solver_warning(kFunction, *t, p, f.status, 0, 1);
    return OFFROAD_OK;
  });
}

offroad_status offroad_evaluate_array(const offroad_tyre* t, offroad_wheel* wheel, size_t n,
                                      const offroad_point_arrays* points, const offroad_force_arrays* out) {
  constexpr const char* kFunction = "offroad_evaluate_array";
  if (t == nullptr || points == nullptr || out == nullptr)
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": tyre, points or out is NULL");
  if (n > 0 && (points->slip == nullptr || points->slip_angle_rad == nullptr || points->load_N == nullptr))
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": points->slip, slip_angle_rad or load_N is NULL");
  if (wheel != nullptr && wheel->tyre != t)
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": the wheel was made for another model");
  return guarded(kFunction, [&] {
    auto point_at = [&](std::size_t i) {
      tyre::OperatingPoint p{points->slip[i], points->slip_angle_rad[i], points->load_N[i],
                             points->speed_mps != nullptr ? points->speed_mps[i] : 1.0};
      if (wheel != nullptr && !wheel->history.virgin) p.history = &wheel->history;
      return p;
    };
    for (std::size_t i = 0; i < n; ++i)
      if (const tyre::OperatingPoint p = point_at(i); !point_in_range(p)) return refuse_point(kFunction, p, i, n);
    std::size_t failures = 0, first_failure = 0;
    tyre::SolveStatus first_status = tyre::SolveStatus::ok;
    auto record = [&](std::size_t i, const tyre::TyreForces& f) {
      to_c(f, *out, i);
      if (f.status != tyre::SolveStatus::ok && failures++ == 0) {
        first_failure = i;
        first_status = f.status;
      }
    };
    if (wheel != nullptr) {
      for (std::size_t i = 0; i < n; ++i) record(i, t->model->evaluate(point_at(i), &wheel->warm));
    } else {
      // As `offroad tyre` tabulates (tyre::evaluate_lines); the one place this interface allocates
      // per call (a wheel's per-step calls take the branch above).
      std::vector<tyre::OperatingPoint> all(n);
      std::vector<tyre::TyreForces> forces(n);
      for (std::size_t i = 0; i < n; ++i) all[i] = point_at(i);
      tyre::evaluate_lines(*t->model, all, forces);
      for (std::size_t i = 0; i < n; ++i) record(i, forces[i]);
    }
    if (failures > 0)
      return solver_warning(kFunction, *t, point_at(first_failure), first_status, first_failure, failures);
    return OFFROAD_OK;
  });
}

int offroad_soil_max_rows(void) { return tyre::SoilProfile::kMaxRows; }

offroad_status offroad_wheel_set_soil_history(offroad_wheel* wheel, const offroad_soil_row* rows, int n_rows, double first_m,
                                              double spacing_m) {
  constexpr const char* kFunction = "offroad_wheel_set_soil_history";
  if (wheel == nullptr || (n_rows > 0 && rows == nullptr))
    return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": wheel or rows is NULL");
  return guarded(kFunction, [&] {
    if (n_rows < 0 || n_rows > tyre::SoilProfile::kMaxRows)
      throw InputError(kFunction, "n_rows", std::to_string(n_rows),
                       "must be in [0, " + std::to_string(tyre::SoilProfile::kMaxRows) + "]");
    if (!std::isfinite(first_m)) throw InputError(kFunction, "first_m", number_text(first_m), "must be finite");
    if (!(spacing_m > 0.0) || !std::isfinite(spacing_m))
      throw InputError(kFunction, "spacing_m", number_text(spacing_m), "must be > 0 and finite");
    tyre::SoilProfile p;
    p.rows = n_rows;
    p.first_m = first_m;
    p.spacing_m = spacing_m;
    p.virgin = true;
    for (int i = 0; i < n_rows; ++i) {
      const offroad_soil_row& r = rows[i];
      const std::string where = std::string(kFunction) + " row " + std::to_string(i);
      if (!(r.weight >= 0.0 && r.weight <= 1.0)) throw InputError(where, "weight", number_text(r.weight), "must be in [0, 1]");
      // The bounds of `offroad tyre --history`; 0 here is a row of virgin soil.
      if (!(r.deepest_m >= 0.0 && r.deepest_m <= tyre::kMaxHistoryDepth_m))
        throw InputError(where, "deepest_m", number_text(r.deepest_m),
                         "must be in [0, " + number_text(tyre::kMaxHistoryDepth_m) + "]");
      if (!(r.pressure_Pa >= 0.0 && r.pressure_Pa <= tyre::kMaxHistoryPressure_Pa))
        throw InputError(where, "pressure_Pa", number_text(r.pressure_Pa),
                         "must be in [0, " + number_text(tyre::kMaxHistoryPressure_Pa) + "]");
      p.weight[static_cast<std::size_t>(i)] = static_cast<float>(r.weight);
      p.deepest_m[static_cast<std::size_t>(i)] = static_cast<float>(r.deepest_m);
      p.pressure_Pa[static_cast<std::size_t>(i)] = static_cast<float>(r.pressure_Pa);
      if (r.weight > 0.0 && r.deepest_m > 0.0) p.virgin = false;
    }
    if (wheel->tyre->soil.is_hard && !p.virgin)
      throw InputError(kFunction, "rows", std::nullopt, "soil '" + wheel->tyre->soil.name + "' is a hard surface: it keeps no history");
    wheel->history = p;
    return OFFROAD_OK;
  });
}

offroad_status offroad_soil_press(const offroad_tyre* t, offroad_soil_cell* cell, double sinkage_m) {
  constexpr const char* kFunction = "offroad_soil_press";
  if (t == nullptr || cell == nullptr) return fail(OFFROAD_BAD_ARGUMENT, std::string(kFunction) + ": tyre or cell is NULL");
  return guarded(kFunction, [&] {
    if (!(sinkage_m >= 0.0) || !std::isfinite(sinkage_m))
      throw InputError(kFunction, "sinkage_m", number_text(sinkage_m), "must be >= 0 and finite");
    if (!(cell->deepest_m >= 0.0) || !std::isfinite(cell->deepest_m))
      throw InputError(kFunction, "cell->deepest_m", number_text(cell->deepest_m), "must be >= 0 and finite");
    if (!(cell->pressure_Pa >= 0.0) || !std::isfinite(cell->pressure_Pa))
      throw InputError(kFunction, "cell->pressure_Pa", number_text(cell->pressure_Pa), "must be >= 0 and finite");
    if (t->soil.is_hard) return OFFROAD_OK;  // a hard surface keeps nothing
    const tyre::LoadHistory after =
        tyre::pressed_to(t->soil, t->spec.contact_width_m, tyre::LoadHistory{cell->deepest_m, cell->pressure_Pa}, sinkage_m);
    cell->deepest_m = after.deepest_m;
    cell->pressure_Pa = after.pressure_Pa;
    cell->rut_m = tyre::rut_depth_m(t->soil, after);
    return OFFROAD_OK;
  });
}

}  // extern "C"
