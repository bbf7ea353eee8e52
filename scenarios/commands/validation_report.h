// The validation report: the claims of scenarios/validation.h run once, as a markdown table per
// section with a gnuplot figure for each claim that has a figure form.
#pragma once

#include <string>
#include <vector>

#include "scenarios/commands/validation.h"

namespace offroad::scenarios {

struct ClaimResult {
  const Claim* claim = nullptr;
  ClaimOutcome outcome;
};

// Every claim of validation_claims(), in order.
std::vector<ClaimResult> run_validation_claims();

// The report's text. `image_folder` is the folder of the PNGs relative to the report
// ("validation"); a claim with a plot links `image_folder/<id>.png`.
std::string validation_markdown(const std::vector<ClaimResult>& results, const std::string& image_folder);

// The gnuplot script (with @OUTPUT@ for the file) of a claim's plot; empty when it has none.
std::string claim_plot_script(const ClaimResult& result);

// The text in a markdown table cell: '|' escaped, line breaks turned into spaces.
std::string markdown_cell(const std::string& text);

}  // namespace offroad::scenarios
