// `offroad validate`: runs every validation claim (scenarios/validation.h) and writes the report
// DIR/validation.md with its figures in DIR/validation/<id>.png.
#pragma once

#include <string>

namespace offroad::scenarios {

struct ValidateCommandOptions {
  std::string out_dir = "out/validation";
};

// Exit status 0 whether or not every claim passes: a failing claim is a finding, reported in the
// table. Bad input (an --out that is not a folder or cannot be made) throws InputError before
// anything is computed or written.
int validate_command(const ValidateCommandOptions& options);

}  // namespace offroad::scenarios
