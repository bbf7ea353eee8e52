// The `offroad` command line. Exit status: 0 done, 2 bad input (one line on stderr, nothing
// written), 3 numerical failure reported, 1 anything else.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "scenarios/spec/provenance.h"
#include "scenarios/spec/scenario_dump.h"
#include "scenarios/spec/parameter_files.h"
#include "scenarios/commands/run_command.h"
#include "scenarios/commands/study_command.h"
#include "scenarios/commands/tyre_command.h"
#include "scenarios/commands/validate_command.h"
#include "scenarios/io/yaml_reader.h"
#include "tyre/model_registry.h"

namespace {

constexpr int kBadInput = 2;

int list_command(const std::string& what) {
  if (what == "models") {
    for (const auto& m : offroad::tyre::registered_models())
      std::printf("%-14s %s\n", std::string(m.name).c_str(), std::string(m.summary).c_str());
    return 0;
  }
  const std::string kind = what.substr(0, what.size() - 1);  // soils -> soil
  for (const auto& e : offroad::scenarios::list_catalog(kind))
    std::printf("%-32s %s\n", e.name.c_str(), e.description.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  offroad::scenarios::set_command_line(std::vector<std::string>(argv, argv + argc));
  CLI::App app{"offroad: off-road vehicle handling simulator with the tyre models of 'Lateral tyre forces on "
               "off-road surfaces'"};
  app.require_subcommand(1);

  offroad::scenarios::TyreCommandOptions tyre_options;
  CLI::App* tyre = app.add_subcommand("tyre", "characteristic table (CSV) and plots of tyre models on soils");
  tyre->add_option("--model", tyre_options.model, "tyre model(s) (offroad list models): a,b,c compares them")->capture_default_str();
  tyre->add_option("--tyre", tyre_options.tyre, "tyre name (offroad list tyres) or YAML file")->capture_default_str();
  tyre->add_option("--soil", tyre_options.soil, "soil name(s) (offroad list soils) or YAML file(s): a,b,c compares them")->capture_default_str();
  tyre->add_option("--load", tyre_options.loads, "vertical load(s) W: a,b,c or start:stop:step")->capture_default_str();
  tyre->add_option("--slip", tyre_options.slips, "slip(s) s in [-1, 1], eq. 4.8/4.9 (negative = braking)")->capture_default_str();
  tyre->add_option("--alpha", tyre_options.slip_angles, "slip angle(s); bare numbers are radians")->capture_default_str();
  tyre->add_option("--speed", tyre_options.speed, "forward speed U")->capture_default_str();
  tyre->add_option("--set", tyre_options.sets, "override a key: tyre.KEY=VALUE or soil.KEY=VALUE (repeatable)");
  tyre->add_option("--out", tyre_options.out, "CSV file (standard output when absent)");
  tyre->add_option("--plot", tyre_options.plot, "PNG file of the characteristic plots");
  tyre->add_flag("--profile", tyre_options.profile,
                 "per-spoke profile along the patch at one --load/--slip/--alpha of one --model (spoke, simple) on one --soil");
  tyre->add_flag("--static", tyre_options.static_tyre, "with --profile: the tyre lowered onto the soil, not rolling");
  tyre->add_option("--history", tyre_options.history,
                   "'DEEPEST, PRESSURE[, SHARE]': soil loaded before to that sinkage and pressure under the patch (SHARE of "
                   "its width, default 1), as a terrain with memory keeps it");

  offroad::scenarios::RunCommandOptions run_options;
  CLI::App* run = app.add_subcommand("run", "run a scenario: time series, summary, plots, optional video");
  run->add_option("file", run_options.file, "scenario YAML file")->required();
  run->add_option("--out", run_options.out_dir, "output folder (default out/<scenario name>)");
  run->add_option("--set", run_options.sets, "override a key: KEY=VALUE (dotted), tractor.KEY=VALUE (repeatable)");
  run->add_flag("--quiet", run_options.quiet, "no progress line and no closing line");
  run->add_flag("--no-plots", run_options.no_plots, "skip the gnuplot plots");
  run->add_option("--video", run_options.video, "MP4 file of the run (H.264)");
  run->add_option("--frames", run_options.frames, "folder for PNG frames");
  run->add_option("--fps", run_options.fps, "video frame rate (default the scenario's, 30)");
  run->add_option("--size", run_options.size, "video size WIDTHxHEIGHT (default the scenario's, 1280x720)");
  run->add_option("--camera", run_options.camera, "chase, side, top or fixed");

  offroad::scenarios::SweepCommandOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "run a study: a scenario over a grid of values; results table and plot");
  sweep->add_option("file", sweep_options.file, "study YAML file (kind: study)")->required();
  sweep->add_option("--jobs,-j", sweep_options.jobs, "threads (0: one a processor core)")->capture_default_str();
  sweep->add_option("--shard", sweep_options.shard, "run only shard I of N (1-based): cases I, I+N, I+2N, ...");
  sweep->add_option("--out", sweep_options.out_dir, "output folder (default out/<study name>)");
  sweep->add_flag("--quiet", sweep_options.quiet, "no progress line and no closing line");
  sweep->add_flag("--runs", sweep_options.runs, "also write each case's time series and summary to DIR/runs/case-NNNN");

  offroad::scenarios::MergeCommandOptions merge_options;
  CLI::App* merge = app.add_subcommand("merge", "join the shards' results of a study into its results table and plot");
  merge->add_option("study", merge_options.study, "the study YAML file the shards ran")->required();
  merge->add_option("shards", merge_options.shards, "results CSV files of the shards")->required();
  merge->add_option("--out", merge_options.out_dir, "output folder (default out/<study name>)");
  merge->add_flag("--quiet", merge_options.quiet, "no closing line");

  offroad::scenarios::ValidateCommandOptions validate_options;
  CLI::App* validate = app.add_subcommand(
      "validate", "check every seed claim and closed form; report DIR/validation.md with figures in DIR/validation/");
  validate->add_option("--out", validate_options.out_dir, "output folder")->capture_default_str();

  std::string list_what;
  CLI::App* list = app.add_subcommand("list", "list the shipped soils, tyres, tractors, implements, trailers or scenarios, or the tyre models");
  list->add_option("what", list_what, "soils, tyres, tractors, implements, trailers, scenarios or models")
      ->required()
      ->check(CLI::IsMember({"soils", "tyres", "tractors", "implements", "trailers", "scenarios", "models"}));

  std::string check_path;
  CLI::App* check = app.add_subcommand("check", "validate a YAML file (soil, tyre, tractor, trailer, scenario, study)");
  check->add_option("file", check_path, "the YAML file")->required();
  bool check_dump = false;
  check->add_flag("--dump", check_dump,
                  "print the scenario as a run sees it, every default and path resolved, as a scenario file");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "offroad: error: %s (offroad --help)\n", e.what());
    return kBadInput;
  }

  try {
    if (*tyre) return offroad::scenarios::run_tyre_command(tyre_options);
    if (*run) return offroad::scenarios::run_command(run_options);
    if (*sweep) return offroad::scenarios::sweep_command(sweep_options);
    if (*merge) return offroad::scenarios::merge_command(merge_options);
    if (*validate) return offroad::scenarios::validate_command(validate_options);
    if (*list) return list_command(list_what);
    if (*check && check_dump) {
      const std::string kind = offroad::scenarios::kind_of_file(check_path);
      if (kind != "scenario")
        throw offroad::scenarios::InputError("offroad", "--dump", kind, "takes a scenario file");
      const std::string text = offroad::scenarios::dump_scenario(check_path);
      std::fwrite(text.data(), 1, text.size(), stdout);
      return std::fflush(stdout) == 0 && !std::ferror(stdout) ? 0 : 1;
    }
    if (*check) {
      std::printf("%s: ok (%s)\n", check_path.c_str(), offroad::scenarios::check_any_file(check_path).c_str());
      return 0;
    }
  } catch (const offroad::scenarios::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "offroad: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
