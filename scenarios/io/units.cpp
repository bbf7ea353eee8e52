#include "scenarios/io/units.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace offroad::scenarios {

namespace {

struct UnitSymbol {
  std::string_view symbol;
  double factor;  // SI value of one of this unit
  Dimension dimension;
};

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kStandardGravity = 9.80665;

// The units a user may write. Symbols are case-sensitive (mN is not MN).
constexpr std::array kUnits = {
    UnitSymbol{"m", 1.0, dim::length},
    UnitSymbol{"cm", 1e-2, dim::length},
    UnitSymbol{"mm", 1e-3, dim::length},
    UnitSymbol{"km", 1e3, dim::length},
    UnitSymbol{"in", 0.0254, dim::length},
    UnitSymbol{"ft", 0.3048, dim::length},
    UnitSymbol{"mi", 1609.344, dim::length},
    UnitSymbol{"kg", 1.0, dim::mass},
    UnitSymbol{"g", 1e-3, dim::mass},
    UnitSymbol{"t", 1e3, dim::mass},
    UnitSymbol{"lb", 0.45359237, dim::mass},
    UnitSymbol{"s", 1.0, dim::time},
    UnitSymbol{"ms", 1e-3, dim::time},
    UnitSymbol{"us", 1e-6, dim::time},  // microseconds, ASCII for µs
    UnitSymbol{"min", 60.0, dim::time},
    UnitSymbol{"h", 3600.0, dim::time},
    UnitSymbol{"N", 1.0, dim::force},
    UnitSymbol{"kN", 1e3, dim::force},
    UnitSymbol{"MN", 1e6, dim::force},
    UnitSymbol{"kp", kStandardGravity, dim::force},  // kilopond, used by the seed (Krick's loads)
    UnitSymbol{"lbf", 4.4482216152605, dim::force},
    UnitSymbol{"Nm", 1.0, Dimension{1, 2, -2, 0}},
    UnitSymbol{"J", 1.0, Dimension{1, 2, -2, 0}},
    UnitSymbol{"W", 1.0, Dimension{1, 2, -3, 0}},
    UnitSymbol{"kW", 1e3, Dimension{1, 2, -3, 0}},
    UnitSymbol{"Pa", 1.0, dim::pressure},
    UnitSymbol{"kPa", 1e3, dim::pressure},
    UnitSymbol{"MPa", 1e6, dim::pressure},
    UnitSymbol{"bar", 1e5, dim::pressure},
    UnitSymbol{"psi", 6894.757293168361, dim::pressure},
    UnitSymbol{"rad", 1.0, dim::angle},
    UnitSymbol{"mrad", 1e-3, dim::angle},
    UnitSymbol{"deg", kDeg, dim::angle},
    UnitSymbol{"rpm", 2.0 * std::numbers::pi / 60.0, Dimension{0, 0, -1, 1}},
    UnitSymbol{"Hz", 1.0, Dimension{0, 0, -1, 0}},
    UnitSymbol{"%", 1e-2, dim::none},
    UnitSymbol{"1", 1.0, dim::none},
};

Dimension scaled(const Dimension& d, double p) { return {d.mass * p, d.length * p, d.time * p, d.angle * p}; }
Dimension added(const Dimension& a, const Dimension& b) {
  return {a.mass + b.mass, a.length + b.length, a.time + b.time, a.angle + b.angle};
}

bool same_dimension(const Dimension& a, const Dimension& b) {
  constexpr double kExponentTolerance = 1e-9;  // exponents are written with a few decimals at most
  return std::abs(a.mass - b.mass) < kExponentTolerance && std::abs(a.length - b.length) < kExponentTolerance &&
         std::abs(a.time - b.time) < kExponentTolerance && std::abs(a.angle - b.angle) < kExponentTolerance;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

bool parse_double(std::string_view s, double& out, std::size_t& used) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (ec != std::errc()) return false;
  used = static_cast<std::size_t>(ptr - s.data());
  return std::isfinite(out);
}

std::string format_exponent(double e) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", e);
  return buf;
}

