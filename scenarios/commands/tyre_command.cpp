#include "scenarios/commands/tyre_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "scenarios/io/gnuplot.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/commands/tyre_plots.h"
#include "scenarios/commands/tyre_profile.h"
#include "scenarios/commands/tyre_table.h"
#include "scenarios/io/value_list.h"
#include "tyre/repetitive_loading.h"
#include "scenarios/io/yaml_reader.h"
#include "tyre/model_registry.h"

namespace offroad::scenarios {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

void check_each(const std::string& option, const std::string& text, const std::vector<double>& values, const Rule& rule,
                const Dimension& d) {
  for (double v : values)
    if (!rule.holds(v))
      throw InputError("offroad", option, text,
                       rule.broken_by(v, d) +
                           (d == dim::angle ? " (a bare number is in radians; write 'deg' for degrees)" : ""));
}

// The table to `out`, whole or not at all, or to standard output when `out` is empty; either
// write is checked.
void write_table(const std::string& out, const std::string& csv) {
  if (!out.empty()) {
    write_file_atomically(out, csv);
    return;
  }
  std::cout << csv << std::flush;
  if (!std::cout) throw std::runtime_error("cannot write the table to standard output");
}

// The names of a comma list ("spoke,extended"; a name or path of a soil file each, for --soil),
// blanks around each name dropped; none may be empty.
std::vector<std::string> name_list(const std::string& option, const std::string& text) {
  std::vector<std::string> names;
  for (std::string_view part : split_list(text, ',')) {
    std::string name(part);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name.empty()) throw InputError("offroad", option, text, "a comma list of names, none of them empty");
    names.push_back(std::move(name));
  }
  return names;
}

}  // namespace

