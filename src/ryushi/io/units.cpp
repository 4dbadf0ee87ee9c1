#include "ryushi/io/units.hpp"

#include <fmt/format.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <utility>

#include "ryushi/core/error.hpp"

namespace ryushi::io {

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension r;
  for (int i = 0; i < 4; ++i) r.power[i] = power[i] + o.power[i];
  return r;
}

Dimension Dimension::operator/(const Dimension& o) const {
  Dimension r;
  for (int i = 0; i < 4; ++i) r.power[i] = power[i] - o.power[i];
  return r;
}

Dimension Dimension::pow(int n) const {
  Dimension r;
  for (int i = 0; i < 4; ++i) r.power[i] = power[i] * n;
  return r;
}

std::string to_string(const Dimension& d) {
  static constexpr const char* base[4] = {"kg", "m", "s", "K"};
  std::string out;
  for (int i = 0; i < 4; ++i) {
    if (d.power[i] == 0) continue;
    if (!out.empty()) out += ' ';
    out += base[i];
    if (d.power[i] != 1) out += fmt::format("^{}", d.power[i]);
  }
  if (out.empty()) return "1";
  // The usual name, as a hint.
  static const std::pair<Dimension, const char*> named[] = {
      {dims::force, "N"},           {dims::pressure, "Pa"},
      {dims::velocity, "m/s"},      {dims::acceleration, "m/s^2"},
      {dims::density, "kg/m^3"},    {dims::kinematic_viscosity, "m^2/s"},
      {dims::rate, "1/s"},          {dims::dynamic_viscosity, "Pa s"}};
  for (const auto& [dim, name] : named)
    if (dim == d) return fmt::format("{} ({})", out, name);
  return out;
}

namespace {

struct Symbol {
  std::string_view name;
  Real scale;
  Dimension dimension;
};

// Unit symbols; "g" (gram) so that "kg" is kilo + gram.
constexpr Symbol symbols[] = {
    {"m", 1.0, dims::length},
    {"g", 1e-3, dims::mass},
    {"s", 1.0, dims::time},
    {"h", 3600.0, dims::time},
    {"K", 1.0, dims::temperature},
    {"N", 1.0, dims::force},
    {"Pa", 1.0, dims::pressure},
    {"J", 1.0, Dimension{{1, 2, -2, 0}}},
    {"W", 1.0, Dimension{{1, 2, -3, 0}}},
    {"Hz", 1.0, Dimension{{0, 0, -1, 0}}},
};

struct Prefix {
  std::string_view name;
  Real scale;
};

constexpr Prefix prefixes[] = {
    {"G", 1e9}, {"M", 1e6}, {"k", 1e3}, {"c", 1e-2}, {"m", 1e-3},
    {"u", 1e-6}, {"\xC2\xB5", 1e-6}, {"\xCE\xBC", 1e-6}, {"n", 1e-9},
};

std::optional<Unit> find_symbol(std::string_view s) {
  for (const auto& sym : symbols)
    if (sym.name == s) return Unit{sym.scale, sym.dimension};
  return std::nullopt;
}

/// A prefixed symbol: the bare symbol wins ("m" is metre, "mm" is milli-metre).
std::optional<Unit> find_prefixed(std::string_view s) {
  if (auto u = find_symbol(s)) return u;
  for (const auto& p : prefixes) {
    if (s.size() > p.name.size() && s.substr(0, p.name.size()) == p.name) {
      if (auto u = find_symbol(s.substr(p.name.size()))) return Unit{u->scale * p.scale, u->dimension};
    }
  }
  return std::nullopt;
}

bool is_symbol_char(char c) {
  return std::isalpha(static_cast<unsigned char>(c)) || (static_cast<unsigned char>(c) >= 0x80);
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

[[noreturn]] void bad_unit(std::string_view text, const std::string& why) {
  throw InputError(fmt::format("unit '{}': {}", text, why));
}

}  // namespace

Unit parse_unit(std::string_view text) {
  const std::string_view s = trim(text);
  Unit result;
  if (s.empty() || s == "1") return result;
  std::size_t i = 0;
  bool divide = false;
  bool expect_factor = true;  // at the start, or after '*' or '/'
  if (s.size() > 1 && s[0] == '1' && trim(s.substr(1)).starts_with("/")) {  // "1/s"
    i = 1;
    expect_factor = false;
  }
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    if (c == '*' || c == '/') {
      if (expect_factor) bad_unit(text, fmt::format("'{}' without a unit before it", c));
      divide = (c == '/');
      expect_factor = true;
      ++i;
      continue;
    }
    if (!is_symbol_char(c)) bad_unit(text, fmt::format("unexpected character '{}'", c));
    std::size_t j = i;
    while (j < s.size() && is_symbol_char(s[j])) ++j;
    const std::string_view name = s.substr(i, j - i);
    const auto factor = find_prefixed(name);
    if (!factor)
      bad_unit(text, fmt::format("unknown unit '{}' (known: m g s h K N Pa J W Hz, prefixes "
                                 "G M k c m u n)", name));
    int power = 1;
    if (j < s.size() && s[j] == '^') {
      ++j;
      std::size_t k = j;
      if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
      while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
      const std::string_view digits = s.substr(j, k - j);
      const char* first = digits.data() + (!digits.empty() && digits[0] == '+' ? 1 : 0);
      auto [end, ec] = std::from_chars(first, digits.data() + digits.size(), power);
      if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
        bad_unit(text, fmt::format("'^' after '{}' needs an integer power", name));
      j = k;
    }
    if (divide) power = -power;
    result.scale *= std::pow(factor->scale, power);
    result.dimension = result.dimension * factor->dimension.pow(power);
    divide = false;
    expect_factor = false;
    i = j;
  }
  if (expect_factor) bad_unit(text, "ends with '*' or '/'");
  return result;
}

Quantity parse_quantity(std::string_view text) {
  const std::string_view s = trim(text);
  Quantity q;
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (first != last && *first == '+') ++first;
  auto [end, ec] = std::from_chars(first, last, q.number);
  if (ec != std::errc() || !std::isfinite(q.number))
    throw InputError(fmt::format("'{}' is not a number with a unit (e.g. \"5 mm\")", text));
  q.unit_text = std::string(trim(std::string_view(end, static_cast<std::size_t>(last - end))));
  q.unit = parse_unit(q.unit_text);
  return q;
}

Real parse_quantity_si(std::string_view text, const Dimension& expected) {
  const Quantity q = parse_quantity(text);
  if (!(q.unit.dimension == expected)) {
    throw InputError(fmt::format("unit '{}' has dimension {}, expected {}",
                                 q.unit_text.empty() ? "1" : q.unit_text,
                                 to_string(q.unit.dimension),
                                 to_string(expected)));
  }
  return q.si();
}

}  // namespace ryushi::io