// unit := term (('*' | '/') term)*;  term := symbol ('^' exponent)?;  exponent := number | '(' number ')'
Quantity parse_unit(std::string_view text, std::string_view whole) {
  Quantity q;
  q.value = 1.0;
  q.bare = false;
  std::size_t i = 0;
  double sign = 1.0;  // +1 after '*' or at the start, -1 after '/'
  while (true) {
    std::size_t start = i;
    while (i < text.size() && text[i] != '*' && text[i] != '/' && text[i] != '^' && text[i] != ' ') ++i;
    const std::string_view symbol = text.substr(start, i - start);
    const UnitSymbol* unit = nullptr;
    for (const UnitSymbol& u : kUnits)
      if (u.symbol == symbol) unit = &u;
    if (unit == nullptr) {
      throw UnitError(symbol.empty() ? "malformed unit in '" + echo(whole) + "'"
                                     : "unknown unit '" + echo(symbol) + "'");
    }
    double exponent = 1.0;
    if (i < text.size() && text[i] == '^') {
      ++i;
      const bool paren = i < text.size() && text[i] == '(';
      if (paren) ++i;
      std::size_t used = 0;
      if (!parse_double(text.substr(i), exponent, used))
        throw UnitError("malformed exponent in '" + echo(whole) + "'");
      i += used;
      if (paren) {
        if (i >= text.size() || text[i] != ')') throw UnitError("missing ')' in '" + echo(whole) + "'");
        ++i;
      }
    }
    q.value *= std::pow(unit->factor, sign * exponent);
    q.dimension = added(q.dimension, scaled(unit->dimension, sign * exponent));
    while (i < text.size() && text[i] == ' ') ++i;
    if (i == text.size()) break;
    if (text[i] == '*') sign = 1.0;
    else if (text[i] == '/') sign = -1.0;
    else throw UnitError("malformed unit in '" + echo(whole) + "'");
    ++i;
    while (i < text.size() && text[i] == ' ') ++i;
  }
  return q;
}

}  // namespace

std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) n = 2;
  else if (b0 == 0xE0) n = 3, lo = 0xA0;
  else if (b0 >= 0xE1 && b0 <= 0xEC) n = 3;
  else if (b0 == 0xED) n = 3, hi = 0x9F;
  else if (b0 >= 0xEE && b0 <= 0xEF) n = 3;
  else if (b0 == 0xF0) n = 4, lo = 0x90;
  else if (b0 >= 0xF1 && b0 <= 0xF3) n = 4;
  else if (b0 == 0xF4) n = 4, hi = 0x8F;
  else return 0;
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  char hex[8];
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i);
    const auto b = static_cast<unsigned char>(text[i]);
    // The C1 controls U+0080-U+009F are C2 80-C2 9F.
    const bool c1 = n == 2 && b == 0xc2 && static_cast<unsigned char>(text[i + 1]) < 0xa0;
    if (n == 1 && b == '\n') {
      out += "\\n";
    } else if (n == 1 && b == '\t') {
      out += "\\t";
    } else if (n == 0 || (n == 1 && (b < 0x20 || b == 0x7f)) || c1) {
      for (std::size_t k = 0; k < std::max<std::size_t>(n, 1); ++k) {
        std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned char>(text[i + k]));
        out += hex;
      }
    } else {
      out.append(text.substr(i, n));
    }
    i += std::max<std::size_t>(n, 1);
  }
  return out;
}

