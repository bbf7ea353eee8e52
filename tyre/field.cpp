#include "tyre/field.h"

#include <cstdio>
#include <stdexcept>

namespace offroad::tyre {

namespace {
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);  // enough to tell a value from a bound it is just outside
  return buf;
}
}  // namespace

std::string range_text_si(const Range& range) {
  switch (range.kind) {
    case Range::Kind::any: return "any value";
    case Range::Kind::positive: return "must be > 0";
    case Range::Kind::non_negative: return "must be >= 0";
    case Range::Kind::range:
      return std::string("must be in ") + (range.lo_inclusive ? "[" : "(") + number_text(range.lo) + ", " +
             number_text(range.hi) + (range.hi_inclusive ? "]" : ")");
  }
  return "";
}

void throw_invalid(std::string_view who, std::string_view key, double value, std::string_view rule) {
  throw std::invalid_argument(std::string(who) + ": " + std::string(key) + " = " + number_text(value) + ": " +
                              std::string(rule));
}

void throw_invalid(std::string_view who, std::string_view key, std::string_view rule) {
  throw std::invalid_argument(std::string(who) + ": " + std::string(key) + ": " + std::string(rule));
}

}  // namespace offroad::tyre
