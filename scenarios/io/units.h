// Quantities with units, as written in YAML files and on the command line: "5.2 kN", "29 deg",
// "1515 kN/m^2.9", "20 km/h", "10 %". A bare number is SI. Units are converted here, once; nothing
// past the loaders sees anything but SI.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include "tyre/field.h"

namespace offroad::scenarios {

// Dimensions and their constants are tyre/field.h's (the field lists below scenarios/ need them).
using Dimension = tyre::Dimension;
namespace dim = tyre::dim;

struct Quantity {
  double value = 0.0;      // in SI
  Dimension dimension;     // of the unit written; meaningless when bare
  bool bare = true;        // no unit was written: the number is SI of whatever is expected
  double unit_factor = 1.0;  // SI value of one of the unit written (1 when bare)
};

// A value as an error message shows it: printable (below), at most kMaxEchoChars bytes, a longer one cut (never inside
// a UTF-8 character) and ended with "...". Every message that quotes input goes through it.
inline constexpr std::size_t kMaxEchoChars = 80;
std::string echo(std::string_view value);
// Length of the UTF-8 sequence starting at text[i], or 0 when it is not valid UTF-8 (RFC 3629: no
// overlong forms, no surrogates, nothing above U+10FFFF): the one UTF-8 rule of the reader, the
// error lines and the YAML writer.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i);

// `text` with every control character and byte that is not UTF-8 written as an escape (\n, \t, \xNN),
// so that a message quoting it stays one line of text.
std::string printable(std::string_view text);

class UnitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses a number with an optional unit. Throws UnitError ("not a number", "unknown unit 'kNN'").
Quantity parse_quantity(std::string_view text);

// `number` of a unit whose SI value is `unit_factor`, in SI. The one check that a value stays a
// finite number after conversion ("1e308 MPa" does not): throws UnitError.
double to_si(double number, double unit_factor);

// The SI value of `text`, which must be bare or of dimension `expected`. Throws UnitError
// ("unit 'm' is a length, expected a pressure (Pa)").
double parse_si(std::string_view text, const Dimension& expected);

// A readable name and SI unit of a dimension, e.g. "a pressure (Pa)", "N/m^2.9".
std::string si_unit(const Dimension& d);
std::string describe(const Dimension& d);

// Formats an SI value for a message in the unit people write for that dimension
// (angles in deg, everything else in SI), e.g. "90 deg", "0 Pa".
std::string format_for_humans(double value_si, const Dimension& d);
// A number in six significant figures ("%.6g"), for tables people read.
std::string six_figures(double v);
// The shortest text that reads back as the same double (a study's results cells, the echo of a
// number a library caller gave).
std::string number_text(double v);

}  // namespace offroad::scenarios