std::string echo(std::string_view raw) {
  const std::string printed = printable(raw);
  const std::string_view value = printed;
  if (value.size() <= kMaxEchoChars) return std::string(value);
  std::size_t cut = kMaxEchoChars - 3;
  // Never cut inside a UTF-8 sequence: back up to the start of the character.
  while (cut > 0 && (static_cast<unsigned char>(value[cut]) & 0xC0) == 0x80) --cut;
  std::string cut_text(value.substr(0, cut));
  cut_text += "...";
  return cut_text;
}

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  double number = 0.0;
  std::size_t used = 0;
  // from_chars rejects a leading '+'; accept it as people write it.
  const std::string_view digits = (!s.empty() && s.front() == '+') ? s.substr(1) : s;
  if (digits.empty() || !parse_double(digits, number, used)) throw UnitError("not a number");
  const std::string_view rest = trim(digits.substr(used));
  if (rest.empty()) return Quantity{number, dim::none, true};
  // "2/s" reads as 2 1/s.
  std::string unit_text(rest);
  if (rest.front() == '/') unit_text.insert(unit_text.begin(), '1');
  Quantity unit = parse_unit(unit_text, s);
  unit.unit_factor = unit.value;
  unit.value = to_si(number, unit.unit_factor);
  return unit;
}

double to_si(double number, double unit_factor) {
  const double si = number * unit_factor;
  if (!std::isfinite(si)) throw UnitError("out of range: beyond the largest number (1.8e308) in SI units");
  return si;
}

double parse_si(std::string_view text, const Dimension& expected) {
  const Quantity q = parse_quantity(text);
  if (!q.bare && !same_dimension(q.dimension, expected)) {
    throw UnitError("unit is " + describe(q.dimension) + ", expected " + describe(expected));
  }
  return q.value;
}

std::string si_unit(const Dimension& d) {
  if (same_dimension(d, dim::none)) return "1";
  if (same_dimension(d, dim::force)) return "N";
  if (same_dimension(d, dim::pressure)) return "Pa";
  if (same_dimension(d, dim::angle)) return "rad";
  if (same_dimension(d, dim::speed)) return "m/s";
  // Force-based units read best as N/m^p: subtract one force, then write lengths and the rest.
  std::string num, den;
  auto put = [&](double e, std::string_view sym) {
    if (std::abs(e) < 1e-9) return;
    std::string& side = e > 0 ? num : den;
    if (!side.empty()) side += "*";
    side += sym;
    if (std::abs(std::abs(e) - 1.0) > 1e-9) {
      side += '^';
      side += format_exponent(std::abs(e));
    }
  };
  Dimension rest = d;
  if (std::abs(d.mass - 1.0) < 1e-9 && std::abs(d.time + 2.0) < 1e-9) {
    num.assign(1, 'N');
    rest = added(d, scaled(dim::force, -1.0));
  } else if (std::abs(d.mass + 1.0) < 1e-9 && std::abs(d.time - 2.0) < 1e-9) {
    den.assign(1, 'N');  // per force: 1/N (Krick's C_T), not s^2/kg*m
    rest = added(d, dim::force);
  }
  put(rest.mass, "kg");
  put(rest.length, "m");
  put(rest.time, "s");
  put(rest.angle, "rad");
  if (num.empty()) num.assign(1, '1');
  if (!den.empty()) {
    num += '/';
    num += den;
  }
  return num;
}

std::string describe(const Dimension& d) {
  struct Named { Dimension d; std::string_view name; };
  const Named names[] = {{dim::none, "dimensionless"}, {dim::length, "a length"}, {dim::angle, "an angle"},
                         {dim::time, "a time"},        {dim::mass, "a mass"},     {dim::force, "a force"},
                         {dim::pressure, "a pressure"}, {dim::speed, "a speed"}};
  for (const Named& n : names)
    if (same_dimension(n.d, d)) return std::string(n.name) + (n.name == "dimensionless" ? "" : " (" + si_unit(d) + ")");
  return si_unit(d);
}

std::string format_for_humans(double value_si, const Dimension& d) {
  char buf[64];
  if (same_dimension(d, dim::angle)) {
    std::snprintf(buf, sizeof buf, "%.6g deg", value_si / kDeg);
  } else if (same_dimension(d, dim::none)) {
    std::snprintf(buf, sizeof buf, "%.6g", value_si);
  } else {
    std::snprintf(buf, sizeof buf, "%.6g %s", value_si, si_unit(d).c_str());
  }
  return buf;
}

std::string six_figures(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string number_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace offroad::scenarios