int run_tyre_command(const TyreCommandOptions& o) {
  // Everything is validated before anything is computed or written: every model, every soil, and
  // every model on every soil.
  std::vector<const tyre::ModelInfo*> infos;
  for (const std::string& name : name_list("--model", o.model)) {
    const tyre::ModelInfo* info = &model_named(name, Origin{"offroad", "--model"});
    if (std::find(infos.begin(), infos.end(), info) != infos.end())
      throw InputError("offroad", "--model", name, "model '" + name + "' is in the list twice");
    infos.push_back(info);
  }
  const TyreSoilOverrides sets = split_tyre_soil_overrides(o.sets);
  const std::vector<Override>& tyre_sets = sets.tyre;
  const std::vector<Override>& soil_sets = sets.soil;
  const tyre::TyreSpec spec = load_tyre(o.tyre, tyre_sets);
  std::vector<tyre::Soil> soils;
  const std::vector<std::string> soil_names = name_list("--soil", o.soil);
  for (const std::string& name : soil_names) {
    tyre::Soil soil = [&] {
      try {
        return load_soil(name, soil_sets);
      } catch (const InputError& e) {
        // A --set soil.KEY that one soil of several refuses (a hard surface has no cohesion) names it.
        if (soil_names.size() < 2 || e.where().rfind("--set soil.", 0) != 0) throw;
        throw InputError(e.where(), e.key(), e.value(), e.rule() + " (soil '" + name + "')");
      }
    }();
    // The table's soil column and the plots' legends tell soils apart by the name in the file.
    for (const tyre::Soil& earlier : soils)
      if (earlier.name == soil.name)
        throw InputError("offroad", "--soil", name,
                         "soil '" + soil.name + "' is in the list twice (the soil column tells soils apart by name)");
    soils.push_back(std::move(soil));
  }

  const std::vector<double> loads = parse_value_list("--load", o.loads, dim::force);
  const std::vector<double> slips = parse_value_list("--slip", o.slips, dim::none);
  const std::vector<double> alphas = parse_value_list("--alpha", o.slip_angles, dim::angle);
  const std::vector<double> speeds = parse_value_list("--speed", o.speed, dim::speed);
  using Ranges = tyre::OperatingPointRanges;
  check_each("--load", o.loads, loads, Ranges::load_N, dim::force);
  check_each("--slip", o.slips, slips, Ranges::slip, dim::none);
  check_each("--alpha", o.slip_angles, alphas, Ranges::slip_angle_rad, dim::angle);
  if (speeds.size() != 1) throw InputError("offroad", "--speed", o.speed, "must be one value");
  check_each("--speed", o.speed, speeds, Ranges::speed_mps, dim::speed);
  if (!o.out.empty()) check_writable("--out", o.out);
  if (!o.plot.empty()) {
    check_writable("--plot", o.plot);
    require_gnuplot("--plot");
  }

  if (o.static_tyre && !o.profile) throw InputError("offroad", "--static", std::nullopt, "goes with --profile");
  // The soil's history under the patch, the same everywhere along it (one row).
  tyre::SoilProfile history;
  if (!o.history.empty()) {
    constexpr const char* kForm = "give 'DEEPEST, PRESSURE' or 'DEEPEST, PRESSURE, SHARE' (the share of the width, (0, 1])";
    const std::vector<std::string_view> parts = split_list(o.history, ',');
    if (parts.size() != 2 && parts.size() != 3) throw InputError("offroad", "--history", o.history, kForm);
    const std::vector<double> deepest = parse_value_list("--history", parts[0], dim::length);
    const std::vector<double> pressure = parse_value_list("--history", parts[1], dim::pressure);
    const std::vector<double> share = parts.size() == 3 ? parse_value_list("--history", parts[2], dim::none) : std::vector<double>{1.0};
    if (deepest.size() != 1 || pressure.size() != 1 || share.size() != 1)
      throw InputError("offroad", "--history", o.history, kForm);
    check_each("--history", o.history, deepest, Rule::between(0.0, tyre::kMaxHistoryDepth_m, false, true), dim::length);
    check_each("--history", o.history, pressure, Rule::between(0.0, tyre::kMaxHistoryPressure_Pa, false, true),
               dim::pressure);
    check_each("--history", o.history, share, Rule::between(0.0, 1.0, false, true), dim::none);
    for (const tyre::Soil& soil : soils)
      if (soil.is_hard) throw InputError("offroad", "--history", o.history, "soil '" + soil.name + "' is a hard surface: it keeps no history");
    history = tyre::SoilProfile::uniform(share.front(), tyre::LoadHistory{deepest.front(), pressure.front()});
  }
  const tyre::SoilProfile* with_history = o.history.empty() ? nullptr : &history;
  // A profile is one tyre's contact patch at one operating point: there is one of each to draw.
  if (o.profile && (infos.size() != 1 || soils.size() != 1))
    throw InputError("offroad", "--profile", std::nullopt,
                     "takes one name each of --model and --soil (got " + std::to_string(infos.size()) + ", " +
                         std::to_string(soils.size()) + "); lists of them go to the table without --profile");
  if (o.profile && (loads.size() != 1 || slips.size() != 1 || alphas.size() != 1))
    throw InputError("offroad", "--profile", std::nullopt,
                     "takes one value each of --load, --slip and --alpha (got " + std::to_string(loads.size()) + ", " +
                         std::to_string(slips.size()) + ", " + std::to_string(alphas.size()) + ")");

  // s = -1 is a locked wheel (eq. 4.9): the soil displacement j along the patch grows without bound
  // there, so a profile has no finite j to write. The table's forces stay defined and keep it.
  if (o.profile && !o.static_tyre && slips.front() <= -1.0)
    throw InputError("offroad", "--slip", o.slips,
                     "with --profile must be in (-1, 1]; at s = -1 (a locked wheel, eq. 4.9) the soil displacement "
                     "j along the patch is unbounded");
  // The models check their parameters with the files' own rules (tyre/*_fields.h); what is left for
  // a constructor to refuse is a combination of the two files, which is still the input's fault.
  // Model outermost, then soil: the order of the tables in the CSV.
  struct Case {
    const tyre::ModelInfo* info;
    const tyre::Soil* soil;
    std::unique_ptr<tyre::TyreModel> model;
  };
  std::vector<Case> cases;
  for (const tyre::ModelInfo* info : infos) {
    for (const tyre::Soil& soil : soils) {
      cases.push_back({info, &soil, make_model_on(*info, spec, soil, Origin{"offroad", "--model"})});
    }
  }

  if (o.profile) {
    const Case& c = cases.front();
    const std::string model_name(c.info->name);
    tyre::OperatingPoint op{slips.front(), alphas.front(), loads.front(), speeds.front()};
    op.history = with_history;
    const std::optional<ContactProfile> profile = contact_profile(*c.model, op, o.static_tyre);
    if (!profile)
      throw InputError("offroad", "--profile", std::nullopt, "model '" + model_name + "' has no per-spoke profile (spoke, simple do)");
    std::ostringstream csv;
    write_profile_csv(csv, profile->spokes);
    write_table(o.out, csv.str());
    char condition[160];
    if (o.static_tyre) std::snprintf(condition, sizeof condition, "static tyre, W = %.4g kN", op.load_N / 1e3);
    else std::snprintf(condition, sizeof condition, "s = %.4g %%, alpha = %.4g deg, W = %.4g kN", op.slip * 100.0,
                       op.slip_angle_rad / kDeg, op.load_N / 1e3);
    if (!o.plot.empty()) run_gnuplot(profile_plot_script(*profile, {model_name, spec.name, c.soil->name}, condition), o.plot);
    if (profile->forces.status != tyre::SolveStatus::ok) {
      std::fprintf(stderr, "offroad: warning: %s on soil %s: %s at %s\n", model_name.c_str(), c.soil->name.c_str(),
                   std::string(tyre::to_string(profile->forces.status)).c_str(), condition);
      return 3;
    }
    return 0;
  }

  std::vector<TyreTable> tables;
  for (const Case& c : cases)
    tables.push_back({std::string(c.info->name), c.soil->name,
                      compute_tyre_table(*c.model, loads, slips, alphas, speeds.front(), with_history)});

  // The plot is made before anything is written, so that a plot with nothing to draw is refused
  // like any other bad input: with nothing written.
  std::optional<std::string> script;
  if (!o.plot.empty()) {
    script = tyre_characteristics_script(tables, spec.name);
    if (!script)
      throw InputError("offroad", "--plot", o.plot,
                       "nothing to draw: a panel draws a force the model defines over more than one slip or slip angle "
                       "(or load, for one model on one soil)");
  }

  int failures = 0;
  std::size_t points = 0;
  for (const TyreTable& t : tables) {
    points += t.rows.size();
    for (const TyreTableRow& r : t.rows) {
      if (r.forces.status == tyre::SolveStatus::ok) continue;
      ++failures;
      std::fprintf(stderr, "offroad: warning: %s on soil %s: %s at load %.6g N, slip %.6g, slip angle %.6g deg\n",
                   t.model.c_str(), t.soil.c_str(), std::string(tyre::to_string(r.forces.status)).c_str(),
                   r.point.load_N, r.point.slip, r.point.slip_angle_rad / kDeg);
    }
  }

  std::ostringstream csv;
  write_tyre_csv(csv, tables);
  write_table(o.out, csv.str());
  if (script) run_gnuplot(*script, o.plot);

  if (failures > 0) {
    std::fprintf(stderr, "offroad: %d of %zu points reported a solver failure\n", failures, points);
    return 3;
  }
  return 0;
}

}  // namespace offroad::scenarios
