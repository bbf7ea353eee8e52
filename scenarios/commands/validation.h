// The validation claims: every closed form and every trend of the seed that the project checks,
// in one list. `offroad validate` (scenarios/validate_command.h) runs them and writes the report
// docs/validation.md; tests/scenarios/test_validation.cpp runs the same list and compares its
// pass/fail column with the committed report. Adding a claim is adding one entry to the list in
// validation.cpp.
//
// Each claim computes its expected value independently of the code under test: a closed form
// written out here from the seed's equation, the tyre file's own data, or a trend the seed
// reports. The models are reached only through their public interface (tyre/model_registry.h)
// and the shipped tyre and soil files, loaded the way `offroad tyre` loads them.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace offroad::scenarios {

// The report's sections, in the order they are printed.
enum class ClaimSection {
  tyre_closed_forms,  // a model against a closed form of the seed (or a limit it reduces to)
  tyre_trends,        // a trend the seed reports in one of its figures
  hard_ground,        // the spoke tyre on a hard surface against its own data (section 5 calibration)
  vehicle,            // the tractor in a steady pull: wheel balances, drawbar pull against slip
};

std::string_view section_title(ClaimSection section);

// One curve of a plot: (x, y) pairs in the units of the panel's labels.
struct PlotSeries {
  std::string title;
  std::vector<std::pair<double, double>> points;
  bool dashed = false;
  int line_type = 0;  // gnuplot line type (colour); 0: the next in turn. Curves that belong together share one.
};

struct PlotPanel {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::vector<PlotSeries> series;
};

// What running a claim gives.
struct ClaimOutcome {
  std::string measured;   // the measured value(s), with units
  std::string expected;   // the expected value or trend, with units
  bool pass = false;
  std::vector<PlotPanel> plot;  // empty: the claim has no figure form
};

struct Claim {
  std::string_view id;  // stable, unique, [a-z0-9.-]; also the PNG's file name
  ClaimSection section;
  std::string_view reference;  // the seed's equation(s), figure(s) or section
  std::string_view statement;  // the claim in words
  std::string_view tolerance;  // what "within" means, with units, and why
  ClaimOutcome (*run)();       // may throw; the report then shows the error as a failure
};

// Every claim, grouped by section.
const std::vector<Claim>& validation_claims();

// Runs one claim; an exception becomes a failed outcome whose measured text is the message.
ClaimOutcome run_claim(const Claim& claim);

}  // namespace offroad::scenarios
