// The one error type of bad input. Whatever finds a mistake (the YAML reader, a file spec, the
// scenario compiler, a command's option check, the results reader of `merge`) throws this with
// its parts, and the command line prints what() as the one line and exits with status 2:
//
//   WHERE: error: KEY = 'VALUE': RULE      soils/x.yaml:4:11: error: cohesion = '-4 kPa': must be >= 0 Pa
//   WHERE: error: KEY: RULE                offroad: error: --static: goes with --profile
//   WHERE: error: RULE                     x.yaml:1:1: error: expected a mapping of keys at the top level
//
// WHERE is file:line:column (or file:line, or file), "--set KEY" for a value an override gave, or
// "offroad" for a command-line option. The value is kept as a bounded echo (at most 80 bytes, cut
// at a character), so a 50 MB value never reaches the terminal. Because the parts are kept, a
// caller can move an error to where its value really came from (a study's grid, for one) without
// parsing the text.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace offroad::scenarios {

// Where a value was given ("file:line:column", "--set KEY", or "offroad" for an option) and the key
// it was given under, kept for a value that is loaded or checked later (a soil name, a tractor
// file), so that an error found then points at it.
struct Origin {
  std::string where = "offroad";
  std::string key;  // as messages name it: "terrain.zones[0].soil", "--soil"
};

class InputError : public std::runtime_error {
 public:
  InputError(std::string where, std::string key, std::optional<std::string> value, std::string rule);
  // WHERE: error: RULE
  InputError(std::string where, std::string rule) : InputError(std::move(where), "", std::nullopt, std::move(rule)) {}

  const std::string& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::optional<std::string>& value() const { return value_; }  // the bounded echo
  const std::string& rule() const { return rule_; }

  // The same error found at another place (and under another key name, when given).
  InputError moved_to(std::string where, std::optional<std::string> key = std::nullopt) const;

 private:
  static std::string line(const std::string& where, const std::string& key, const std::optional<std::string>& value,
                          const std::string& rule);
  std::string where_, key_;
  std::optional<std::string> value_;
  std::string rule_;
};

}  // namespace offroad::scenarios
