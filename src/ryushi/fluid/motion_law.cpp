#include "ryushi/fluid/motion_law.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>

#include "ryushi/core/error.hpp"

namespace ryushi::fluid {

MotionLaw MotionLaw::harmonic(Real amplitude, Real omega) {
  MotionLaw m;
  m.type_ = Type::harmonic;
  m.amplitude_ = amplitude;
  m.omega_ = omega;
  return m;
}

MotionLaw MotionLaw::wave_maker(Real amplitude, Real omega) {
  MotionLaw m = harmonic(amplitude, omega);
  m.type_ = Type::wave_maker;
  return m;
}

MotionLaw MotionLaw::table(std::vector<Real> times, std::vector<Real> displacements, const std::string& source) {
  if (times.size() != displacements.size())
    throw InputError(fmt::format("{}: motion table: {} times but {} displacements", source, times.size(),
                                 displacements.size()));
  if (times.size() < 2)
    throw InputError(fmt::format("{}: motion table: needs at least two rows (time, displacement), got {}", source,
                                 times.size()));
  for (std::size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k]) || !std::isfinite(displacements[k]))
      throw InputError(fmt::format("{}: motion table: row {} is not finite", source, k + 1));
    if (k > 0 && !(times[k] > times[k - 1]))
      throw InputError(fmt::format("{}: motion table: times must strictly increase (row {}: t = {} s after {} s)",
                                   source, k + 1, times[k], times[k - 1]));
  }
  MotionLaw m;
  m.type_ = Type::table;
  m.times_ = std::move(times);
  m.values_ = std::move(displacements);
  m.source_ = source;
  return m;
}

std::size_t MotionLaw::segment(Real t) const {
  const Real eps = 1e-12 * std::max<Real>(1, std::abs(times_.back()));
  if (!(t >= times_.front() - eps && t <= times_.back() + eps))
    throw DomainError(fmt::format("{}: motion table covers [{}, {}] s, asked for t = {} s", source_, times_.front(),
                                  times_.back(), t));
  const auto it = std::upper_bound(times_.begin(), times_.end(), t);
  const auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - times_.begin(), 1) - 1);
  return std::min(k, times_.size() - 2);
}

Real MotionLaw::displacement(Real t) const {
  switch (type_) {
    case Type::harmonic: return amplitude_ * std::sin(omega_ * t);
    case Type::wave_maker: return amplitude_ * (1 - std::cos(omega_ * t));  // = A {1 + sin(omega t - pi/2)}
    case Type::table: {
      const std::size_t k = segment(t);
      const Real s = (t - times_[k]) / (times_[k + 1] - times_[k]);
      return values_[k] + s * (values_[k + 1] - values_[k]);
    }
  }
  return 0;
}

Real MotionLaw::velocity(Real t) const {
  switch (type_) {
    case Type::harmonic: return amplitude_ * omega_ * std::cos(omega_ * t);
    case Type::wave_maker: return amplitude_ * omega_ * std::sin(omega_ * t);  // exactly 0 at t = 0
    case Type::table: {
      const std::size_t k = segment(t);
      return (values_[k + 1] - values_[k]) / (times_[k + 1] - times_[k]);
    }
  }
  return 0;
}

Real MotionLaw::max_speed() const {
  if (type_ != Type::table) return std::abs(amplitude_ * omega_);
  Real v = 0;
  for (std::size_t k = 0; k + 1 < times_.size(); ++k)
    v = std::max(v, std::abs((values_[k + 1] - values_[k]) / (times_[k + 1] - times_[k])));
  return v;
}

Real MotionLaw::first_time() const {
  return type_ == Type::table ? times_.front() : -std::numeric_limits<Real>::infinity();
}

Real MotionLaw::last_time() const {
  return type_ == Type::table ? times_.back() : std::numeric_limits<Real>::infinity();
}

namespace {

/// The numbers of a row split at commas, semicolons and blanks; false if a token is not a number.
bool parse_row(const std::string& line, std::vector<Real>& out) {
  out.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ',' || line[i] == ';' || std::isspace(static_cast<unsigned char>(line[i])))) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ',' && line[j] != ';' && !std::isspace(static_cast<unsigned char>(line[j]))) ++j;
    Real v = 0;
    const auto [end, ec] = std::from_chars(line.data() + i, line.data() + j, v);
    if (ec != std::errc() || end != line.data() + j) return false;
    out.push_back(v);
    i = j;
  }
  return true;
}

}  // namespace

MotionLaw read_motion_table(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the motion table", path));
  std::vector<Real> times, values, row;
  std::string line;
  int number = 0;
  bool first_row = true;
  while (std::getline(in, line)) {
    ++number;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r,;") == std::string::npos) continue;
    const bool numeric = parse_row(line, row);
    if (!numeric && first_row) {  // a header line
      first_row = false;
      continue;
    }
    first_row = false;
    if (!numeric || row.size() != 2)
      throw InputError(fmt::format("{}:{}: motion table: expected two numbers 'time, displacement' (s, m), got '{}'",
                                   path, number, line));
    if (!times.empty() && !(row[0] > times.back()))
      throw InputError(fmt::format("{}:{}: motion table: times must strictly increase (t = {} s after {} s)", path,
                                   number, row[0], times.back()));
    times.push_back(row[0]);
    values.push_back(row[1]);
  }
  return MotionLaw::table(std::move(times), std::move(values), path);
}

}  // namespace ryushi::fluid
