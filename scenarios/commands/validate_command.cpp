#include "scenarios/commands/validate_command.h"

#include <cstdio>
#include <filesystem>

#include "scenarios/io/gnuplot.h"
#include "scenarios/io/output_file.h"
#include "scenarios/commands/validation_report.h"
#include "scenarios/io/yaml_reader.h"

namespace offroad::scenarios {

namespace fs = std::filesystem;

namespace {

constexpr const char* kImageFolder = "validation";  // beside validation.md

}  // namespace

int validate_command(const ValidateCommandOptions& o) {
  const std::string& dir = o.out_dir;
  if (dir.empty()) throw InputError("offroad", "--out", "", "must name a folder");
  const fs::path images = fs::path(dir) / kImageFolder;
  const std::string report = (fs::path(dir) / "validation.md").string();
  // Every path checked before a folder is made.
  check_output_folder("--out", dir);
  check_output_folder("--out", images.string());
  check_replaceable("--out", report);
  require_gnuplot("validate");
  OutputFolder folder(images.string());

  const std::vector<ClaimResult> results = run_validation_claims();
  int passed = 0;
  for (const ClaimResult& r : results) {
    if (r.outcome.pass) ++passed;
    if (!r.outcome.plot.empty())
      run_gnuplot(claim_plot_script(r), (images / (std::string(r.claim->id) + ".png")).string());
  }
  write_file_atomically(report, validation_markdown(results, kImageFolder));
  folder.keep();
  std::printf("offroad validate: %zu claims, %d pass, %zu fail; report %s\n", results.size(), passed,
              results.size() - static_cast<std::size_t>(passed), report.c_str());
  return 0;
}

}  // namespace offroad::scenarios
