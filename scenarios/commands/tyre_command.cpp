#include "scenarios/commands/tyre_command.h"

#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "scenarios/io/gnuplot.h"
#include "scenarios/io/output_file.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/commands/tyre_plots.h"
#include "scenarios/commands/tyre_profile.h"
#include "scenarios/commands/tyre_table.h"
#include "scenarios/io/value_list.h"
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
                       format_for_humans(v, d) + " " + rule.text(d) +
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

}  // namespace

int run_tyre_command(const TyreCommandOptions& o) {
  // Everything is validated before anything is computed or written.
  const tyre::ModelInfo* info = tyre::find_model(o.model);
  if (info == nullptr) {
    std::string known;
    for (const tyre::ModelInfo& m : tyre::registered_models()) known += (known.empty() ? "" : ", ") + std::string(m.name);
    throw InputError("offroad", "--model", o.model, "unknown model (known: " + known + ")");
  }
  std::vector<Override> tyre_sets, soil_sets;
  for (const std::string& text : o.sets) {
    auto [prefix, override_value] = split_override(text);
    if (prefix == "tyre") tyre_sets.push_back(override_value);
    else if (prefix == "soil") soil_sets.push_back(override_value);
    else throw InputError("offroad", "--set", text, "prefix '" + prefix + "' must be tyre or soil");
  }
  const tyre::TyreSpec spec = load_tyre(o.tyre, tyre_sets);
  const tyre::Soil soil = load_soil(o.soil, soil_sets);

  const std::vector<double> loads = parse_value_list("--load", o.loads, dim::force);
  const std::vector<double> slips = parse_value_list("--slip", o.slips, dim::none);
  const std::vector<double> alphas = parse_value_list("--alpha", o.slip_angles, dim::angle);
  const std::vector<double> speeds = parse_value_list("--speed", o.speed, dim::speed);
  check_each("--load", o.loads, loads, Rule::positive(), dim::force);
  check_each("--slip", o.slips, slips, Rule::between(-1.0, 1.0), dim::none);
  check_each("--alpha", o.slip_angles, alphas, Rule::between(-90.0 * kDeg, 90.0 * kDeg, false, false), dim::angle);
  if (speeds.size() != 1) throw InputError("offroad", "--speed", o.speed, "must be one value");
  check_each("--speed", o.speed, speeds, Rule::non_negative(), dim::speed);
  if (!o.out.empty()) check_writable("--out", o.out);
  if (!o.plot.empty()) {
    check_writable("--plot", o.plot);
    require_gnuplot("--plot");
  }

  if (o.static_tyre && !o.profile) throw InputError("offroad", "--static", std::nullopt, "goes with --profile");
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
  const auto model = [&] {
    try {
      return info->make(spec, soil);
    } catch (const std::invalid_argument& e) {
      throw InputError("offroad", "--model", o.model,
                       std::string(e.what()) + " (tyre '" + spec.name + "', soil '" + soil.name + "')");
    }
  }();
  if (o.profile) {
    const tyre::OperatingPoint op{slips.front(), alphas.front(), loads.front(), speeds.front()};
    const std::optional<ContactProfile> profile = contact_profile(*model, op, o.static_tyre);
    if (!profile)
      throw InputError("offroad", "--profile", std::nullopt, "model '" + o.model + "' has no per-spoke profile (spoke, simple do)");
    std::ostringstream csv;
    write_profile_csv(csv, profile->spokes);
    write_table(o.out, csv.str());
    char condition[160];
    if (o.static_tyre) std::snprintf(condition, sizeof condition, "static tyre, W = %.4g kN", op.load_N / 1e3);
    else std::snprintf(condition, sizeof condition, "s = %.4g %%, alpha = %.4g deg, W = %.4g kN", op.slip * 100.0,
                       op.slip_angle_rad / kDeg, op.load_N / 1e3);
    if (!o.plot.empty())
      run_gnuplot(profile_plot_script(*profile, {std::string(info->name), spec.name, soil.name}, condition), o.plot);
    if (profile->forces.status != tyre::SolveStatus::ok) {
      std::fprintf(stderr, "offroad: warning: %s: %s at %s\n", info->name.data(),
                   std::string(tyre::to_string(profile->forces.status)).c_str(), condition);
      return 3;
    }
    return 0;
  }

  const std::vector<TyreTableRow> rows = compute_tyre_table(*model, loads, slips, alphas, speeds.front());

  int failures = 0;
  for (const TyreTableRow& r : rows) {
    if (r.forces.status == tyre::SolveStatus::ok) continue;
    ++failures;
    std::fprintf(stderr, "offroad: warning: %s: %s at load %.6g N, slip %.6g, slip angle %.6g deg\n", info->name.data(),
                 std::string(tyre::to_string(r.forces.status)).c_str(), r.point.load_N, r.point.slip,
                 r.point.slip_angle_rad / kDeg);
  }

  std::ostringstream csv;
  write_tyre_csv(csv, info->name, rows);
  write_table(o.out, csv.str());
  if (!o.plot.empty()) run_gnuplot(tyre_characteristics_script(rows, {std::string(info->name), spec.name, soil.name}), o.plot);

  if (failures > 0) {
    std::fprintf(stderr, "offroad: %d of %zu points reported a solver failure\n", failures, rows.size());
    return 3;
  }
  return 0;
}

}  // namespace offroad::scenarios
